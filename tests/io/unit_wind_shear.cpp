// The wind.shear and wind.ground_clearance_m keys: a profile built at the operating point with
// U_ref at the reference height (the equator by default), and each bad value an InputError that
// names the key, the value and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/config.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

// pow/log of O(1-10) numbers: a few ulp (relative).
constexpr double kRoundOff = 1e-13;

/// A rotor with an aero-free config and the given wind section (the shear only needs the path).
std::string with_wind(const std::string& wind) {
  return R"(
name: t
rotor: {blades: 2, rotor_speed_rpm: 50}
geometry: {type: troposkien, equator_radius_m: 1.0, half_height_m: 1.0}
wind:
)" + wind;
}

void expect_error(const std::string& yaml, const std::vector<std::string>& fragments) {
  try {
    const io::Case c = io::load_case_from_string(yaml, "case.yaml");
    (void)io::operating_point(c, c.wind_speeds.at(0));
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << msg << " | " << f;
  }
}

}  // namespace

TEST(WindShearConfig, NoShearIsUniform) {
  const io::Case c = io::load_case_from_string(with_wind("  wind_speed_mps: 9.0\n"), "case.yaml");
  const core::OperatingPoint op = io::operating_point(c, 9.0);
  EXPECT_EQ(op.wind.law(), core::WindProfile::Law::kUniform);
  EXPECT_EQ(op.wind.speed_at(0.3), 9.0);
}

TEST(WindShearConfig, PowerLawFromTheEquatorByDefault) {
  const io::Case c =
      io::load_case_from_string(with_wind("  wind_speed_mps: 9.0\n  ground_clearance_m: 4.0\n"
                                          "  shear: {law: power, exponent: 0.2}\n"),
                                "case.yaml");
  const core::OperatingPoint op = io::operating_point(c, 9.0);
  ASSERT_EQ(op.wind.law(), core::WindProfile::Law::kPower);
  // the equator of the H = 2 m troposkien is 1 m above the bottom hub, 5 m above the ground
  EXPECT_REL_NEAR(op.wind.reference_height(), 5.0, kRoundOff, "clearance + half height");
  EXPECT_REL_NEAR(op.wind.speed_at(1.0), 9.0, kRoundOff, "U_ref at the equator");
  EXPECT_REL_NEAR(op.wind.speed_at(0.0), 9.0 * std::pow(4.0 / 5.0, 0.2), kRoundOff, "bottom hub");
}

TEST(WindShearConfig, LogLawWithAReferenceHeight) {
  const io::Case c = io::load_case_from_string(
      with_wind("  wind_speed_mps: 9.0\n  ground_clearance_m: 4.0\n"
                "  shear: {law: log, roughness_length_m: 0.03, reference_height_m: 10}\n"),
      "case.yaml");
  const core::OperatingPoint op = io::operating_point(c, 9.0);
  ASSERT_EQ(op.wind.law(), core::WindProfile::Law::kLog);
  EXPECT_REL_NEAR(op.wind.speed_at(2.0), 9.0 * std::log(6.0 / 0.03) / std::log(10.0 / 0.03),
                  kRoundOff, "log law at the top hub");
}

TEST(WindShearConfig, BadValuesNameTheKey) {
  const std::string u = "  wind_speed_mps: 9.0\n";
  expect_error(with_wind(u + "  shear: {law: power, exponent: -0.1}\n"),
               {"wind.shear.exponent", "-0.1", ">= 0"});
  expect_error(with_wind(u + "  shear: {law: log, roughness_length_m: 0}\n"),
               {"wind.shear.roughness_length_m", "0", "> 0"});
  expect_error(with_wind(u + "  shear: {law: log, roughness_length_m: -0.1}\n"),
               {"wind.shear.roughness_length_m", "-0.1"});
  expect_error(with_wind(u + "  shear: {law: power, exponent: 0.2, reference_height_m: 0}\n"),
               {"wind.shear.reference_height_m", "0", "> 0"});
  expect_error(
      with_wind(u + "  shear: {law: log, roughness_length_m: 0.1, reference_height_m: -5}\n"),
      {"wind.shear.reference_height_m", "-5"});
  expect_error(with_wind(u + "  shear: {law: log, roughness_length_m: 2, reference_height_m: 1}\n"),
               {"wind.shear.reference_height_m", "1", "roughness length"});
  expect_error(with_wind(u + "  shear: {law: cubic}\n"), {"wind.shear.law", "cubic", "power"});
  expect_error(with_wind(u + "  shear: {law: power}\n"), {"wind.shear.exponent"});
  expect_error(with_wind(u + "  ground_clearance_m: -1\n"), {"wind.ground_clearance_m", "-1"});
  // the default reference height (the equator, 1 m above the ground here) below z0
  expect_error(with_wind(u + "  shear: {law: log, roughness_length_m: 1.5}\n"),
               {"wind.shear.roughness_length_m", "1.5", "reference height"});
}
