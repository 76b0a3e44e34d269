#include "drivers/modal_study.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <ostream>

#include "core/error.hpp"
#include "core/frames.hpp"
#include "core/units.hpp"
#include "drivers/setup.hpp"
#include "io/vtk.hpp"
#include "modal/eigen_solver.hpp"

namespace vawt::drivers {

using clock_type = std::chrono::steady_clock;

namespace {
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
}  // namespace

namespace {
/// The sampled crossings of the sweep, refined with the sweep's own solver and settings.
void refine_study_crossings(const io::Case& c, const modal::CampbellSettings& cs, ModalStudy& s) {
  modal::ModalSettings ms = cs.modal;
  ms.modes = cs.modal.modes + cs.extra_modes;  // as many modes as the sweep solved
  modal::RefineSettings rs;
  rs.tolerance = core::rpm_to_rad_s(c.modal.refine_tol_rpm);
  s.crossings = modal::sampled_crossings(s.campbell, c.modal.harmonics);
  if (s.rotor) {
    const beam::RotorModel& r = *s.rotor;
    std::unique_ptr<modal::RotorModalSolver> solver;
    if (!cs.dense) solver = std::make_unique<modal::RotorModalSolver>(r);
    modal::refine_crossings(
        s.campbell,
        [&](double om) {
          return solver ? solver->solve(om, ms) : modal::solve_rotor_dense(r, om, ms);
        },
        [&](const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
          return modal::rotor_mac(r, a, b);
        },
        rs, s.crossings);
  } else {
    std::unique_ptr<modal::SparseModalSolver> solver;
    if (!cs.dense) solver = std::make_unique<modal::SparseModalSolver>(s.model);
    modal::refine_crossings(
        s.campbell,
        [&](double om) {
          return solver ? solver->solve(om, ms) : modal::solve_dense(s.model, om, ms);
        },
        [&](const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
          return modal::mac(s.model, a, b);
        },
        rs, s.crossings);
  }
  s.refined = true;
}
}  // namespace

ModalStudy run_modal_study(const io::Case& c, const std::atomic<bool>* stop) {
  ModalStudy s;
  auto t0 = clock_type::now();
  s.model = blade_model(c);
  if (c.rotor.enabled) {
    s.rotor = std::make_unique<beam::RotorModel>(beam::build_rotor_model(s.model, c.rotor));
  }
  s.seconds_model = seconds_since(t0);

  t0 = clock_type::now();
  s.rpm = c.modal.rpm_speeds();
  modal::CampbellSettings cs = c.modal.campbell();
  cs.stop = stop;
  cs.keep_modes = c.modal.refine;  // the bracket ends' shapes, to follow each mode inside
  s.campbell =
      s.rotor ? modal::rotor_campbell_sweep(*s.rotor, cs) : modal::campbell_sweep(s.model, cs);
  s.seconds_sweep = seconds_since(t0);
  if (s.campbell.stopped) {
    s.partial = true;
    s.rpm.resize(s.campbell.rotor_speed.size());
  }
  if (c.modal.refine && !s.partial) {
    t0 = clock_type::now();
    refine_study_crossings(c, cs, s);
    s.seconds_refine = seconds_since(t0);
  }
  s.campbell.modes = {};  // the shapes were only kept for the refinement

  t0 = clock_type::now();
  const double omega = io::rotor_speed(c);
  if (s.rotor) {
    if (c.modal.dense) {
      s.operating = modal::solve_rotor_dense(*s.rotor, omega, c.modal.modal);
    } else {
      modal::RotorModalSolver solver(*s.rotor);
      s.operating = solver.solve(omega, c.modal.modal);
    }
  } else if (c.modal.dense) {
    s.operating = modal::solve_dense(s.model, omega, c.modal.modal);
  } else {
    modal::SparseModalSolver solver(s.model);
    s.operating = solver.solve(omega, c.modal.modal);
  }
  s.seconds_operating = seconds_since(t0);
  std::vector<double> f;
  for (const auto& m : s.operating.modes) {
    if (s.rotor) {
      s.rotor_labels.push_back(modal::label_rotor_mode(*s.rotor, m, omega));
    } else {
      s.operating_labels.push_back(modal::label_mode(s.model, m.shape));
    }
    f.push_back(m.omega / core::two_pi);
  }
  s.resonance = modal::resonance_table(f, c.rotor_speed_rpm / 60.0, c.blades, c.modal.harmonics,
                                       c.modal.resonance_margin_percent);
  return s;
}

std::vector<double> signed_component(const Eigen::VectorXcd& shape, int component) {
  const Eigen::Index nodes = shape.size() / 6;
  std::complex<double> ref = 0.0;
  for (Eigen::Index i = 0; i < nodes; ++i) {
    if (std::abs(shape(6 * i + component)) > std::abs(ref)) ref = shape(6 * i + component);
  }
  const std::complex<double> rot = std::abs(ref) > 0.0 ? std::conj(ref) / std::abs(ref) : 1.0;
  std::vector<double> out(static_cast<std::size_t>(nodes));
  for (Eigen::Index i = 0; i < nodes; ++i) {
    out[static_cast<std::size_t>(i)] = (shape(6 * i + component) * rot).real();
  }
  return out;
}

namespace {

void write_campbell_csv(const ModalStudy& s, const std::string& path) {
  io::CsvWriter csv(path, {"rpm", "mode", "label", "freq_hz", "freq_rad_s", "damping_ratio",
                           "confidence", "status"});
  for (std::size_t k = 0; k < s.rpm.size(); ++k) {
    for (std::size_t j = 0; j < s.campbell.tracked.size(); ++j) {
      const auto& t = s.campbell.tracked[j];
      csv.row(s.rpm[k], j + 1, t.label[k], t.omega[k] / core::two_pi, t.omega[k], t.damping[k],
              t.confidence[k], modal::to_string(t.kind[k]));
    }
  }
  csv.close();
}

void write_modes_csv(const ModalStudy& s, const std::string& path) {
  if (s.rotor) {
    // the rotor: every part's nodes, components in the part's frame (column: rotor axes X, Y, Z;
    // blades: section frame), position along the part (column height, blade arc length)
    const beam::RotorModel& r = *s.rotor;
    io::CsvWriter csv(
        path, {"mode", "label", "part", "node", "position_m", "u_mag_m", "u_phase_deg", "v_mag_m",
               "v_phase_deg", "w_mag_m", "w_phase_deg", "alpha_mag_rad", "alpha_phase_deg"});
    for (std::size_t m = 0; m < s.operating.modes.size(); ++m) {
      const Eigen::VectorXcd& x = s.operating.modes[m].shape;
      auto rows = [&](const std::string& part, Eigen::Index off, int nodes,
                      const std::vector<double>& pos) {
        for (int i = 0; i < nodes; ++i) {
          auto mag = [&](int c) { return std::abs(x(off + 6 * i + c)); };
          auto ph = [&](int c) { return core::rad_to_deg(std::arg(x(off + 6 * i + c))); };
          csv.row(m + 1, s.label(m), part, i, pos[static_cast<std::size_t>(i)], mag(beam::kU),
                  ph(beam::kU), mag(beam::kV), ph(beam::kV), mag(beam::kW), ph(beam::kW),
                  mag(beam::kAlpha), ph(beam::kAlpha));
        }
      };
      rows("column", 0, r.column_nodes(), r.z_column);
      for (int k = 0; k < r.n_blades; ++k)
        rows("blade" + std::to_string(k + 1), r.blade_part_offset(k), r.blade.elements() + 1,
             r.blade.s_node);
      // struts: section frame (e1 up, e2 = -e_theta, e3 along the strut), position from the root
      for (const beam::RotorStrut& st : r.struts) {
        rows("strut" + std::to_string(st.level + 1) + "_blade" + std::to_string(st.blade + 1),
             st.part_offset, st.nodes(), st.s_node);
      }
    }
    csv.close();
    return;
  }
  io::CsvWriter csv(path,
                    {"mode", "label", "s_m", "s_over_length", "u_mag_m", "u_phase_deg", "v_mag_m",
                     "v_phase_deg", "w_mag_m", "w_phase_deg", "alpha_mag_rad", "alpha_phase_deg"});
  const int n = s.model.elements();
  for (std::size_t m = 0; m < s.operating.modes.size(); ++m) {
    const Eigen::VectorXcd& x = s.operating.modes[m].shape;
    for (int i = 0; i <= n; ++i) {
      auto mag = [&](int c) { return std::abs(x(6 * i + c)); };
      auto ph = [&](int c) { return core::rad_to_deg(std::arg(x(6 * i + c))); };
      csv.row(m + 1, s.operating_labels[m].text(), s.model.s_node[static_cast<std::size_t>(i)],
              s.model.s_node[static_cast<std::size_t>(i)] / s.model.length(), mag(beam::kU),
              ph(beam::kU), mag(beam::kV), ph(beam::kV), mag(beam::kW), ph(beam::kW),
              mag(beam::kAlpha), ph(beam::kAlpha));
    }
  }
  csv.close();
}

void write_resonance_csv(const ModalStudy& s, const std::string& path) {
  io::CsvWriter csv(path, {"mode", "label", "freq_hz", "nearest_harmonic_n", "harmonic_freq_hz",
                           "margin_percent", "nearest_blade_passing_n", "blade_passing_freq_hz",
                           "blade_passing_margin_percent", "flagged"});
  const double rotor_hz = core::rad_s_to_rpm(s.operating.rotor_speed) / 60.0;
  for (std::size_t i = 0; i < s.resonance.size(); ++i) {
    const auto& r = s.resonance[i];
    csv.row(r.mode, s.label(i), r.freq_hz, r.nearest_n, r.nearest_n * rotor_hz, r.margin_percent,
            r.nearest_bp_n, r.nearest_bp_n * rotor_hz, r.bp_margin_percent, r.flagged ? 1 : 0);
  }
  csv.close();
}

std::string digits15(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

/// The refined crossings: beside the sampled estimate (linear interpolation on the sweep) the
/// refined speed to 15 digits (the tolerance may be below the writer's 10).
void write_crossings_csv(const ModalStudy& s, const std::string& path) {
  io::CsvWriter csv(
      path, {"mode", "label", "harmonic_n", "sweep_rpm_lo", "sweep_rpm_hi", "sampled_rpm",
             "sampled_freq_hz", "refined_rpm", "refined_freq_hz", "refined_minus_sampled_rpm",
             "bracket_rpm", "solves", "min_mac", "converged"});
  for (const modal::Crossing& x : s.crossings) {
    const double rpm = core::rad_s_to_rpm(x.omega_refined);
    const double sampled = core::rad_s_to_rpm(x.omega_sampled);
    csv.cells({std::to_string(x.mode),
               s.campbell.tracked[static_cast<std::size_t>(x.mode - 1)].label[x.k_lo],
               std::to_string(x.harmonic), digits15(s.rpm[x.k_lo]), digits15(s.rpm[x.k_lo + 1]),
               digits15(sampled), digits15(x.freq_sampled_hz), digits15(rpm),
               digits15(x.freq_refined_hz), digits15(rpm - sampled),
               digits15(core::rad_s_to_rpm(x.bracket_hi - x.bracket_lo)), std::to_string(x.solves),
               digits15(x.min_mac), x.converged ? "1" : "0"});
  }
  csv.close();
}

/// Legacy VTK polydata: the rotor at azimuth 0 in the inertial frame, one polyline per part
/// (column, blade after blade, strut after strut), one vector field per mode (real part of the
/// translation, inertial frame).
void write_rotor_modes_vtk(const ModalStudy& s, const std::string& path) {
  const beam::RotorModel& r = *s.rotor;
  io::ModeShapes m;
  m.title = "vawt rotor mode shapes at the operating speed";
  const Eigen::Matrix3d R_in_rot = core::R_in_rot(0.0);  // rotor axes X, Y, Z = e_r, e_theta, j
  auto add_point = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d y = R_in_rot * x;
    m.points.push_back({y(0), y(1), y(2)});
  };
  auto add_line = [&](std::size_t points) {
    if (points > 0) m.line_points.push_back(points);
  };
  for (double z : r.z_column)
    add_point(Eigen::Vector3d(0.0, 0.0, z));
  add_line(r.z_column.size());  // none for a rigid column
  for (int k = 0; k < r.n_blades; ++k) {
    const double psi = core::two_pi * k / r.n_blades;
    for (const auto& p : r.blade.node_point)
      add_point(Eigen::Vector3d(p.r * std::cos(psi), p.r * std::sin(psi), p.z));
    add_line(r.blade.node_point.size());
  }
  // a strut runs along e_r (its e3) at its height, s from the root at root_radius
  for (const beam::RotorStrut& st : r.struts) {
    for (double sn : st.s_node)
      add_point((st.root_radius + sn) * st.R_rot_sec.col(2) + st.z * Eigen::Vector3d::UnitZ());
    add_line(st.s_node.size());
  }
  for (const auto& mode : s.operating.modes) {
    const Eigen::VectorXcd& x = mode.shape;
    std::vector<io::Point3> field;
    auto add = [&](const Eigen::Matrix3d& R, Eigen::Index o) {
      const Eigen::Vector3d d =
          R_in_rot * R *
          Eigen::Vector3d(x(o + beam::kU).real(), x(o + beam::kV).real(), x(o + beam::kW).real());
      field.push_back({d(0), d(1), d(2)});
    };
    for (int j = 0; j < r.column_nodes(); ++j)
      add(Eigen::Matrix3d::Identity(), 6 * j);
    for (int k = 0; k < r.n_blades; ++k) {
      for (int i = 0; i <= r.blade.elements(); ++i)
        add(beam::blade_frame(r, k, r.blade.node_point[static_cast<std::size_t>(i)].phi),
            r.blade_part_offset(k) + 6 * i);
    }
    for (const beam::RotorStrut& st : r.struts) {
      for (int i = 0; i < st.nodes(); ++i)
        add(st.R_rot_sec, st.part_offset + 6 * i);
    }
    m.modes.push_back(std::move(field));
  }
  io::write_mode_shapes_vtk(path, m);
}

void write_modes_vtk(const ModalStudy& s, const std::string& path) {
  if (s.rotor) {
    write_rotor_modes_vtk(s, path);
    return;
  }
  io::ModeShapes m;
  m.title = "vawt mode shapes at the operating speed";
  const int n = s.model.elements();
  const Eigen::Matrix3d R_in_rot = core::R_in_rot(0.0);
  for (int i = 0; i <= n; ++i) {
    const auto& p = s.model.node_point[static_cast<std::size_t>(i)];
    const Eigen::Vector3d x = R_in_rot * Eigen::Vector3d(p.r, 0.0, p.z);
    m.points.push_back({x(0), x(1), x(2)});
  }
  for (const auto& mode : s.operating.modes) {
    const Eigen::VectorXcd& x = mode.shape;
    std::vector<io::Point3> field;
    for (int i = 0; i <= n; ++i) {
      const auto& p = s.model.node_point[static_cast<std::size_t>(i)];
      const Eigen::Vector3d d_sec(x(6 * i + beam::kU).real(), x(6 * i + beam::kV).real(),
                                  x(6 * i + beam::kW).real());
      const Eigen::Vector3d d = R_in_rot * core::R_rot_sec(p.phi) * d_sec;
      field.push_back({d(0), d(1), d(2)});
    }
    m.modes.push_back(std::move(field));
  }
  io::write_mode_shapes_vtk(path, m);
}

void plot_campbell(const io::Case& c, const ModalStudy& s, const std::string& script,
                   const std::string& png) {
  std::ofstream gp(script);
  gp << "# Campbell diagram of " << c.name << " (gnuplot " << script << ")\n"
     << "set terminal pngcairo size 1000,700 font ',11'\nset output '" << png << "'\n"
     << "set title 'Campbell diagram: " << c.name << "'\n"
     << "set xlabel 'rotor speed [rpm]'\nset ylabel 'natural frequency [Hz]'\nset grid\n"
     << "set key outside right\n";
  double fmax = 0.0;
  for (const auto& t : s.campbell.tracked) {
    for (double w : t.omega)
      fmax = std::max(fmax, w / core::two_pi);
  }
  double rmin = std::min(s.rpm.front(), c.rotor_speed_rpm);
  double rmax = std::max(s.rpm.back(), c.rotor_speed_rpm);
  if (rmax - rmin < 1.0) {  // a single speed: give the axis some width
    rmin = std::max(0.0, rmin - 1.0);
    rmax += 1.0;
  }
  gp << "set xrange [" << rmin << ":" << rmax << "]\nset yrange [0:" << 1.05 * fmax << "]\n";
  gp << "set arrow from " << c.rotor_speed_rpm << ",0 to " << c.rotor_speed_rpm << ","
     << 1.05 * fmax << " nohead dt 2 lw 2 lc rgb 'black'\n";
  gp << "set label 'operating " << c.rotor_speed_rpm << " rpm' at " << c.rotor_speed_rpm << ","
     << 1.0 * fmax << " offset 0.5,0\n";
  gp << "plot ";
  for (int n = 1; n <= c.modal.harmonics; ++n) {
    gp << n << "*x/60 w l dt 3 lc rgb 'gray40' " << (n == 1 ? "title '1P..." : "notitle")
       << (n == 1 ? std::to_string(c.modal.harmonics) + "P'" : "") << ", ";
  }
  for (std::size_t j = 0; j < s.campbell.tracked.size(); ++j) {
    gp << "'-' w lp pt 7 ps 0.4 lw 2 title 'mode " << j + 1 << " ("
       << s.campbell.tracked[j].label.front() << ")'"
       << (j + 1 < s.campbell.tracked.size() ? ", " : "\n");
  }
  for (const auto& t : s.campbell.tracked) {
    for (std::size_t k = 0; k < s.rpm.size(); ++k) {
      gp << s.rpm[k] << ' ' << t.omega[k] / core::two_pi << '\n';
    }
    gp << "e\n";
  }
}

void plot_modes(const io::Case& c, const ModalStudy& s, const std::string& script,
                const std::string& png) {
  std::ofstream gp(script);
  const std::size_t shown = std::min<std::size_t>(2, s.operating.modes.size());
  gp << "# First mode shapes of " << c.name << " at " << c.rotor_speed_rpm << " rpm\n"
     << "set terminal pngcairo size 1100,800 font ',10'\nset output '" << png << "'\n"
     << "set multiplot layout 2,2 title 'Mode shapes at " << c.rotor_speed_rpm << " rpm: " << c.name
     << " (normalized to the largest translation)'\nset grid\n"
     << "set xlabel 's / l (from the top hub)'\n";
  const int comps[4] = {beam::kU, beam::kV, beam::kW, beam::kAlpha};
  const char* names[4] = {"plunge u [-]", "chordwise v [-]", "spanwise w [-]", "pitch alpha [rad]"};
  const double Om = s.operating.rotor_speed;
  for (int k = 0; k < 4; ++k) {
    gp << "set ylabel '" << names[k] << "'\nplot ";
    for (std::size_t m = 0; m < shown; ++m) {
      gp << "'-' w l lw 2 title 'mode " << m + 1 << ": w/W = " << s.operating.modes[m].omega / Om
         << "'" << (m + 1 < shown ? ", " : "\n");
    }
    for (std::size_t m = 0; m < shown; ++m) {
      const std::vector<double> y = signed_component(s.operating.modes[m].shape, comps[k]);
      for (std::size_t i = 0; i < y.size(); ++i) {
        gp << s.model.s_node[i] / s.model.length() << ' ' << y[i] << '\n';
      }
      gp << "e\n";
    }
  }
  gp << "unset multiplot\n";
}

}  // namespace

std::vector<std::string> modal_warnings(const ModalStudy& s) {
  std::vector<std::string> out;
  const modal::ModeKind kinds[2] = {modal::ModeKind::divergence, modal::ModeKind::flutter};
  for (const modal::ModeKind kind : kinds) {
    std::vector<double> rpm;
    for (std::size_t k = 0; k < s.rpm.size(); ++k) {
      for (const auto& t : s.campbell.tracked) {
        if (t.kind[k] == kind) {
          rpm.push_back(s.rpm[k]);
          break;
        }
      }
    }
    if (rpm.empty()) continue;
    std::string speeds = core::format_number(rpm.front());
    if (rpm.size() > 1) {
      speeds += (rpm.size() > 2 ? " ... " : ", ") + core::format_number(rpm.back());
    }
    out.push_back(std::string(modal::to_string(kind)) + " at " + std::to_string(rpm.size()) +
                  " of the sweep's speeds (" + speeds + " rpm): " +
                  (kind == modal::ModeKind::divergence
                       ? "a real eigenvalue pair (reported as 0 Hz), the centrifugal softening "
                         "exceeds the stiffness"
                       : "a complex eigenvalue with a growing part (two modes merged)") +
                  "; the rotor is unstable there and those rows are growth rates, not vibration "
                  "frequencies (campbell.csv status column)");
  }
  for (const modal::Crossing& x : s.crossings) {
    if (x.converged) continue;
    out.push_back("the crossing of mode " + std::to_string(x.mode) + " with " +
                  std::to_string(x.harmonic) + "P near " +
                  core::format_number(core::rad_s_to_rpm(x.omega_refined)) +
                  " rpm was not refined to the tolerance (" + std::to_string(x.solves) +
                  " solves, lowest MAC " + core::format_number(x.min_mac) +
                  "): its bracket so far is in crossings_refined.csv, converged 0");
  }
  const modal::ModeKind op = s.operating.status();
  if (op != modal::ModeKind::oscillatory) {
    out.push_back(std::string(modal::to_string(op)) + " at the operating speed (" +
                  core::format_number(core::rad_s_to_rpm(s.operating.rotor_speed)) +
                  " rpm): its modes are not vibration modes (summary.json modes[].status)");
  }
  return out;
}

void write_modal_study(const io::Case& c, const ModalStudy& s, io::Staging& out, bool plot,
                       std::ostream& log) {
  for (const std::string& w : modal_warnings(s))
    log << "vawt-modal: warning: " << w << "\n";
  write_campbell_csv(s, out.file("campbell.csv"));
  write_modes_csv(s, out.file("modes.csv"));
  write_resonance_csv(s, out.file("resonance.csv"));
  if (s.refined) write_crossings_csv(s, out.file("crossings_refined.csv"));
  write_modes_vtk(s, out.file("modes.vtk"));

  const double Om = s.operating.rotor_speed;
  nlohmann::json modes = nlohmann::json::array();
  double min_margin = 1e300;
  nlohmann::json flagged = nlohmann::json::array();
  for (std::size_t i = 0; i < s.operating.modes.size(); ++i) {
    const auto& m = s.operating.modes[i];
    const auto& r = s.resonance[i];
    min_margin = std::min({min_margin, r.margin_percent, r.bp_margin_percent});
    if (r.flagged) flagged.push_back(i + 1);
    if (s.rotor) {
      const auto& l = s.rotor_labels[i];
      modes.push_back(
          {{"mode", i + 1},
           {"label", l.text},
           {"freq_hz", m.omega / core::two_pi},
           {"status", modal::to_string(m.kind)},
           {"freq_rad_s", m.omega},
           {"freq_over_rotor_speed", m.omega / Om},
           {"damping_ratio", m.damping_ratio},
           {"energy_share_blades_tower_drive", {l.share_blades, l.share_tower, l.share_drive}},
           {"rotor_torsion_mac", l.torsion_mac},
           {"whirl", l.whirl > 0 ? "forward" : (l.whirl < 0 ? "backward" : "none")},
           {"fixed_frame_freq_hz", l.fixed_frame_hz},
           {"blade_pattern", l.blade_pattern},
           {"nearest_harmonic_n", r.nearest_n},
           {"margin_percent", r.margin_percent}});
      continue;
    }
    const auto& l = s.operating_labels[i];
    modes.push_back({{"mode", i + 1},
                     {"label", l.text()},
                     {"freq_hz", m.omega / core::two_pi},
                     {"status", modal::to_string(m.kind)},
                     {"freq_rad_s", m.omega},
                     {"freq_over_rotor_speed", m.omega / Om},
                     {"damping_ratio", m.damping_ratio},
                     {"energy_share_u_v_w_alpha", {l.share[0], l.share[1], l.share[2], l.share[3]}},
                     {"nearest_harmonic_n", r.nearest_n},
                     {"margin_percent", r.margin_percent}});
  }
  double min_conf = 1.0;
  for (const auto& t : s.campbell.tracked) {
    for (double cf : t.confidence)
      min_conf = std::min(min_conf, cf);
  }
  const auto& cs = c.modal;
  nlohmann::json j = {
      {"case", c.name},
      {"config", c.config_path},
      {"rotor_speed_rpm", c.rotor_speed_rpm},
      {"blades", c.blades},
      {"geometry",
       {{"description", c.path->describe()},
        {"blade_length_m", c.path->length()},
        {"height_m", c.path->height()},
        {"equator_radius_m", c.path->max_radius()},
        {"swept_area_m2", c.path->swept_area()}}},
      {"section", c.section_info},
      {"structure",
       {{"mesh_elements", s.model.elements()},
        {"blade_mass_kg", s.model.blade_mass},
        {"tension",
         s.model.tension_used == beam::TensionModel::kClosedForm ? "closed_form" : "static"},
        {"equator_tension_n", s.model.tau0_node1(s.model.elements() / 2) * Om * Om},
        {"mass_offset", c.beam.mass_offset},
        {"inertia44", c.beam.thesis_inertia44 ? "thesis" : "default"}}},
      {"settings",
       {{"coriolis", cs.modal.coriolis},
        {"stiffening", cs.modal.terms.stiffening},
        {"softening", cs.modal.terms.softening},
        {"rpm_min", cs.rpm_min},
        {"rpm_max", cs.rpm_max},
        {"rpm_step", cs.rpm_step},
        {"modes", cs.modal.modes},
        {"continuation", cs.continuation && !s.rotor},  // whole-rotor sweeps stay cold
        {"continued_solves", s.campbell.continued},
        {"solver", cs.dense ? "dense reference (Eigen::EigenSolver)"
                            : "Spectra shift-invert on the sparse descriptor system "
                              "(CHOLMOD LDL^T / UMFPACK)"},
        {"resonance_margin_percent", c.modal.resonance_margin_percent},
        {"harmonics", c.modal.harmonics}}},
      {"modes", modes},
      {"min_margin_percent", min_margin},
      {"flagged_modes", flagged},
      {"campbell_min_tracking_confidence", min_conf},
      {"partial", s.partial},
      {"run_time_s",
       {{"model", s.seconds_model},
        {"sweep", s.seconds_sweep},
        {"operating", s.seconds_operating}}}};
  if (s.refined) {
    int solves = 0, unconverged = 0;
    for (const modal::Crossing& x : s.crossings) {
      solves += x.solves;
      if (!x.converged) ++unconverged;
    }
    j["crossings_refined"] = {{"file", "crossings_refined.csv"},
                              {"tolerance_rpm", c.modal.refine_tol_rpm},
                              {"crossings", s.crossings.size()},
                              {"solves", solves},
                              {"unconverged", unconverged}};
    j["run_time_s"]["refine"] = s.seconds_refine;
  }
  if (s.rotor) {
    const beam::RotorModel& r = *s.rotor;
    const auto& o = r.options;
    const char* mode = o.drive_train.mode == beam::DriveTrainMode::kFree     ? "free"
                       : o.drive_train.mode == beam::DriveTrainMode::kBraked ? "braked"
                                                                             : "constant_speed";
    j["rotor_model"] = {
        {"blades", r.n_blades},
        {"gravity_mps2", c.beam.gravity},
        {"tower",
         {{"rigid", o.tower.rigid},
          {"elements", std::max(0, r.column_nodes() - 1)},
          {"bottom_m", r.z_column.empty() ? 0.0 : r.z_column.front()},
          {"top_m", r.z_column.empty() ? 0.0 : r.z_column.back()},
          {"mass_kg", r.column_mass},
          {"bottom_bearing", o.tower.bottom_clamped ? "clamped" : "pinned"}}},
        {"guys",
         {{"cables", o.guys.cables},
          {"lateral_stiffness_n_per_m", r.guy_lateral_stiffness},
          {"vertical_stiffness_n_per_m", r.guy_vertical_stiffness},
          {"vertical_load_n", r.guy_vertical_load}}},
        {"drive_train",
         {{"mode", mode},
          {"shaft_stiffness_nm_per_rad", o.drive_train.shaft_stiffness},
          {"generator_inertia_kg_m2", o.drive_train.generator_inertia},
          {"rotor_axial_inertia_kg_m2",
           beam::axial_inertia(r) -
               (r.system.rigid_body.size() > 0 ? o.drive_train.generator_inertia : 0.0)},
          // the free train's rigid rotation about the axis: not among the modes (a zero
          // eigenvalue, no vibration), taken out by the eigen engine (modal/rotor_modes.hpp)
          {"rigid_body", r.system.rigid_body.size() > 0 ? "rotation about the axis (free drive "
                                                          "train): removed from the modes"
                                                        : "none"}}},
        {"column_foot_axial_force_n",
         r.column_axial0.size() > 0 ? r.column_axial0(0) + r.column_axial1(0) * Om * Om : 0.0},
        {"unknowns", {{"F", r.system.nF()}, {"D", r.system.nD()}}}};
    if (!r.struts.empty()) {
      // per strut level (blade 1's strut; the others are its copies round the axis)
      nlohmann::json levels = nlohmann::json::array();
      for (const beam::RotorStrut& st : r.struts) {
        if (st.blade != 0) continue;
        levels.push_back({{"z_m", st.z},
                          {"blade_node", st.blade_node},
                          {"root_radius_m", st.root_radius},
                          {"tip_radius_m", st.tip_radius},
                          {"elements", st.nodes() - 1},
                          {"mass_kg", st.mass},
                          {"axial_force_root_n", st.axial0(0) + st.axial1(0) * Om * Om},
                          {"axial_force_tip_n",
                           st.axial0(st.nodes() - 1) + st.axial1(st.nodes() - 1) * Om * Om}});
      }
      j["rotor_model"]["struts"] = {
          {"count", r.struts.size()}, {"mass_kg", r.strut_mass()}, {"levels", levels}};
    }
  }
  io::write_json(out.file("summary.json"), j);

  if (plot) {
    const std::string campbell_gp = out.file("campbell.gp");
    out.file("campbell.png");
    plot_campbell(c, s, campbell_gp, "campbell.png");
    if (s.rotor) {  // the blade-curve plot does not apply to the rotor's part vectors
      io::run_gnuplot_scripts({campbell_gp}, "vawt-modal", log);
    } else {
      const std::string modes_gp = out.file("modes.gp");
      out.file("modes.png");
      plot_modes(c, s, modes_gp, "modes.png");
      io::run_gnuplot_scripts({campbell_gp, modes_gp}, "vawt-modal", log);
    }
  }
}

}  // namespace vawt::drivers
