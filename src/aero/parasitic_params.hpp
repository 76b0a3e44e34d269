#pragma once
/// \file
/// The non-lifting parts that turn with the rotor or stand in its flow, as a config gives them
/// (aero.losses): struts, joints, the column. Plain data, fixed after setup; the physics and
/// the units' meaning are in aero/parasitic.hpp. Heights above the bottom hub [m].
#include <vector>

namespace vawt::aero {

/// One strut per blade: radial, horizontal.
struct Strut {
  double z = 0.0;        ///< height above the bottom hub [m]
  double r_inner = 0.0;  ///< radius where it starts [m]
  double r_outer = 0.0;  ///< radius where it ends [m]
  double chord = 0.0;    ///< section chord (or diameter) [m]
  double cd = 0.0;       ///< section drag coefficient on the chord [-]
};

/// One joint per blade: an equivalent drag area.
struct Joint {
  double z = 0.0;          ///< height above the bottom hub [m]
  double r = 0.0;          ///< radius [m]
  double drag_area = 0.0;  ///< CD A [m^2]
};

/// The column: a circular cylinder on the axis.
struct Column {
  double diameter = 0.0;  ///< D [m] (0: none)
  double z_bottom = 0.0;  ///< [m]
  double z_top = 0.0;     ///< [m]
  double cd = 0.0;        ///< drag coefficient [-] (0: cylinder_cd at its Re)
  /// Whether its wake shades the blades on their downwind pass (aero/parasitic.hpp,
  /// column_shadow: Powles' deficit); false: the drag is reported, no power is lost to it.
  bool shadow = false;
};

struct ParasiticParams {
  std::vector<Strut> struts;  ///< each one per blade
  std::vector<Joint> joints;  ///< each one per blade
  Column column;
  /// Whether any loss is given (else the outputs carry no breakdown).
  bool any() const { return !struts.empty() || !joints.empty() || column.diameter > 0.0; }
};

}  // namespace vawt::aero
