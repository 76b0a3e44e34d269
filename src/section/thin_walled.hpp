#pragma once
/// \file
/// Thin-walled cross-section calculator (SPEC.md §2.4).
///
/// A section is a network of straight wall panels between nodes in the section plane, coordinates
/// (xi, eta): xi along the chord from the leading edge toward the trailing edge, eta across it
/// (flatwise direction). The network must be symmetric about eta = 0 (all vawt sections are
/// symmetric airfoils); closed cells, internal webs and open branches are all allowed.
///
/// Method (thin-wall theory, midline idealization, walls of constant thickness per panel):
/// - area, centroid and second moments by exact integration along each straight panel;
/// - shear flows from the complementary energy: among the flows that satisfy the wall equilibrium
///   dq/ds = -t (V/I) eta (or the edgewise analogue) and flow balance at every node, the actual one
///   minimizes U = 1/2 integral q^2/(G t) ds; stationarity in the cell flows is the zero-twist
///   compatibility of each cell, so the minimizer's moment resultant locates the shear centre and
///   U gives the shear stiffness GA = V^2 / integral q^2/(G t) ds;
/// - torsion the same way: minimize U - theta' T(q) over balanced loop flows, giving Bredt's
///   GJ = 4 A^2 G / integral ds/t for a single cell and the multi-cell result for webs; plus the
///   open-wall St Venant part G l t^3 / 3 of every panel.
///
/// Usage:
///   vawt::section::WallNetwork net = vawt::section::naca_shell_network(spec);
///   const vawt::section::ThinWalledResult res = vawt::section::analyze(net, material);
#include <string>
#include <vector>

#include "section/properties.hpp"

namespace vawt::section {

struct Material {
  std::string name;           ///< e.g. "6063-T6 aluminium"
  double E = 0.0;             ///< Young's modulus [Pa]
  double G = 0.0;             ///< shear modulus [Pa]
  double density = 0.0;       ///< [kg/m^3]
  double yield_stress = 0.0;  ///< allowable reference, 0 if unknown [Pa]
};

/// Materials of the design card's table, by key (aluminium-6063-t6, aluminium-6061-t6, steel,
/// glass-epoxy); throws core::InputError for an unknown key.
Material material_by_name(const std::string& key);
/// The keys material_by_name() accepts.
std::vector<std::string> material_names();

struct WallNetwork {
  struct Node {
    double xi = 0.0;   ///< chordwise coordinate from the leading edge [m]
    double eta = 0.0;  ///< thickness-direction coordinate [m]
  };
  struct Panel {
    int a = 0;               ///< start node index
    int b = 0;               ///< end node index
    double thickness = 0.0;  ///< wall thickness [m]
  };
  std::vector<Node> nodes;
  std::vector<Panel> panels;
};

struct ThinWalledResult {
  double area = 0.0;             ///< wall area [m^2]
  double xi_centroid = 0.0;      ///< area centroid [m]
  double I_flat = 0.0;           ///< integral eta^2 dA about the centroid (flatwise, Ixx) [m^4]
  double I_edge = 0.0;           ///< integral (xi - xi_c)^2 dA (edgewise, Iyy) [m^4]
  double J = 0.0;                ///< torsion constant, GJ / G [m^4]
  double xi_shear_centre = 0.0;  ///< shear centre on the symmetry line [m]
  double shear_area_flat = 0.0;  ///< GA_flat / G for shear along eta [m^2]
  double shear_area_edge = 0.0;  ///< GA_edge / G for shear along xi [m^2]
  double perimeter = 0.0;        ///< total wall length [m]
};

/// Section analysis of a symmetric wall network. Throws core::InputError for a network that is not
/// symmetric about eta = 0 or has a non-positive thickness; core::NumericalError if the flow
/// problem is singular (e.g. a disconnected network).
ThinWalledResult analyze(const WallNetwork& net);

/// Thin-walled symmetric NACA 00tt extrusion (SPEC §2.4): outer surface the NACA 4-digit profile
/// (closed trailing edge), wall midline offset inward by half the local wall thickness.
struct NacaShellSpec {
  double chord = 0.0;                ///< [m]
  double thickness_ratio = 0.0;      ///< tt/100, e.g. 0.15 for NACA 0015 [-]
  double wall_thickness = 0.0;       ///< skin thickness [m]
  double spar_end_x_over_c = 0.0;    ///< thicker leading-edge skin ends here (0: no spar) [-]
  double spar_wall_thickness = 0.0;  ///< skin thickness ahead of spar_end_x_over_c [m]
  struct Web {
    double x_over_c = 0.0;   ///< chordwise web position [-]
    double thickness = 0.0;  ///< [m]
  };
  std::vector<Web> webs;  ///< internal vertical webs
  Material material;
  double nonstructural_mass = 0.0;       ///< added mass per length (paint, fasteners, fill) [kg/m]
  double nonstructural_x_over_c = -1.0;  ///< its chordwise position; < 0: at the wall centroid
  double edgewise_stiffness_factor = 1.0;  ///< multiplies EI_edge (calibration knob) [-]
  double flatwise_stiffness_factor = 1.0;  ///< multiplies EI_flat (calibration knob) [-]
  int panels_per_surface = 240;            ///< discretization of each surface [-]
};

/// Validates the spec (names config keys under `where`) and builds the wall network.
WallNetwork naca_shell_network(const NacaShellSpec& spec, const std::string& where);

/// Beam constants of the NACA shell, with the aerodynamic centre at the quarter chord.
struct NacaShellResult {
  ThinWalledResult walls;
  SectionProperties props;
};
NacaShellResult compute_naca_shell(const NacaShellSpec& spec, const std::string& where);

/// NACA 4-digit symmetric half-thickness y_t / c at x/c (closed trailing edge).
double naca_half_thickness(double x_over_c, double thickness_ratio);

}  // namespace vawt::section
