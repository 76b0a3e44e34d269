// Issue 13, one test per class of bad input (not per example): sizes checked against what the run
// would allocate, non-finite and out-of-range flags, files (a directory, bytes that are not UTF-8,
// duplicate keys), messages naming the file and the key as written, and the output-folder
// policy. Each of these was accepted, or misreported, before.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/config.hpp"
#include "io/output.hpp"

using namespace vawt;
namespace fs = std::filesystem;

namespace {

const char* kCase = R"(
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
aero: {airfoil: none.dat, elements: 12}
wind: {tsr: 4}
transient: {revs: 2, steps_per_rev: 10}
)";

std::string edit(const std::string& from, const std::string& to) {
  std::string s = kCase;
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  s.replace(pos, from.size(), to);
  return s;
}

/// Runs f and expects a one-line InputError containing every fragment.
template <class F>
void expect_input_error(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "accepted; expected an error naming " << fragments.front();
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << msg << " | " << frag;
  }
}

/// A fresh folder under the test's temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("vawt-limits-" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream os(p, std::ios::binary);
  os << text;
}

}  // namespace

// --- sizes: a count of 10^9 is an input error naming the key and the limit, before allocating

TEST(Limits, HugeSizesNameTheKeyAndTheLimit) {
  // the memory limit is fixed for the test so that the message does not depend on the machine
  ::setenv("VAWT_MEMORY_LIMIT_GB", "4", 1);
  {
    io::Case c = io::load_case_from_string(edit("mesh_elements: 40", "mesh_elements: 1000000000"),
                                           "case.yaml");
    io::apply_overrides(c, {});
    expect_input_error([&] { io::check_limits(c, io::RunKind::kModal); },
                       {"case.yaml: structure.mesh_elements", "1000000000", "at most ", "elements",
                        "the limit is 4 GiB"});
  }
  {
    io::Case c = io::load_case_from_string(kCase, "case.yaml");
    io::Overrides o;
    o.aero_elements = 1000000000;
    io::apply_overrides(c, o);
    expect_input_error([&] { io::check_limits(c, io::RunKind::kRigid, o); },
                       {"--elements", "1000000000", "elements per blade"});
  }
  {
    io::Case c = io::load_case_from_string(edit("revs: 2", "revs: 1000000000"), "case.yaml");
    io::apply_overrides(c, {});
    expect_input_error(
        [&] { io::check_limits(c, io::RunKind::kRigid); },
        {"case.yaml: transient.revs x transient.steps_per_rev", "aerodynamic steps"});
  }
  {
    // the shipped sizes pass (the 17-m's 368 elements, 10 revolutions of 40 steps are tiny)
    io::Case c = io::load_case_from_string(kCase, "case.yaml");
    io::apply_overrides(c, {});
    EXPECT_NO_THROW(io::check_limits(c, io::RunKind::kModal));
    EXPECT_NO_THROW(io::check_limits(c, io::RunKind::kAeroelastic));
    EXPECT_LT(io::estimated_bytes(c, io::RunKind::kAeroelastic), 1.0e9);
  }
  ::unsetenv("VAWT_MEMORY_LIMIT_GB");
}

TEST(Limits, ModesBeyondTheMeshAreAnInputError) {
  // --modes 100000 used to reach the eigen engine and exit 3 as a numerical failure
  io::Case c = io::load_case_from_string(kCase, "case.yaml");
  io::Overrides o;
  o.modes = 100000;
  io::apply_overrides(c, o);
  // 40 elements: 3 (40 - 1) - 2 = 115 modes in a symmetry half, less the 2 extra modes
  expect_input_error([&] { io::check_limits(c, io::RunKind::kModal, o); },
                     {"--modes", "100000", "at most 113 modes"});
  o.modes = 113;
  io::Case ok = io::load_case_from_string(kCase, "case.yaml");
  io::apply_overrides(ok, o);
  EXPECT_NO_THROW(io::check_limits(ok, io::RunKind::kModal, o));
}

