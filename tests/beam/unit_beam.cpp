// Structural invariants of the mixed FEM (SPEC.md §2.4): M symmetric positive definite, C skew,
// K_D, K_DD and the condensed K symmetric; the descriptor route equals the dense condensation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "beam/beam_model.hpp"
#include "beam/saddle_solver.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "models.hpp"
#include "test_util.hpp"

using namespace vawt;

namespace {
double max_abs(const Eigen::MatrixXd& A) {
  return A.cwiseAbs().maxCoeff();
}
}  // namespace

TEST(BeamMatrices, SymmetryAndDefiniteness) {
  // x_alpha != 0 (the shell's own offsets) so every coupling term is present.
  const beam::BeamModel m = test::sandia_shell_model(30);
  const Eigen::MatrixXd M(m.M), C(m.C1), KD(m.KD1), KDD(m.KDD1), KFF(m.K_FF);
  // Assembly sums the (i,j) and (j,i) contributions in different orders: symmetric to round-off.
  const double eps = 1e-14;
  EXPECT_LE(max_abs(M - M.transpose()), eps * max_abs(M));
  EXPECT_LE(max_abs(C + C.transpose()), eps * max_abs(C));  // skew
  EXPECT_GT(max_abs(C), 0.0);
  EXPECT_LE(max_abs(KD - KD.transpose()), eps * max_abs(KD));
  EXPECT_LE(max_abs(KDD - KDD.transpose()), eps * max_abs(KDD));
  EXPECT_LE(max_abs(KFF - KFF.transpose()), eps * max_abs(KFF));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ff(-KFF);
  EXPECT_GT(ff.eigenvalues().minCoeff(), 0.0);  // K_FF negative definite
  // K_D is negative semi-definite (softening), K_DD positive semi-definite for tension.
  EXPECT_LE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(KD).eigenvalues().maxCoeff(),
            1e-12 * max_abs(KD));
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(KDD).eigenvalues().minCoeff(),
            -1e-12 * max_abs(KDD));
  // The condensed stiffness is symmetric to round-off and positive definite at rest.
  const Eigen::MatrixXd K = beam::condensed_stiffness_dense(m, beam::SparseMatrix(m.nD(), m.nD()));
  EXPECT_LT(max_abs(K - K.transpose()), 1e-10 * max_abs(K));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (K + K.transpose()))
                .eigenvalues()
                .minCoeff(),
            0.0);
}

TEST(BeamMatrices, ConsistentMassIntegratesExactly) {
  // A unit chordwise translation of every interior node: the sum of interior hat functions is 1
  // except on the two end elements, where it ramps (integral of ramp^2 = h/3). With the 3-point
  // rule the consistent mass is exact: e^T M e = sigmaA (L - 2 h0/3 - 2 hN/3).
  const beam::BeamModel m = test::sandia_shell_model(40);
  const double sigmaA = m.section_at(0.0).mass;
  EXPECT_REL_NEAR(m.blade_mass, sigmaA * m.length(), 1e-12, "uniform section");
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nD());
  for (Eigen::Index i = 0; i < m.nD(); i += 6)
    e(i + beam::kV) = 1.0;
  const double h0 = m.s_node[1] - m.s_node[0];
  const double hN = m.s_node.back() - m.s_node[m.s_node.size() - 2];
  EXPECT_REL_NEAR(e.dot(m.M * e), sigmaA * (m.length() - 2 * h0 / 3 - 2 * hN / 3), 1e-12,
                  "Gauss rule exact for the quadratic integrand");
}

