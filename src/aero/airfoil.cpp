#include "aero/airfoil.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"

namespace vawt::aero {

using core::format_number;
using core::InputError;

namespace {

/// Linear interpolation in one block; repeated alpha rows form a step (zero-width intervals are
/// never selected by upper_bound).
void block_at(const AirfoilTable::Block& b, double alpha, double& cl, double& cd, double& cm) {
  const auto& a = b.alpha;
  auto it = std::upper_bound(a.begin(), a.end(), alpha);
  if (it == a.begin()) it = a.begin() + 1;
  if (it == a.end()) it = a.end() - 1;
  const auto i = static_cast<std::size_t>(it - a.begin());
  const double w = (alpha - a[i - 1]) / (a[i] - a[i - 1]);
  cl = b.cl[i - 1] + w * (b.cl[i] - b.cl[i - 1]);
  cd = b.cd[i - 1] + w * (b.cd[i] - b.cd[i - 1]);
  cm = b.cm[i - 1] + w * (b.cm[i] - b.cm[i - 1]);
}

double wrap(double alpha) {
  // to [-pi, pi)
  alpha = std::fmod(alpha + core::pi, core::two_pi);
  if (alpha < 0.0) alpha += core::two_pi;
  return alpha - core::pi;
}

struct Row {
  double alpha_deg, cl, cd, cm;
  int line;
};

/// Validates and converts the rows of one block; mirrors alpha >= 0 data.
AirfoilTable::Block make_block(const std::string& file, double re, std::vector<Row> rows) {
  if (rows.size() < 2) {
    throw InputError(file + ": Re block " + format_number(re) + ": " + std::to_string(rows.size()) +
                     " rows; expected a table of alpha, CL, CD");
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].alpha_deg < rows[i - 1].alpha_deg) {
      throw InputError(file + ":" + std::to_string(rows[i].line) + ": alpha " +
                       format_number(rows[i].alpha_deg) + " deg after " +
                       format_number(rows[i - 1].alpha_deg) +
                       " deg; expected alpha ascending within each Reynolds-number block");
    }
    if (rows[i].alpha_deg == rows[i - 1].alpha_deg && i + 1 < rows.size() &&
        rows[i + 1].alpha_deg == rows[i].alpha_deg) {
      throw InputError(file + ":" + std::to_string(rows[i].line) +
                       ": alpha repeated three times; expected at most a step (two rows)");
    }
  }
  if (rows.front().alpha_deg >= 0.0) {  // symmetric section given for alpha >= 0 only
    std::vector<Row> mirrored;
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
      if (it->alpha_deg > 0.0)
        mirrored.push_back({-it->alpha_deg, -it->cl, it->cd, -it->cm, it->line});
    }
    mirrored.insert(mirrored.end(), rows.begin(), rows.end());
    rows.swap(mirrored);
  }
  if (rows.front().alpha_deg > -180.0 + 1e-9 || rows.back().alpha_deg < 180.0 - 1e-9) {
    throw InputError(file + ": Re block " + format_number(re) + ": alpha from " +
                     format_number(rows.front().alpha_deg) + " to " +
                     format_number(rows.back().alpha_deg) +
                     " deg; expected -180 to 180 deg (or 0 to 180 for a symmetric section)");
  }
  AirfoilTable::Block b;
  b.reynolds = re;
  for (const auto& r : rows) {
    if (!std::isfinite(r.cl) || !std::isfinite(r.cd) || !std::isfinite(r.cm)) {
      throw InputError(file + ":" + std::to_string(r.line) + ": non-finite coefficient");
    }
    b.alpha.push_back(core::deg_to_rad(r.alpha_deg));
    b.cl.push_back(r.cl);
    b.cd.push_back(r.cd);
    b.cm.push_back(r.cm);
  }
  return b;
}