// --- non-finite and out-of-range flags: named with their value, like config keys

TEST(Limits, NonFiniteFlagsNameTheFlag) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Flag {
    const char* name;
    std::optional<double> io::Overrides::*field;
  };
  const Flag flags[] = {{"--rpm-min", &io::Overrides::rpm_min},
                        {"--rpm-max", &io::Overrides::rpm_max},
                        {"--rpm-step", &io::Overrides::rpm_step},
                        {"--tsr", &io::Overrides::tsr},
                        {"--wind-speed", &io::Overrides::wind_speed_mps},
                        {"--wind-speed-mph", &io::Overrides::wind_speed_mph}};
  for (const Flag& f : flags) {
    for (double v : {inf, -inf, nan}) {
      io::Case c = io::load_case_from_string(kCase, "case.yaml");
      io::Overrides o;
      o.*(f.field) = v;
      expect_input_error([&] { io::apply_overrides(c, o); }, {f.name, "finite"});
    }
  }
  // finite but absurd: a TSR of 1e300 used to become "a wind speed of 0"
  io::Case c = io::load_case_from_string(kCase, "case.yaml");
  io::Overrides o;
  o.tsr = 1e300;
  expect_input_error([&] { io::apply_overrides(c, o); }, {"--tsr", "1e+300", "a TSR from"});
  o = {};
  o.wind_speed_mps = 1e6;
  expect_input_error([&] { io::apply_overrides(c, o); }, {"--wind-speed", "1000000", "m/s"});
  // lists: inf, and a step so small that the list would fill the memory before being counted
  expect_input_error([] { io::parse_list("2,inf", "--tsr-sweep"); }, {"--tsr-sweep", "2,inf"});
  expect_input_error([] { io::parse_list("1:2:1e-300", "--tsr-sweep"); },
                     {"--tsr-sweep", "between 1 and 200 values"});
}

// --- files: a directory, bytes that are not UTF-8, a key given twice

TEST(Limits, ConfigPathThatIsADirectory) {
  const fs::path d = scratch("dir-config");
  expect_input_error([&] { io::load_case(d.string()); }, {d.string(), "a directory"});
  expect_input_error([&] { io::load_case((d / "missing.yaml").string()); },
                     {"missing.yaml", "no such file"});
}

TEST(Limits, BytesThatAreNotUtf8NameFileAndLine) {
  // Latin-1 "é" (0xE9) in the case name used to pass the whole solve and fail in the JSON writer
  std::string yaml = edit("name: t", "name: t\xe9st");
  expect_input_error([&] { io::load_case_from_string(yaml, "case.yaml"); },
                     {"case.yaml:2:", "0xE9", "UTF-8"});
  // a truncated multi-byte sequence and an overlong encoding of '/' are refused too
  expect_input_error([&] { io::load_case_from_string(edit("name: t", "name: t\xc3"), "c.yaml"); },
                     {"c.yaml:2:", "0xC3"});
  expect_input_error(
      [&] { io::load_case_from_string(edit("name: t", "name: t\xc0\xaf"), "c.yaml"); },
      {"c.yaml:2:", "0xC0"});
  // valid UTF-8 passes
  EXPECT_EQ(io::load_case_from_string(edit("name: t", "name: t\xc3\xa9st"), "c.yaml").name,
            "t\xc3\xa9st");
}

TEST(Limits, DuplicateKeysNameBothLines) {
  // yaml-cpp keeps the first of two equal keys silently
  expect_input_error(
      [] {
        io::load_case_from_string(edit("structure: {mesh_elements: 40}",
                                       "structure:\n  mesh_elements: 40\n  mesh_elements: 80"),
                                  "case.yaml");
      },
      {"case.yaml: structure.mesh_elements", "given twice", "lines 17 and 18"});
  expect_input_error(
      [] { io::load_case_from_string(std::string(kCase) + "rotor: {blades: 3}\n", "case.yaml"); },
      {"case.yaml: rotor", "given twice", "lines 3 and 21"});
}

