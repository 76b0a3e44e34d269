// Aeroelastic coupling (SPEC.md §4): the structure -> aerodynamics kinematics against exact
// rotations and finite differences, and the coupled run against its two limits: infinitely stiff
// blades (the rigid-rotor aerodynamics) and no aerodynamic load (the static centrifugal solution).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "aero_cases.hpp"
#include "beam/beam_model.hpp"
#include "core/error.hpp"
#include "core/frames.hpp"
#include "core/units.hpp"
#include "coupling/aeroelastic.hpp"
#include "coupling/kinematics.hpp"
#include "drivers/setup.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {

/// A point on the 17-m blade's lower arc, where r, z and phi are all general.
geometry::PathPoint general_point() {
  const auto path = geometry::make_sandia_path({8.365, 5.64, 6.21});
  return path->at(0.62 * path->length());
}

coupling::Vec6 general_state(double scale) {
  coupling::Vec6 y;
  y << 0.031, -0.012, 0.017, 0.008, -0.006, 0.015;  // u chi1 v chi2 w alpha: all six
  return scale * y;
}

}  // namespace

TEST(Kinematics, VelocityIsTheTimeDerivativeOfThePosition) {
  // y(t) = y0 + t y', theta(t) = theta0 + Omega t: the AC's inertial position differenced over a
  // step must give the velocity rOmega e_theta + eps' + Omega j x eps (eq. A.12).
  const geometry::PathPoint p = general_point();
  const double omega = 5.3, theta0 = 0.7, d0 = 0.04;
  const coupling::Vec6 y0 = general_state(1.0);
  coupling::Vec6 rate;
  rate << 0.41, -0.23, -0.37, 0.19, 0.11, -0.29;
  auto position = [&](double t) {
    return coupling::ac_kinematics(p, theta0 + omega * t, omega, d0, y0 + t * rate, rate).x;
  };
  const double h = 1e-4;
  const Eigen::Vector3d fd = (position(h) - position(-h)) / (2 * h);
  const coupling::AcKinematics k = coupling::ac_kinematics(p, theta0, omega, d0, y0, rate);
  const double rel = (fd - k.velocity).norm() / k.velocity.norm();
  // and the elastic part alone: the displacement's difference at a fixed azimuth
  auto dx = [&](double t) {
    return coupling::ac_kinematics(p, theta0, omega, d0, y0 + t * rate, rate).dx;
  };
  const Eigen::Vector3d fd_rate = (dx(h) - dx(-h)) / (2 * h);
  const double rel_rate = (fd_rate - k.rate).norm() / k.rate.norm();
  std::cout << "[ kinematics ] |FD - V| / |V| = " << rel << ", elastic rate " << rel_rate << "\n";
  // central difference error (h Omega)^2 / 6 ~ 5e-8 relative
  EXPECT_LT(rel, 1e-6);
  EXPECT_LT(rel_rate, 1e-6);
  // The elastic velocity is not negligible next to r Omega here (the check sees it).
  EXPECT_GT(k.rate.norm(), 1e-2 * k.velocity.norm());
}

TEST(Kinematics, SmallRotationLimitOfTheExactFiniteRotation) {
  // Rodrigues' formula for the section's rotation chi1 e1 + chi2 e2 + alpha e3: the linearized
  // AC position differs from it at second order in the rotation.
  const geometry::PathPoint p = general_point();
  const double d0 = 0.3;  // a large offset, so the rotation of d0 e2 matters
  double prev = 0.0;
  for (double scale : {1.0, 0.1, 0.01}) {
    const coupling::Vec6 y = general_state(scale);
    const Eigen::Vector3d lin =
        coupling::ac_kinematics(p, 1.1, 5.3, d0, y, coupling::Vec6::Zero()).x;
    const Eigen::Vector3d exact = coupling::ac_position_finite_rotation(p, 1.1, d0, y);
    const double err = (lin - exact).norm();
    const double first_order =
        (coupling::ac_kinematics(p, 1.1, 5.3, d0, y, coupling::Vec6::Zero()).dx).norm();
    std::cout << "[ kinematics ] scale " << scale << ": |linear - Rodrigues| = " << err
              << " m, first-order displacement " << first_order << " m\n";
    if (prev > 0.0) {
      // second order: the error falls 100x per 10x smaller state (to 2 %)
      EXPECT_NEAR(prev / err, 100.0, 2.0);
    }
    prev = err;
  }
  // The chord direction: c' = -e2 turned by the rotation, to first order.
  const coupling::Vec6 y = general_state(0.01);
  const Eigen::Vector3d rot(y(1), y(3), y(5));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(rot.norm(), rot.normalized()).toRotationMatrix();
  const Eigen::Matrix3d R_in_sec = core::R_in_rot(1.1) * core::R_rot_sec(p.phi);
  const Eigen::Vector3d exact_chord = R_in_sec * (R * Eigen::Vector3d(0.0, -1.0, 0.0));
  const Eigen::Vector3d chord =
      coupling::ac_kinematics(p, 1.1, 5.3, d0, y, coupling::Vec6::Zero()).chord;
  EXPECT_LT((chord - exact_chord).norm(), 1e-3 * rot.norm());  // O(|rotation|^2) = 4e-4 |rot|
  EXPECT_GT((chord - R_in_sec * Eigen::Vector3d(0.0, -1.0, 0.0)).norm(), 0.5 * rot.norm());
}

