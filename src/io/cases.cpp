#include "io/cases.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/config.hpp"
#include "io/output.hpp"

namespace fs = std::filesystem;

namespace vawt::io {

using core::InputError;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, sep))
    out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

/// Writes text to path through a temporary file and a rename (readers never see half a file).
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream os(tmp);
    if (!os) throw core::Error("cannot write " + tmp);
    os << text;
    if (!os) throw core::Error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += '"';
    q += ch == '\n' ? ' ' : ch;
  }
  return q + "\"";
}

const std::vector<std::string> kTools = {"modal", "transient", "transient-rigid"};

}  // namespace

SweepAxis parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  SweepAxis a;
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--sweep", text, "KEY=V1,V2,... (a config key path, '=', values)");
  }
  a.key = trim(text.substr(0, eq));
  for (const std::string& v : split(text.substr(eq + 1), ',')) {
    const std::string t = trim(v);
    if (t.empty()) throw InputError("--sweep " + a.key, text, "non-empty values V1,V2,...");
    a.values.push_back(t);
  }
  if (a.values.empty()) throw InputError("--sweep " + a.key, text, "at least one value");
  for (const std::string& part : split(a.key, '.')) {
    if (part.empty()) throw InputError("--sweep", a.key, "a dotted key path such as wind.tsr");
  }
  return a;
}

std::string yaml_with(const std::string& yaml, const std::string& name,
                      const std::vector<std::pair<std::string, std::string>>& values) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", std::string("readable YAML (") + e.what() + ")");
  }
  for (const auto& [key, value] : values) {
    const std::vector<std::string> parts = split(key, '.');
    YAML::Node cur;
    cur.reset(root);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (cur[parts[i]] && !cur[parts[i]].IsMap()) {
        throw InputError("--sweep " + key, value,
                         "a key under a map (" + parts[i] + " is not a section of the config)");
      }
      YAML::Node next = cur[parts[i]];
      cur.reset(next);
    }
    if (parts.size() == 2 && parts[0] == "wind") {
      for (const char* k : {"wind_speed_mps", "wind_speed_mph", "tsr"}) {
        if (parts[1] != k) cur.remove(k);
      }
    }
    if (!value.empty() && value.front() == '[') {
      try {
        cur[parts.back()] = YAML::Load(value);  // a list, e.g. [0.25, 0.5]
      } catch (const YAML::Exception&) {
        throw InputError("--sweep " + key, value, "a YAML list [a, b, ...]");
      }
    } else {
      cur[parts.back()] = value;
    }
  }
  YAML::Emitter em;
  em << root;
  return std::string(em.c_str()) + "\n";
}

std::string config_with(const std::string& config_path,
                        const std::vector<std::pair<std::string, std::string>>& values) {
  std::ifstream is(config_path);
  if (!is) throw InputError(config_path, "", "a readable config file");
  std::ostringstream text;
  text << is.rdbuf();
  return yaml_with(text.str(), config_path, values);
}

std::string case_dir(const CaseList& list, const std::string& id) {
  return (fs::path(list.dir) / id).string();
}

namespace {

std::string case_id(std::size_t n, std::size_t total) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total).size());
  const std::string num = std::to_string(n + 1);
  return "case-" + std::string(width - std::min(num.size(), width), '0') + num;
}

void check_tool(const std::string& tool) {
  if (std::find(kTools.begin(), kTools.end(), tool) == kTools.end()) {
    throw InputError("--tool", tool, "modal, transient or transient-rigid");
  }
}

}  // namespace

CaseList make_cases(const std::string& config_path, const std::vector<SweepAxis>& axes,
                    const std::string& tool, const std::string& dir) {
  check_tool(tool);
  if (axes.empty()) throw InputError("--sweep", "", "at least one --sweep KEY=V1,V2,...");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (axes[i].key == axes[j].key) throw InputError("--sweep", axes[i].key, "each key once");
    }
  }
  // the base case's airfoil, made absolute (the case folders are elsewhere)
  std::vector<std::pair<std::string, std::string>> fixed;
  {
    Case base = load_case(config_path);
    if (base.aero.present) {
      try {
        fixed.emplace_back("aero.airfoil",
                           fs::absolute(resolve_airfoil(base)).lexically_normal().string());
      } catch (const InputError&) {
        if (tool != "modal") throw;  // a modal run never reads it
      }
    }
  }
  std::size_t total = 1;
  for (const auto& a : axes)
    total *= a.values.size();
  if (total > 100000) {
    throw InputError("--sweep", std::to_string(total) + " cases", "at most 100000 cases");
  }
  std::vector<std::vector<std::string>> values;
  std::vector<std::string> texts;
  for (std::size_t n = 0; n < total; ++n) {
    std::vector<std::pair<std::string, std::string>> kv = fixed;
    std::size_t rest = n;
    std::vector<std::size_t> pick(axes.size());
    for (std::size_t i = axes.size(); i-- > 0;) {  // the last axis varies fastest
      pick[i] = rest % axes[i].values.size();
      rest /= axes[i].values.size();
    }
    std::vector<std::string> v;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      v.push_back(axes[i].values[pick[i]]);
      kv.emplace_back(axes[i].key, v.back());
    }
    values.push_back(v);
    texts.push_back(config_with(config_path, kv));
  }
  return make_case_list(fs::absolute(config_path).lexically_normal().string(), axes, values, texts,
                        tool, dir);
}

