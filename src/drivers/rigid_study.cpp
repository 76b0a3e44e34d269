#include "drivers/rigid_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "aero/performance.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "drivers/progress.hpp"
#include "drivers/setup.hpp"
#include "drivers/wake_summary.hpp"
#include "post/revolutions.hpp"

namespace vawt::drivers {

using core::format_number;
using core::InputError;

RigidSettings rigid_settings(const io::Case& c) {
  io::validate_transient(c, false);
  RigidSettings s;
  s.params = aero_params(c, &s.airfoil_file);
  s.steps = io::step_count(c);
  s.steps_per_rev = io::rotor_speed(c) > 0.0 ? c.transient.steps_per_rev : 0;
  s.revs_auto = c.transient.revs_auto && s.steps_per_rev > 0;
  s.wake_length_diameters = c.transient.wake_length_diameters;
  s.stations = c.transient.stations;
  s.snapshots_deg = c.transient.snapshots_deg;
  s.losses = c.aero.losses;
  // the wake model's own invariants at every operating point, before anything is built
  for (double u : c.wind_speeds)
    aero::validate(s.params, io::operating_point(c, u));
  return s;
}

RigidRun run_rigid(const RigidSettings& s, const core::OperatingPoint& op, io::Staging* out,
                   const std::atomic<bool>* stop) {
  const double wind_speed = op.wind.reference_speed();
  const auto t0 = std::chrono::steady_clock::now();
  aero::VortexModel model(s.params, op);
  RigidRun run;
  run.op = op;
  run.wind_speed = wind_speed;
  const double R = s.params.path->max_radius();
  run.tsr = op.omega > 0.0 ? aero::tip_speed_ratio(R, op.omega, wind_speed) : 0.0;
  const long steps =
      s.revs_auto
          ? static_cast<long>(io::auto_revs(s.wake_length_diameters, run.tsr)) * s.steps_per_rev
          : s.steps;
  const double rho = s.params.air_density, area = model.swept_area();
  const double L = s.params.path->length();
  // stations: the element whose midpoint is nearest
  const std::vector<double>& sn = model.node_arc_lengths();
  std::vector<std::size_t> station_elem;
  for (double st : s.stations) {
    const double sv = st * L;
    std::size_t best = 0;
    double bd = 1e300;
    const auto ne = static_cast<std::size_t>(s.params.elements);
    for (std::size_t e = 0; e < ne; ++e) {
      // uniform: (e + 1/2) L / NE, as before the option (a station on an element boundary is a
      // tie, and the round-off of the other sum would pick the other element)
      const double mid = s.params.element_spacing == aero::ElementSpacing::kUniform
                             ? (static_cast<double>(e) + 0.5) * L / static_cast<double>(ne)
                             : 0.5 * (sn[e] + sn[e + 1]);
      if (std::abs(mid - sv) < bd) {
        bd = std::abs(mid - sv);
        best = e;
      }
    }
    station_elem.push_back(best);
  }
  std::vector<double> snaps = s.snapshots_deg;
  std::sort(snaps.begin(), snaps.end());
  std::size_t next_snap = 0;
  std::ostringstream label;
  label << "vawt-transient";
  if (run.tsr > 0.0) label << " (TSR " << run.tsr << ")";
  // the wake grows by a row per step: the work so far grows faster than the steps
  Progress progress(label.str(), steps, s.progress, wake_work_exponent(s.params));
  int iterations_max = 0;
  for (long n = 0; n < steps; ++n) {
    if (stop && stop->load()) {
      run.partial = true;
      break;
    }
    model.step();
    StepRecord r;
    r.time = model.time();
    r.azimuth_deg = core::rad_to_deg(model.azimuth());
    r.torque = model.torque();
    r.power = model.power();
    r.cp = aero::power_coefficient(r.power, rho, area, wind_speed);
    r.iterations = model.last_iterations();
    r.residual = model.last_residual();
    r.fallback = model.last_fallback();
    iterations_max = std::max(iterations_max, r.iterations);
    run.steps.push_back(r);
    run.max_kelvin_residual = std::max(run.max_kelvin_residual, model.circulation_residual());
    for (std::size_t b = 0; b < model.loads().size(); ++b) {
      for (std::size_t k = 0; k < station_elem.size(); ++k) {
        StationRecord sr;
        sr.time = r.time;
        sr.azimuth_deg = r.azimuth_deg;
        sr.blade = static_cast<int>(b) + 1;
        sr.s_over_l = s.stations[k];
        sr.blade_azimuth_deg = r.azimuth_deg + 360.0 * static_cast<double>(b) / s.params.blades;
        sr.load = model.loads()[b][station_elem[k]];
        run.stations.push_back(sr);
      }
    }
    while (out && next_snap < snaps.size() &&
           r.azimuth_deg + 0.5 * core::rad_to_deg(op.omega * op.dt) >= snaps[next_snap]) {
      std::ostringstream name;
      name << "wake_" << std::lround(snaps[next_snap]) << "deg";
      if (run.tsr > 0.0) name << "_tsr" << run.tsr;
      name << ".vtp";
      io::write_wake_vtp(out->file(name.str()), wake_lines(model));
      run.snapshots.push_back(name.str());
      ++next_snap;
    }
    progress.update(n + 1);
  }
  progress.finish();
  // the last revolution computed (all steps for a rotor at rest or a run stopped within its first)
  const auto done = static_cast<long>(run.steps.size());
  const long last_rev_begin =
      op.omega > 0.0 ? std::max(0L, done - static_cast<long>(s.steps_per_rev)) : 0;
  double sum_torque = 0.0;
  long n_avg = 0;
  for (long n = last_rev_begin; n < done; ++n) {
    sum_torque += run.steps[static_cast<std::size_t>(n)].torque;
    ++n_avg;
  }
  run.mean_torque = n_avg > 0 ? sum_torque / static_cast<double>(n_avg) : 0.0;
  run.mean_power = op.omega * run.mean_torque;
  run.cp = aero::power_coefficient(run.mean_power, rho, area, wind_speed);
  run.breakdown = cp_breakdown(s, op, run.cp);
  run.cq = aero::torque_coefficient(run.mean_torque, rho, area, R, wind_speed);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.interactions = model.interactions();
  run.re_clamped_low = model.re_clamped_low();
  run.re_clamped_high = model.re_clamped_high();
  run.final_wake_nodes = model.wake_nodes();
  run.far = model.wake_sum_stats();
  run.solve = solve_stats(model, iterations_max);
  return run;
}

SolveStats solve_stats(const aero::VortexModel& m, int iterations_max) {
  SolveStats s;
  s.fallbacks = m.circulation_fallbacks();
  s.restarts = m.circulation_restarts();
  s.unconverged = m.circulation_unconverged();
  s.residual_max = m.circulation_residual_max();
  s.speed_ratio_max = m.speed_ratio_max();
  s.iterations_max = iterations_max;
  return s;
}

nlohmann::json to_json(const SolveStats& s) {
  return {{"near_wake_fallbacks", s.fallbacks}, {"restarts", s.restarts},
          {"unconverged_steps", s.unconverged}, {"residual_max", s.residual_max},
          {"iterations_max", s.iterations_max}, {"speed_ratio_max", s.speed_ratio_max}};
}

nlohmann::json solve_totals(const std::vector<std::pair<double, SolveStats>>& runs) {
  long fallbacks = 0;
  double residual_max = 0.0;
  for (const auto& [tsr, st] : runs) {
    fallbacks += st.fallbacks;
    residual_max = std::max(residual_max, st.residual_max);
  }
  return {{"near_wake_fallbacks", fallbacks}, {"circulation_residual_max", residual_max}};
}

void warn_fallbacks(const std::vector<std::pair<double, SolveStats>>& runs, std::ostream& log) {
  long total = 0;
  std::ostringstream where;
  for (const auto& [tsr, st] : runs) {
    if (st.fallbacks == 0) continue;
    where << (total == 0 ? "" : ", ") << st.fallbacks << " at TSR " << format_number(tsr);
    total += st.fallbacks;
  }
  if (total == 0) return;
  log << "vawt-transient: warning: " << total
      << " step(s) rejected the iterated near-wake circulation (unconverged, or outside the "
         "physical bounds on |UR| and on the change of circulation) and took the lagged near "
         "wake instead ("
      << where.str() << "); see circulation_solve in summary.json\n";
}

namespace {

void plot_torque(const io::Case& c, const std::vector<RigidRun>& runs, const std::string& script) {
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1000,600 font ',11'\nset output 'torque.png'\n"
     << "set title 'Rotor torque: " << c.name << "'\nset xlabel 'rotor azimuth [deg]'\n"
     << "set ylabel 'torque [kN m]'\nset grid\nset key outside right\nplot ";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    gp << "'-' w l lw 2 title 'TSR " << runs[i].tsr << "'" << (i + 1 < runs.size() ? ", " : "\n");
  }
  for (const auto& r : runs) {
    for (const auto& st : r.steps)
      gp << st.azimuth_deg << ' ' << st.torque / 1e3 << '\n';
    gp << "e\n";
  }
}

void plot_elements(const io::Case& c, const RigidRun& run, const std::string& script) {
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1000,800 font ',11'\nset output 'elements.png'\n"
     << "set multiplot layout 2,1 title 'Blade 1 at s/l = "
     << (run.stations.empty() ? 0.5 : run.stations.front().s_over_l) << ": " << c.name << " (TSR "
     << run.tsr << ")'\nset grid\nset xlabel 'blade azimuth [deg]'\n";
  for (int k = 0; k < 2; ++k) {
    gp << "set ylabel '" << (k == 0 ? "F+T = CT (UR/Uinf)^2" : "F+N = CN (UR/Uinf)^2")
       << "'\nplot '-' w l lw 2 notitle\n";
    const double s0 = run.stations.empty() ? 0.5 : run.stations.front().s_over_l;
    for (const auto& st : run.stations) {
      if (st.blade != 1 || st.s_over_l != s0) continue;
      gp << st.blade_azimuth_deg << ' ' << (k == 0 ? st.load.ft_plus : st.load.fn_plus) << '\n';
    }
    gp << "e\n";
  }
  gp << "unset multiplot\n";
}

}  // namespace

