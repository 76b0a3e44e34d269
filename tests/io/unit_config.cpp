// Config reading: every shipped config loads; each kind of bad input is an InputError naming the
// key, the bad value and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/config.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

const char* kGood = R"(
name: t
rotor: {blades: 2, rotor_speed_rpm: 50}
geometry: {type: sandia, equator_radius_m: 8.365, arc_radius_m: 5.64, straight_length_m: 6.21}
section:
  type: direct
  chord_m: 0.5
  EA_n: 3.0e8
  EI_flatwise_nm2: 2.0e5
  EI_edgewise_nm2: 8.0e5
  GJ_nm2: 1.5e5
  GA_n: 5.0e7
  mass_per_length_kg_m: 12.0
  radius_of_gyration_m: 0.12
  lambda: 0.97
structure: {mesh_elements: 40}
modal: {rpm_min: 0, rpm_max: 60, rpm_step: 5, modes: 4}
)";

/// Replaces the first occurrence of `from` in the good config.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  s.replace(pos, from.size(), to);
  return s;
}

/// Loads and expects an InputError whose message contains every fragment.
void expect_error(const std::string& yaml, const std::vector<std::string>& fragments) {
  try {
    io::load_case_from_string(yaml, "case.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << msg << " | " << f;
  }
}

}  // namespace

TEST(Config, GoodConfigLoads) {
  const io::Case c = io::load_case_from_string(kGood, "case.yaml");
  EXPECT_EQ(c.blades, 2);
  EXPECT_EQ(c.beam.elements, 40);
  EXPECT_NEAR(c.path->length(), 24.469, 5e-4);
  EXPECT_EQ(c.modal.modal.modes, 4);
  EXPECT_DOUBLE_EQ(c.sections.at(0.5).EI_edge, 8.0e5);
}

TEST(Config, EveryShippedConfigLoads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(test::source_path("configs"))) {
    if (f.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(io::load_case(f.path().string())) << f.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(Config, MissingKey) {
  expect_error(edit("  EA_n: 3.0e8\n", ""), {"case.yaml", "section.EA_n", "missing"});
  expect_error(edit("rotor: {blades: 2, rotor_speed_rpm: 50}", "rotor: {blades: 2}"),
               {"rotor.rotor_speed_rpm", "missing"});
}

TEST(Config, UnknownKey) {
  expect_error(edit("arc_radius_m: 5.64", "arc_radus_m: 5.64"),
               {"geometry.arc_radus_m", "unknown key", "arc_radius_m"});
  expect_error(edit("structure: {mesh_elements: 40}", "structure: {mesh_elements: 40, foo: 1}"),
               {"structure.foo", "unknown key"});
  expect_error(std::string(kGood) + "extra_section: {a: 1}\n", {"extra_section", "unknown key"});
}

TEST(Config, NegativeStiffness) {
  expect_error(edit("EI_flatwise_nm2: 2.0e5", "EI_flatwise_nm2: -2.0e5"),
               {"section.EI_flatwise_nm2", "-200000", "positive"});
}

TEST(Config, InvertedRpmRange) {
  expect_error(edit("rpm_min: 0, rpm_max: 60", "rpm_min: 70, rpm_max: 60"),
               {"modal.rpm_max", "60", "inverted"});
  expect_error(edit("rpm_step: 5", "rpm_step: 0"), {"modal.rpm_step", "positive"});
}

TEST(Config, TooFewElements) {
  expect_error(edit("mesh_elements: 40", "mesh_elements: 1"),
               {"structure.mesh_elements", "'1'", "at least 2"});
}

TEST(Config, NonMonotonicBladePath) {
  const std::string pts =
      "geometry:\n  type: points\n  points_m: [[0, 0], [3, 2], [4, 5], [3, 4], [0, 8]]\n";
  std::string s = kGood;
  const auto a = s.find("geometry:");
  const auto b = s.find('\n', a);
  s.replace(a, b - a + 1, pts);
  expect_error(s, {"case.yaml", "geometry.points_m[3].z", "monotonic"});
}

TEST(Config, BadValuesNameKeyValueAndExpectation) {
  expect_error(edit("blades: 2", "blades: two"), {"rotor.blades", "two"});
  expect_error(edit("type: sandia", "type: helix"), {"geometry.type", "helix", "troposkien"});
  expect_error(edit("lambda: 0.97", "lambda: 1.5"), {"section.lambda", "1.5"});
  expect_error(edit("arc_radius_m: 5.64", "arc_radius_m: 9.0"), {"geometry.arc_radius_m", "9"});
}

TEST(Config, NacaShellAndMaterialErrors) {
  const std::string shell = R"(
rotor: {blades: 2, rotor_speed_rpm: 50}
geometry: {type: troposkien, equator_radius_m: 5, half_height_m: 5}
section: {type: naca_shell, chord_m: 0.4, thickness_ratio: 0.15, wall_thickness_m: 0.004,
          material: aluminium-6063-t6}
)";
  EXPECT_NO_THROW(io::load_case_from_string(shell, "s.yaml"));
  std::string bad = shell;
  bad.replace(bad.find("aluminium-6063-t6"), 17, "wood");
  expect_error(bad, {"section.material", "wood", "aluminium-6063-t6"});
  bad = shell;
  bad.replace(bad.find("0.004"), 5, "0.05");
  expect_error(bad, {"section.wall_thickness_m", "thin wall"});
}

TEST(Config, StationsVaryAlongTheSpan) {
  const std::string yaml = R"(
rotor: {blades: 2, rotor_speed_rpm: 50}
geometry: {type: straight, radius_m: 3, height_m: 10}
section:
  stations:
    - {s_over_length: 0.0, type: direct, chord_m: 0.5, EA_n: 3e8, EI_flatwise_nm2: 2e5,
       EI_edgewise_nm2: 8e5, GJ_nm2: 1e5, GA_n: 5e7, mass_per_length_kg_m: 10,
       radius_of_gyration_m: 0.1, lambda: 0.97}
    - {s_over_length: 1.0, type: direct, chord_m: 0.5, EA_n: 3e8, EI_flatwise_nm2: 4e5,
       EI_edgewise_nm2: 8e5, GJ_nm2: 1e5, GA_n: 5e7, mass_per_length_kg_m: 20,
       radius_of_gyration_m: 0.1, lambda: 0.97}
)";
  const io::Case c = io::load_case_from_string(yaml, "st.yaml");
  EXPECT_DOUBLE_EQ(c.sections.at(0.5).mass, 15.0);
  EXPECT_DOUBLE_EQ(c.sections.at(0.25).EI_flat, 2.5e5);
}

