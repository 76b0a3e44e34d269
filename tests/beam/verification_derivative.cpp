// Exact derivatives of the blade model with respect to its section constants
// (beam/model_derivative.hpp) against central differences of whole rebuilt models: every field
// of SectionProperties the matrices use, perturbed at one station of a three-station blade
// (Sandia arc-and-line path, so the static-solve tension; gravity on, so the gravity tension and
// KDDg too), and the closed-form tension of a uniform exact troposkien.
//
// Tolerance: the central difference with h = 1e-3 |p| has truncation (h/p)^2 |d3X/dp3| p^3 / 6,
// about 1e-7 of ||dX|| (the entries are rational functions of the constants of low degree), and
// round-off: eps ||X|| / (h/p) for the assembled blocks (1e-13 ||X|| / |p|), but for the
// prestress (tau0, KDD1, KDDg) the static solve's error, its backward error times the saddle
// matrix's conditioning, over 2h: measured at h = 1e-4 |p| as up to 2.5e-4 of the smallest
// tension derivatives (x_alpha's), ten times less at h = 1e-3 |p|, so a round-off that scales as
// 1/h (the exact derivative is not in question there; a missed term does not scale). 1e-5 of
// ||dX|| plus a floor of 1e-9 ||X|| / |p| (a block the field does not touch: both sides 0, or
// the difference's noise on a derivative of 1e-10 of the block) bounds both.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "beam/beam_model.hpp"
#include "beam/model_derivative.hpp"
#include "core/units.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

using Field = double section::SectionProperties::*;

struct Named {
  const char* name;
  Field field;
};

const std::vector<Named> kFields = {{"EA", &section::SectionProperties::EA},
                                    {"EI_flat", &section::SectionProperties::EI_flat},
                                    {"EI_edge", &section::SectionProperties::EI_edge},
                                    {"GJ", &section::SectionProperties::GJ},
                                    {"GA_flat", &section::SectionProperties::GA_flat},
                                    {"GA_edge", &section::SectionProperties::GA_edge},
                                    {"mass", &section::SectionProperties::mass},
                                    {"x_alpha", &section::SectionProperties::x_alpha},
                                    {"x_n", &section::SectionProperties::x_n},
                                    {"r_alpha", &section::SectionProperties::r_alpha},
                                    {"lambda", &section::SectionProperties::lambda},
                                    {"chord", &section::SectionProperties::chord}};

void expect_close(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& fd, double base_norm,
                  double p, const std::string& what) {
  const double tol = 1e-5 * fd.norm() + 1e-9 * base_norm / std::abs(p);
  EXPECT_LE((exact - fd).norm(), tol) << what << ": |fd| = " << fd.norm();
}

/// Every block's and vector's derivative for `field` at station `k` against the central
/// difference of models built from `stations` with that one constant at p +- h.
void check_field(const geometry::BladePathPtr& path,
                 const std::vector<section::SectionTable::Station>& stations,
                 const beam::BeamOptions& o, std::size_t k, const Named& f) {
  const beam::BeamModel m = beam::build_beam_model(path, section::SectionTable(stations), o);
  const double p = stations[k].props.*f.field;
  const double h = 1e-3 * std::abs(p);
  auto with = [&](double v) {
    std::vector<section::SectionTable::Station> st = stations;
    st[k].props.*f.field = v;
    return beam::build_beam_model(path, section::SectionTable(st), o);
  };
  const beam::BeamModel plus = with(p + h), minus = with(p - h);
  // the neighbours share a tension model (with auto, a non-uniform mass change of a uniform
  // troposkien takes both to the static tension, and the derivative with them)
  ASSERT_EQ(plus.tension_used, minus.tension_used);
  std::vector<section::SectionTable::Station> dst = stations;
  for (auto& s : dst) {
    s.props = section::SectionProperties{};
    s.props.lambda = 0.0;  // every field's derivative 0 (the default lambda is 1)
  }
  dst[k].props.*f.field = 1.0;
  const beam::ModelDerivative d = beam::section_derivative(m, section::SectionTable(dst));
  const double w = 0.5 / h;
  const std::string at = std::string(f.name) + " at station " + std::to_string(k);
  auto blocks = [&](const beam::SparseMatrix& exact, const beam::SparseMatrix& a,
                    const beam::SparseMatrix& b, const beam::SparseMatrix& x, const char* name) {
    expect_close(Eigen::MatrixXd(exact), Eigen::MatrixXd(w * (a - b)), Eigen::MatrixXd(x).norm(), p,
                 at + " " + name);
  };
  blocks(d.K_FF, plus.K_FF, minus.K_FF, m.K_FF, "K_FF");
  blocks(d.K_FD, plus.K_FD, minus.K_FD, m.K_FD, "K_FD");
  blocks(d.M, plus.M, minus.M, m.M, "M");
  blocks(d.C1, plus.C1, minus.C1, m.C1, "C1");
  blocks(d.KD1, plus.KD1, minus.KD1, m.KD1, "KD1");
  blocks(d.KDD1, plus.KDD1, minus.KDD1, m.KDD1, "KDD1 (the static prestress)");
  blocks(d.KDDg, plus.KDDg, minus.KDDg, m.KDDg, "KDDg (the gravity prestress)");
  expect_close(d.f_ss1, w * (plus.f_ss1 - minus.f_ss1), m.f_ss1.norm(), p, at + " f_ss1");
  expect_close(d.f_g, w * (plus.f_g - minus.f_g), m.f_g.norm(), p, at + " f_g");
  expect_close(d.tau0_node1, w * (plus.tau0_node1 - minus.tau0_node1), m.tau0_node1.norm(), p,
               at + " tau0");
  EXPECT_NEAR(
      d.blade_mass, w * (plus.blade_mass - minus.blade_mass),
      1e-5 * std::abs(w * (plus.blade_mass - minus.blade_mass)) + 1e-9 * m.blade_mass / std::abs(p))
      << at << " blade mass";
}

}  // namespace

