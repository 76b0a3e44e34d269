#include "aero/vortex_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "aero/circulation.hpp"
#include "aero/tree_code.hpp"
#include "aero/wake_management.hpp"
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

void validate(const AeroParams& params, const OperatingPoint& op) {
  auto require = [](bool ok, const char* key, double v, const char* expected) {
    if (!ok) throw InputError(key, format_number(v), expected);
  };
  if (!params.path) throw InputError("geometry", "", "a blade path");
  if (!params.airfoil) throw InputError("aero.airfoil", "", "an airfoil table");
  require(params.blades >= 1, "rotor.blades", params.blades, "at least 1 blade");
  require(params.elements >= 1, "aero.elements", params.elements, "at least 1 element per blade");
  require(params.chord > 0.0, "aero.chord_m", params.chord, "a positive chord in metres");
  require(op.dt > 0.0 && std::isfinite(op.dt), "time step", op.dt,
          "a positive time step (steps per revolution >= 1, or time_step_s > 0)");
  require(op.wind.reference_speed() > 0.0, "wind speed", op.wind.reference_speed(),
          "a positive wind speed in m/s");
  require(op.omega >= 0.0, "rotor speed", op.omega, "a non-negative rotor speed");
  require(params.air_density > 0.0, "aero.air_density_kg_m3", params.air_density, "> 0");
  require(params.kinematic_viscosity > 0.0, "aero.kinematic_viscosity_m2_s",
          params.kinematic_viscosity, "> 0");
  if (params.fixed_reynolds) {
    require(params.reynolds > 0.0, "aero.reynolds", params.reynolds, "a positive Reynolds number");
  }
  require(params.mount_x_over_c >= 0.0 && params.mount_x_over_c <= 1.0, "aero.mount_x_over_c",
          params.mount_x_over_c, "the mount's chordwise position over the chord, 0 to 1");
  const std::vector<double>& ps = params.pitch_s_over_length;
  require(ps.size() == params.pitch_along_span.size(), "aero.pitch_along_span.pitch_deg",
          static_cast<double>(params.pitch_along_span.size()), "one pitch per station");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    require(ps[i] >= 0.0 && ps[i] <= 1.0 && (i == 0 || ps[i] > ps[i - 1]),
            "aero.pitch_along_span.s_over_length", ps[i], "ascending stations s/l in [0, 1]");
  }
}

VortexModel::VortexModel(AeroParams params, OperatingPoint op, std::unique_ptr<FarField> far)
    : params_(std::move(params)), op_(op), far_(far ? std::move(far) : make_far_field(params_)) {
  validate(params_, op_);
  // the near wake by a tree only when the far field is one (a far field given as a DirectSum
  // keeps the model exact whatever params_.wake_sum says)
  if (const auto* tree = dynamic_cast<const TreeSum*>(far_.get()))
    near_far_ = std::make_unique<TreeSum>(tree->options());
  if (params_.core_radius <= 0.0) params_.core_radius = 0.05 * params_.chord;
  const double L = params_.path->length();
  for (int k = 0; k <= params_.elements; ++k) {
    // uniform: L k / NE, as before the option (bit for bit: the regression reference)
    s_node_.push_back(params_.element_spacing == ElementSpacing::kCosine
                          ? 0.5 * L * (1.0 - std::cos(core::pi * k / params_.elements))
                          : L * k / params_.elements);
  }
  state_.blades.resize(static_cast<std::size_t>(params_.blades));
  for (int b = 0; b < params_.blades; ++b) {
    phase_.push_back(core::two_pi * b / params_.blades);
    state_.blades[static_cast<std::size_t>(b)].gamma.assign(
        static_cast<std::size_t>(params_.elements), 0.0);
    state_.blades[static_cast<std::size_t>(b)].stall.assign(
        static_cast<std::size_t>(params_.elements), DynamicStallState{});
  }
  if (params_.dynamic_stall.model != DynamicStall::kNone) {
    stall_table_ = StallTable(*params_.airfoil);
  }
  // the shed wake is the attached-flow lag here (aero/dynamic_stall.hpp)
  params_.dynamic_stall.attached_lag = false;
  state_.loads.assign(state_.blades.size(),
                      std::vector<ElementLoad>(static_cast<std::size_t>(params_.elements)));
  area_ = params_.path->swept_area();
  max_radius_ = params_.path->max_radius();
  for (const AirfoilTable::Block& blk : params_.airfoil->blocks()) {
    for (double cl : blk.cl)
      cl_max_ = std::max(cl_max_, std::abs(cl));
  }
}