CaseList make_case_list(const std::string& base_config, const std::vector<SweepAxis>& axes,
                        const std::vector<std::vector<std::string>>& values,
                        const std::vector<std::string>& configs, const std::string& tool,
                        const std::string& dir) {
  check_tool(tool);
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_empty(dir, ec)) {
    throw InputError("--out", dir, "a new or empty folder (it holds files already)");
  }
  CaseList list;
  list.dir = dir;
  list.tool = tool;
  list.base_config = base_config;
  list.axes = axes;
  const std::size_t total = configs.size();
  const fs::path staging = fs::path(dir).string() + ".making-" + std::to_string(::getpid());
  fs::remove_all(staging, ec);
  fs::create_directories(staging);
  try {
    nlohmann::json manifest = {{"tool", tool}, {"base_config", list.base_config}};
    nlohmann::json jaxes = nlohmann::json::array();
    for (const auto& a : axes)
      jaxes.push_back({{"key", a.key}, {"values", a.values}});
    manifest["sweep"] = jaxes;
    nlohmann::json jcases = nlohmann::json::array();
    for (std::size_t n = 0; n < total; ++n) {
      CaseEntry e;
      e.id = case_id(n, total);
      e.values = values.at(n);
      const fs::path cdir = staging / e.id;
      fs::create_directories(cdir);
      const std::string cfg = (cdir / "config.yaml").string();
      {
        std::ofstream os(cfg);
        os << "# " << e.id << " of a case list made by vawt-cases from " << list.base_config
           << "\n";
        for (std::size_t i = 0; i < axes.size(); ++i)
          os << "#   " << axes[i].key << " = " << e.values[i] << "\n";
        os << configs[n];
      }
      try {
        Case c = load_case(cfg);
        if (tool != "modal") {
          apply_overrides(c, Overrides{});
          validate_transient(c, tool == "transient");
        }
      } catch (const InputError& err) {
        // name the case's config where it will be, not in the staging folder
        std::string what = err.what();
        const std::string from = staging.string(), to = fs::path(dir).string();
        for (auto p = what.find(from); p != std::string::npos; p = what.find(from, p + to.size()))
          what.replace(p, from.size(), to);
        std::string where;
        for (std::size_t i = 0; i < axes.size(); ++i)
          where += (i ? ", " : "") + axes[i].key + " = " + e.values[i];
        throw InputError(e.id + " (" + where + "): " + what);
      }
      jcases.push_back({{"id", e.id}, {"values", e.values}});
      list.cases.push_back(e);
    }
    manifest["cases"] = jcases;
    write_json((staging / "cases.json").string(), manifest);
    list.dir = staging.string();
    write_cases_csv(list);
    list.dir = dir;
    if (fs::exists(dir)) fs::remove(dir);  // empty (checked above)
    const fs::path parent = fs::path(dir).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    fs::rename(staging, dir);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  return list;
}

CaseList read_cases(const std::string& dir) {
  const fs::path mf = fs::path(dir) / "cases.json";
  std::ifstream is(mf);
  if (!is) throw InputError("DIR", dir, "a case list made by `vawt-cases make` (no cases.json)");
  nlohmann::json j;
  try {
    is >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(mf.string(), "", std::string("a readable manifest (") + e.what() + ")");
  }
  CaseList list;
  list.dir = dir;
  list.tool = j.at("tool").get<std::string>();
  list.base_config = j.at("base_config").get<std::string>();
  for (const auto& a : j.at("sweep"))
    list.axes.push_back(
        {a.at("key").get<std::string>(), a.at("values").get<std::vector<std::string>>()});
  for (const auto& c : j.at("cases")) {
    CaseEntry e;
    e.id = c.at("id").get<std::string>();
    e.values = c.at("values").get<std::vector<std::string>>();
    std::ifstream st(fs::path(case_dir(list, e.id)) / "status.json");
    if (st) {
      nlohmann::json s;
      try {
        st >> s;
        e.status = s.value("status", "pending");
        e.message = s.value("message", "");
      } catch (const nlohmann::json::exception&) {
        e.status = "pending";  // a status being written when we looked: not finished
      }
    }
    if (e.status == "done" && !fs::exists(fs::path(case_dir(list, e.id)) / "out/summary.json")) {
      e.status = "pending";
    }
    list.cases.push_back(e);
  }
  return list;
}

void write_cases_csv(const CaseList& list) {
  std::ostringstream os;
  os << "case_id";
  for (const auto& a : list.axes)
    os << ',' << csv_cell(a.key);
  os << ",status,message\n";
  for (const auto& c : list.cases) {
    os << c.id;
    for (const auto& v : c.values)
      os << ',' << csv_cell(v);
    os << ',' << c.status << ',' << csv_cell(c.message) << '\n';
  }
  write_atomically((fs::path(list.dir) / "cases.csv").string(), os.str());
}

bool case_done(const CaseList& list, const std::string& id) {
  const fs::path d = case_dir(list, id);
  std::ifstream st(d / "status.json");
  if (!st) return false;
  try {
    nlohmann::json s;
    st >> s;
    return s.value("status", "") == "done" && fs::exists(d / "out/summary.json");
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

void write_status(const CaseList& list, const std::string& id, const nlohmann::json& status) {
  write_atomically((fs::path(case_dir(list, id)) / "status.json").string(), status.dump(2) + "\n");
}

std::size_t case_index(const CaseList& list, const std::string& id) {
  for (std::size_t i = 0; i < list.cases.size(); ++i) {
    if (list.cases[i].id == id) return i;
  }
  throw InputError("ID", id,
                   "a case id of " + list.dir + " (`vawt-cases list " + list.dir + "` names them)");
}

}  // namespace vawt::io
