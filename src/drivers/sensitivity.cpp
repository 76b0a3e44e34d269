#include "drivers/sensitivity.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <set>

#include "beam/model_derivative.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "drivers/setup.hpp"
#include "io/config_keys.hpp"
#include "io/output.hpp"
#include "modal/eigen_solver.hpp"
#include "modal/rotor_modes.hpp"
#include "modal/sensitivity.hpp"

namespace vawt::drivers {

namespace {
const char* const kRotorSpeedKey = "rotor.rotor_speed_rpm";
const char* const kSectionPrefix = "section.";
}  // namespace

void check_sensitivity_keys(const io::Case& c, const std::vector<std::string>& keys) {
  std::set<std::string> seen;
  for (const std::string& k : keys) {
    if (!seen.insert(k).second) throw core::InputError("--sensitivity", k, "each key once");
    try {
      io::config_number(c.config_path, k);
    } catch (const core::InputError& e) {
      throw core::InputError(std::string("--sensitivity: ") + e.what());
    }
  }
}

io::Case load_case_set(const std::string& config_path, const std::vector<io::KeyValue>& set) {
  if (set.empty()) return io::load_case(config_path);
  try {
    return io::load_case_with(config_path, set);
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    for (const io::KeyValue& kv : set) {  // say where a refused value came from
      if (msg.find(": " + kv.key + ":") != std::string::npos) {
        throw core::InputError(msg + " (set by --set " + kv.key + "=...)");
      }
    }
    throw;
  }
}

namespace {

/// The system the engine solves for a case: the blade's full system, or the whole rotor's.
beam::MixedSystem system_of(const io::Case& c, const beam::BeamModel& m) {
  return c.rotor.enabled ? beam::build_rotor_model(m, c.rotor).system : beam::full_system(m);
}

}  // namespace

SystemDerivative system_derivative(const io::Case& c, const io::Overrides& o, const ModalStudy& s,
                                   const std::string& key, const std::vector<io::KeyValue>& set,
                                   bool difference_of_matrices) {
  const bool rotor = s.rotor != nullptr;
  const std::string what = "--sensitivity " + key;
  auto values_with = [&](double value) {
    std::vector<io::KeyValue> values;
    for (const io::KeyValue& kv : set)
      if (kv.key != key) values.push_back(kv);
    values.push_back({key, value});
    return values;
  };
  auto rebuilt = [&](double value) {
    io::Case cp = io::load_case_with(c.config_path, values_with(value));
    io::validate_structure(cp);
    io::apply_overrides(cp, o);
    return system_of(cp, blade_model(cp));
  };
  // a section key on a blade: only the section constants are rebuilt (section::build_sections)
  auto sections_at = [&](double value) {
    io::Case cp = io::load_case_with(c.config_path, values_with(value));
    io::validate_structure(cp);
    return cp.sections;
  };
  SystemDerivative out;
  out.value = io::config_number(c.config_path, key, set);
  if (key == kRotorSpeedKey) {
    out.method = "analytic";
    return out;
  }
  const bool relative = out.value != 0.0;  // 0 may be the edge of the key's range: one-sided
  out.step = relative ? kRelativeStep * std::abs(out.value) : kAbsoluteStep;
  const double h = out.step;
  if (!difference_of_matrices && !rotor && key.rfind(kSectionPrefix, 0) == 0) {
    // exact matrices and prestress (beam/model_derivative.hpp) of the difference of the section
    // constants alone; a key that moves a station (stations[i].s_over_length, .z_m) moves the
    // sections along the blade: the rebuilt matrices below
    const section::SectionTable a = sections_at(relative ? out.value + h : h);
    const section::SectionTable b = sections_at(relative ? out.value - h : 2.0 * h);
    if (beam::same_stations(a, s.model.sections) && beam::same_stations(b, s.model.sections)) {
      section::SectionTable dt;
      if (relative) {
        out.method = "analytic_of_central_difference_of_sections";
        dt = beam::difference_of_sections({0.5 / h, -0.5 / h}, {&a, &b}, what);
      } else {
        out.method = "analytic_of_forward_difference_of_sections";
        dt = beam::difference_of_sections({-1.5 / h, 2.0 / h, -0.5 / h},
                                          {&s.model.sections, &a, &b}, what);
      }
      out.system = beam::derivative_system(s.model, beam::section_derivative(s.model, dt));
      return out;
    }
  }
  const beam::MixedSystem base = rotor ? s.rotor->system : beam::full_system(s.model);
  if (relative) {
    out.method = "central_difference_of_matrices";
    const beam::MixedSystem plus = rebuilt(out.value + h);
    const beam::MixedSystem minus = rebuilt(out.value - h);
    out.system = modal::difference_of_systems({0.5 / h, -0.5 / h}, {&plus, &minus}, base, what);
  } else {
    out.method = "forward_difference_of_matrices";
    const beam::MixedSystem at1 = rebuilt(h);
    const beam::MixedSystem at2 = rebuilt(2.0 * h);
    out.system = modal::difference_of_systems({-1.5 / h, 2.0 / h, -0.5 / h}, {&base, &at1, &at2},
                                              base, what);
  }
  return out;
}

SensitivityStudy run_sensitivities(const io::Case& c, const io::Overrides& o, const ModalStudy& s,
                                   const std::vector<std::string>& keys,
                                   const std::vector<io::KeyValue>& set,
                                   const std::vector<double>& rpm) {
  const auto t0 = std::chrono::steady_clock::now();
  const modal::ModalSettings& ms = c.modal.modal;
  const bool rotor = s.rotor != nullptr;
  const beam::MixedSystem base = rotor ? s.rotor->system : beam::full_system(s.model);

  // the derivatives of the speed-independent matrices, once per key
  std::vector<KeySensitivity> proto;
  std::vector<beam::MixedSystem> dsys;
  for (const std::string& key : keys) {
    SystemDerivative sd = system_derivative(c, o, s, key, set);
    KeySensitivity k;
    k.key = key;
    k.value = sd.value;
    k.step = sd.step;
    k.method = sd.method;
    dsys.push_back(std::move(sd.system));
    proto.push_back(std::move(k));
  }

  // the modes at each speed: the study's operating modes, or solved at the listed speeds
  std::vector<double> speeds_rpm = rpm.empty() ? std::vector<double>{c.rotor_speed_rpm} : rpm;
  std::unique_ptr<modal::SparseModalSolver> blade_solver;
  std::unique_ptr<modal::RotorModalSolver> rotor_solver;
  SensitivityStudy out;
  for (double r : speeds_rpm) {
    const double omega = core::rpm_to_rad_s(r);
    SpeedSensitivity sp;
    sp.rpm = r;
    modal::ModalResult solved;
    const modal::ModalResult* res = &s.operating;
    if (!rpm.empty()) {
      if (rotor) {
        if (!rotor_solver) rotor_solver = std::make_unique<modal::RotorModalSolver>(*s.rotor);
        solved = rotor_solver->solve(omega, ms);
      } else if (c.modal.dense) {
        solved = modal::solve_dense(s.model, omega, ms);
      } else {
        if (!blade_solver) blade_solver = std::make_unique<modal::SparseModalSolver>(s.model);
        solved = blade_solver->solve(omega, ms);
      }
      res = &solved;
    }
    for (std::size_t i = 0; i < res->modes.size(); ++i) {
      const modal::Mode& m = res->modes[i];
      sp.freq_hz.push_back(m.omega / core::two_pi);
      sp.label.push_back(rotor ? modal::label_rotor_mode(*s.rotor, m, omega).text
                               : modal::label_mode(s.model, m.shape).text());
    }
    const modal::Pencil q = modal::pencil(base, omega, ms);
    const modal::EigenSensitivity sens = rotor
                                             ? modal::EigenSensitivity(q, res->modes, base.expand_D)
                                             : modal::EigenSensitivity(q, res->modes);
    for (std::size_t j = 0; j < keys.size(); ++j) {
      KeySensitivity k = proto[j];
      modal::Pencil dq;
      if (k.method == "analytic") {
        dq = modal::pencil_rotor_speed_derivative(base, omega, ms);
        const double drad_drpm = core::two_pi / 60.0;
        dq.C *= drad_drpm;
        dq.Kd *= drad_drpm;
      } else {
        dq = modal::pencil(dsys[j], omega, ms);
      }
      for (const modal::ModeSensitivity& d : sens.derivative(dq)) {
        k.dfreq_hz.push_back(d.domega / core::two_pi);
        k.ddamping.push_back(d.ddamping);
        k.degenerate.push_back(d.degenerate);
      }
      sp.keys.push_back(std::move(k));
    }
    out.speeds.push_back(std::move(sp));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void write_sensitivities_csv(const SensitivityStudy& d, const std::string& path) {
  io::CsvWriter csv(path, {"rpm", "mode", "label", "freq_hz", "key", "value_key_unit",
                           "step_key_unit", "dfreq_hz_dvalue", "dlog_freq_dlog_value",
                           "ddamping_ratio_dvalue", "degenerate", "method"});
  for (const SpeedSensitivity& sp : d.speeds) {
    for (const KeySensitivity& k : sp.keys) {
      for (std::size_t i = 0; i < k.dfreq_hz.size(); ++i) {
        const double f = sp.freq_hz[i];
        const double dlog = f > 0.0 ? k.dfreq_hz[i] * k.value / f : 0.0;
        csv.row(sp.rpm, i + 1, sp.label[i], f, k.key, k.value, k.step, k.dfreq_hz[i], dlog,
                k.ddamping[i], k.degenerate[i] ? 1 : 0, k.method);
      }
    }
  }
  csv.close();
}

}  // namespace vawt::drivers