CpBreakdown cp_breakdown(const RigidSettings& s, const core::OperatingPoint& op, double cp) {
  const double rho = s.params.air_density, area = s.params.path->swept_area();
  const double u = op.wind.reference_speed();
  CpBreakdown b;
  b.losses =
      aero::parasitic_losses(s.losses, s.params.blades, op, rho, s.params.kinematic_viscosity);
  b.cp_gross = cp;
  b.cp_struts = aero::power_coefficient(b.losses.strut_power_w, rho, area, u);
  b.cp_joints = aero::power_coefficient(b.losses.joint_power_w, rho, area, u);
  b.cp_column = aero::power_coefficient(b.losses.column_power_w, rho, area, u);
  b.cp_net = cp - b.cp_struts - b.cp_joints - b.cp_column;
  return b;
}

nlohmann::json losses_json(const CpBreakdown& b) {
  const aero::ParasiticLosses& l = b.losses;
  return {{"cp_gross", b.cp_gross},
          {"cp_struts", b.cp_struts},
          {"cp_joints", b.cp_joints},
          {"cp_column", b.cp_column},
          {"cp_net", b.cp_net},
          {"strut_power_w", l.strut_power_w},
          {"joint_power_w", l.joint_power_w},
          {"column_power_w", l.column_power_w},
          {"column_drag_n", l.column_drag_n},
          {"column_cd", l.column_cd},
          {"column_reynolds", l.column_re},
          {"note", l.column_shadow
                       ? "losses in the undisturbed free stream, averaged over a revolution; the "
                         "column's wake deficit on the downwind pass is in the wake model's loads "
                         "(shadow: powles), so in cp_gross (column power 0)"
                       : "losses in the undisturbed free stream, averaged over a revolution; the "
                         "column's wake deficit on the downwind pass is not modelled (column "
                         "power 0)"}};
}