TEST(Config, AutoRevolutionsCarryTheWakeItsLengthDownstream) {
  // transient.revs: auto runs each point for the free stream to carry the wake L rotor diameters
  // downstream: a revolution (2 pi / Omega) moves it 2 pi U / Omega = pi D / TSR, so
  // revs = ceil(L TSR / pi), at least 2. The closed form by hand: L = 3 at TSR 2: 6/pi = 1.91 ->
  // 2; TSR 4.36: 4.16 -> 5; TSR 10: 9.55 -> 10; L = 6 at TSR 5.2: 9.93 -> 10.
  EXPECT_EQ(io::auto_revs(3.0, 2.0), 2);
  EXPECT_EQ(io::auto_revs(3.0, 4.36), 5);
  EXPECT_EQ(io::auto_revs(3.0, 10.0), 10);
  EXPECT_EQ(io::auto_revs(6.0, 5.2), 10);
  EXPECT_EQ(io::auto_revs(3.0, 0.5), 2);  // the start-up revolution and one to average
  // L TSR / pi an integer in exact arithmetic (3 here): no extra revolution from round-off
  EXPECT_EQ(io::auto_revs(core::pi, 3.0), 3);
  const std::string yaml = std::string(kGood) +
                           "aero: {airfoil: x.dat, elements: 4}\nwind: {tsr: 4}\n"
                           "transient: {revs: auto, wake_length_diameters: 3}\n";
  io::Case c = io::load_case_from_string(yaml, "case.yaml");
  EXPECT_TRUE(c.transient.revs_auto);
  EXPECT_EQ(c.transient.revs, 4);  // ceil(12 / pi) = ceil(3.82)
  // a sweep: each point its own, the case's revs the most of them
  io::Overrides o;
  o.tsr_sweep = {2.0, 8.0};
  io::apply_overrides(c, o);
  EXPECT_EQ(io::revs_at(c, c.wind_speeds[0]), 2);
  EXPECT_EQ(io::revs_at(c, c.wind_speeds[1]), 8);  // ceil(24 / pi) = ceil(7.64)
  EXPECT_EQ(c.transient.revs, 8);
  // a number given on the command line replaces auto
  o.revs = 3;
  io::apply_overrides(c, o);
  EXPECT_FALSE(c.transient.revs_auto);
  EXPECT_EQ(io::revs_at(c, c.wind_speeds[1]), 3);
  expect_error(std::string(kGood) +
                   "aero: {airfoil: x.dat, elements: 4}\n"
                   "transient: {revs: auto, wake_length_diameters: 0}\n",
               {"transient.wake_length_diameters", "0", "> 0"});
  expect_error(std::string(kGood) +
                   "aero: {airfoil: x.dat, elements: 4}\n"
                   "transient: {revs: often}\n",
               {"transient.revs", "often", "or auto"});
}

