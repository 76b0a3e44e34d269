#pragma once
/// \file
/// Shared error handling of the vawt tools: input errors (config, flags) print one line and exit
/// with status 2; numerical failures exit 3; anything else 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "core/error.hpp"

namespace vawt::cli {

inline constexpr int kExitInput = 2;
inline constexpr int kExitNumerical = 3;

/// A message on one line: line breaks (a YAML parser's context, a quoted file line) become "; ",
/// other control bytes are escaped.
inline std::string one_line(const std::string& msg) {
  std::string out;
  for (char ch : msg) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      out += "; ";
    } else if (ch == '\r' || ch == '\t') {
      out += ' ';
    } else if (u < 0x20 || u == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", u);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out;
}

/// Runs body() and maps exceptions to exit codes with a one-line message on stderr (README
/// "Errors and exit codes"): 2 bad input, 3 a numerical failure, 1 anything else (a bug).
template <class Body>
int guarded(const std::string& tool, Body&& body) {
  try {
    return body();
  } catch (const core::InputError& e) {
    std::cerr << tool << ": error: " << one_line(e.what()) << '\n';
    return kExitInput;
  } catch (const core::NumericalError& e) {
    std::cerr << tool << ": numerical failure: " << one_line(e.what()) << '\n';
    return kExitNumerical;
  } catch (const std::bad_alloc&) {
    std::cerr << tool << ": error: out of memory (README \"Limits\": lower the sizes or "
              << "$VAWT_MEMORY_LIMIT_GB)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << one_line(e.what()) << '\n';
    return 1;
  }
}

/// Parses the command line; a bad flag prints one line (or the help text) and exits.
inline void parse(CLI::App& app, int argc, char** argv, const std::string& tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": error: " << e.what() << " (see --help)\n";
    std::exit(kExitInput);
  }
}

}  // namespace vawt::cli
