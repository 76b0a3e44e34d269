#include "coupling/aeroelastic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace vawt::coupling {

using core::format_number;
using core::NumericalError;

AeroelasticSimulation::AeroelasticSimulation(const beam::BeamModel& model, aero::AeroParams aero,
                                             aero::OperatingPoint op,
                                             const CouplingSettings& settings)
    : model_(model), vortex_(std::move(aero), op), op_(op), settings_(settings) {
  if (settings.substeps < 1) {
    throw core::InputError("transient.substeps", std::to_string(settings.substeps),
                           "at least 1 structural step per aerodynamic step");
  }
  if (!(settings.damping_ratio >= 0.0)) {
    throw core::InputError("transient.damping_ratio", format_number(settings.damping_ratio),
                           "a non-negative damping ratio");
  }
  if (std::abs(vortex_.params().path->length() - model.length()) > 1e-9 * model.length()) {
    throw core::InputError("aero/structure", "", "the same blade path for both");
  }
  // Stiffness-proportional damping at the reference frequency.
  if (settings.damping_ratio > 0.0) {
    if (!(settings.damping_reference_frequency > 0.0)) {
      throw core::InputError("damping reference frequency",
                             format_number(settings.damping_reference_frequency),
                             "a positive frequency in rad/s for a damping ratio > 0");
    }
    beta_ = beam::stiffness_damping(settings.damping_ratio, settings.damping_reference_frequency);
  }
  beam::NewmarkSettings ns;
  ns.omega = op.omega;
  ns.dt = op.dt / settings.substeps;
  ns.beta = beta_;
  ns.coriolis = settings.coriolis;
  ns.terms = settings.terms;
  newmark_ = std::make_unique<beam::NewmarkIntegrator>(model, ns);
  steady_load_ = op.omega * op.omega * model.f_ss1 + model.f_g;

  // Spread weights: integral of each FEM hat function over each aerodynamic element.
  const auto& sa = vortex_.node_arc_lengths();
  const int n = model.elements();
  spread_.resize(sa.size() - 1);
  for (std::size_t e = 0; e + 1 < sa.size(); ++e) {
    for (int k = 0; k < n; ++k) {
      const double s0 = model.s_node[static_cast<std::size_t>(k)];
      const double s1 = model.s_node[static_cast<std::size_t>(k + 1)];
      const double lo = std::max(s0, sa[e]);
      const double hi = std::min(s1, sa[e + 1]);
      if (!(hi > lo)) continue;
      const double h = s1 - s0;
      // integral over [lo, hi] of N_k = (s1 - s)/h and N_{k+1} = (s - s0)/h
      const double wk = ((s1 - lo) * (s1 - lo) - (s1 - hi) * (s1 - hi)) / (2.0 * h);
      const double wk1 = ((hi - s0) * (hi - s0) - (lo - s0) * (lo - s0)) / (2.0 * h);
      spread_[e].push_back({k, wk});
      spread_[e].push_back({k + 1, wk1});
    }
  }
  const int nb = vortex_.params().blades;
  loads_.assign(static_cast<std::size_t>(nb), steady_load_);
  beam::NewmarkState start = newmark_->initial_state(steady_load_);
  if (settings.initial == InitialState::kStatic) {
    // Equilibrium K y = F_c: zero velocity and acceleration.
    const beam::StaticSolution st = beam::solve_static(model, op.omega, settings.terms);
    start.y = st.yD.segment(6, model.nD());
    start.f = st.yF;
    start.a.setZero();
  }
  states_.assign(static_cast<std::size_t>(nb), start);
  if (settings_.feedback) update_deflections();
}

SectionResult AeroelasticSimulation::section(int blade, double s) const {
  const auto& st = states_[static_cast<std::size_t>(blade)];
  const auto& sn = model_.s_node;
  s = std::clamp(s, 0.0, model_.length());
  auto it = std::upper_bound(sn.begin() + 1, sn.end() - 1, s);
  const int k = static_cast<int>(it - sn.begin()) - 1;
  const double w = (s - sn[static_cast<std::size_t>(k)]) /
                   (sn[static_cast<std::size_t>(k + 1)] - sn[static_cast<std::size_t>(k)]);
  const int n = model_.elements();
  auto d_at = [&](const Eigen::VectorXd& x, int node) {
    if (node == 0 || node == n) return Vec6(Vec6::Zero());
    return Vec6(x.segment<6>(6 * (node - 1)));
  };
  SectionResult r;
  r.y = (1.0 - w) * d_at(st.y, k) + w * d_at(st.y, k + 1);
  r.v = (1.0 - w) * d_at(st.v, k) + w * d_at(st.v, k + 1);
  r.f = (1.0 - w) * st.f.segment<6>(6 * k) + w * st.f.segment<6>(6 * (k + 1));
  return r;
}