/// Parses "a b c [d]" as numbers; false if the line is not a data row.
bool parse_row(const std::string& line, Row& r) {
  std::istringstream is(line);
  std::vector<double> v;
  std::string tok;
  while (is >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return false;
    v.push_back(x);
  }
  if (v.size() < 3 || v.size() > 4) return false;
  r.alpha_deg = v[0];
  r.cl = v[1];
  r.cd = v[2];
  r.cm = v.size() == 4 ? v[3] : 0.0;
  return true;
}

/// A line inside a table that is not a data row: an error naming the file and line (never a row
/// skipped silently: a typo in one coefficient would shift the whole curve).
[[noreturn]] void bad_row(const std::string& path, std::size_t i, const std::string& line) {
  throw InputError(path + ":" + std::to_string(i + 1), line,
                   "a data row of 3 or 4 numbers: alpha_deg, CL, CD[, CM]");
}

bool blank(const std::string& l) {
  return l.find_first_not_of(" \t") == std::string::npos;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw InputError(path, "", "a readable airfoil table file");
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(is, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

AirfoilTable read_cactus(const std::string& path, const std::vector<std::string>& lines) {
  std::vector<AirfoilTable::Block> blocks;
  std::string title = path;
  double re = -1.0;
  bool in_table = false;  ///< inside a block's rows
  std::vector<Row> rows;
  auto flush = [&] {
    if (re > 0.0) blocks.push_back(make_block(path, re, rows));
    rows.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("Title:", 0) == 0) title = l.substr(6);
    if (l.rfind("Reynolds Number:", 0) == 0) {
      flush();
      in_table = false;
      re = std::strtod(l.c_str() + 16, nullptr);
      if (!(re > 0.0)) {
        throw InputError(path + ":" + std::to_string(i + 1), l, "a positive Reynolds number");
      }
      continue;
    }
    // A table runs from its "AOA" header (or its first row) to the next blank line: every line
    // in it must be a data row.
    if (re > 0.0 && !in_table && l.rfind("AOA", 0) == 0) {
      in_table = true;
      continue;
    }
    if (blank(l)) {
      in_table = false;
      continue;
    }
    Row r;
    if (re > 0.0 && parse_row(l, r)) {
      r.line = static_cast<int>(i + 1);
      rows.push_back(r);
      in_table = true;
    } else if (in_table) {
      bad_row(path, i, l);
    }
  }
  flush();
  title.erase(0, title.find_first_not_of(" \t"));
  return AirfoilTable(title, std::move(blocks));
}

/// AeroDyn AirfoilInfo v1.01 ("NumTabs", per table "Re", "NumAlf") or the older single-table
/// layout ("Number of airfoil tables", "Reynolds numbers in millions", rows).
AirfoilTable read_aerodyn(const std::string& path, const std::vector<std::string>& lines) {
  std::vector<AirfoilTable::Block> blocks;
  auto first_number = [](const std::string& l, double& x) {
    std::istringstream is(l);
    std::string tok;
    if (!(is >> tok)) return false;
    char* end = nullptr;
    x = std::strtod(tok.c_str(), &end);
    return end != tok.c_str() && *end == '\0';
  };
  auto has = [](const std::string& l, const char* key) { return l.find(key) != std::string::npos; };
  const bool v101 = std::any_of(lines.begin(), lines.end(),
                                [&](const std::string& l) { return has(l, "NumTabs"); });
  if (v101) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
      double re_m = 0.0;
      if (!(has(lines[i], " Re ") && first_number(lines[i], re_m))) continue;
      std::size_t j = i + 1;
      double nalf = 0.0;
      while (j < lines.size() && !(has(lines[j], "NumAlf") && first_number(lines[j], nalf)))
        ++j;
      if (j == lines.size())
        throw InputError(path + ": table without NumAlf after line " + std::to_string(i + 1));
      std::vector<Row> rows;
      for (std::size_t k = j + 1; k < lines.size() && static_cast<double>(rows.size()) < nalf;
           ++k) {
        Row r;
        const std::string& l = lines[k];
        if (blank(l) || l.find_first_not_of(" \t") == l.find('!')) continue;  // comments
        if (!parse_row(l, r)) bad_row(path, k, l);
        r.line = static_cast<int>(k + 1);
        rows.push_back(r);
      }
      blocks.push_back(make_block(path, re_m * 1e6, rows));
      i = j;
    }
  } else {
    double re_m = 0.0;
    std::vector<Row> rows;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      double x = 0.0;
      if (has(lines[i], "Reynolds numbers in millions") && first_number(lines[i], x)) re_m = x;
      Row r;
      if (re_m > 0.0 && parse_row(lines[i], r)) {
        r.line = static_cast<int>(i + 1);
        rows.push_back(r);
      } else if (!rows.empty() && !blank(lines[i])) {
        bad_row(path, i, lines[i]);  // the rows run to the end of the file
      }
    }
    if (!(re_m > 0.0)) throw InputError(path + ": no 'Reynolds numbers in millions' line");
    blocks.push_back(make_block(path, re_m * 1e6, rows));
  }
  std::string title = lines.empty() ? path : lines.front();
  return AirfoilTable(title, std::move(blocks));
}

}  // namespace