// --- messages: the file name for modal.* and structure.* keys, the key as written for points

TEST(Limits, ModalAndStructureErrorsNameTheFile) {
  expect_input_error(
      [] { io::load_case_from_string(edit("mesh_elements: 40", "mesh_elements: 1"), "c.yaml"); },
      {"c.yaml: structure.mesh_elements"});
  expect_input_error(
      [] { io::load_case_from_string(edit("rpm_max: 60", "rpm_max: -5"), "c.yaml"); },
      {"c.yaml: modal.rpm_max"});
  expect_input_error(
      [] { io::load_case_from_string(edit("modes: 4", "modes: 4, harmonics: 0"), "c.yaml"); },
      {"c.yaml: modal.harmonics"});
  expect_input_error(
      [] {
        io::load_case_from_string(edit("structure: {mesh_elements: 40}",
                                       "structure: {mesh_elements: 40, gauss_points: 9}"),
                                  "c.yaml");
      },
      {"c.yaml: structure.gauss_points", "2 to 8"});
}

TEST(Limits, PointsErrorsNameThePointsKey) {
  expect_input_error(
      [] {
        io::load_case_from_string(
            edit(
                "geometry: {type: sandia, equator_radius_m: 8.365, arc_radius_m: 5.64, "
                "straight_length_m: 6.21}",
                "geometry: {type: points, points_m: [[0, 0], [3, 2], [4, 5], [3.5, 4.5], [0, 9]]}"),
            "c.yaml");
      },
      {"c.yaml: geometry.points_m[3].z"});
}

// --- output folders: never two runs mixed

TEST(OutputPolicy, RefusesAFolderHoldingOtherFiles) {
  const fs::path d = scratch("foreign");
  write(d / "notes.txt", "mine");
  expect_input_error([&] { io::check_output_dir(d.string()); }, {"--out", d.string(), "notes.txt"});
  expect_input_error([&] { io::Staging s(d.string()); }, {"--out"});
  EXPECT_TRUE(fs::exists(d / "notes.txt"));  // never touched
  // a file given as the folder
  expect_input_error([&] { io::check_output_dir((d / "notes.txt").string()); }, {"a directory"});
}

TEST(OutputPolicy, ReplacesTheToolsEarlierRunCompletely) {
  const fs::path d = scratch("rerun");
  {
    io::Staging s(d.string());
    write(s.file("summary.json"), "{}");
    write(s.file("wake_90deg.vtp"), "old");
    io::Staging sub(s, "best-modal");
    write(sub.file("campbell.csv"), "old");
    sub.commit();
    s.commit();
  }
  ASSERT_TRUE(fs::exists(d / "wake_90deg.vtp"));
  ASSERT_TRUE(fs::exists(d / "best-modal" / "campbell.csv"));
  ASSERT_TRUE(fs::exists(d / io::kManifestName));
  // a killed run's staging folder is the tool's own: it neither blocks nor stays
  fs::create_directories(d / ".staging-999999999");
  EXPECT_NO_THROW(io::check_output_dir(d.string()));
  {
    io::Staging s(d.string());
    write(s.file("summary.json"), "{\"new\": 1}");
    // a failed run (no commit) leaves the earlier outputs as they were
  }
  EXPECT_TRUE(fs::exists(d / "wake_90deg.vtp"));
  {
    io::Staging s(d.string());
    write(s.file("summary.json"), "{\"new\": 1}");
    s.commit();
  }
  // the earlier run's snapshot and sub-folder are gone: the folder is exactly the new run
  EXPECT_FALSE(fs::exists(d / "wake_90deg.vtp"));
  EXPECT_FALSE(fs::exists(d / "best-modal"));
  EXPECT_FALSE(fs::exists(d / ".staging-999999999"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{io::kManifestName, "summary.json"}));
  fs::remove_all(d.parent_path());
}
