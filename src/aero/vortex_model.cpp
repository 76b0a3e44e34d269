#include "aero/vortex_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/frames.hpp"
#include "core/units.hpp"

namespace vawt::aero {

using core::format_number;
using core::InputError;
using core::NumericalError;

namespace {
constexpr double kAlphaLamb = 1.25643;
}

VortexModel::VortexModel(AeroParams params, OperatingPoint op)
    : params_(std::move(params)), op_(op) {
  auto require = [](bool ok, const char* key, double v, const char* expected) {
    if (!ok) throw InputError(key, format_number(v), expected);
  };
  if (!params_.path) throw InputError("geometry", "", "a blade path");
  if (!params_.airfoil) throw InputError("aero.airfoil", "", "an airfoil table");
  require(params_.blades >= 1, "rotor.blades", params_.blades, "at least 1 blade");
  require(params_.elements >= 1, "aero.elements", params_.elements, "at least 1 element per blade");
  require(params_.chord > 0.0, "aero.chord_m", params_.chord, "a positive chord in metres");
  require(op_.dt > 0.0 && std::isfinite(op_.dt), "time step", op_.dt,
          "a positive time step (steps per revolution >= 1, or time_step_s > 0)");
  require(op_.wind_speed > 0.0, "wind speed", op_.wind_speed, "a positive wind speed in m/s");
  require(op_.omega >= 0.0, "rotor speed", op_.omega, "a non-negative rotor speed");
  require(params_.air_density > 0.0, "aero.air_density_kg_m3", params_.air_density, "> 0");
  require(params_.kinematic_viscosity > 0.0, "aero.kinematic_viscosity_m2_s",
          params_.kinematic_viscosity, "> 0");
  if (params_.fixed_reynolds) {
    require(params_.reynolds > 0.0, "aero.reynolds", params_.reynolds,
            "a positive Reynolds number");
  }
  if (params_.core_radius <= 0.0) params_.core_radius = 0.05 * params_.chord;
  const double L = params_.path->length();
  for (int k = 0; k <= params_.elements; ++k)
    s_node_.push_back(L * k / params_.elements);
  blades_.resize(static_cast<std::size_t>(params_.blades));
  for (int b = 0; b < params_.blades; ++b) {
    Blade& bl = blades_[static_cast<std::size_t>(b)];
    bl.phase = core::two_pi * b / params_.blades;
    bl.gamma.assign(static_cast<std::size_t>(params_.elements), 0.0);
  }
  loads_.assign(blades_.size(),
                std::vector<ElementLoad>(static_cast<std::size_t>(params_.elements)));
  area_ = params_.path->swept_area();
}

Eigen::Vector3d VortexModel::free_stream(const Eigen::Vector3d& /*x*/) const {
  return {op_.wind_speed, 0.0, 0.0};
}

double VortexModel::core_at(double age) const {
  return std::sqrt(params_.core_radius * params_.core_radius +
                   4.0 * kAlphaLamb * params_.core_growth_delta * params_.kinematic_viscosity *
                       std::max(age, 0.0));
}

void VortexModel::set_deflections(std::vector<BladeDeflection> d) {
  if (!d.empty()) {
    const auto nn = s_node_.size();
    const auto ne = nn - 1;
    if (d.size() != blades_.size()) {
      throw NumericalError("set_deflections: one deflection per blade expected");
    }
    for (const auto& b : d) {
      if (b.node_dx.size() != nn || b.node_dv.size() != nn || b.mid_dx.size() != ne ||
          b.mid_dv.size() != ne || b.chord.size() != ne) {
        throw NumericalError("set_deflections: sizes do not match the blade's elements");
      }
    }
  }
  deflection_ = std::move(d);
}

void VortexModel::place_blades(double t) {
  for (std::size_t bi = 0; bi < blades_.size(); ++bi) {
    Blade& b = blades_[bi];
    const double theta = b.phase + op_.omega * t;
    const Eigen::Matrix3d R = core::R_in_rot(theta);
    b.node.resize(s_node_.size());
    for (std::size_t j = 0; j < s_node_.size(); ++j) {
      const geometry::PathPoint p = params_.path->at(s_node_[j]);
      b.node[j] = R * Eigen::Vector3d(p.r, 0.0, p.z);
      if (!deflection_.empty()) b.node[j] += deflection_[bi].node_dx[j];
    }
  }
}

void VortexModel::build_far() {
  far_.clear();
  const auto ne = static_cast<std::size_t>(params_.elements);
  spanwise_far_.assign(blades_.size(), std::vector<double>(ne, 0.0));
  for (std::size_t bi = 0; bi < blades_.size(); ++bi) {
    const Blade& b = blades_[bi];
    const std::size_t R = b.rows.size();
    for (std::size_t k = 0; k < R; ++k) {
      const Row& row = b.rows[k];
      const double age = t_ - row.birth;
      for (std::size_t e = 0; e < ne; ++e) {
        // ring k-1's newer edge (+), ring k's older edge (-); the bound ring (newest row's older
        // edge) belongs to the near set
        const double g = (k >= 1 ? b.ring[k - 1][e] : 0.0) - (k + 1 < R ? b.ring[k][e] : 0.0);
        spanwise_far_[bi][e] += g;
        if (g != 0.0) far_.add(row.x[e], row.x[e + 1], g, core_at(age));
      }
      if (k + 1 < R) {
        const double age_t = t_ - 0.5 * (row.birth + b.rows[k + 1].birth);
        for (std::size_t j = 0; j <= ne; ++j) {
          const double g = (j < ne ? b.ring[k][j] : 0.0) - (j >= 1 ? b.ring[k][j - 1] : 0.0);
          if (g != 0.0) far_.add(row.x[j], b.rows[k + 1].x[j], g, core_at(age_t));
        }
      }
    }
  }
}

void VortexModel::build_near() {
  near_.clear();
  const auto ne = static_cast<std::size_t>(params_.elements);
  spanwise_near_.assign(blades_.size(), std::vector<double>(ne, 0.0));
  for (std::size_t bi = 0; bi < blades_.size(); ++bi) {
    const Blade& b = blades_[bi];
    if (b.rows.empty()) continue;  // impulsive start: no wake yet
    for (std::size_t e = 0; e < ne; ++e) {
      near_.add(b.node[e], b.node[e + 1], b.gamma[e], params_.core_radius);
      spanwise_near_[bi][e] += b.gamma[e];
    }
    const Row& last = b.rows.back();
    const double age = t_ - last.birth;
    for (std::size_t e = 0; e < ne; ++e) {
      near_.add(last.x[e], last.x[e + 1], -b.gamma[e], core_at(age));
      spanwise_near_[bi][e] -= b.gamma[e];
    }
    for (std::size_t j = 0; j <= ne; ++j) {
      const double g = (j < ne ? b.gamma[j] : 0.0) - (j >= 1 ? b.gamma[j - 1] : 0.0);
      near_.add(last.x[j], b.node[j], g, core_at(0.5 * age));
    }
  }
}

void VortexModel::evaluate_loads() {
  const auto nb = blades_.size();
  const auto nn = s_node_.size();
  const auto ne = static_cast<std::size_t>(params_.elements);
  const std::size_t nel = nb * ne;
  const bool at_ends = params_.velocity_point == VelocityPoint::kElementEnds;
  const bool has_wake = !blades_.front().rows.empty();
  // Targets: the blade nodes (for the new wake row, and for the loads with kElementEnds), then
  // the element midpoints on the bound line (loads with kMidpoint).
  const std::size_t n_nodes = nb * nn;
  const std::size_t n_targets = n_nodes + (at_ends ? 0 : nel);
  std::vector<Eigen::Vector3d> target(n_targets);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t j = 0; j < nn; ++j)
      target[b * nn + j] = blades_[b].node[j];
    if (!at_ends) {
      for (std::size_t e = 0; e < ne; ++e) {
        target[n_nodes + b * ne + e] = 0.5 * (blades_[b].node[e] + blades_[b].node[e + 1]);
      }
    }
  }
  std::vector<double> x(n_targets), y(n_targets), z(n_targets);
  for (std::size_t i = 0; i < n_targets; ++i) {
    x[i] = target[i].x();
    y[i] = target[i].y();
    z[i] = target[i].z();
  }
  Eigen::Matrix3Xd u_far = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n_targets));
  interactions_ +=
      far_.add_velocities(x.data(), y.data(), z.data(), n_targets, u_far, params_.threads);

  // Element evaluation: the far-wake velocity u0_e, and the bound rings' influence A (velocity at
  // element e per unit circulation of ring f), averaged over the ends or at the midpoint.
  auto element_value = [&](const Eigen::Matrix3Xd& u, std::size_t b, std::size_t e) {
    if (at_ends) {
      const auto ia = static_cast<Eigen::Index>(b * nn + e);
      return Eigen::Vector3d(0.5 * (u.col(ia) + u.col(ia + 1)));
    }
    return Eigen::Vector3d(u.col(static_cast<Eigen::Index>(n_nodes + b * ne + e)));
  };
  std::vector<Eigen::Vector3d> u0(nel);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e)
      u0[b * ne + e] = element_value(u_far, b, e);
  }
  std::vector<Eigen::Matrix3Xd> A(nel, Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(nel)));
  if (has_wake) {
    for (std::size_t fb = 0; fb < nb; ++fb) {
      const Blade& bl = blades_[fb];
      const Row& last = bl.rows.back();
      const double rc_back = core_at(t_ - last.birth);
      const double rc_side = core_at(0.5 * (t_ - last.birth));
      for (std::size_t f = 0; f < ne; ++f) {
        // unit ring f: bound line +, back edge -, trailing at column f +, at column f+1 -
        Eigen::Matrix3Xd ur = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n_targets));
        for (std::size_t i = 0; i < n_targets; ++i) {
          const Eigen::Vector3d& p = target[i];
          ur.col(static_cast<Eigen::Index>(i)) =
              segment_velocity(bl.node[f], bl.node[f + 1], 1.0, params_.core_radius, p) -
              segment_velocity(last.x[f], last.x[f + 1], 1.0, rc_back, p) +
              segment_velocity(last.x[f], bl.node[f], 1.0, rc_side, p) -
              segment_velocity(last.x[f + 1], bl.node[f + 1], 1.0, rc_side, p);
        }
        interactions_ += 4.0 * static_cast<double>(n_targets);
        for (std::size_t b = 0; b < nb; ++b) {
          for (std::size_t e = 0; e < ne; ++e) {
            A[b * ne + e].col(static_cast<Eigen::Index>(fb * ne + f)) = element_value(ur, b, e);
          }
        }
      }
    }
  }

  const Eigen::Vector3d omega_vec(0.0, op_.omega, 0.0);
  const double C = params_.chord;
  const double u_inf = op_.wind_speed;
  // Element frames and kinematic velocities (independent of Gamma).
  std::vector<Eigen::Vector3d> en(nel), ec(nel), ekin(nel);
  const bool elastic = !deflection_.empty();
  for (std::size_t b = 0; b < nb; ++b) {
    const Blade& bl = blades_[b];
    const double theta = bl.phase + op_.omega * t_;
    const Eigen::Vector3d c_rigid(std::cos(theta), 0.0, -std::sin(theta));  // toward the TE
    for (std::size_t e = 0; e < ne; ++e) {
      const Eigen::Vector3d& a = bl.node[e];
      const Eigen::Vector3d& bnode = bl.node[e + 1];
      const Eigen::Vector3d sv = (bnode - a).normalized();
      // the deflected section's chord, made normal to the deflected element
      Eigen::Vector3d c0 = elastic ? deflection_[b].chord[e] : c_rigid;
      c0 = (c0 - c0.dot(sv) * sv).normalized();
      const Eigen::Vector3d n0 = sv.cross(c0);
      const Eigen::Vector3d c = std::cos(params_.pitch) * c0 + std::sin(params_.pitch) * n0;
      ec[b * ne + e] = c;
      en[b * ne + e] = sv.cross(c);
      if (at_ends) {
        ekin[b * ne + e] = 0.5 * (free_stream(a) - omega_vec.cross(a) + free_stream(bnode) -
                                  omega_vec.cross(bnode));
        if (elastic) {
          ekin[b * ne + e] -= 0.5 * (deflection_[b].node_dv[e] + deflection_[b].node_dv[e + 1]);
        }
      }
      ElementLoad& L = loads_[b][e];
      L.length = (bnode - a).norm();
      L.s_mid = 0.5 * (s_node_[e] + s_node_[e + 1]);
      const geometry::PathPoint pm = params_.path->at(L.s_mid);
      L.r = pm.r;
      if (!at_ends) {
        // Kinematics of the blade section at mid-element on the blade path (radius r(s_mid));
        // the induced velocity is taken on the straight bound filament's midpoint, its sagitta
        // away (a point off the filament would pick up its own singular near field).
        Eigen::Vector3d m = core::R_in_rot(theta) * Eigen::Vector3d(pm.r, 0.0, pm.z);
        if (elastic) m += deflection_[b].mid_dx[e];
        ekin[b * ne + e] = free_stream(m) - omega_vec.cross(m);
        if (elastic) ekin[b * ne + e] -= deflection_[b].mid_dv[e];
      }
    }
  }
  // G(Gamma): the circulation the airfoil table gives for the velocities induced with Gamma;
  // optionally the derivative of each element's G with respect to its velocity.
  Eigen::VectorXd gamma(static_cast<Eigen::Index>(nel));
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e)
      gamma(static_cast<Eigen::Index>(b * ne + e)) = blades_[b].gamma[e];
  }
  long low = 0, high = 0;
  std::vector<Eigen::RowVector3d> dG_du(nel);
  auto evaluate = [&](const Eigen::VectorXd& g, bool derivatives) {
    Eigen::VectorXd out(static_cast<Eigen::Index>(nel));
    low = high = 0;
    for (std::size_t k = 0; k < nel; ++k) {
      const std::size_t b = k / ne;
      const std::size_t e = k % ne;
      const Eigen::Vector3d ui = u0[k] + A[k] * g;
      const Eigen::Vector3d ur = ekin[k] + ui;
      const double un = ur.dot(en[k]);
      const double uc = ur.dot(ec[k]);
      ElementLoad& L = loads_[b][e];
      L.u_induced = ui;
      L.alpha = std::atan2(-un, uc);
      L.ur = std::hypot(un, uc);
      L.re = params_.fixed_reynolds ? params_.reynolds : L.ur * C / params_.kinematic_viscosity;
      const Coefficients co = params_.airfoil->at(L.alpha, L.re);
      if (co.re_clamped != 0 && !params_.fixed_reynolds) {
        if (!params_.clamp_reynolds) {
          throw InputError("blade " + std::to_string(b + 1) + " element " + std::to_string(e + 1) +
                           " at t = " + format_number(t_) + " s: Re = " + format_number(L.re) +
                           " outside the table's range " +
                           format_number(params_.airfoil->min_reynolds()) + " to " +
                           format_number(params_.airfoil->max_reynolds()) +
                           " (aero.clamp_reynolds is false)");
        }
        (co.re_clamped < 0 ? low : high) += 1;
      }
      L.cl = co.cl;
      L.cd = co.cd;
      L.gamma = 0.5 * L.cl * C * L.ur;
      out(static_cast<Eigen::Index>(k)) = L.gamma;
      if (!std::isfinite(L.gamma)) {
        throw NumericalError("free-vortex wake: non-finite circulation at blade " +
                             std::to_string(b + 1) + ", element " + std::to_string(e + 1) +
                             ", t = " + format_number(t_) + " s (alpha " + format_number(L.alpha) +
                             " rad, |UR| " + format_number(L.ur) + " m/s): the wake diverged");
      }
      if (derivatives) {
        // dG/du = C/2 (CL' |U| dalpha/du + CL d|U|/du); CL' by a central difference
        constexpr double h = 1e-4;
        const double dcl = (params_.airfoil->at(L.alpha + h, L.re).cl -
                            params_.airfoil->at(L.alpha - h, L.re).cl) /
                           (2.0 * h);
        const double u2 = L.ur * L.ur;
        const Eigen::Vector3d dalpha = (un * ec[k] - uc * en[k]) / u2;
        const Eigen::Vector3d dmag = (un * en[k] + uc * ec[k]) / L.ur;
        dG_du[k] = (0.5 * C * (dcl * L.ur * dalpha + L.cl * dmag)).transpose();
      }
    }
    return out;
  };
  last_iterations_ = 1;
  if (!has_wake) {
    gamma = evaluate(gamma, false);  // impulsive start: no bound ring yet
  } else if (params_.near_wake == NearWake::kLagged) {
    // the bound ring at the previous step's Gamma (one explicit pass)
    gamma = evaluate(gamma, false);
  } else {
    // Newton on R(Gamma) = Gamma - G(Gamma), Jacobian I - dG/du A, with step halving.
    Eigen::VectorXd G = evaluate(gamma, true);
    Eigen::VectorXd R = gamma - G;
    for (int it = 0; it < params_.iterations; ++it) {
      const double scale = std::max(G.cwiseAbs().maxCoeff(), 1e-300);
      if (R.cwiseAbs().maxCoeff() <= params_.iteration_tolerance * scale) break;
      Eigen::MatrixXd J =
          Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(nel), static_cast<Eigen::Index>(nel));
      for (std::size_t k = 0; k < nel; ++k)
        J.row(static_cast<Eigen::Index>(k)) -= dG_du[k] * A[k];
      const Eigen::VectorXd delta = J.partialPivLu().solve(-R);
      double lambda = 1.0;
      Eigen::VectorXd trial, Gt, Rt;
      for (int ls = 0; ls < 8; ++ls, lambda *= 0.5) {
        trial = gamma + lambda * delta;
        Gt = evaluate(trial, true);
        Rt = trial - Gt;
        if (Rt.cwiseAbs().maxCoeff() < R.cwiseAbs().maxCoeff()) break;
      }
      gamma = trial;
      G = Gt;
      R = Rt;
      last_iterations_ = it + 2;
    }
    gamma = G;  // loads_ hold the evaluation at the final iterate
  }
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e) {
      blades_[b].gamma[e] = gamma(static_cast<Eigen::Index>(b * ne + e));
      ElementLoad& L = loads_[b][e];
      const double sa = std::sin(L.alpha);
      const double ca = std::cos(L.alpha);
      L.ct = L.cl * sa - L.cd * ca;
      L.cn = -L.cl * ca - L.cd * sa;
      const double q = 0.5 * params_.air_density * C * L.length * L.ur * L.ur;
      L.ft = q * L.ct;
      L.fn = q * L.cn;
      L.ft_plus = L.ct * L.ur * L.ur / (u_inf * u_inf);
      L.fn_plus = L.cn * L.ur * L.ur / (u_inf * u_inf);
    }
  }
  clamped_low_ += low;
  clamped_high_ += high;
  // Final bound ring and the velocities at the blade nodes that go with it (the new wake row's
  // first step).
  build_near();
  Eigen::Matrix3Xd un = u_far.leftCols(static_cast<Eigen::Index>(n_nodes));
  interactions_ += near_.add_velocities(x.data(), y.data(), z.data(), n_nodes, un, params_.threads);
  torque_ = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    blades_[b].node_u.resize(nn);
    for (std::size_t j = 0; j < nn; ++j) {
      blades_[b].node_u[j] = un.col(static_cast<Eigen::Index>(b * nn + j));
    }
    for (const ElementLoad& L : loads_[b])
      torque_ += L.r * L.ft;
  }
}