AirfoilTable::AirfoilTable(std::string name, std::vector<Block> blocks)
    : name_(std::move(name)), blocks_(std::move(blocks)) {
  if (blocks_.empty()) throw InputError(name_ + ": no coefficient tables found");
  std::stable_sort(blocks_.begin(), blocks_.end(),
                   [](const Block& a, const Block& b) { return a.reynolds < b.reynolds; });
  for (std::size_t i = 1; i < blocks_.size(); ++i) {
    if (blocks_[i].reynolds == blocks_[i - 1].reynolds) {
      throw InputError(name_ + ": two tables at Re = " + format_number(blocks_[i].reynolds));
    }
  }
}

void AirfoilTable::override_reynolds(double re) {
  if (blocks_.size() != 1) {
    throw InputError("aero.airfoil_reynolds", format_number(re),
                     "no override for a table with " + std::to_string(blocks_.size()) +
                         " Reynolds numbers (only for single-table files)");
  }
  blocks_.front().reynolds = re;
}

Coefficients AirfoilTable::at(double alpha, double re) const {
  alpha = wrap(alpha);
  Coefficients c;
  if (blocks_.size() == 1 || re <= blocks_.front().reynolds) {
    block_at(blocks_.front(), alpha, c.cl, c.cd, c.cm);
    if (blocks_.size() > 1 && re < blocks_.front().reynolds) c.re_clamped = -1;
    if (blocks_.size() == 1 && re != blocks_.front().reynolds) {
      c.re_clamped = re < blocks_.front().reynolds ? -1 : 1;
    }
    return c;
  }
  if (re >= blocks_.back().reynolds) {
    block_at(blocks_.back(), alpha, c.cl, c.cd, c.cm);
    c.re_clamped = re > blocks_.back().reynolds ? 1 : 0;
    return c;
  }
  auto it = std::upper_bound(blocks_.begin(), blocks_.end(), re,
                             [](double v, const Block& b) { return v < b.reynolds; });
  const Block& hi = *it;
  const Block& lo = *(it - 1);
  const double w = std::log(re / lo.reynolds) / std::log(hi.reynolds / lo.reynolds);
  double l1, d1, m1, l2, d2, m2;
  block_at(lo, alpha, l1, d1, m1);
  block_at(hi, alpha, l2, d2, m2);
  c.cl = l1 + w * (l2 - l1);
  c.cd = d1 + w * (d2 - d1);
  c.cm = m1 + w * (m2 - m1);
  return c;
}

AirfoilTable load_airfoil(const std::string& path) {
  const std::vector<std::string> lines = read_lines(path);
  const bool cactus = std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.rfind("Reynolds Number:", 0) == 0;
  });
  return cactus ? read_cactus(path, lines) : read_aerodyn(path, lines);
}

}  // namespace vawt::aero