void write_power_curve(const std::string& path, const std::vector<RigidRun>& runs,
                       bool with_losses) {
  // cp: the wake model's (gross); with losses their shares and the net (aero/parasitic.hpp)
  std::vector<std::string> header = {"tsr", "wind_speed_mps", "cp", "cq"};
  if (with_losses)
    header.insert(header.end(), {"cp_struts", "cp_joints", "cp_column", "cp_net", "column_drag_n"});
  io::CsvWriter csv(path, header);
  for (const auto& r : runs) {
    std::vector<double> v = {r.tsr, r.wind_speed, r.cp, r.cq};
    if (with_losses) {
      const CpBreakdown& b = r.breakdown;
      v.insert(v.end(), {b.cp_struts, b.cp_joints, b.cp_column, b.cp_net, b.losses.column_drag_n});
    }
    std::vector<std::string> cells;
    for (double x : v)
      cells.push_back(core::format_number(x));  // 10 digits, as CsvWriter::row
    csv.cells(cells);
  }
  csv.close();
}

void plot_power_curve(const io::Case& c, const std::vector<RigidRun>& runs,
                      const std::string& script) {
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 900,600 font ',11'\nset output 'power_curve.png'\n"
     << "set title 'Power curve: " << c.name << " at " << c.rotor_speed_rpm << " rpm'\n"
     << "set xlabel 'tip-speed ratio R Omega / U [-]'\nset ylabel 'CP (last revolution) [-]'\n"
     << "set grid\nplot '-' w lp pt 7 lw 2 title 'vawt free-vortex model'\n";
  for (const auto& r : runs)
    gp << r.tsr << ' ' << r.cp << '\n';
  gp << "e\n";
}

