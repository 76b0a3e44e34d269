// Config-reader fuzzing (issue 13): deterministic mutations of every shipped config (each scalar
// value replaced by 0, -1, a huge value, NaN, infinity, a string, a list, a map or nothing; each
// value line deleted; the file truncated at pseudo-random offsets) go through the loader and every
// validator the tools run before computing (load_case, apply_overrides, check_limits,
// validate_structure, validate_transient, load_problem). Each must either pass or throw
// core::InputError (exit 2) or core::NumericalError (exit 3) with a one-line message; anything
// else (another exception, a crash) fails the test, naming the config, line and mutation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/config.hpp"
#include "io/problem_config.hpp"

using namespace vawt;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> shipped_configs() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(VAWT_SOURCE_DIR) / "configs")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream is(text);
  std::string l;
  while (std::getline(is, l))
    lines.push_back(l);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += l + '\n';
  return s;
}

/// What the tools check before any computation; returns "" or what went wrong.
std::string check(const std::string& text, const fs::path& cfg, const fs::path& tmp,
                  bool optimize) {
  try {
    try {
      // the config's own path for messages and relative data files (nothing is read from it)
      io::Case c = io::load_case_from_string(text, cfg.string());
      io::apply_overrides(c, {});
      if (c.has_section) {
        io::validate_structure(c);
        io::check_limits(c, io::RunKind::kModal);
      }
      if (c.aero.present) {
        io::check_limits(c, io::RunKind::kRigid);
        io::validate_transient(c, false);
        if (c.has_section) io::check_limits(c, io::RunKind::kAeroelastic);
      }
      if (optimize) {
        std::ofstream(tmp, std::ios::binary) << text;
        (void)io::load_problem(tmp.string());
      }
    } catch (const core::InputError& e) {
      const std::string msg = e.what();
      if (msg.find('\n') != std::string::npos) return "a message of several lines: " + msg;
      if (msg.empty()) return "an empty message";
    } catch (const core::NumericalError& e) {
      const std::string msg = e.what();
      if (msg.find('\n') != std::string::npos) return "a message of several lines: " + msg;
    }
  } catch (const std::exception& e) {
    return std::string("an uncaught ") + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return "an uncaught non-standard exception";
  }
  return "";
}

}  // namespace

TEST(ConfigFuzz, EveryMutationOfEveryShippedConfigFailsCleanly) {
  // key: value lines (the value up to a comment); flow maps and lists are replaced whole
  const std::regex value_line(
      R"(^(\s*-?\s*[A-Za-z_][A-Za-z0-9_.]*:\s+)([^#\s][^#]*?)(\s*(#.*)?)$)");
  const std::vector<std::string> values = {"0",    "-1",  "1e300",   "1000000000", ".nan",
                                           ".inf", "abc", "[1, 2]",  "{a: 1}",     "",
                                           "\"\"", "2.5", "-1e-300", "[[0, 1]]"};
  const fs::path tmp =
      fs::temp_directory_path() / ("vawt-fuzz-" + std::to_string(::getpid()) + ".yaml");
  int runs = 0, failures = 0;
  for (const fs::path& cfg : shipped_configs()) {
    std::ifstream is(cfg);
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string text = ss.str();
    const bool optimize = text.find("\noptimize:") != std::string::npos;
    ASSERT_EQ(check(text, cfg, tmp, optimize), "") << cfg << " as shipped";
    const std::vector<std::string> lines = split_lines(text);
    auto run = [&](const std::string& mutant, const std::string& what) {
      ++runs;
      const std::string err = check(mutant, cfg, tmp, optimize);
      if (!err.empty() && ++failures <= 20) {
        ADD_FAILURE() << cfg.filename().string() << ": " << what << ": " << err;
      }
    };
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::smatch m;
      if (!std::regex_match(lines[i], m, value_line)) continue;
      for (const auto& v : values) {
        std::vector<std::string> mutant = lines;
        mutant[i] = m[1].str() + v;
        run(join(mutant), "line " + std::to_string(i + 1) + " value '" + v + "'");
      }
      std::vector<std::string> deleted = lines;
      deleted.erase(deleted.begin() + static_cast<long>(i));
      run(join(deleted), "line " + std::to_string(i + 1) + " deleted");
    }
    // truncation at 24 offsets of a fixed linear congruential sequence (Knuth's MMIX constants)
    unsigned long long x = 12345;
    for (int k = 0; k < 24; ++k) {
      x = 6364136223846793005ULL * x + 1442695040888963407ULL;
      const std::size_t at = static_cast<std::size_t>((x >> 33) % text.size());
      run(text.substr(0, at), "truncated at byte " + std::to_string(at));
    }
  }
  std::error_code ec;
  fs::remove(tmp, ec);
  EXPECT_EQ(failures, 0) << failures << " of " << runs << " mutations failed";
  EXPECT_GT(runs, 1000);  // the mutations really ran (7 configs, about 100 values each)
}
