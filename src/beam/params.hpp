#pragma once
/// \file
/// Parameters of the mixed-FEM blade model (beam/beam_model.hpp): plain values that io builds from
/// a config's "structure" and "modal" sections and the drivers pass to the engines.
///
/// Usage:
///   vawt::beam::BeamOptions o;  o.elements = 64;  o.tension = vawt::beam::TensionModel::kStatic;
namespace vawt::beam {

/// How the pre-tension tau0 of the K_DD term is obtained.
enum class TensionModel {
  kAuto,        ///< closed form for an exact troposkien of uniform section, else static
  kClosedForm,  ///< troposkien closed form (eqs. 2.5, 2.6); only for exact troposkien paths
  kStatic,      ///< tau of the linear static solution under the steady centrifugal load f_ss
};

struct BeamOptions {
  int elements = 368;  ///< number of linear elements along the blade [-]
  TensionModel tension = TensionModel::kAuto;
  bool mass_offset = true;        ///< keep the x_alpha terms (false: x_alpha = 0 everywhere)
  bool thesis_inertia44 = false;  ///< M(4,4) = (1 - lambda^2) b^2 r_a^2 and K_D(4,4) = -b^2 x_a^2
                                  ///< as printed (default: (1 - lambda) b^2 r_a^2 and 0; SPEC §2.4)
  int gauss_points = 3;  ///< quadrature points per element [-]
  /// Gravitational acceleration along -j, the rotation axis pointing up [m/s^2]; 0: no gravity.
  /// Along the axis it is the same in every rotating position, so the rotating-frame system stays
  /// time-invariant: a static load and the tension it causes (SPEC §2.4 extended).
  double gravity = 0.0;
};

/// Which Omega-dependent terms enter the stiffness.
struct StiffnessTerms {
  bool softening = true;   ///< K_D (centrifugal softening)
  bool stiffening = true;  ///< K_DD (tension stiffening)
};

}  // namespace vawt::beam
