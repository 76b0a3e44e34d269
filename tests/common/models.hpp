#pragma once
/// \file
/// Blade models shared by the tests.
#include "beam/beam_model.hpp"
#include "geometry/blade_path.hpp"
#include "section/thin_walled.hpp"

namespace vawt::test {

/// The plain 17-m shell section (NACA 0015, 5 mm 6063-T6 wall), optionally with x_alpha = x_n = 0.
inline section::SectionProperties shell_17m(bool centred = false) {
  section::NacaShellSpec spec;
  spec.chord = 0.61;
  spec.thickness_ratio = 0.15;
  spec.wall_thickness = 0.005;
  spec.material = section::material_by_name("aluminium-6063-t6");
  section::SectionProperties p = section::compute_naca_shell(spec, "section").props;
  if (centred) p.x_alpha = p.x_n = 0.0;
  return p;
}

inline beam::BeamModel sandia_shell_model(int elements, bool centred = false) {
  beam::BeamOptions o;
  o.elements = elements;
  return beam::build_beam_model(geometry::make_sandia_path({8.365, 5.64, 6.21}),
                                section::SectionTable({{0.0, shell_17m(centred)}}), o);
}

}  // namespace vawt::test
