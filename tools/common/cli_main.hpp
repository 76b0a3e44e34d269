#pragma once
/// \file
/// Shared error handling of the vawt tools: input errors (config, flags) print one line and exit
/// with status 2; numerical failures exit 3; anything else 1.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "core/error.hpp"

namespace vawt::cli {

inline constexpr int kExitInput = 2;
inline constexpr int kExitNumerical = 3;

/// Runs body() and maps exceptions to exit codes with a one-line message on stderr.
template <class Body>
int guarded(const std::string& tool, Body&& body) {
  try {
    return body();
  } catch (const core::InputError& e) {
    std::cerr << tool << ": error: " << e.what() << '\n';
    return kExitInput;
  } catch (const core::NumericalError& e) {
    std::cerr << tool << ": numerical failure: " << e.what() << '\n';
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << '\n';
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