TEST(BeamMatrices, ChordwiseCentrifugalLoadOnTheOffsetMassCentre) {
  // SPEC §2.4: the v entry of f_ss is -sigmaA Omega^2 b x_alpha (not in the thesis's print). Its
  // consistent load sums to sigmaA b x_alpha times the interior length; next to the radial load
  // sigmaA r it is small, about b x_alpha / r_mean.
  beam::BeamOptions o;
  o.elements = 60;
  section::SectionProperties p = test::shell_17m(true);
  p.x_alpha = -0.1;
  const beam::BeamModel m = beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                                                   section::SectionTable({{0.0, p}}), o);
  double sum_v = 0.0, sum_radial = 0.0;
  for (int i = 1; i < m.elements(); ++i) {
    const auto& pt = m.node_point[static_cast<std::size_t>(i)];
    const auto f = m.f_ss1.segment<6>(6 * (i - 1));
    sum_v += f(beam::kV);
    // radial part of the applied centrifugal force: -sin(phi) f1 + cos(phi) f3 (e_r components)
    sum_radial += -std::sin(pt.phi) * f(beam::kU) + std::cos(pt.phi) * f(beam::kW);
  }
  const double b = p.semichord();
  const double h0 = m.s_node[1];
  const double interior = m.length() - h0;  // uniform mesh pieces: half an element at each end
  EXPECT_NEAR(sum_v, p.mass * b * p.x_alpha * interior, 0.02 * std::abs(sum_v))
      << "chordwise load, one element per end missing";
  const double ratio = std::abs(sum_v / sum_radial);
  std::cout << "[ chordwise / radial centrifugal load ] " << ratio
            << " (b x_alpha = " << b * p.x_alpha << " m)\n";
  EXPECT_GT(ratio, 1e-3);
  EXPECT_LT(ratio, 1e-2);  // b|x_alpha| = 0.03 m against radii of 3-8 m
}

TEST(BeamMatrices, DescriptorStaticSolveEqualsDenseCondensation) {
  // SPEC §2.3: the sparse saddle-point route must match K^-1 f with the dense condensed K.
  const beam::BeamModel m = test::sandia_shell_model(24);
  const double omega = core::rpm_to_rad_s(50.6);
  const beam::StiffnessTerms terms;
  const beam::StaticSolution st = beam::solve_static(m, omega, terms);
  const Eigen::MatrixXd K =
      beam::condensed_stiffness_dense(m, beam::rotating_stiffness(m, omega, terms));
  const Eigen::VectorXd d = K.partialPivLu().solve(omega * omega * m.f_ss1);
  const Eigen::VectorXd ds = st.yD.segment(6, m.nD());
  EXPECT_LT((ds - d).norm(), 1e-9 * d.norm());
  // and the forces: yF = -K_FF^-1 K_FD yD
  const Eigen::VectorXd yF = -Eigen::MatrixXd(m.K_FF).ldlt().solve(Eigen::MatrixXd(m.K_FD) * d);
  EXPECT_LT((st.yF - yF).norm(), 1e-8 * yF.norm());
}

TEST(SaddlePointSolver, LdltAndUmfpackAgree) {
  const beam::BeamModel m = test::sandia_shell_model(50);
  const double w2 = std::pow(core::rpm_to_rad_s(50.6), 2);
  beam::SaddlePointSolver sym(m), gen(m);
  sym.factorize({w2, w2, 0.0, 0.0}, "test");
  EXPECT_TRUE(sym.used_ldlt());
  // a tiny Coriolis coefficient forces the unsymmetric (UMFPACK) path; compare with 1e-300 of it
  gen.factorize({w2, w2, 0.0, 1e-300}, "test");
  EXPECT_FALSE(gen.used_ldlt());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m.nF() + m.nD());
  b.tail(m.nD()) = m.f_ss1;
  const Eigen::VectorXd x1 = sym.solve(b);
  const Eigen::VectorXd x2 = gen.solve(b);
  EXPECT_LT((x1 - x2).norm(), 1e-9 * x1.norm());
  const beam::SparseMatrix S = sym.matrix();
  EXPECT_LT((S * x1 - b).norm(), 1e-9 * (b.norm() + 1e-30));
}

TEST(BeamModel, RejectsTooFewElements) {
  beam::BeamOptions o;
  o.elements = 1;
  EXPECT_THROW(beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                                      section::SectionTable({{0.0, test::shell_17m()}}), o),
               core::InputError);
  o.elements = 40;
  o.tension = beam::TensionModel::kClosedForm;  // not a troposkien
  EXPECT_THROW(beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                                      section::SectionTable({{0.0, test::shell_17m()}}), o),
               core::InputError);
}

TEST(BeamModel, MeshPutsNodesOnTheArcJunctions) {
  const beam::BeamModel m = test::sandia_shell_model(368);
  const auto bp = m.path->breakpoints();
  for (double b : bp) {
    double best = 1e9;
    for (double s : m.s_node)
      best = std::min(best, std::abs(s - b));
    EXPECT_LT(best, 1e-12);
  }
  EXPECT_EQ(m.elements(), 368);
  // symmetric about mid-span
  for (std::size_t i = 0; i < m.s_node.size(); ++i) {
    EXPECT_NEAR(m.s_node[i] + m.s_node[m.s_node.size() - 1 - i], m.length(), 1e-12);
  }
}