void VortexModel::step() {
  t_ = steps_ * op_.dt;
  place_blades(t_);
  build_far();
  evaluate_loads();

  // Convect the wake: all rows with the induced velocity of every filament.
  std::vector<double> x, y, z;
  for (const Blade& b : blades_) {
    for (const Row& r : b.rows) {
      for (const auto& p : r.x) {
        x.push_back(p.x());
        y.push_back(p.y());
        z.push_back(p.z());
      }
    }
  }
  Eigen::Matrix3Xd u = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(x.size()));
  interactions_ += far_.add_velocities(x.data(), y.data(), z.data(), x.size(), u, params_.threads);
  interactions_ += near_.add_velocities(x.data(), y.data(), z.data(), x.size(), u, params_.threads);
  const double dt = op_.dt;
  Eigen::Index k = 0;
  for (Blade& b : blades_) {
    for (Row& r : b.rows) {
      for (std::size_t j = 0; j < r.x.size(); ++j, ++k) {
        const Eigen::Vector3d ui = u.col(k);
        const Eigen::Vector3d step =
            r.has_prev ? (1.5 * ui - 0.5 * r.u_prev[j]) : ui;  // AB2, Euler on the first step
        r.x[j] += dt * (free_stream(r.x[j]) + step);
        r.u_prev[j] = ui;
        if (!r.x[j].allFinite()) {
          throw NumericalError("free-vortex wake: non-finite wake node position at t = " +
                               format_number(t_) + " s: the wake diverged");
        }
      }
      r.has_prev = true;
    }
    // The blade's bound line becomes a new row; the bound ring becomes a wake ring.
    if (!b.rows.empty()) b.ring.push_back(b.gamma);
    Row fresh;
    fresh.birth = t_;
    fresh.x = b.node;
    fresh.u_prev = b.node_u;
    for (std::size_t j = 0; j < fresh.x.size(); ++j) {
      fresh.x[j] += dt * (free_stream(b.node[j]) + b.node_u[j]);
    }
    fresh.has_prev = true;
    b.rows.push_back(std::move(fresh));
  }
  ++steps_;
}

