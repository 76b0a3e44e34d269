#pragma once
/// \file
/// Shared test helpers: the one named tolerance check, paths to shipped configs and shared data.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace vawt::test {

/// |actual - expected| <= rel * |expected|, with the reason for the tolerance in the message.
inline ::testing::AssertionResult rel_near(double actual, double expected, double rel,
                                           const char* why = "") {
  const double err = std::abs(actual - expected);
  if (err <= rel * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected
                                       << ": relative error " << err / std::abs(expected) << " > "
                                       << rel << (why[0] ? " (" : "") << why << (why[0] ? ")" : "");
}

#define EXPECT_REL_NEAR(actual, expected, rel, why) \
  EXPECT_TRUE(::vawt::test::rel_near((actual), (expected), (rel), (why)))

inline std::string source_path(const std::string& rel) {
  return std::string(VAWT_SOURCE_DIR) + "/" + rel;
}
inline std::string shared_path(const std::string& rel) {
  return std::string(VAWT_SHARED_DIR) + "/" + rel;
}

}  // namespace vawt::test
