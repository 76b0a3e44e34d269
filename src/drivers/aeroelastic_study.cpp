#include "drivers/aeroelastic_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "aero/performance.hpp"
#include "core/error.hpp"
#include "core/frames.hpp"
#include "core/units.hpp"
#include "drivers/fatigue_study.hpp"
#include "drivers/progress.hpp"
#include "drivers/setup.hpp"
#include "drivers/wake_summary.hpp"
#include "io/vtk.hpp"
#include "post/spectrum.hpp"

namespace vawt::drivers {

using core::format_number;
using core::InputError;

AeroelasticSettings aeroelastic_settings(const io::Case& c) {
  io::validate_transient(c, true);
  AeroelasticSettings s;
  s.run = rigid_settings(c);
  s.coupling = c.transient.coupling;
  s.damping_mode = c.transient.damping_mode;
  s.stress_azimuths_deg = c.transient.stress_azimuths_deg;
  s.transient_revs = c.transient.transient_revs;
  return s;
}

namespace {

/// Axial stress from the generalized forces at a section point (x along e2) [Pa].
double stress_at(const section::SectionProperties& p, const coupling::Vec6& f, double x) {
  return beam::axial_stress(p, f(beam::kTau), f(beam::kM1), f(beam::kM2), x, 0.0);
}

}  // namespace

AeroelasticRun run_aeroelastic(const beam::BeamModel& model, const AeroelasticSettings& s,
                               const core::OperatingPoint& op, io::Staging* out,
                               const std::atomic<bool>* stop) {
  const RigidSettings& rs = s.run;
  const double wind_speed = op.wind.reference_speed();
  const auto t0 = std::chrono::steady_clock::now();
  coupling::CouplingSettings cs = s.coupling;
  if (cs.damping_ratio > 0.0) {
    cs.damping_reference_frequency =
        damping_reference_frequency(model, op.omega, s.damping_mode, cs.coriolis, cs.terms);
  }
  coupling::AeroelasticSimulation sim(model, rs.params, op, cs);
  AeroelasticRun run;
  run.op = op;
  run.wind_speed = wind_speed;
  const double R = rs.params.path->max_radius();
  run.tsr = aero::tip_speed_ratio(R, op.omega, wind_speed);
  run.beta = sim.damping_beta();
  run.omega_ref = sim.reference_frequency();
  const long steps = rs.steps;
  const double L = model.length();
  const int n = model.elements();
  const section::SectionProperties root = model.section_at(L);
  std::vector<section::SectionProperties> st_props;
  for (double st : rs.stations)
    st_props.push_back(model.section_at(st * L));
  std::vector<double> snaps = rs.snapshots_deg, profiles = s.stress_azimuths_deg;
  std::sort(snaps.begin(), snaps.end());
  std::sort(profiles.begin(), profiles.end());
  std::size_t next_snap = 0, next_profile = 0;
  const double half_step_deg = 0.5 * core::rad_to_deg(op.omega * op.dt);
  const double rho = rs.params.air_density, area = rs.params.path->swept_area();
  std::ostringstream label;
  label << "vawt-transient aeroelastic (TSR " << run.tsr << ")";
  Progress progress(label.str(), steps, rs.progress, wake_work_exponent(rs.params));
  // Internal forces and stresses along every blade at the current state.
  auto take_profiles = [&](double azimuth_deg) {
    for (int b = 0; b < rs.params.blades; ++b) {
      StressProfile sp;
      sp.azimuth_deg = azimuth_deg;
      sp.blade = b + 1;
      for (int i = 0; i <= n; ++i) {
        const double sv = model.s_node[static_cast<std::size_t>(i)];
        const coupling::Vec6 f = sim.node_forces(b, i);
        const auto p = model.section_at(sv);
        sp.s.push_back(sv);
        sp.tau.push_back(f(beam::kTau));
        sp.m1.push_back(f(beam::kM1));
        sp.m2.push_back(f(beam::kM2));
        sp.stress_ea.push_back(stress_at(p, f, 0.0));
        sp.stress_te.push_back(stress_at(p, f, p.x_te));
      }
      run.profiles.push_back(std::move(sp));
    }
  };
  int iterations_max = 0;
  for (long k = 0; k < steps; ++k) {
    if (stop && stop->load()) {
      run.partial = true;
      break;
    }
    sim.step();
    AeroelasticRecord rec;
    rec.time = sim.time();
    rec.azimuth_deg = core::rad_to_deg(sim.azimuth());
    rec.torque = sim.aero().torque();
    rec.cp = aero::power_coefficient(op.omega * rec.torque, rho, area, wind_speed);
    rec.iterations = sim.aero().last_iterations();
    rec.residual = sim.aero().last_residual();
    rec.fallback = sim.aero().last_fallback();
    iterations_max = std::max(iterations_max, rec.iterations);
    for (int b = 0; b < rs.params.blades; ++b) {
      BladeRecord br;
      // state after the substeps belongs to t + dt; the loads to t: report both at t + dt's
      // structure, as the thesis does (loads held over the interval)
      br.equator = sim.section(b, 0.5 * L).y;
      const coupling::Vec6 f = sim.node_forces(b, n);
      br.root_m1 = f(beam::kM1);
      br.root_m2 = f(beam::kM2);
      br.root_tau = f(beam::kTau);
      br.root_strain_ea = beam::axial_strain(root, br.root_tau, br.root_m1, br.root_m2, 0.0, 0.0);
      br.root_strain_te =
          beam::axial_strain(root, br.root_tau, br.root_m1, br.root_m2, root.x_te, 0.0);
      br.root_stress_ea = beam::axial_stress(root, br.root_tau, br.root_m1, br.root_m2, 0.0, 0.0);
      br.root_stress_te =
          beam::axial_stress(root, br.root_tau, br.root_m1, br.root_m2, root.x_te, 0.0);
      for (std::size_t i = 0; i < rs.stations.size(); ++i) {
        const coupling::Vec6 fs = sim.section(b, rs.stations[i] * L).f;
        const auto& p = st_props[i];
        br.station_stress_ea.push_back(stress_at(p, fs, 0.0));
        br.station_stress_te.push_back(stress_at(p, fs, p.x_te));
      }
      rec.blades.push_back(std::move(br));
    }
    while (next_profile < profiles.size() &&
           rec.azimuth_deg + half_step_deg >= profiles[next_profile]) {
      take_profiles(profiles[next_profile]);
      ++next_profile;
    }
    while (out && next_snap < snaps.size() && rec.azimuth_deg + half_step_deg >= snaps[next_snap]) {
      std::ostringstream tag;
      tag << std::lround(snaps[next_snap]) << "deg_tsr" << run.tsr;
      const std::string wake = "wake_" + tag.str() + ".vtp";
      io::write_wake_vtp(out->file(wake), wake_lines(sim.aero()));
      // deformed blades: elastic axis with its displacement and stresses
      const std::string blades = "blades_" + tag.str() + ".vtp";
      io::BladeLines bl;
      bl.blades = rs.params.blades;
      bl.nodes_per_blade = n + 1;
      for (int b = 0; b < bl.blades; ++b) {
        const double theta = core::two_pi * b / bl.blades + op.omega * sim.structure_time();
        const Eigen::Matrix3d Rr = core::R_in_rot(theta);
        for (int i = 0; i <= n; ++i) {
          const auto& pp = model.node_point[static_cast<std::size_t>(i)];
          const coupling::SectionResult sr =
              sim.section(b, model.s_node[static_cast<std::size_t>(i)]);
          const Eigen::Vector3d d =
              Rr * core::R_rot_sec(pp.phi) * Eigen::Vector3d(sr.y(0), sr.y(2), sr.y(4));
          const Eigen::Vector3d x = Rr * Eigen::Vector3d(pp.r, 0.0, pp.z) + d;
          const auto p = model.section_at(model.s_node[static_cast<std::size_t>(i)]);
          bl.points.push_back({x.x(), x.y(), x.z()});
          bl.displacement.push_back({d.x(), d.y(), d.z()});
          bl.stress_ea.push_back(stress_at(p, sr.f, 0.0));
          bl.stress_te.push_back(stress_at(p, sr.f, p.x_te));
        }
      }
      io::write_blades_vtp(out->file(blades), bl);
      run.snapshots.push_back(wake);
      run.snapshots.push_back(blades);
      ++next_snap;
    }
    run.records.push_back(std::move(rec));
    progress.update(k + 1);
  }
  progress.finish();
  // none asked for (or none reached): the last state
  if (run.profiles.empty() && !run.records.empty()) take_profiles(run.records.back().azimuth_deg);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.interactions = sim.aero().interactions();
  run.far = sim.aero().wake_sum_stats();
  run.solve = solve_stats(sim.aero(), iterations_max);
  run.structure_seconds = sim.structure_seconds();

  // Per-revolution statistics (blade 1).
  const auto spr = static_cast<std::size_t>(rs.steps_per_rev);
  for (std::size_t k0 = 0; k0 + spr <= run.records.size(); k0 += spr) {
    std::vector<double> torque, u, v, tau, ste;
    for (std::size_t i = k0; i < k0 + spr; ++i) {
      const auto& rec = run.records[i];
      const auto& b = rec.blades.front();
      torque.push_back(rec.torque);
      u.push_back(b.equator(beam::kU));
      v.push_back(b.equator(beam::kV));
      tau.push_back(b.root_tau);
      ste.push_back(b.root_stress_te);
    }
    RevolutionStats r;
    r.revolution = static_cast<int>(k0 / spr) + 1;
    const post::WindowStats wu = post::window_stats(u.data(), spr);
    const post::WindowStats wv = post::window_stats(v.data(), spr);
    r.torque_mean = post::window_stats(torque.data(), spr).mean;
    r.eq_u_mean = wu.mean;
    r.eq_u_range = wu.range();
    r.eq_v_mean = wv.mean;
    r.eq_v_range = wv.range();
    r.root_tau_mean = post::window_stats(tau.data(), spr).mean;
    r.root_te_vibratory = post::window_stats(ste.data(), spr).amplitude();
    r.cp = aero::power_coefficient(op.omega * r.torque_mean, rho, area, wind_speed);
    run.revolutions.push_back(r);
  }
  if (!run.revolutions.empty()) {
    run.settled_after_revs = post::means_settled_after(run.revolutions);
    run.amplitudes_settled_after_revs = post::amplitudes_settled_after(run.revolutions);
    const int skip = std::min(s.transient_revs, static_cast<int>(run.revolutions.size()) - 1);
    int count = 0;
    for (const auto& r : run.revolutions) {
      if (r.revolution <= skip) continue;
      run.cp += r.cp;
      run.root_te_vibratory += r.root_te_vibratory;
      run.equator_u_mean += r.eq_u_mean;
      run.root_tau_mean += r.root_tau_mean;
      ++count;
    }
    if (count > 0) {
      run.cp /= count;
      run.root_te_vibratory /= count;
      run.equator_u_mean /= count;
      run.root_tau_mean /= count;
    }
    run.root_stress_ea_mean = root.youngs_modulus * run.root_tau_mean / root.EA;
  }
  return run;
}

namespace {

/// Fatigue rates of blade 1's trailing edge at the root and the stations, over the whole
/// revolutions after the start-up transient (the vibratory stress's window).
FatiguePoint fatigue_point(const AeroelasticRun& run, const AeroelasticSettings& s,
                           const post::FatigueSettings& f) {
  FatiguePoint p;
  p.wind_speed = run.wind_speed;
  const auto spr = static_cast<std::size_t>(s.run.steps_per_rev);
  const std::size_t revs = run.records.size() / spr;
  const std::size_t skip =
      revs > 0 ? std::min(static_cast<std::size_t>(std::max(0, s.transient_revs)), revs - 1) : 0;
  const std::size_t k0 = skip * spr, k1 = revs * spr;
  const double seconds = static_cast<double>(k1 - k0) * run.op.dt;
  const double nrev = static_cast<double>(revs - skip);
  std::vector<double> x;
  for (std::size_t k = k0; k < k1; ++k)
    x.push_back(run.records[k].blades.front().root_stress_te);
  p.stations.push_back(station_fatigue("root_te", 1.0, x, seconds, nrev, f));
  for (std::size_t i = 0; i < s.run.stations.size(); ++i) {
    x.clear();
    for (std::size_t k = k0; k < k1; ++k)
      x.push_back(run.records[k].blades.front().station_stress_te[i]);
    std::ostringstream name;
    name << 's' << s.run.stations[i] << "_te";
    p.stations.push_back(station_fatigue(name.str(), s.run.stations[i], x, seconds, nrev, f));
  }
  return p;
}

void plot_history(const io::Case& c, const AeroelasticRun& run, const std::string& script) {
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1000,900 font ',10'\nset output 'displacement.png'\n"
     << "set multiplot layout 2,1 title 'Equator of blade 1: " << c.name << " (TSR " << run.tsr
     << ")'\nset grid\nset xlabel 'rotor azimuth [deg]'\nset ylabel 'displacement [mm]'\n"
     << "plot '-' w l lw 2 title 'plunge u', '-' w l lw 2 title 'chordwise v', '-' w l lw 2 title "
        "'spanwise w'\n";
  for (int comp : {beam::kU, beam::kV, beam::kW}) {
    for (const auto& r : run.records)
      gp << r.azimuth_deg << ' ' << 1e3 * r.blades[0].equator(comp) << '\n';
    gp << "e\n";
  }
  gp << "set ylabel 'rotation [deg]'\nplot '-' w l lw 2 title 'pitch alpha', '-' w l lw 2 title "
        "'chi1', '-' w l lw 2 title 'chi2'\n";
  for (int comp : {beam::kAlpha, beam::kChi1, beam::kChi2}) {
    for (const auto& r : run.records) {
      gp << r.azimuth_deg << ' ' << core::rad_to_deg(r.blades[0].equator(comp)) << '\n';
    }
    gp << "e\n";
  }
  gp << "unset multiplot\n";
  std::ofstream gs(script.substr(0, script.size() - 3) + "_stress.gp");
  gs << "set terminal pngcairo size 1000,600 font ',11'\nset output 'root_stress.png'\n"
     << "set title 'Axial stress at the root of blade 1: " << c.name << "'\nset grid\n"
     << "set xlabel 'rotor azimuth [deg]'\nset ylabel 'stress [MPa]'\n"
     << "plot '-' w l lw 2 title 'elastic axis', '-' w l lw 2 title 'trailing edge'\n";
  for (int k = 0; k < 2; ++k) {
    for (const auto& r : run.records) {
      gs << r.azimuth_deg << ' '
         << 1e-6 * (k == 0 ? r.blades[0].root_stress_ea : r.blades[0].root_stress_te) << '\n';
    }
    gs << "e\n";
  }
}

}  // namespace

void write_aeroelastic_study(const io::Case& c, const beam::BeamModel& model,
                             const AeroelasticSettings& s, const std::vector<AeroelasticRun>& runs,
                             io::Staging& out, bool plot, std::ostream& log) {
  const RigidSettings& rs = s.run;
  const int nb = rs.params.blades;
  {
    std::vector<std::string> h = {"tsr", "time_s", "azimuth_deg", "torque_nm", "cp"};
    for (int b = 1; b <= nb; ++b) {
      const std::string p = "b" + std::to_string(b) + "_";
      for (const char* q :
           {"eq_u_m", "eq_chi1_rad", "eq_v_m", "eq_chi2_rad", "eq_w_m", "eq_alpha_rad",
            "root_m1_nm", "root_m2_nm", "root_tau_n", "root_strain_ea_ustrain",
            "root_strain_te_ustrain", "root_stress_ea_pa", "root_stress_te_pa"}) {
        h.push_back(p + q);
      }
      for (double st : rs.stations) {
        std::ostringstream tag;
        tag << p << "s" << st << "_";
        h.push_back(tag.str() + "stress_ea_pa");
        h.push_back(tag.str() + "stress_te_pa");
      }
    }
    for (const char* q : {"circulation_iterations", "circulation_residual", "near_wake_fallback"})
      h.push_back(q);
    io::CsvWriter csv(out.file("history.csv"), h);
    for (const auto& run : runs) {
      for (const auto& r : run.records) {
        std::vector<std::string> cells;
        auto num = [&](double v) {
          std::ostringstream os;
          os.precision(10);
          os << v;
          cells.push_back(os.str());
        };
        num(run.tsr);
        num(r.time);
        num(r.azimuth_deg);
        num(r.torque);
        num(r.cp);
        for (const auto& b : r.blades) {
          for (int k = 0; k < 6; ++k)
            num(b.equator(k));
          num(b.root_m1);
          num(b.root_m2);
          num(b.root_tau);
          num(1e6 * b.root_strain_ea);
          num(1e6 * b.root_strain_te);
          num(b.root_stress_ea);
          num(b.root_stress_te);
          for (std::size_t i = 0; i < b.station_stress_ea.size(); ++i) {
            num(b.station_stress_ea[i]);
            num(b.station_stress_te[i]);
          }
        }
        num(r.iterations);
        num(r.residual);
        num(r.fallback ? 1 : 0);
        csv.cells(cells);
      }
    }
    csv.close();
  }
  {
    io::CsvWriter csv(
        out.file("revolutions.csv"),
        {"tsr", "revolution", "cp", "torque_mean_nm", "eq_u_mean_m", "eq_u_range_m", "eq_v_mean_m",
         "eq_v_range_m", "root_tau_mean_n", "root_te_vibratory_stress_pa"});
    for (const auto& run : runs) {
      for (const auto& r : run.revolutions) {
        csv.row(run.tsr, r.revolution, r.cp, r.torque_mean, r.eq_u_mean, r.eq_u_range, r.eq_v_mean,
                r.eq_v_range, r.root_tau_mean, r.root_te_vibratory);
      }
    }
    csv.close();
  }
  {
    io::CsvWriter csv(out.file("stress_along_blade.csv"),
                      {"tsr", "azimuth_deg", "blade", "s_m", "s_over_length", "tau_n", "m1_nm",
                       "m2_nm", "stress_ea_pa", "stress_te_pa"});
    for (const auto& run : runs) {
      for (const auto& p : run.profiles) {
        for (std::size_t i = 0; i < p.s.size(); ++i) {
          csv.row(run.tsr, p.azimuth_deg, p.blade, p.s[i], p.s[i] / model.length(), p.tau[i],
                  p.m1[i], p.m2[i], p.stress_ea[i], p.stress_te[i]);
        }
      }
    }
    csv.close();
  }
  // Spectra of blade 1 after the transient (an integer number of revolutions).
  const AeroelasticRun& main = runs.front();
  {
    const auto spr = static_cast<std::size_t>(rs.steps_per_rev);
    const std::size_t full = main.records.size() / spr * spr;
    // as for the statistics: at least the last revolution is kept
    const std::size_t skip =
        std::min(static_cast<std::size_t>(s.transient_revs) * spr, full > spr ? full - spr : 0);
    std::vector<std::vector<double>> ch(6);
    for (std::size_t i = std::min(skip, full); i < full; ++i) {
      const auto& b = main.records[i].blades.front();
      ch[0].push_back(b.equator(beam::kU));
      ch[1].push_back(b.equator(beam::kV));
      ch[2].push_back(b.equator(beam::kW));
      ch[3].push_back(b.equator(beam::kAlpha));
      ch[4].push_back(b.root_stress_te);
      ch[5].push_back(b.root_tau);
    }
    const double omega = main.op.omega;
    const double dt = main.op.dt;
    std::vector<std::vector<std::pair<double, double>>> sp;
    for (const auto& x : ch)
      sp.push_back(post::amplitude_spectrum(x, dt));
    io::CsvWriter csv(
        out.file("spectra.csv"),
        {"freq_hz", "freq_rad_s", "harmonic_per_rev", "eq_u_amp_m", "eq_v_amp_m", "eq_w_amp_m",
         "eq_alpha_amp_rad", "root_stress_te_amp_pa", "root_tau_amp_n"});
    const double f_rot = omega / core::two_pi;
    for (std::size_t k = 0; !sp.empty() && k < sp[0].size(); ++k) {
      const double f = sp[0][k].first;
      csv.row(f, core::two_pi * f, f / f_rot, sp[0][k].second, sp[1][k].second, sp[2][k].second,
              sp[3][k].second, sp[4][k].second, sp[5][k].second);
    }
    csv.close();
  }
  if (runs.size() > 1) {
    io::CsvWriter csv(out.file("vibratory_stress.csv"),
                      {"wind_speed_mps", "wind_speed_mph", "tsr", "cp",
                       "root_te_vibratory_stress_pa", "root_te_vibratory_stress_psi"});
    for (const auto& r : runs) {
      csv.row(r.wind_speed, r.wind_speed * 3600.0 / 1609.344, r.tsr, r.cp, r.root_te_vibratory,
              core::pa_to_psi(r.root_te_vibratory));
    }
    csv.close();
  }
  nlohmann::json points = nlohmann::json::array();
  double seconds = 0.0;
  bool partial = false;
  std::vector<FatiguePoint> fatigue;
  std::vector<std::pair<double, SolveStats>> stats;
  for (const auto& r : runs) {
    stats.emplace_back(r.tsr, r.solve);
    if (c.fatigue.enabled) fatigue.push_back(fatigue_point(r, s, c.fatigue));
    seconds += r.seconds;
    partial = partial || r.partial;
    nlohmann::json revs = nlohmann::json::array();
    for (const auto& q : r.revolutions)
      revs.push_back(q.root_te_vibratory / 1e6);
    points.push_back(
        {{"tsr", r.tsr},
         {"wind_speed_mps", r.wind_speed},
         {"cp", r.cp},
         {"root_te_vibratory_stress_mpa", r.root_te_vibratory / 1e6},
         {"root_te_vibratory_stress_psi", core::pa_to_psi(r.root_te_vibratory)},
         {"vibratory_stress_per_revolution_mpa", revs},
         {"equator_u_mean_m", r.equator_u_mean},
         {"root_axial_force_mean_n", r.root_tau_mean},
         {"root_axial_stress_mean_mpa", r.root_stress_ea_mean / 1e6},
         {"settled_after_revs", r.settled_after_revs},
         {"amplitudes_settled_after_revs", r.amplitudes_settled_after_revs},
         {"steps_done", r.records.size()},
         {"partial", r.partial},
         {"run_time_s", r.seconds},
         {"structure_time_s", r.structure_seconds},
         {"interactions", r.interactions},
         {"wake_sum", wake_sum_json(rs.params, r.far, static_cast<long>(r.records.size()),
                                    r.interactions, r.seconds)},
         {"circulation_solve", to_json(r.solve)},
         {"snapshots", r.snapshots}});
    if (rs.losses.any()) {
      // the parasitic losses (aero/parasitic.hpp) against this point's CP, as the rigid run
      points.back()["losses"] = losses_json(cp_breakdown(rs, r.op, r.cp));
    }
    if (c.fatigue.enabled) {
      nlohmann::json st = nlohmann::json::array();
      for (const auto& q : fatigue.back().stations)
        st.push_back(to_json(q));
      points.back()["fatigue"] = st;
    }
  }
  nlohmann::json j = {{"case", c.name},
                      {"config", c.config_path},
                      {"mode", "aeroelastic"},
                      {"partial", partial},
                      {"tsr", main.tsr},
                      {"wind_speed_mps", main.wind_speed},
                      {"cp", main.cp},
                      {"root_te_vibratory_stress_mpa", main.root_te_vibratory / 1e6},
                      {"equator_u_mean_m", main.equator_u_mean},
                      {"root_axial_force_mean_n", main.root_tau_mean},
                      {"root_axial_stress_mean_mpa", main.root_stress_ea_mean / 1e6},
                      {"settled_after_revs", main.settled_after_revs},
                      {"amplitudes_settled_after_revs", main.amplitudes_settled_after_revs},
                      {"root", "bottom hub attachment (s = blade length)"},
                      {"transient_revs_excluded", s.transient_revs},
                      {"structure",
                       {{"mesh_elements", model.elements()},
                        {"substeps", s.coupling.substeps},
                        {"damping_ratio", s.coupling.damping_ratio},
                        {"damping_mode", s.damping_mode},
                        {"initial_state",
                         s.coupling.initial == coupling::InitialState::kStatic ? "static" : "zero"},
                        {"damping_beta_s", main.beta},
                        {"reference_frequency_rad_s", main.omega_ref}}},
                      {"run_time_s", seconds},
                      {"points", points}};
  j.update(solve_totals(stats));
  std::vector<std::string> scripts;
  if (c.fatigue.enabled) write_fatigue(c.fatigue, fatigue, out, j, plot, scripts, c.name);
  io::write_json(out.file("summary.json"), j);
  warn_fallbacks(stats, log);
  if (plot) {
    const std::string history_script = out.file("displacement.gp");
    scripts.push_back(history_script);
    out.file("displacement.png");
    scripts.push_back(out.file("displacement_stress.gp"));
    out.file("root_stress.png");
    plot_history(c, main, history_script);
    {
      scripts.push_back(out.file("spectra.gp"));
      out.file("spectra.png");
      std::ofstream gp(scripts.back());
      gp << "set terminal pngcairo size 1000,600 font ',11'\nset output 'spectra.png'\n"
         << "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
         << "set title 'Equator deflection spectra after the start-up transient: " << c.name
         << "'\nset xlabel 'frequency [per revolution]'\nset ylabel 'amplitude [mm]'\n"
         << "set logscale y\nset xrange [0:8]\nset xtics 1\n"
         << "plot 'spectra.csv' every ::1 u 3:($4*1000) w lp pt 7 ps 0.6 lw 1.5 "
            "title 'u (plunge)', '' every ::1 u 3:($5*1000) w lp pt 5 ps 0.6 lw 1.5 "
            "title 'v (chordwise)'\n";
    }
    if (runs.size() > 1) {
      scripts.push_back(out.file("vibratory_stress.gp"));
      out.file("vibratory_stress.png");
      std::ofstream gp(scripts.back());
      gp << "set terminal pngcairo size 900,600 font ',11'\nset output 'vibratory_stress.png'\n"
         << "set title 'Trailing-edge vibratory stress at the root: " << c.name << " at "
         << c.rotor_speed_rpm << " rpm (cf. thesis Fig. 4.11)'\nset grid\n"
         << "set xlabel 'wind speed [mph]'\nset ylabel 'vibratory stress [psi]'\n"
         << "plot '-' w lp pt 7 lw 2 title 'vawt aeroelastic'\n";
      for (const auto& r : runs) {
        gp << r.wind_speed * 3600.0 / 1609.344 << ' ' << core::pa_to_psi(r.root_te_vibratory)
           << '\n';
      }
      gp << "e\n";
    }
    io::run_gnuplot_scripts(scripts, "vawt-transient", log);
  }
}

}  // namespace vawt::drivers