double VortexModel::circulation_residual() const {
  // Sum of the net spanwise strengths of the filaments actually used at the last step (bound line,
  // shed rows), per element column, relative to the largest bound circulation.
  double worst = 0.0, scale = 0.0;
  for (std::size_t b = 0; b < blades_.size(); ++b) {
    for (std::size_t e = 0; e < blades_[b].gamma.size(); ++e) {
      const double near = spanwise_near_.empty() ? 0.0 : spanwise_near_[b][e];
      const double far = spanwise_far_.empty() ? 0.0 : spanwise_far_[b][e];
      worst = std::max(worst, std::abs(near + far));
      scale = std::max(scale, std::abs(blades_[b].gamma[e]));
    }
  }
  return scale > 0.0 ? worst / scale : worst;
}

std::size_t VortexModel::wake_nodes() const {
  std::size_t n = 0;
  for (const Blade& b : blades_)
    n += b.rows.size() * s_node_.size();
  return n;
}

void VortexModel::write_vtp(const std::string& path) const {
  std::ofstream os(path);
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> age;
  std::vector<std::array<std::size_t, 2>> lines;
  std::vector<double> gam;
  const auto ne = static_cast<std::size_t>(params_.elements);
  const std::size_t nn = s_node_.size();
  for (const Blade& b : blades_) {
    const std::size_t base = pts.size();
    const std::size_t R = b.rows.size();
    for (const Row& r : b.rows) {
      for (const auto& p : r.x) {
        pts.push_back(p);
        age.push_back(t_ + op_.dt - r.birth);
      }
    }
    auto id = [&](std::size_t k, std::size_t j) { return base + k * nn + j; };
    for (std::size_t k = 0; k < R; ++k) {
      for (std::size_t e = 0; e < ne; ++e) {
        lines.push_back({id(k, e), id(k, e + 1)});
        gam.push_back((k >= 1 ? b.ring[k - 1][e] : 0.0) - (k + 1 < R ? b.ring[k][e] : 0.0));
      }
      if (k + 1 < R) {
        for (std::size_t j = 0; j <= ne; ++j) {
          lines.push_back({id(k, j), id(k + 1, j)});
          gam.push_back((j < ne ? b.ring[k][j] : 0.0) - (j >= 1 ? b.ring[k][j - 1] : 0.0));
        }
      }
    }
  }
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
     << pts.size() << "\" NumberOfLines=\"" << lines.size() << "\">\n";
  os << "<PointData Scalars=\"age_s\"><DataArray type=\"Float64\" Name=\"age_s\" "
        "format=\"ascii\">\n";
  for (double a : age)
    os << a << ' ';
  os << "\n</DataArray></PointData>\n";
  os << "<CellData Scalars=\"gamma_m2_s\"><DataArray type=\"Float64\" Name=\"gamma_m2_s\" "
        "format=\"ascii\">\n";
  for (double g : gam)
    os << g << ' ';
  os << "\n</DataArray></CellData>\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n";
  for (const auto& p : pts)
    os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  os << "</DataArray></Points>\n<Lines><DataArray type=\"Int64\" Name=\"connectivity\" "
        "format=\"ascii\">\n";
  for (const auto& l : lines)
    os << l[0] << ' ' << l[1] << '\n';
  os << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < lines.size(); ++i)
    os << 2 * (i + 1) << ' ';
  os << "\n</DataArray></Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace vawt::aero
