#include "drivers/setup.hpp"

#include <memory>

#include "aero/airfoil.hpp"
#include "core/error.hpp"
#include "modal/eigen_solver.hpp"

namespace vawt::drivers {

beam::BeamModel blade_model(const io::Case& c) {
  return beam::build_beam_model(c.path, c.sections, c.beam);
}

aero::AeroParams aero_params(const io::Case& c, std::string* airfoil_file) {
  aero::AeroParams p = c.aero.params;
  const std::string file = io::resolve_airfoil(c);
  if (airfoil_file) *airfoil_file = file;
  try {
    auto table = std::make_shared<aero::AirfoilTable>(aero::load_airfoil(file));
    if (c.aero.airfoil_reynolds > 0.0) table->override_reynolds(c.aero.airfoil_reynolds);
    p.airfoil = table;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind(c.config_path, 0) == 0) throw;
    throw core::InputError(c.config_path + ": " + msg);
  }
  return p;
}

double damping_reference_frequency(const beam::BeamModel& model, double omega, int mode,
                                   bool coriolis, const beam::StiffnessTerms& terms) {
  modal::ModalSettings ms;
  ms.modes = mode;
  ms.coriolis = coriolis;
  ms.terms = terms;
  modal::SparseModalSolver solver(model);
  const modal::ModalResult r = solver.solve(omega, ms);
  if (static_cast<int>(r.modes.size()) < mode) {
    throw core::NumericalError("aeroelastic damping: the " + std::to_string(mode) +
                               "th natural frequency did not converge");
  }
  return r.modes.back().omega;
}

io::WakeLines wake_lines(const aero::VortexModel& model) {
  io::WakeLines w;
  const aero::WakeState& st = model.state();
  const auto ne = static_cast<std::size_t>(model.params().elements);
  const std::size_t nn = ne + 1;
  const double t_next = st.t + model.operating_point().dt;
  for (const aero::BladeWake& b : st.blades) {
    const std::size_t base = w.points.size();
    const std::size_t R = b.rows.size();
    for (const aero::WakeRow& r : b.rows) {
      for (const auto& p : r.x_in) {
        w.points.push_back({p.x(), p.y(), p.z()});
        w.age.push_back(t_next - r.birth);
      }
    }
    auto id = [&](std::size_t k, std::size_t j) { return base + k * nn + j; };
    for (std::size_t k = 0; k < R; ++k) {
      for (std::size_t e = 0; e < ne; ++e) {
        w.segments.push_back({id(k, e), id(k, e + 1)});
        w.gamma.push_back(aero::shed_strength(b, k, e));
      }
      if (k + 1 < R) {
        for (std::size_t j = 0; j <= ne; ++j) {
          w.segments.push_back({id(k, j), id(k + 1, j)});
          w.gamma.push_back(aero::trailing_strength(b, k, j));
        }
      }
    }
  }
  return w;
}

}  // namespace vawt::drivers
