#pragma once
/// \file
/// Typed errors shared by every vawt module.
///
/// - InputError: a config key, CLI flag or data file holds a value the model cannot take. Its
///   message names the thing, the bad value and what was expected; tools print it on one line and
///   exit with status 2 (STYLE.md, "Errors").
/// - NumericalError: a computation failed (singular factorization, NaN, non-convergence). Its
///   message says what diverged and where.
///
/// Usage:
///   throw vawt::core::InputError("geometry.arc_radius_m", "-1", "a positive length in metres");
#include <stdexcept>
#include <string>

namespace vawt::core {

/// Base of all vawt errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid user input: config key, CLI flag, data file. Maps to exit status 2.
class InputError : public Error {
 public:
  /// \param where   the key path or flag, e.g. "section.wall_thickness_m" or "--rpm-step"
  /// \param value   the offending value as text (may be empty for a missing key)
  /// \param expected what would have been accepted
  InputError(const std::string& where, const std::string& value, const std::string& expected);
  /// Free-form message (already one line, naming the thing and what was expected).
  explicit InputError(const std::string& message);

  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

/// A numerical failure: what diverged and where.
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// Formats a double for messages with enough digits to be unambiguous.
std::string format_number(double value);

}  // namespace vawt::core
