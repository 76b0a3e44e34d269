#pragma once
/// \file
/// Sparse direct solver for the mixed-FEM saddle-point matrices (SPEC.md §2.3), with SuiteSparse:
///     S = [ K_FF   K_FD                                   ]   (order yF, yD)
///         [ K_DF   a KD1 + b KDD1 + c M + d C1 + e Kextra + g KDDg ]
/// the forms every vawt solve needs (static: a = b = Omega^2; modal shift-invert at sigma:
/// c = sigma^2, d = sigma Omega; Newmark: c = 4/dt^2, ...).
///
/// Why a wrapper: S mixes compliances (1/EA ~ 1e-10) with unit coupling terms, and a fill-reducing
/// ordering chosen from the pattern alone sends UMFPACK's and KLU's threshold pivoting into heavy
/// fill (~160 ms per factorization for the 368-element blade, against ~1.5 ms here). Ordered node
/// by node (F0, D1, F1, ..., F_N) the matrix is banded, and
/// - a symmetric S (d = 0) is factorized by CHOLMOD's simplicial LDL^T in that order: the F pivots
///   stay negative (K_FF is negative definite) and the D pivots take the positive Schur complement
///   of the forces already eliminated, so no pivoting is needed in practice; the factorization is
///   accepted only if a test solve has a normwise backward error below 1e-13, else
/// - UMFPACK (partial pivoting, the banded order kept) is used; it also takes unsymmetric S.
/// The pattern is fixed at construction, so a new speed or time step only recombines value arrays
/// and refactorizes numerically (the symbolic analysis is done once).
///
/// Usage:
///   vawt::beam::SaddlePointSolver solver(vawt::beam::full_system(model));
///   solver.factorize({omega * omega, omega * omega}, "static solution");
///   Eigen::VectorXd x = solver.solve(rhs);
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <string>

#include "beam/beam_model.hpp"
#include "beam/mixed_system.hpp"

namespace vawt::beam {

class SaddlePointSolver {
 public:
  struct Coefficients {
    double kd1 = 0.0;       ///< a: factor on KD1 (centrifugal softening per Omega^2)
    double kdd1 = 0.0;      ///< b: factor on KDD1 (tension stiffening per Omega^2)
    double mass = 0.0;      ///< c: factor on M
    double coriolis = 0.0;  ///< d: factor on C1 (makes S unsymmetric)
    double extra = 0.0;     ///< e: factor on the extra D-block matrix given at construction
    double kddg = 1.0;      ///< factor on KDDg (the gravity tension's stiffening, zero without
                            ///< gravity): 1, or 0 with the stiffening switched off
  };

  /// `extra` (nD x nD, optional, symmetric) joins the D block's pattern, e.g. a damping matrix.
  explicit SaddlePointSolver(const MixedSystem& system, const SparseMatrix& extra = SparseMatrix());
  /// The whole blade of a model.
  explicit SaddlePointSolver(const BeamModel& model, const SparseMatrix& extra = SparseMatrix());

  /// Factorizes S for the given coefficients. `what` names the system in error messages. Throws
  /// core::NumericalError if S is singular to working precision.
  void factorize(const Coefficients& coeffs, const std::string& what);
  /// Solves S x = b (order: the system's yF, then its yD), reusing x's storage.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// Solves S X = B for every column of B at once (one CHOLMOD / UMFPACK call: the factor is
  /// read once per block of columns, not once per column), reusing X's storage.
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;
  /// True if the last factorization used CHOLMOD LDL^T, false if UMFPACK.
  bool used_ldlt() const { return use_ldlt_; }
  /// The matrix of the last factorization, in the original order.
  SparseMatrix matrix() const;

 private:
  Eigen::PermutationMatrix<Eigen::Dynamic> perm_;  ///< original -> banded node order
  SparseMatrix Sp_;  ///< permuted matrix; its values are recombined on every factorization
  Eigen::VectorXd base_, kd1_, kdd1_, kddg_, mass_, cor_,
      extra_;  ///< value arrays on Sp_'s pattern
  Eigen::CholmodSimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt_;
  Eigen::UmfPackLU<SparseMatrix> lu_;
  bool ldlt_analyzed_ = false;
  bool lu_analyzed_ = false;
  bool use_ldlt_ = false;
  mutable Eigen::VectorXd bp_, xp_;
  mutable Eigen::MatrixXd Bp_, Xp_;
};

}  // namespace vawt::beam