// Whole-rotor keys (rotor.tower, rotor.guys, rotor.drive_train): the tube's section, the guys'
// and drive train's values as given, gravity on by default for a rotor and off for a blade.
TEST(Config, RotorKeysAndTheirDefaults) {
  const io::Case blade = io::load_case_from_string(kGood, "case.yaml");
  EXPECT_FALSE(blade.rotor.enabled);
  EXPECT_EQ(blade.beam.gravity, 0.0);
  const std::string rotor = edit("rotor: {blades: 2, rotor_speed_rpm: 50}", R"(rotor:
  blades: 2
  rotor_speed_rpm: 50
  tower:
    bottom_m: -1
    tube: {outer_diameter_m: 0.5, wall_thickness_m: 0.01, youngs_modulus_pa: 2.0e11,
           shear_modulus_pa: 8.0e10, density_kg_m3: 8000}
  guys: {cables: 4, EA_n: 1.0e7, length_m: 20, angle_deg: 30, pretension_n: 1000}
  drive_train: {mode: braked, shaft_stiffness_nm_per_rad: 1.0e6})");
  const io::Case c = io::load_case_from_string(rotor, "case.yaml");
  EXPECT_TRUE(c.rotor.enabled);
  EXPECT_EQ(c.rotor.blades, 2);
  EXPECT_EQ(c.beam.gravity, core::standard_gravity);
  const double A = core::pi * (0.25 * 0.25 - 0.24 * 0.24);
  EXPECT_NEAR(c.rotor.tower.EA / (2.0e11 * A), 1.0, 1e-14);
  EXPECT_NEAR(c.rotor.tower.mass / (8000 * A), 1.0, 1e-14);
  EXPECT_EQ(c.rotor.tower.z_bottom, -1.0);
  EXPECT_EQ(c.rotor.guys.cables, 4);
  EXPECT_NEAR(c.rotor.guys.angle, core::pi / 6.0, 1e-15);
  EXPECT_TRUE(c.rotor.drive_train.mode == beam::DriveTrainMode::kBraked);
  EXPECT_EQ(c.rotor.drive_train.shaft_stiffness, 1.0e6);
  // an explicit gravity_mps2 wins over the rotor's default
  std::string no_g = rotor;
  no_g.replace(no_g.find("structure: {mesh_elements: 40}"), 30,
               "structure: {mesh_elements: 40, gravity_mps2: 0}");
  EXPECT_EQ(io::load_case_from_string(no_g, "case.yaml").beam.gravity, 0.0);
  // errors name the key
  std::string two = rotor;
  two.replace(two.find("cables: 4"), 9, "cables: 2");
  expect_error(two, {"rotor.guys.cables", "2", "at least 3"});
  std::string mode = rotor;
  mode.replace(mode.find("mode: braked"), 12, "mode: parked");
  expect_error(mode, {"rotor.drive_train.mode", "parked"});
  std::string no_section = rotor;
  no_section.replace(no_section.find("    tube: {"), 11, "    tubes: {");
  expect_error(no_section, {"rotor.tower", "tubes"});
  expect_error(edit("rotor: {blades: 2, rotor_speed_rpm: 50}",
                    "rotor: {blades: 2, rotor_speed_rpm: 50, guys: {cables: 3}}"),
               {"rotor.guys", "rotor.tower"});
  // joints: rigid by default; flexible with both stiffnesses
  EXPECT_FALSE(c.rotor.joints.flexible);
  const std::string drive = "  drive_train: {mode: braked, shaft_stiffness_nm_per_rad: 1.0e6}";
  std::string flex = rotor;
  flex.replace(flex.find(drive), drive.size(),
               drive +
                   "\n  joints: {type: flexible, translational_stiffness_n_per_m: 1.0e8, "
                   "rotational_stiffness_nm_per_rad: 2.0e7}");
  const io::Case cf = io::load_case_from_string(flex, "case.yaml");
  EXPECT_TRUE(cf.rotor.joints.flexible);
  EXPECT_EQ(cf.rotor.joints.translational, 1.0e8);
  EXPECT_EQ(cf.rotor.joints.rotational, 2.0e7);
  std::string bad_k = flex;
  bad_k.replace(bad_k.find("1.0e8"), 5, "-1.0e8");
  expect_error(bad_k, {"rotor.joints.translational_stiffness_n_per_m", "-1"});
  std::string no_k = flex;
  no_k.replace(no_k.find(", rotational_stiffness_nm_per_rad: 2.0e7"), 40, "");
  expect_error(no_k, {"rotor.joints.rotational_stiffness_nm_per_rad"});
  std::string bad_type = flex;
  bad_type.replace(bad_type.find("type: flexible"), 14, "type: welded");
  expect_error(bad_type, {"rotor.joints.type", "welded"});
  std::string rigid_k = flex;
  rigid_k.replace(rigid_k.find("type: flexible"), 14, "type: rigid");
  expect_error(rigid_k, {"rotor.joints.translational_stiffness_n_per_m", "type: flexible"});
  // struts: a list of levels, values in SI as given, elements 8 and root at the axis by default
  const std::string strut_line =
      "\n  struts:\n  - {z_m: 6, EA_n: 2.0e8, EI_flat_nm2: 2.0e5, EI_edge_nm2: 2.0e6, GJ_nm2: "
      "1.0e5, "
      "GA_n: 4.0e7, mass_kg_per_m: 8, rotary_inertia_flat_kg_m: 0.002, "
      "rotary_inertia_edge_kg_m: 0.02}";
  std::string st = rotor;
  st.replace(st.find(drive), drive.size(), drive + strut_line);
  const io::Case cs = io::load_case_from_string(st, "case.yaml");
  ASSERT_EQ(cs.rotor.struts.size(), 1u);
  EXPECT_EQ(cs.rotor.struts[0].z, 6.0);
  EXPECT_LT(cs.rotor.struts[0].s_over_length, 0.0);
  EXPECT_EQ(cs.rotor.struts[0].elements, 8);
  EXPECT_EQ(cs.rotor.struts[0].root_radius, 0.0);
  EXPECT_EQ(cs.rotor.struts[0].EI_edge, 2.0e6);
  EXPECT_EQ(cs.rotor.struts[0].inertia_flat, 0.002);
  std::string both = st;
  both.replace(both.find("{z_m: 6"), 7, "{z_m: 6, s_over_length: 0.5");
  expect_error(both, {"rotor.struts[0]", "both z_m and s_over_length"});
  std::string bad_ea = st;
  bad_ea.replace(bad_ea.find("EA_n: 2.0e8"), 11, "EA_n: -2.0e8");
  expect_error(bad_ea, {"rotor.struts[0].EA_n", "-2"});
  std::string no_m = st;
  no_m.replace(no_m.find("mass_kg_per_m: 8, "), 18, "");
  expect_error(no_m, {"rotor.struts[0].mass_kg_per_m", "missing"});
  std::string typo = st;
  typo.replace(typo.find("EI_flat_nm2"), 11, "EI_flap_nm2");
  expect_error(typo, {"rotor.struts[0].EI_flap_nm2", "unknown key"});
  std::string few = st;
  few.replace(few.find("{z_m: 6"), 7, "{z_m: 6, elements: 0");
  expect_error(few, {"rotor.struts[0].elements", "0", "at least 1"});
  expect_error(edit("rotor: {blades: 2, rotor_speed_rpm: 50}",
                    "rotor: {blades: 2, rotor_speed_rpm: 50, struts: []}"),
               {"rotor.struts", "rotor.tower"});
}

