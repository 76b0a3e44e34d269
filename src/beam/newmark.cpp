#include "beam/newmark.hpp"

#include <Eigen/SparseCholesky>

#include "core/error.hpp"

namespace vawt::beam {

NewmarkIntegrator::NewmarkIntegrator(const BeamModel& model, const NewmarkSettings& settings)
    : model_(model), settings_(settings) {
  if (!(settings.dt > 0.0)) {
    throw core::InputError("structural time step", core::format_number(settings.dt),
                           "a positive time step in seconds");
  }
  if (!(settings.beta >= 0.0)) {
    throw core::InputError("structural damping beta", core::format_number(settings.beta),
                           "a non-negative stiffness-damping coefficient");
  }
  const double h = settings.dt;
  const double w2 = settings.omega * settings.omega;
  const double cor = settings.coriolis ? settings.omega : 0.0;
  Kd_ = rotating_stiffness(model, settings.omega, settings.terms);
  C_ = cor * model.C1;
  gamma_ = 1.0 + 2.0 * settings.beta / h;
  SaddlePointSolver::Coefficients c;
  c.kd1 = settings.terms.softening ? w2 : 0.0;
  c.kdd1 = settings.terms.stiffening ? w2 : 0.0;
  c.kddg = settings.terms.stiffening ? 1.0 : 0.0;
  c.mass = 4.0 / (gamma_ * h * h);
  c.coriolis = 2.0 * cor / (gamma_ * h);
  solver_ = std::make_unique<SaddlePointSolver>(model);
  solver_->factorize(c, "Newmark effective matrix (h = " + core::format_number(h) + " s)");
  rhs_ = Eigen::VectorXd::Zero(model.nF() + model.nD());
}

NewmarkState NewmarkIntegrator::initial_state(const Eigen::VectorXd& load0) const {
  NewmarkState s;
  s.y = Eigen::VectorXd::Zero(model_.nD());
  s.v = Eigen::VectorXd::Zero(model_.nD());
  s.f = Eigen::VectorXd::Zero(model_.nF());
  s.fv = Eigen::VectorXd::Zero(model_.nF());
  Eigen::SimplicialLLT<SparseMatrix> llt(model_.M);
  if (llt.info() != Eigen::Success) {
    throw core::NumericalError("Newmark: the mass matrix is not positive definite");
  }
  s.a = llt.solve(load0);
  return s;
}

void NewmarkIntegrator::step(NewmarkState& s, const Eigen::VectorXd& load_next) const {
  const double h = settings_.dt;
  const double beta = settings_.beta;
  const Eigen::Index nF = model_.nF();
  const Eigen::Index nD = model_.nD();
  // rhs of the D rows (before the division by gamma)
  const Eigen::VectorXd ym = (4.0 / (h * h)) * (s.y + h * s.v) + s.a;  // M part
  const Eigen::VectorXd yc = (2.0 / h) * s.y + s.v;                    // C and damping part
  auto tail = rhs_.tail(nD);
  tail.noalias() = load_next + model_.M * ym + C_ * yc;
  if (beta > 0.0) {
    tail.noalias() += beta * (Kd_ * yc);
    const Eigen::VectorXd fc = (2.0 / h) * s.f + s.fv;
    tail.noalias() += beta * (model_.K_FD.transpose() * fc);
  }
  tail /= gamma_;
  rhs_.head(nF).setZero();
  solver_->solve(rhs_, sol_);
  const Eigen::VectorXd y_new = sol_.tail(nD);
  const Eigen::VectorXd f_new = sol_.head(nF);
  const Eigen::VectorXd v_new = (2.0 / h) * (y_new - s.y) - s.v;
  s.a = (4.0 / (h * h)) * (y_new - s.y - h * s.v) - s.a;
  s.fv = (2.0 / h) * (f_new - s.f) - s.fv;
  s.v = v_new;
  s.y = y_new;
  s.f = f_new;
  s.time += h;
}

double NewmarkIntegrator::kinetic_energy(const NewmarkState& s) const {
  return 0.5 * s.v.dot(model_.M * s.v);
}

double NewmarkIntegrator::strain_energy(const NewmarkState& s) const {
  return 0.5 * (s.y.dot(Kd_ * s.y) - s.f.dot(model_.K_FF * s.f));
}

}  // namespace vawt::beam