void write_rigid_study(const io::Case& c, const RigidSettings& s, const std::vector<RigidRun>& runs,
                       io::Staging& out, bool plot, std::ostream& log) {
  {
    io::CsvWriter csv(out.file("performance.csv"),
                      {"tsr", "time_s", "azimuth_deg", "torque_nm", "power_w", "cp",
                       "circulation_iterations", "circulation_residual", "near_wake_fallback"});
    for (const auto& r : runs) {
      for (const auto& st : r.steps)
        csv.row(r.tsr, st.time, st.azimuth_deg, st.torque, st.power, st.cp, st.iterations,
                st.residual, st.fallback ? 1 : 0);
    }
    csv.close();
  }
  {
    io::CsvWriter csv(out.file("elements.csv"),
                      {"tsr", "time_s", "azimuth_deg", "blade", "s_over_length",
                       "blade_azimuth_deg", "alpha_deg", "re", "cl", "cd", "ct", "cn", "ur_mps",
                       "ft_plus", "fn_plus", "ft_n", "fn_n", "gamma_m2_s"});
    for (const auto& r : runs) {
      for (const auto& st : r.stations) {
        const auto& L = st.load;
        csv.row(r.tsr, st.time, st.azimuth_deg, st.blade, st.s_over_l, st.blade_azimuth_deg,
                core::rad_to_deg(L.alpha), L.re, L.cl, L.cd, L.ct, L.cn, L.ur, L.ft_plus, L.fn_plus,
                L.ft, L.fn, L.gamma);
      }
    }
    csv.close();
  }
  {
    // CP, CQ and torque averaged over each revolution (thesis eq. 3.16)
    io::CsvWriter csv(out.file("revolutions.csv"),
                      {"tsr", "revolution", "torque_mean_nm", "power_mean_w", "cp", "cq"});
    const double rho = s.params.air_density, area = s.params.path->swept_area();
    const double R = s.params.path->max_radius();
    const auto spr = static_cast<std::size_t>(std::max(1, s.steps_per_rev));
    for (const auto& r : runs) {
      const double omega = r.op.omega;
      if (!(omega > 0.0)) continue;
      std::vector<double> torque;
      for (const auto& st : r.steps)
        torque.push_back(st.torque);
      for (std::size_t k = 0; k + spr <= r.steps.size(); k += spr) {
        const double tq = post::mean(torque.data() + k, spr);
        const double u = r.wind_speed;
        csv.row(r.tsr, k / spr + 1, tq, omega * tq,
                aero::power_coefficient(omega * tq, rho, area, u),
                aero::torque_coefficient(tq, rho, area, R, u));
      }
    }
    csv.close();
  }
  write_power_curve(out.file("power_curve.csv"), runs, s.losses.any());
  nlohmann::json points = nlohmann::json::array();
  double seconds = 0.0, interactions = 0.0;
  for (const auto& r : runs) {
    seconds += r.seconds;
    interactions += r.interactions;
    points.push_back(
        {{"tsr", r.tsr},
         {"wind_speed_mps", r.wind_speed},
         {"cp", r.cp},
         {"cq", r.cq},
         {"mean_torque_nm", r.mean_torque},
         {"mean_power_w", r.mean_power},
         {"run_time_s", r.seconds},
         {"interactions", r.interactions},
         {"re_clamped_below", r.re_clamped_low},
         {"re_clamped_above", r.re_clamped_high},
         {"kelvin_residual_max", r.max_kelvin_residual},
         {"circulation_solve", to_json(r.solve)},
         {"wake_nodes", r.final_wake_nodes},
         {"wake_sum", wake_sum_json(s.params, r.far, static_cast<long>(r.steps.size()),
                                    r.interactions, r.seconds)},
         {"revs",
          s.steps_per_rev > 0 ? static_cast<double>(r.steps.size()) / s.steps_per_rev : 0.0},
         {"snapshots", r.snapshots},
         {"partial", r.partial}});
    if (s.losses.any()) points.back()["losses"] = losses_json(r.breakdown);
  }
  bool partial = false;
  for (const auto& r : runs)
    partial = partial || r.partial;
  const RigidRun& last = runs.back();
  const auto& p = s.params;
  std::vector<std::pair<double, SolveStats>> stats;
  for (const auto& r : runs)
    stats.emplace_back(r.tsr, r.solve);
  nlohmann::json j = {
      {"case", c.name},
      {"config", c.config_path},
      {"mode", "rigid"},
      {"cp", last.cp},
      {"cq", last.cq},
      {"tsr", last.tsr},
      {"wind_speed_mps", last.wind_speed},
      {"rotor_speed_rpm", c.rotor_speed_rpm},
      {"partial", partial},
      {"run_time_s", seconds},
      {"interactions", interactions},
      {"interactions_per_s", seconds > 0.0 ? interactions / seconds : 0.0},
      {"model",
       {{"blades", p.blades},
        {"elements", p.elements},
        {"element_spacing",
         p.element_spacing == aero::ElementSpacing::kCosine ? "cosine" : "uniform"},
        {"chord_m", p.chord},
        {"airfoil", s.airfoil_file},
        {"reynolds", p.fixed_reynolds ? "fixed" : "variable"},
        {"fixed_reynolds", p.reynolds},
        {"near_wake", p.near_wake == aero::NearWake::kIterate ? "iterate" : "lagged"},
        {"velocity_point",
         p.velocity_point == aero::VelocityPoint::kMidpoint ? "midpoint" : "ends"},
        {"wake_origin", p.wake_origin == aero::WakeOrigin::kTrailingEdge ? "trailing_edge"
                        : p.wake_origin == aero::WakeOrigin::kBoundLine
                            ? "bound_line"
                            : "trailing_edge_unconvected"},
        {"dynamic_stall", aero::to_string(p.dynamic_stall.model)},
        {"core_radius_m", p.core_radius > 0.0 ? p.core_radius : 0.05 * p.chord},
        {"core_growth_delta", p.core_growth_delta},
        {"swept_area_m2", p.path->swept_area()},
        {"revs", c.transient.revs},
        {"revs_auto", c.transient.revs_auto},
        {"wake_length_diameters", c.transient.wake_length_diameters},
        {"steps_per_rev", c.transient.steps_per_rev}}},
      {"points", points}};
  j.update(solve_totals(stats));
  // the blade's attachment, written when a config sets it (the shipped cases' summaries unchanged)
  if (p.flow_curvature != aero::FlowCurvature::kNone) j["model"]["flow_curvature"] = "migliore";
  if (p.mount_x_over_c != 0.25) j["model"]["mount_x_over_c"] = p.mount_x_over_c;
  if (!p.pitch_s_over_length.empty()) {
    nlohmann::json deg = nlohmann::json::array();
    for (double v : p.pitch_along_span)
      deg.push_back(core::rad_to_deg(v));
    j["model"]["pitch_along_span"] = {{"s_over_length", p.pitch_s_over_length}, {"pitch_deg", deg}};
  }
  if (s.losses.any()) {
    // the last point's breakdown at the top level, next to its cp (gross)
    const nlohmann::json l = losses_json(last.breakdown);
    for (const char* k : {"cp_gross", "cp_struts", "cp_joints", "cp_column", "cp_net"})
      j[k] = l.at(k);
  }
  io::write_json(out.file("summary.json"), j);
  warn_fallbacks(stats, log);
  if (plot) {
    std::vector<std::string> scripts;
    scripts.push_back(out.file("torque.gp"));
    out.file("torque.png");
    plot_torque(c, runs, scripts.back());
    scripts.push_back(out.file("elements.gp"));
    out.file("elements.png");
    plot_elements(c, runs.front(), scripts.back());
    if (runs.size() > 1) {
      scripts.push_back(out.file("power_curve.gp"));
      out.file("power_curve.png");
      plot_power_curve(c, runs, scripts.back());
    }
    io::run_gnuplot_scripts(scripts, "vawt-transient", log);
  }
}

}  // namespace vawt::drivers
