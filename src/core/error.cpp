#include "core/error.hpp"

#include <sstream>

namespace vawt::core {

namespace {
std::string compose(const std::string& where, const std::string& value,
                    const std::string& expected) {
  std::ostringstream os;
  os << where << ": ";
  if (value.empty()) {
    os << "missing; expected " << expected;
  } else {
    os << "got '" << value << "', expected " << expected;
  }
  return os.str();
}
}  // namespace

InputError::InputError(const std::string& where, const std::string& value,
                       const std::string& expected)
    : Error(compose(where, value, expected)), where_(where) {}

InputError::InputError(const std::string& message) : Error(message) {}

std::string format_number(double value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

}  // namespace vawt::core