VortexModel::VortexModel(const VortexModel& o)
    : params_(o.params_),
      op_(o.op_),
      s_node_(o.s_node_),
      phase_(o.phase_),
      area_(o.area_),
      max_radius_(o.max_radius_),
      cl_max_(o.cl_max_),
      deflection_(o.deflection_),
      stall_table_(o.stall_table_),
      state_(o.state_),
      far_(o.far_->clone()),
      far_filaments_(o.far_filaments_),
      near_(o.near_),
      near_far_(o.near_far_ ? o.near_far_->clone() : nullptr),
      wake_x_(o.wake_x_),
      wake_y_(o.wake_y_),
      wake_z_(o.wake_z_),
      wake_u_(o.wake_u_),
      low_(o.low_),
      high_(o.high_),
      node_chord_(o.node_chord_),
      stall_next_(o.stall_next_),
      spanwise_far_(o.spanwise_far_),
      spanwise_near_(o.spanwise_near_) {}

VortexModel& VortexModel::operator=(const VortexModel& o) {
  if (this != &o) {
    VortexModel copy(o);
    *this = std::move(copy);
  }
  return *this;
}

Eigen::Vector3d VortexModel::free_stream(const Eigen::Vector3d& x) const {
  return {op_.wind.speed_at(x.y()), 0.0, 0.0};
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
    if (d.size() != state_.blades.size()) {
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

void VortexModel::restore(const WakeState& s) {
  const std::size_t nb = state_.blades.size();
  const std::size_t ne = static_cast<std::size_t>(params_.elements);
  const std::size_t nn = ne + 1;
  auto fail = [](const std::string& what, std::size_t got, const std::string& expected) {
    throw InputError("wake state: " + what, std::to_string(got), expected);
  };
  if (s.steps < 0) throw InputError("wake state: steps", std::to_string(s.steps), ">= 0");
  if (s.blades.size() != nb) fail("blades", s.blades.size(), std::to_string(nb) + " blades");
  if (s.loads.size() != nb) fail("loads", s.loads.size(), std::to_string(nb) + " blades");
  for (std::size_t b = 0; b < nb; ++b) {
    const BladeWake& w = s.blades[b];
    const std::string blade = "blade " + std::to_string(b + 1) + " ";
    const std::string per_element = std::to_string(ne) + " (the model's elements)";
    const std::string per_node = std::to_string(nn) + " (elements + 1)";
    if (s.loads[b].size() != ne) fail(blade + "loads", s.loads[b].size(), per_element);
    if (w.gamma.size() != ne) fail(blade + "gamma", w.gamma.size(), per_element);
    if (w.stall.size() != ne) fail(blade + "dynamic-stall states", w.stall.size(), per_element);
    if (!w.node_in.empty() && w.node_in.size() != nn) {
      fail(blade + "nodes", w.node_in.size(), "0 or " + per_node);
    }
    if (!w.node_u_in.empty() && w.node_u_in.size() != nn) {
      fail(blade + "node velocities", w.node_u_in.size(), "0 or " + per_node);
    }
    if (w.frozen > w.rows.size()) fail(blade + "frozen rows", w.frozen, "at most the rows");
    const std::size_t rings = w.rows.empty() ? 0 : w.rows.size() - 1;
    if (w.ring.size() != rings) {
      fail(blade + "rings", w.ring.size(), std::to_string(rings) + " (rows - 1)");
    }
    for (const auto& r : w.ring) {
      if (r.size() != ne) fail(blade + "ring", r.size(), per_element);
    }
    for (const WakeRow& r : w.rows) {
      if (r.x_in.size() != nn) fail(blade + "wake row", r.x_in.size(), per_node);
      if (r.u_prev_in.size() != nn)
        fail(blade + "wake row velocities", r.u_prev_in.size(), per_node);
    }
  }
  state_ = s;
}

void VortexModel::place_blades(double t) {
  for (std::size_t bi = 0; bi < state_.blades.size(); ++bi) {
    BladeWake& b = state_.blades[bi];
    const double theta = phase_[bi] + op_.omega * t;
    const Eigen::Matrix3d R = core::R_in_rot(theta);
    b.node_in.resize(s_node_.size());
    for (std::size_t j = 0; j < s_node_.size(); ++j) {
      const geometry::PathPoint p = params_.path->at(s_node_[j]);
      b.node_in[j] = R * Eigen::Vector3d(p.r, 0.0, p.z);
      if (!deflection_.empty()) b.node_in[j] += deflection_[bi].node_dx[j];
    }
  }
}

void VortexModel::build_far() {
  far_filaments_.clear();
  const auto ne = static_cast<std::size_t>(params_.elements);
  spanwise_far_.assign(state_.blades.size(), std::vector<double>(ne, 0.0));
  for (std::size_t bi = 0; bi < state_.blades.size(); ++bi) {
    const BladeWake& b = state_.blades[bi];
    const std::size_t R = b.rows.size();
    for (std::size_t k = 0; k < R; ++k) {
      const WakeRow& row = b.rows[k];
      const double age = state_.t - row.birth;
      for (std::size_t e = 0; e < ne; ++e) {
        // ring k-1's newer edge (+), ring k's older edge (-); the bound ring (newest row's older
        // edge) belongs to the near set
        const double g = shed_strength(b, k, e);
        spanwise_far_[bi][e] += g;
        if (g != 0.0) far_filaments_.add(row.x_in[e], row.x_in[e + 1], g, core_at(age));
      }
      if (k + 1 < R) {
        const double age_t = state_.t - 0.5 * (row.birth + b.rows[k + 1].birth);
        for (std::size_t j = 0; j <= ne; ++j) {
          const double g = trailing_strength(b, k, j);
          if (g != 0.0) far_filaments_.add(row.x_in[j], b.rows[k + 1].x_in[j], g, core_at(age_t));
        }
      }
    }
  }
  far_->take(std::move(far_filaments_));
}

void VortexModel::build_near() {
  near_.clear();
  const auto ne = static_cast<std::size_t>(params_.elements);
  spanwise_near_.assign(state_.blades.size(), std::vector<double>(ne, 0.0));
  for (std::size_t bi = 0; bi < state_.blades.size(); ++bi) {
    const BladeWake& b = state_.blades[bi];
    if (b.rows.empty()) continue;  // impulsive start: no wake yet
    for (std::size_t e = 0; e < ne; ++e) {
      near_.add(b.node_in[e], b.node_in[e + 1], b.gamma[e], params_.core_radius);
      spanwise_near_[bi][e] += b.gamma[e];
    }
    const WakeRow& last = b.rows.back();
    const double age = state_.t - last.birth;
    for (std::size_t e = 0; e < ne; ++e) {
      near_.add(last.x_in[e], last.x_in[e + 1], -b.gamma[e], core_at(age));
      spanwise_near_[bi][e] -= b.gamma[e];
    }
    for (std::size_t j = 0; j <= ne; ++j) {
      const double g = (j < ne ? b.gamma[j] : 0.0) - (j >= 1 ? b.gamma[j - 1] : 0.0);
      near_.add(last.x_in[j], b.node_in[j], g, core_at(0.5 * age));
    }
  }
}

VortexModel::Targets VortexModel::load_targets() const {
  const auto nb = state_.blades.size();
  const auto nn = s_node_.size();
  const auto ne = static_cast<std::size_t>(params_.elements);
  const bool at_ends = params_.velocity_point == VelocityPoint::kElementEnds;
  Targets tg;
  tg.nodes = nb * nn;
  const std::size_t n_targets = tg.nodes + (at_ends ? 0 : nb * ne);
  tg.p.resize(n_targets);
  for (std::size_t b = 0; b < nb; ++b) {
    const BladeWake& bl = state_.blades[b];
    for (std::size_t j = 0; j < nn; ++j)
      tg.p[b * nn + j] = bl.node_in[j];
    if (!at_ends) {
      for (std::size_t e = 0; e < ne; ++e)
        tg.p[tg.nodes + b * ne + e] = 0.5 * (bl.node_in[e] + bl.node_in[e + 1]);
    }
  }
  tg.x.resize(n_targets);
  tg.y.resize(n_targets);
  tg.z.resize(n_targets);
  for (std::size_t i = 0; i < n_targets; ++i) {
    tg.x[i] = tg.p[i].x();
    tg.y[i] = tg.p[i].y();
    tg.z[i] = tg.p[i].z();
  }
  return tg;
}

Eigen::Vector3d VortexModel::element_value(const Eigen::Matrix3Xd& u, const Targets& tg,
                                           std::size_t b, std::size_t e) const {
  if (params_.velocity_point == VelocityPoint::kElementEnds) {
    const auto ia = static_cast<Eigen::Index>(b * s_node_.size() + e);
    return Eigen::Vector3d(0.5 * (u.col(ia) + u.col(ia + 1)));
  }
  const auto ne = static_cast<std::size_t>(params_.elements);
  return Eigen::Vector3d(u.col(static_cast<Eigen::Index>(tg.nodes + b * ne + e)));
}

std::vector<Eigen::Matrix3Xd> VortexModel::bound_ring_influence(const Targets& tg) {
  const auto nb = state_.blades.size();
  const auto ne = static_cast<std::size_t>(params_.elements);
  const std::size_t nel = nb * ne;
  const std::size_t n_targets = tg.p.size();
  std::vector<Eigen::Matrix3Xd> A(nel, Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(nel)));
  if (state_.blades.front().rows.empty()) return A;  // impulsive start: no bound ring yet
  for (std::size_t fb = 0; fb < nb; ++fb) {
    const BladeWake& bl = state_.blades[fb];
    const WakeRow& last = bl.rows.back();
    const double rc_back = core_at(state_.t - last.birth);
    const double rc_side = core_at(0.5 * (state_.t - last.birth));
    for (std::size_t f = 0; f < ne; ++f) {
      // unit ring f: bound line +, back edge -, trailing at column f +, at column f+1 -
      Eigen::Matrix3Xd ur = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n_targets));
      for (std::size_t i = 0; i < n_targets; ++i) {
        const Eigen::Vector3d& p = tg.p[i];
        ur.col(static_cast<Eigen::Index>(i)) =
            segment_velocity(bl.node_in[f], bl.node_in[f + 1], 1.0, params_.core_radius, p) -
            segment_velocity(last.x_in[f], last.x_in[f + 1], 1.0, rc_back, p) +
            segment_velocity(last.x_in[f], bl.node_in[f], 1.0, rc_side, p) -
            segment_velocity(last.x_in[f + 1], bl.node_in[f + 1], 1.0, rc_side, p);
      }
      state_.interactions += 4.0 * static_cast<double>(n_targets);
      for (std::size_t b = 0; b < nb; ++b) {
        for (std::size_t e = 0; e < ne; ++e) {
          A[b * ne + e].col(static_cast<Eigen::Index>(fb * ne + f)) = element_value(ur, tg, b, e);
        }
      }
    }
  }
  return A;
}