TEST(ModelDerivative, EverySectionConstantAtEveryStationAgainstRebuiltModels) {
  section::SectionProperties a = test::shell_17m();
  section::SectionProperties b = a;  // a different mid-span station: every constant moved
  b.EA *= 1.3;
  b.EI_flat *= 0.8;
  b.EI_edge *= 1.2;
  b.GJ *= 0.9;
  b.GA_flat *= 1.1;
  b.GA_edge *= 0.7;
  b.mass *= 1.15;
  b.x_alpha *= 1.4;
  b.x_n *= 0.6;
  b.r_alpha *= 1.05;
  b.lambda = 0.8 * a.lambda;
  b.chord *= 1.1;
  ASSERT_NE(a.x_alpha, 0.0);
  ASSERT_NE(a.x_n, 0.0);
  const std::vector<section::SectionTable::Station> stations = {{0.0, a}, {0.5, b}, {1.0, a}};
  beam::BeamOptions o;
  o.elements = 24;
  o.gravity = core::standard_gravity;
  const auto path = geometry::make_sandia_path({8.365, 5.64, 6.21});
  for (std::size_t k = 0; k < stations.size(); k += 1) {
    for (const Named& f : kFields)
      check_field(path, stations, o, k, f);
  }
}

TEST(ModelDerivative, TensionOfAUniformTroposkien) {
  // Equal stations on an exact troposkien: auto picks the closed-form tension (proportional to
  // the mass per length), and no gravity (KDDg = 0 on both sides). With one station, every change
  // keeps the mass uniform: the closed form's derivative. With two, a change of one station's
  // makes the neighbouring models non-uniform (static tension): the derivative must be the
  // static tension's, the one the models at p +- h have.
  beam::BeamOptions o;
  o.elements = 24;
  const auto path = geometry::make_troposkien_path(geometry::TroposkienSpec{8.4, 8.5});
  const std::vector<std::vector<section::SectionTable::Station>> cases = {
      {{0.0, test::shell_17m()}}, {{0.0, test::shell_17m()}, {1.0, test::shell_17m()}}};
  for (const auto& stations : cases) {
    ASSERT_EQ(beam::build_beam_model(path, section::SectionTable(stations), o).tension_used,
              beam::TensionModel::kClosedForm);
    for (const Named& f : kFields)
      check_field(path, stations, o, 0, f);
  }
}

TEST(ModelDerivative, ThesisInertiaAndNoMassOffset) {
  // The options' other inertia terms: M(4,4) = (1 - lambda^2) b^2 r_a^2 and K_D(4,4) = -b^2 x_a^2
  // as the thesis prints them, and the mass offset switched off (x_alpha = 0 at every point, so
  // its derivative is 0 as well).
  beam::BeamOptions o;
  o.elements = 24;
  o.thesis_inertia44 = true;
  const auto path = geometry::make_sandia_path({8.365, 5.64, 6.21});
  section::SectionProperties b = test::shell_17m();
  b.mass *= 1.2;
  b.lambda *= 0.9;
  const std::vector<section::SectionTable::Station> stations = {
      {0.0, test::shell_17m()}, {0.5, b}, {1.0, test::shell_17m()}};
  for (bool offset : {true, false}) {
    o.mass_offset = offset;
    for (const Named& f : kFields)
      check_field(path, stations, o, 1, f);
  }
}
