#pragma once
/// \file
/// A blade section as the user describes it (a config's "section": a thin-walled NACA shell or
/// the constants given directly, then optional overrides), as a value, and the section constants
/// it gives. io reads a config into these; vawt-optimize changes a field and builds again.
///
/// Building one station: the NACA shell's constants (section/thin_walled.hpp) or the direct ones
/// (radius of gyration over the semichord, trailing edge at d0 - 3/4 chord unless given), then
/// the overrides in a fixed order (EA, EI_flat, EI_edge, GJ, GA (both), GA_flat, GA_edge, mass,
/// x_alpha, x_n, radius of gyration, lambda, d0, x_te, E, chord), then an edgewise stiffness given
/// about the shear centre (a direct section's or an override's, by `edgewise_axis`) moved to the
/// neutral centre with the final EA and x_n (EIyy_c = EIyy - EA (b x_n)^2), then validate().
///
/// Usage:
///   vawt::section::SectionSpec s;  s.kind = vawt::section::SectionSpec::Kind::kNacaShell;
///   s.shell.chord = 0.61;  ...
///   vawt::section::SectionTable t = vawt::section::build_sections({s});
#include <optional>
#include <string>
#include <vector>

#include "geometry/blade_path.hpp"
#include "section/properties.hpp"
#include "section/thin_walled.hpp"

namespace vawt::section {

/// Replacements of computed constants (config "overrides:"); unset: keep.
struct PropertyOverrides {
  std::optional<double> EA, EI_flat, EI_edge, GJ;  ///< [N], [N m^2]
  std::optional<double> GA;                        ///< both shear stiffnesses [N]
  std::optional<double> GA_flat, GA_edge;          ///< [N]
  std::optional<double> mass;                      ///< [kg/m]
  std::optional<double> x_alpha, x_n;              ///< [semichords]
  std::optional<double> radius_of_gyration;        ///< about the mass centre [m]
  std::optional<double> lambda;                    ///< [-]
  std::optional<double> d0, x_te;                  ///< [m]
  std::optional<double> youngs_modulus;            ///< [Pa]
  std::optional<double> chord;                     ///< [m]
  bool any() const;
};
/// Applies the overrides in the documented order.
void apply(const PropertyOverrides& o, SectionProperties& p);

/// Constants given directly, before the derived ones are formed.
struct DirectSpec {
  SectionProperties props;          ///< every field but r_alpha and x_te
  double radius_of_gyration = 0.0;  ///< polar, about the mass centre [m]
  std::optional<double> x_te;       ///< trailing edge along e2 from the elastic axis [m]
};

/// The axis a given edgewise stiffness EI_edgewise_nm2 is about (config `stiffness_axis`).
enum class StiffnessAxis {
  kShearCentre,    ///< the beam's reference axis (SPEC §2.2; default)
  kNeutralCentre,  ///< the neutral (tension) centre: the centroidal value
};

struct SectionSpec {
  enum class Kind { kNacaShell, kDirect };
  Kind kind = Kind::kNacaShell;
  /// Axis of an EI_edge given directly (kDirect) or as an override; a shell's computed value is
  /// centroidal by construction.
  StiffnessAxis edgewise_axis = StiffnessAxis::kShearCentre;
  NacaShellSpec shell;  ///< kNacaShell
  DirectSpec direct;    ///< kDirect
  PropertyOverrides overrides;
  double s_over_l = 0.0;    ///< station position (one station: a uniform blade) [-]
  std::optional<double> z;  ///< or its height above the bottom hub [m] (then s_over_l follows from
                            ///< the blade path, section::build_sections)
  std::string where;        ///< key path for messages, e.g. "section.stations[1]"
};

/// One station's constants, with the shell's wall analysis for summaries.
struct BuiltSection {
  SectionProperties props;                ///< the constants used (overrides applied)
  SectionProperties computed;             ///< before the overrides
  std::optional<ThinWalledResult> walls;  ///< kNacaShell only
};
/// Builds one station (core::InputError naming spec.where for bad input).
BuiltSection build_section(const SectionSpec& spec);
/// The station positions s/l on `path`: a station given by its height z is placed where the path
/// is at that height (paths are monotonic in z); core::InputError naming `where`.z_m outside the
/// blade. Sorted by s/l (stably: the two halves of a step keep their order).
std::vector<SectionSpec> placed(std::vector<SectionSpec> specs, const geometry::BladePath& path);
/// The table of all stations, placed on the path.
SectionTable build_sections(const std::vector<SectionSpec>& specs, const geometry::BladePath& path);

}  // namespace vawt::section