std::vector<ElementKinematics> VortexModel::all_element_kinematics() {
  const auto nb = state_.blades.size();
  const auto ne = static_cast<std::size_t>(params_.elements);
  std::vector<ElementKinematics> kin(nb * ne);
  const bool elastic = !deflection_.empty();
  for (std::size_t b = 0; b < nb; ++b) {
    const BladeWake& bl = state_.blades[b];
    const double theta = phase_[b] + op_.omega * state_.t;
    for (std::size_t e = 0; e < ne; ++e) {
      ElementLoad& L = state_.loads[b][e];
      L.length = (bl.node_in[e + 1] - bl.node_in[e]).norm();
      L.s_mid = 0.5 * (s_node_[e] + s_node_[e + 1]);
      const geometry::PathPoint pm = params_.path->at(L.s_mid);
      L.r = pm.r;
      kin[b * ne + e] = element_kinematics(bl.node_in[e], bl.node_in[e + 1], pm, theta, params_,
                                           op_, elastic ? &deflection_[b] : nullptr, e);
    }
  }
  return kin;
}

Eigen::VectorXd VortexModel::evaluate_circulation(const Eigen::VectorXd& g,
                                                  const std::vector<Eigen::Vector3d>& u0,
                                                  const std::vector<Eigen::Matrix3Xd>& A,
                                                  const std::vector<ElementKinematics>& kin,
                                                  std::vector<Eigen::RowVector3d>* dG_du) {
  const std::size_t nel = kin.size();
  const auto ne = static_cast<std::size_t>(params_.elements);
  const double C = params_.chord;
  Eigen::VectorXd out(static_cast<Eigen::Index>(nel));
  low_ = high_ = 0;
  stall_next_.resize(nel);
  for (std::size_t k = 0; k < nel; ++k) {
    const std::size_t b = k / ne;
    const std::size_t e = k % ne;
    const Eigen::Vector3d ui = u0[k] + A[k] * g;
    const ElementFlow f = element_flow(kin[k], ui, params_);
    ElementLoad& L = state_.loads[b][e];
    L.u_induced = ui;
    L.alpha = f.alpha;
    L.ur = f.ur;
    L.re = f.re;
    Coefficients co;
    double dcl_dalpha = 0.0;
    if (params_.dynamic_stall.model == DynamicStall::kNone) {
      co = params_.airfoil->at(f.alpha_section, L.re);
    } else {
      // the previous step's history, the same for every iterate of this step
      const DynamicStallState& hist = state_.blades[b].stall[e];
      const StallInput in{f.alpha_section, L.ur, L.re, op_.dt, C};
      StallResponse r =
          dynamic_stall(params_.dynamic_stall, stall_table_, *params_.airfoil, hist, in);
      co.cl = r.cl;
      co.cd = r.cd;
      co.re_clamped = r.re_clamped;
      stall_next_[k] = r.next;
      if (dG_du) {
        constexpr double h = 1e-4;
        StallInput ip = in, im = in;
        ip.alpha += h;
        im.alpha -= h;
        dcl_dalpha =
            (dynamic_stall(params_.dynamic_stall, stall_table_, *params_.airfoil, hist, ip).cl -
             dynamic_stall(params_.dynamic_stall, stall_table_, *params_.airfoil, hist, im).cl) /
            (2.0 * h);
      }
    }
    if (co.re_clamped != 0 && !params_.fixed_reynolds) {
      if (!params_.clamp_reynolds) {
        throw InputError("blade " + std::to_string(b + 1) + " element " + std::to_string(e + 1) +
                         " at t = " + format_number(state_.t) + " s: Re = " + format_number(L.re) +
                         " outside the table's range " +
                         format_number(params_.airfoil->min_reynolds()) + " to " +
                         format_number(params_.airfoil->max_reynolds()) +
                         " (aero.clamp_reynolds is false)");
      }
      (co.re_clamped < 0 ? low_ : high_) += 1;
    }
    L.cl = co.cl;
    L.cd = co.cd;
    L.gamma = bound_circulation(L.cl, C, L.ur);
    out(static_cast<Eigen::Index>(k)) = L.gamma;
    if (!std::isfinite(L.gamma)) {
      throw NumericalError("free-vortex wake: non-finite circulation at blade " +
                           std::to_string(b + 1) + ", element " + std::to_string(e + 1) + ", t = " +
                           format_number(state_.t) + " s (alpha " + format_number(L.alpha) +
                           " rad, |UR| " + format_number(L.ur) + " m/s): the wake diverged");
    }
    if (dG_du) {
      (*dG_du)[k] = params_.dynamic_stall.model == DynamicStall::kNone
                        ? circulation_gradient(kin[k], f, L.cl, *params_.airfoil, C)
                        : circulation_gradient(kin[k], f, L.cl, dcl_dalpha, C);
    }
  }
  return out;
}