namespace {

beam::BeamModel stiffened_shell(int elements, double factor) {
  section::SectionProperties p = test::shell_17m();
  p.EA *= factor;
  p.EI_flat *= factor;
  p.EI_edge *= factor;
  p.GJ *= factor;
  p.GA_flat *= factor;
  p.GA_edge *= factor;
  beam::BeamOptions o;
  o.elements = elements;
  return beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                                section::SectionTable({{0.0, p}}), o);
}

}  // namespace

TEST(Aeroelastic, InfinitelyStiffBladesGiveTheRigidRotorTorque) {
  // 17-m shell blade, 46 FEM and 12 aerodynamic elements, TSR 4.36, 20 steps per revolution,
  // 3 revolutions.
  const double omega = core::rpm_to_rad_s(50.6);
  const aero::AeroParams ap = test::sandia17m(12);
  const aero::OperatingPoint op{omega, ap.path->max_radius() * omega / 4.36,
                                core::two_pi / (omega * 20)};
  const int steps = 60;
  aero::VortexModel rigid(ap, op);
  std::vector<double> q_rigid;
  double mean = 0.0;
  for (int n = 0; n < steps; ++n) {
    rigid.step();
    q_rigid.push_back(rigid.torque());
    mean += std::abs(rigid.torque()) / steps;
  }
  auto worst_difference = [&](double factor) {
    const beam::BeamModel m = stiffened_shell(46, factor);
    coupling::CouplingSettings cs;  // the default damping: 5 % at the 10th mode
    cs.damping_reference_frequency =
        drivers::damping_reference_frequency(m, op.omega, 10, cs.coriolis, cs.terms);
    coupling::AeroelasticSimulation sim(m, ap, op, cs);
    double worst = 0.0;
    for (int n = 0; n < steps; ++n) {
      sim.step();
      worst = std::max(worst, std::abs(sim.aero().torque() - q_rigid[static_cast<std::size_t>(n)]));
    }
    return worst / mean;
  };
  const double stiff = worst_difference(1e6);
  const double elastic = worst_difference(1.0);
  std::cout << "[ rigid limit ] max |Q - Q_rigid| / mean |Q_rigid|: stiffness x 1e6 " << stiff
            << ", the real blade " << elastic << "\n";
  EXPECT_LT(stiff, 1e-3);  // the 0.1 %
  // while the real blade's deflections do change the torque: by 0.9 % here, four orders of
  // magnitude above the stiff limit (it was 1.6 % with the edgewise stiffness a0 times too small)
  EXPECT_GT(elastic, 5e-3);
}

TEST(Aeroelastic, CentrifugalLoadAloneSettlesToTheStaticSolution) {
  const double omega = core::rpm_to_rad_s(50.6);
  const beam::BeamModel m = test::sandia_shell_model(46);
  const aero::AeroParams ap = test::sandia17m(6);
  const aero::OperatingPoint op{omega, 8.0, core::two_pi / (omega * 20)};
  coupling::CouplingSettings cs;
  cs.aero_loads = false;
  cs.initial = coupling::InitialState::kZero;  // from rest, undeflected: the load does the work
  cs.damping_ratio = 0.5;  // heavy damping at the first mode: settles within a few revolutions
  cs.damping_reference_frequency =
      drivers::damping_reference_frequency(m, op.omega, 1, cs.coriolis, cs.terms);
  coupling::AeroelasticSimulation sim(m, ap, op, cs);
  const beam::StaticSolution st = beam::solve_static(m, omega, {});
  const Eigen::VectorXd ref = st.yD.segment(6, m.nD());
  sim.step();
  const double early = (sim.states()[0].y - ref).norm() / ref.norm();
  for (int n = 1; n < 100; ++n)
    sim.step();  // 5 revolutions, 6 s
  const double err = (sim.states()[0].y - ref).norm() / ref.norm();
  const double err2 = (sim.states()[1].y - ref).norm() / ref.norm();
  std::cout << "[ no wind ] |y - y_static| / |y_static| = " << early << " after one step, " << err
            << " (blade 1), " << err2 << " (blade 2) after 5 revolutions\n";
  EXPECT_GT(early, 0.1);  // it did start away from the static solution
  // exp(-zeta w1 t) = exp(-0.5 * 9.5 * 6) ~ 4e-13 for the slowest mode
  EXPECT_LT(err, 1e-8);
  EXPECT_LT(err2, 1e-8);
}

TEST(Aeroelastic, DampingWithoutAReferenceFrequencyIsAnInputError) {
  // coupling takes omega_ref as a parameter (the driver computes it): a damping ratio with no
  // frequency to place it at is refused, naming the parameter, before any step.
  const double omega = core::rpm_to_rad_s(50.6);
  const beam::BeamModel m = test::sandia_shell_model(12);
  const aero::OperatingPoint op{omega, 8.0, core::two_pi / (omega * 20)};
  coupling::CouplingSettings cs;
  cs.damping_ratio = 0.05;
  try {
    coupling::AeroelasticSimulation sim(m, test::sandia17m(4), op, cs);
    ADD_FAILURE() << "accepted a damping ratio without a reference frequency";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damping reference frequency"), std::string::npos);
  }
  cs.damping_ratio = 0.0;  // undamped: no frequency needed
  coupling::AeroelasticSimulation undamped(m, test::sandia17m(4), op, cs);
  EXPECT_EQ(undamped.damping_beta(), 0.0);
}
