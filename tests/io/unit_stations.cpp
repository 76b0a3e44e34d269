// Sections placed by height (`z_m`) and step changes (`above:` / `below:` at one station):
// the station lands where the blade path is at that height, a step keeps each side's section up
// to the step, the mesh puts a node on it, and the blade's mass is the exact piecewise integral.
#include <gtest/gtest.h>

#include <iomanip>
#include <sstream>
#include <string>

#include "beam/beam_model.hpp"
#include "core/error.hpp"
#include "io/config.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

std::string direct(double mass) {
  return "{type: direct, chord_m: 0.5, EA_n: 3e8, EI_flatwise_nm2: 2e5, EI_edgewise_nm2: 8e5, "
         "GJ_nm2: 1e5, GA_n: 5e7, mass_per_length_kg_m: " +
         std::to_string(mass) + ", radius_of_gyration_m: 0.1, lambda: 0.97}";
}

/// A straight vertical blade, 10 m, with a step from 30 kg/m (above) to 10 kg/m (below) at
/// z = 3 m, and uniform pieces on either side.
std::string stepped(const std::string& mesh) {
  return "rotor: {blades: 2, rotor_speed_rpm: 50}\n"
         "geometry: {type: straight, radius_m: 3, height_m: 10}\n"
         "structure: {mesh_elements: " +
         mesh +
         "}\n"
         "section:\n"
         "  stations:\n"
         "    - {z_m: 10.0, " +
         direct(30.0).substr(1) +
         "\n"
         "    - z_m: 3.0\n"
         "      above: " +
         direct(30.0) +
         "\n"
         "      below: " +
         direct(10.0) +
         "\n"
         "    - {z_m: 0.0, " +
         direct(10.0).substr(1) + "\n";
}

}  // namespace

TEST(Stations, PlacedByHeightOnTheBladePath) {
  // The 17-m Sandia shape: the equator (half the height) is mid-span by symmetry; the hubs are
  // the ends. Stations given bottom-up are sorted along s (from the top hub).
  const std::string yaml =
      "rotor: {blades: 2, rotor_speed_rpm: 50}\n"
      "geometry: {type: sandia, equator_radius_m: 8.365, arc_radius_m: 5.64, "
      "straight_length_m: 6.21}\n"
      "section:\n  stations:\n"
      "    - {z_m: 0.0, " +
      direct(10.0).substr(1) + "\n    - {z_m: HALF, " + direct(20.0).substr(1) +
      "\n    - {z_m: TOP, " + direct(30.0).substr(1) + "\n";
  io::Case probe = io::load_case_from_string(
      "rotor: {blades: 2, rotor_speed_rpm: 50}\ngeometry: {type: sandia, equator_radius_m: 8.365, "
      "arc_radius_m: 5.64, straight_length_m: 6.21}\n",
      "probe.yaml");
  const double H = probe.path->height();
  std::string y = yaml;
  auto exact = [](double v) {
    std::ostringstream o;
    o << std::setprecision(17) << v;
    return o.str();
  };
  y.replace(y.find("HALF"), 4, exact(0.5 * H));
  y.replace(y.find("TOP"), 3, exact(H));
  const io::Case c = io::load_case_from_string(y, "z.yaml");
  const auto& st = c.sections.stations();
  ASSERT_EQ(st.size(), 3u);
  EXPECT_DOUBLE_EQ(st[0].props.mass, 30.0);  // the top station first
  EXPECT_EQ(st[0].s_over_l, 0.0);            // a hub: the table's end exactly
  EXPECT_NEAR(st[1].s_over_l, 0.5, 1e-12);   // the bisection's round-off
  EXPECT_EQ(st[2].s_over_l, 1.0);
}

TEST(Stations, StepChangeKeepsEachSideAndGetsAMeshNode) {
  // 37 elements: without a node at the step (s = 7 m of 10), it would sit inside an element
  // whose Gauss points see a blend, and the blade's mass would miss 30 * 7 + 10 * 3 = 240 kg by
  // up to half an element's mass difference (5 kg).
  const io::Case c = io::load_case_from_string(stepped("37"), "step.yaml");
  ASSERT_EQ(c.sections.steps().size(), 1u);
  EXPECT_NEAR(c.sections.steps()[0], 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(c.sections.at(0.7 - 1e-9).mass, 30.0);
  EXPECT_DOUBLE_EQ(c.sections.at(0.7 + 1e-9).mass, 10.0);
  const beam::BeamModel m =
      beam::build_beam_model(c.path, c.sections, c.beam);  // the model as the drivers build it
  bool node_on_step = false;
  for (double s : m.s_node)
    node_on_step = node_on_step || std::abs(s - 7.0) < 1e-9;
  EXPECT_TRUE(node_on_step);
  EXPECT_REL_NEAR(m.blade_mass, 240.0, 1e-12, "piecewise-constant mass integrated exactly");
}

TEST(Stations, BadPositionsNameTheKey) {
  // both positions, none, and a height off the blade
  for (const auto& [from, to, key] :
       {std::tuple<std::string, std::string, std::string>{
            "- {z_m: 10.0,", "- {z_m: 10.0, s_over_length: 0,", "section.stations[0]"},
        {"- {z_m: 10.0,", "- {", "section.stations[0]"},
        {"- {z_m: 0.0,", "- {z_m: -1.0,", "z_m"}}) {
    std::string y = stepped("20");
    y.replace(y.find(from), from.size(), to);
    try {
      io::load_case_from_string(y, "bad.yaml");
      ADD_FAILURE() << "accepted: " << to;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}