void VortexModel::evaluate_loads() {
  const auto nb = state_.blades.size();
  const auto nn = s_node_.size();
  const auto ne = static_cast<std::size_t>(params_.elements);
  const std::size_t nel = nb * ne;
  const bool has_wake = !state_.blades.front().rows.empty();
  const Targets tg = load_targets();
  const std::size_t n_targets = tg.p.size();

  // The older wake's velocity at the load points (far field), then the bound rings' influence.
  Eigen::Matrix3Xd u_far = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n_targets));
  state_.interactions += far_->add_velocities_accurate(tg.x.data(), tg.y.data(), tg.z.data(),
                                                       n_targets, u_far, params_.threads);
  std::vector<Eigen::Vector3d> u0(nel);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e)
      u0[b * ne + e] = element_value(u_far, tg, b, e);
  }
  const std::vector<Eigen::Matrix3Xd> A = bound_ring_influence(tg);

  // Kinematics (independent of Gamma), then the circulation solve.
  const std::vector<ElementKinematics> kin = all_element_kinematics();
  node_chord_.assign(nb, std::vector<Eigen::Vector3d>(nn, Eigen::Vector3d::Zero()));
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e) {
      node_chord_[b][e] += kin[b * ne + e].c_in;
      node_chord_[b][e + 1] += kin[b * ne + e].c_in;
    }
    for (Eigen::Vector3d& c : node_chord_[b])
      c.normalize();
  }
  Eigen::VectorXd gamma(static_cast<Eigen::Index>(nel));
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e)
      gamma(static_cast<Eigen::Index>(b * ne + e)) = state_.blades[b].gamma[e];
  }
  // The rotor's own speed scale at each element for the bounds, V_k = Omega r_k + U_inf(z_k),
  // U_inf(z_k) no less than the reference speed (a sheared profile is slower near the ground).
  Eigen::VectorXd v_ref(static_cast<Eigen::Index>(nel));
  for (std::size_t b = 0; b < nb; ++b) {
    const BladeWake& bl = state_.blades[b];
    for (std::size_t e = 0; e < ne; ++e) {
      const Eigen::Vector3d mid = 0.5 * (bl.node_in[e] + bl.node_in[e + 1]);
      v_ref(static_cast<Eigen::Index>(b * ne + e)) =
          op_.omega * state_.loads[b][e].r +
          std::max(std::abs(free_stream(mid).x()), op_.wind.reference_speed());
    }
  }
  // |UR_k| (3-D) of the flow induced by circulation g over V_k, and the worst element.
  auto speed_ratio = [&](const Eigen::VectorXd& g, std::size_t* worst) {
    double m = 0.0;
    for (std::size_t k = 0; k < nel; ++k) {
      const double q =
          (kin[k].u_kin_in + u0[k] + A[k] * g).norm() / v_ref(static_cast<Eigen::Index>(k));
      if (q > m) {
        m = q;
        if (worst) *worst = k;
      }
    }
    return m;
  };
  const Eigen::VectorXd gamma_prev = gamma;
  state_.last_iterations = 1;
  state_.last_converged = true;
  state_.last_residual = 0.0;
  state_.last_fallback = false;
  if (!has_wake || params_.near_wake == NearWake::kLagged) {
    // impulsive start (no bound ring yet), or the bound ring at the previous step's Gamma: one
    // explicit pass
    gamma = evaluate_circulation(gamma, u0, A, kin, nullptr);
  } else {
    const CirculationMap G = [&](const Eigen::VectorXd& g, std::vector<Eigen::RowVector3d>* d) {
      return evaluate_circulation(g, u0, A, kin, d);
    };
    const double jump_scale = params_.max_circulation_jump * params_.chord * cl_max_;
    const CirculationBounds physical = [&](const Eigen::VectorXd& g, const Eigen::VectorXd& Gg) {
      if (speed_ratio(g, nullptr) > params_.max_speed_ratio) return false;
      return ((Gg - gamma_prev).cwiseAbs().array() <= jump_scale * v_ref.array()).all();
    };
    const CirculationSolution sol =
        solve_circulation(gamma, A, G, params_.iterations, params_.iteration_tolerance, physical);
    if (sol.restarted) ++state_.circulation_restarts;
    if (sol.admissible && (sol.converged || sol.residual <= params_.max_unconverged_residual)) {
      gamma = sol.gamma;  // the loads hold the evaluation at the final iterate
      state_.last_iterations = sol.iterations;
      state_.last_converged = sol.converged;
      state_.last_residual = sol.residual;
      state_.circulation_residual_max = std::max(state_.circulation_residual_max, sol.residual);
      if (!sol.converged) ++state_.circulation_unconverged;
    } else {
      // A root (or iterate) outside the physical bounds: this step takes the lagged near wake,
      // the bound ring at the previous step's Gamma, one explicit pass (as NearWake::kLagged).
      gamma = evaluate_circulation(gamma_prev, u0, A, kin, nullptr);
      state_.last_iterations = sol.iterations;
      state_.last_converged = false;
      state_.last_residual = sol.residual;  // of the rejected solve
      state_.last_fallback = true;
      ++state_.circulation_fallbacks;
      std::size_t k = 0;
      const double q = speed_ratio(gamma_prev, &k);
      if (q > params_.max_speed_ratio) {
        throw NumericalError(
            "free-vortex wake: relative speed " +
            format_number(q * v_ref(static_cast<Eigen::Index>(k))) + " m/s at blade " +
            std::to_string(k / ne + 1) + ", element " + std::to_string(k % ne + 1) + ", t = " +
            format_number(state_.t) + " s exceeds " + format_number(params_.max_speed_ratio) +
            " (Omega r + U_inf) even with the lagged near wake: the wake diverged");
      }
    }
  }
  // The dynamic-stall histories advance with the flow the loads were evaluated with (the last
  // evaluation of G belongs to the returned circulation, fallback included).
  if (params_.dynamic_stall.model != DynamicStall::kNone) {
    for (std::size_t k = 0; k < nel; ++k)
      state_.blades[k / ne].stall[k % ne] = stall_next_[k];
  }
  // the relative speed of the flow the loads were evaluated with
  state_.last_speed_ratio = 0.0;
  for (std::size_t k = 0; k < nel; ++k) {
    const Eigen::Vector3d w = kin[k].u_kin_in + state_.loads[k / ne][k % ne].u_induced;
    state_.last_speed_ratio =
        std::max(state_.last_speed_ratio, w.norm() / v_ref(static_cast<Eigen::Index>(k)));
  }
  state_.speed_ratio_max = std::max(state_.speed_ratio_max, state_.last_speed_ratio);

  // Loads.
  const double u_ref = op_.wind.reference_speed();
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t e = 0; e < ne; ++e) {
      state_.blades[b].gamma[e] = gamma(static_cast<Eigen::Index>(b * ne + e));
      ElementLoad& L = state_.loads[b][e];
      const SectionLoads s = section_loads(L.cl, L.cd, L.alpha, L.ur, L.length, params_.chord,
                                           params_.air_density, u_ref);
      L.ct = s.ct;
      L.cn = s.cn;
      L.ft = s.ft;
      L.fn = s.fn;
      L.ft_plus = s.ft_plus;
      L.fn_plus = s.fn_plus;
    }
  }
  state_.re_clamped_low += low_;
  state_.re_clamped_high += high_;

  // Final bound ring and the velocities at the blade nodes that go with it (the new wake row's
  // first step).
  build_near();
  Eigen::Matrix3Xd un = u_far.leftCols(static_cast<Eigen::Index>(tg.nodes));
  state_.interactions +=
      near_.add_velocities(tg.x.data(), tg.y.data(), tg.z.data(), tg.nodes, un, params_.threads);
  state_.torque = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    BladeWake& bl = state_.blades[b];
    bl.node_u_in.resize(nn);
    for (std::size_t j = 0; j < nn; ++j)
      bl.node_u_in[j] = un.col(static_cast<Eigen::Index>(b * nn + j));
    for (const ElementLoad& L : state_.loads[b])
      state_.torque += L.r * L.ft;
  }
  state_.filaments = far_->size() + near_.size();
  kelvin_residual();
}