Vec6 AeroelasticSimulation::node_forces(int blade, int node) const {
  return states_[static_cast<std::size_t>(blade)].f.segment<6>(6 * node);
}

void AeroelasticSimulation::update_deflections() {
  const auto& p = vortex_.params();
  const auto& sa = vortex_.node_arc_lengths();
  const double t = structure_time();
  std::vector<aero::BladeDeflection> defl(static_cast<std::size_t>(p.blades));
  for (int b = 0; b < p.blades; ++b) {
    const double theta = core::two_pi * b / p.blades + op_.omega * t;
    aero::BladeDeflection& d = defl[static_cast<std::size_t>(b)];
    auto kin = [&](double s) {
      const SectionResult sr = section(b, s);
      const double d0 = model_.section_at(s).d0;
      return ac_kinematics(p.path->at(s), theta, op_.omega, d0, sr.y, sr.v);
    };
    for (double s : sa) {
      const AcKinematics k = kin(s);
      d.node_dx.push_back(k.dx);
      d.node_dv.push_back(k.rate);
    }
    for (std::size_t e = 0; e + 1 < sa.size(); ++e) {
      const AcKinematics k = kin(0.5 * (sa[e] + sa[e + 1]));
      d.mid_dx.push_back(k.dx);
      d.mid_dv.push_back(k.rate);
      d.chord.push_back(k.chord.normalized());
    }
  }
  vortex_.set_deflections(std::move(defl));
}

void AeroelasticSimulation::update_loads() {
  const auto& p = vortex_.params();
  const auto& sa = vortex_.node_arc_lengths();
  const int n = model_.elements();
  for (int b = 0; b < p.blades; ++b) {
    Eigen::VectorXd& F = loads_[static_cast<std::size_t>(b)];
    F = steady_load_;
    if (!settings_.aero_loads) continue;
    const auto& loads = vortex_.loads()[static_cast<std::size_t>(b)];
    for (std::size_t e = 0; e < loads.size(); ++e) {
      const double arc = sa[e + 1] - sa[e];
      const double N = loads[e].fn / arc;  // per unit length of the elastic axis [N/m]
      const double T = loads[e].ft / arc;
      const double d0 = model_.section_at(0.5 * (sa[e] + sa[e + 1])).d0;
      for (const auto& [node, w] : spread_[e]) {
        if (node == 0 || node == n) continue;  // clamped hubs
        const Eigen::Index i = 6 * (node - 1);
        F(i + beam::kU) += w * N;
        F(i + beam::kV) += w * T;
        F(i + beam::kAlpha) += -w * d0 * N;
      }
    }
  }
}

void AeroelasticSimulation::check_state(int blade) const {
  const auto& st = states_[static_cast<std::size_t>(blade)];
  const double limit = settings_.runaway_fraction * model_.length();
  static const char* kNames[6] = {"u (plunge)", "chi1",         "v (chordwise)",
                                  "chi2",       "w (spanwise)", "alpha (pitch)"};
  for (Eigen::Index i = 0; i < st.y.size(); ++i) {
    const int c = static_cast<int>(i % 6);
    const bool translation = c == beam::kU || c == beam::kV || c == beam::kW;
    const double x = st.y(i);
    const bool bad = !std::isfinite(x) || (translation ? std::abs(x) > limit : std::abs(x) > 1.0);
    if (bad) {
      const auto node = static_cast<std::size_t>(i / 6 + 1);
      throw NumericalError(
          "aeroelastic run diverged: blade " + std::to_string(blade + 1) +
          ", station s = " + format_number(model_.s_node[node]) + " m, " + kNames[c] + " = " +
          format_number(x) + (translation ? " m" : " rad") + " at t = " + format_number(st.time) +
          " s (limit " + (translation ? format_number(limit) + " m" : std::string("1 rad")) + ")");
    }
  }
}

void AeroelasticSimulation::step() {
  vortex_.step();
  const auto t0 = std::chrono::steady_clock::now();
  update_loads();
  for (std::size_t b = 0; b < states_.size(); ++b) {
    for (int k = 0; k < settings_.substeps; ++k)
      newmark_->step(states_[b], loads_[b]);
    check_state(static_cast<int>(b));
  }
  if (settings_.feedback) update_deflections();
  structure_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace vawt::coupling
