#pragma once
/// \file
/// Beam cross-section constants of the mixed curved-beam model (SPEC.md §2.2, §2.4) and their
/// variation along the span.
///
/// Reference points (SPEC §2.2; the beam's reference axis is the shear centre, the elastic axis):
///   EA                   at the neutral (tension) centre, the modulus-weighted centroid;
///   EI_edge              about the neutral centre (centroidal, EIyy_c): the beam forms the value
///                        about the shear centre, EIyy = EIyy_c + EA e^2 with e = b x_n, itself;
///   EI_flat              about the chord line (the e2 axis, which holds both centres);
///   GJ, GA_flat, GA_edge about the shear centre (GJ and GA of a closed thin wall do not depend on
///                        the axis);
///   mass, x_alpha        the mass centre's offset from the shear centre along e2;
///   r_alpha, lambda      the polar radius of gyration about the mass centre and the share of that
///                        polar inertia about the e1 axis through the mass centre;
///   x_n                  the neutral centre's offset from the shear centre along e2;
///   d0, x_te             from the shear centre along e2.
/// Offsets follow the thesis (Fig. 2.4): along e2, positive toward the leading edge, from the shear
/// centre, in semichords b = chord/2 where the thesis uses semichords (x_alpha, x_n, r_alpha). A
/// section given with its edgewise stiffness about the shear centre (the default of a `direct`
/// section, section/spec.hpp) is converted on building: EIyy_c = EIyy - EA e^2.
///
/// Usage:
///   vawt::section::SectionTable table({{0.0, props}, {1.0, props}});
///   const vawt::section::SectionProperties p = table.at(0.5);  // at mid-span (s/l = 0.5)
#include <string>
#include <vector>

namespace vawt::section {

struct SectionProperties {
  double EA = 0.0;       ///< axial stiffness [N]
  double EI_flat = 0.0;  ///< flatwise bending stiffness EIxx, about the chord line e2 [N m^2]
  double EI_edge = 0.0;  ///< edgewise bending stiffness EIyy_c, about e1 through the neutral
                         ///< centre [N m^2]
  double GJ = 0.0;       ///< torsional stiffness G I_alpha [N m^2]
  double GA_flat = 0.0;  ///< shear stiffness for Q1 (shear along e1) [N]
  double GA_edge = 0.0;  ///< shear stiffness for Q2 (shear along e2) [N]
  double mass = 0.0;     ///< sigma A, mass per unit length [kg/m]
  double x_alpha = 0.0;  ///< mass-centre offset from the shear centre along e2 [semichords]
  double x_n = 0.0;      ///< neutral-centre offset from the shear centre along e2 [semichords]
  double r_alpha = 0.0;  ///< polar mass radius of gyration about the mass centre [semichords]
  double lambda = 1.0;   ///< Iyy / I_alpha: share of the polar inertia about e1 [-]
  double d0 = 0.0;       ///< elastic axis -> aerodynamic centre along e2, + AC ahead [m]
  double chord = 0.0;    ///< chord length [m]
  double youngs_modulus = 0.0;  ///< E of the wall for stress recovery [Pa]
  double x_te = 0.0;            ///< trailing-edge position along e2 from the shear centre [m], < 0

  double semichord() const { return 0.5 * chord; }
};

/// Checks that every stiffness and the mass are positive and finite and the ratios are in range;
/// throws core::InputError naming `where` (a config key path) and the first bad field.
void validate(const SectionProperties& p, const std::string& where);

/// Linear interpolation of SectionProperties between stations given in s/l (arc length over blade
/// length), ascending, covering [0, 1]. One station means a uniform blade. Two consecutive
/// stations at the same s/l are a step change: the first holds on the side of smaller s (toward
/// the top hub), the second beyond it.
class SectionTable {
 public:
  struct Station {
    double s_over_l = 0.0;  ///< station position along the blade, 0 at the top hub [-]
    SectionProperties props;
  };
  SectionTable() = default;
  explicit SectionTable(std::vector<Station> stations);

  SectionProperties at(double s_over_l) const;
  const std::vector<Station>& stations() const { return stations_; }
  /// True if all stations are identical (uniform blade).
  bool uniform() const { return stations_.size() == 1; }
  /// The s/l of every step change (ascending), where a mesh needs a node.
  std::vector<double> steps() const;

 private:
  std::vector<Station> stations_;
};

}  // namespace vawt::section