void VortexModel::kelvin_residual() {
  // Sum of the net spanwise strengths of the filaments actually used in this step (bound line,
  // shed rows), per element column, relative to the largest bound circulation.
  double worst = 0.0, scale = 0.0;
  for (std::size_t b = 0; b < state_.blades.size(); ++b) {
    const std::vector<double>& gamma = state_.blades[b].gamma;
    for (std::size_t e = 0; e < gamma.size(); ++e) {
      const double near = spanwise_near_.empty() ? 0.0 : spanwise_near_[b][e];
      const double far = spanwise_far_.empty() ? 0.0 : spanwise_far_[b][e];
      worst = std::max(worst, std::abs(near + far));
      scale = std::max(scale, std::abs(gamma[e]));
    }
  }
  state_.circulation_residual = scale > 0.0 ? worst / scale : worst;
}

void VortexModel::step() {
  state_.t = state_.steps * op_.dt;
  place_blades(state_.t);
  build_far();
  evaluate_loads();

  // Convect the wake: all rows but the frozen far wake with the induced velocity of every
  // filament.
  std::vector<double>& x = wake_x_;
  std::vector<double>& y = wake_y_;
  std::vector<double>& z = wake_z_;
  x.clear();
  y.clear();
  z.clear();
  for (const BladeWake& b : state_.blades) {
    for (std::size_t kr = b.frozen; kr < b.rows.size(); ++kr) {
      for (const auto& p : b.rows[kr].x_in) {
        x.push_back(p.x());
        y.push_back(p.y());
        z.push_back(p.z());
      }
    }
  }
  // u: the first x.size() columns of wake_u_, which grows by doubling (an Eigen resize would
  // reallocate at every step as the wake grows)
  Eigen::Matrix3Xd& u = wake_u_;
  const auto nw = static_cast<Eigen::Index>(x.size());
  if (u.cols() < nw) u.resize(3, std::max(nw, 2 * u.cols()));
  u.leftCols(nw).setZero();
  state_.interactions +=
      far_->add_velocities(x.data(), y.data(), z.data(), x.size(), u, params_.threads);
  if (near_far_) {
    near_far_->build(near_);
    state_.interactions +=
        near_far_->add_velocities(x.data(), y.data(), z.data(), x.size(), u, params_.threads);
  } else {
    state_.interactions +=
        near_.add_velocities(x.data(), y.data(), z.data(), x.size(), u, params_.threads);
  }
  const double dt = op_.dt;
  Eigen::Index k = 0;
  for (BladeWake& b : state_.blades) {
    for (std::size_t kr = 0; kr < b.frozen; ++kr) {
      for (Eigen::Vector3d& xf : b.rows[kr].x_in)
        xf += dt * free_stream(xf);
    }
    for (std::size_t kr = b.frozen; kr < b.rows.size(); ++kr) {
      WakeRow& r = b.rows[kr];
      for (std::size_t j = 0; j < r.x_in.size(); ++j, ++k) {
        const Eigen::Vector3d ui = u.col(k);
        const Eigen::Vector3d step =
            r.has_prev ? (1.5 * ui - 0.5 * r.u_prev_in[j]) : ui;  // AB2, Euler on the first step
        r.x_in[j] += dt * (free_stream(r.x_in[j]) + step);
        r.u_prev_in[j] = ui;
        if (!r.x_in[j].allFinite()) {
          throw NumericalError("free-vortex wake: non-finite wake node position at t = " +
                               format_number(state_.t) + " s: the wake diverged");
        }
      }
      r.has_prev = true;
    }
    // The blade's bound line becomes a new row; the bound ring becomes a wake ring.
    if (!b.rows.empty()) b.ring.push_back(b.gamma);
    WakeRow fresh;
    fresh.birth = state_.t;
    fresh.x_in = b.node_in;
    fresh.u_prev_in = b.node_u_in;
    // Released on the bound line or at the trailing edge, 3/4 chord behind it along the
    // section's chord (WakeOrigin), and convected one forward-Euler step with the velocity
    // induced at the blade node (eq. 3.11); kTrailingEdgeUnconvected: at the trailing edge, not
    // convected.
    const std::size_t bi = static_cast<std::size_t>(&b - state_.blades.data());
    const double te = params_.wake_origin == WakeOrigin::kBoundLine ? 0.0 : 0.75 * params_.chord;
    const double first_step =
        params_.wake_origin == WakeOrigin::kTrailingEdgeUnconvected ? 0.0 : dt;
    for (std::size_t j = 0; j < fresh.x_in.size(); ++j) {
      fresh.x_in[j] +=
          te * node_chord_[bi][j] + first_step * (free_stream(b.node_in[j]) + b.node_u_in[j]);
    }
    fresh.has_prev = true;
    b.rows.push_back(std::move(fresh));
  }
  manage_far_wake(state_, params_, max_radius_);
  ++state_.steps;
}

}  // namespace vawt::aero