TEST(Config, BladeAttachmentAndLossesAreReadInSiAndValidated) {
  const std::string aero = std::string(kGood) +
                           "aero:\n  airfoil: x.dat\n  mount_x_over_c: 0.4\n"
                           "  flow_curvature: migliore\n  element_spacing: cosine\n"
                           "  pitch_along_span: {s_over_length: [0, 1], pitch_deg: [1, 3]}\n"
                           "  losses:\n"
                           "    struts: [{z_m: 3, r_inner_m: 0.2, r_outer_m: 5, chord_m: 0.2, "
                           "cd: 0.02}]\n"
                           "    joints: [{z_m: 3, r_m: 5, drag_area_m2: 0.01}]\n"
                           "    column: {diameter_m: 0.4, cd: auto}\n";
  const io::Case c = io::load_case_from_string(aero, "case.yaml");
  const aero::AeroParams& p = c.aero.params;
  EXPECT_EQ(p.mount_x_over_c, 0.4);
  EXPECT_EQ(p.flow_curvature, aero::FlowCurvature::kMigliore);
  EXPECT_EQ(p.element_spacing, aero::ElementSpacing::kCosine);
  ASSERT_EQ(p.pitch_along_span.size(), 2u);
  EXPECT_DOUBLE_EQ(p.pitch_along_span[1], core::deg_to_rad(3.0));
  ASSERT_EQ(c.aero.losses.struts.size(), 1u);
  EXPECT_EQ(c.aero.losses.struts[0].r_outer, 5.0);
  EXPECT_EQ(c.aero.losses.joints[0].drag_area, 0.01);
  EXPECT_EQ(c.aero.losses.column.cd, 0.0);                         // auto: the cylinder's CD(Re)
  EXPECT_DOUBLE_EQ(c.aero.losses.column.z_top, c.path->height());  // default: the rotor's height
  EXPECT_FALSE(c.aero.losses.column.shadow);                       // default: no shadow
  EXPECT_FALSE(p.shadow_column.shadow);
  // the shadow: the column as given reaches the blade sections' free stream
  const io::Case s = io::load_case_from_string(
      std::string(kGood) +
          "aero:\n  airfoil: x.dat\n  losses: {column: {diameter_m: 0.4, cd: 0.8, shadow: "
          "powles}}\n",
      "case.yaml");
  EXPECT_TRUE(s.aero.params.shadow_column.shadow);
  EXPECT_EQ(s.aero.params.shadow_column.diameter, 0.4);
  EXPECT_EQ(s.aero.params.shadow_column.cd, 0.8);
  // defaults: the quarter chord, no curvature, no losses
  const io::Case d =
      io::load_case_from_string(std::string(kGood) + "aero: {airfoil: x.dat}\n", "case.yaml");
  EXPECT_EQ(d.aero.params.mount_x_over_c, 0.25);
  EXPECT_EQ(d.aero.params.flow_curvature, aero::FlowCurvature::kNone);
  EXPECT_EQ(d.aero.params.element_spacing, aero::ElementSpacing::kUniform);
  EXPECT_FALSE(d.aero.losses.any());
  const std::string base = std::string(kGood) + "aero:\n  airfoil: x.dat\n";
  expect_error(base + "  mount_x_over_c: 1.5\n", {"aero.mount_x_over_c", "1.5", "0 to 1"});
  expect_error(base + "  flow_curvature: yes\n", {"aero.flow_curvature", "migliore"});
  expect_error(base + "  element_spacing: sine\n", {"aero.element_spacing", "sine", "cosine"});
  expect_error(base + "  pitch_along_span: {s_over_length: [0, 1], pitch_deg: [1]}\n",
               {"aero.pitch_along_span.pitch_deg", "one pitch per station"});
  expect_error(base + "  pitch_along_span: {s_over_length: [0.5, 0.2], pitch_deg: [1, 2]}\n",
               {"aero.pitch_along_span.s_over_length[1]", "ascending"});
  expect_error(base +
                   "  losses: {struts: [{z_m: 3, r_inner_m: 2, r_outer_m: 1, chord_m: 0.2, "
                   "cd: 0.02}]}\n",
               {"r_outer_m", "more than r_inner_m"});
  expect_error(base + "  losses: {struts: [{z_m: 3, r_outer_m: 1, chord_m: 0.2}]}\n", {"cd"});
  expect_error(base + "  losses: {joints: [{z_m: 99, r_m: 1, drag_area_m2: 0.1}]}\n",
               {"z_m", "99", "height"});
  expect_error(base + "  losses: {column: {diameter_m: -1}}\n", {"column.diameter_m", "-1"});
  expect_error(base + "  losses: {tower: {}}\n", {"tower"});
}
