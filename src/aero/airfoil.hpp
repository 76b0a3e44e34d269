#pragma once
/// \file
/// Airfoil section tables: lift, drag and moment coefficients against angle of attack at one or
/// more Reynolds numbers (SPEC.md §3 step 2; Sheldahl & Klimas, SAND80-2114 lineage).
///
/// Readers: the CACTUS format (blocks headed "Reynolds Number: ...", rows "AOA(deg) CL CD Cm25")
/// and the AeroDyn formats (v13 single-table headers, and AirfoilInfo v1.01 with NumTabs tables).
/// Pitfalls of the shipped tables (../shared/data/airfoils/README.md) are handled: every Re block
/// keeps its own alpha grid; repeated alpha rows (a step in CL, CD) are kept as a discontinuity
/// (the interval of zero width is never used); Cm may be all zero; a block given for alpha >= 0
/// only is mirrored (CL, Cm odd, CD even) for a symmetric section; a table's Reynolds number can
/// be overridden (the NACA 0012 table labelled 3.6e6 is really 3.6e5).
///
/// Interpolation rule: linear in alpha within each Re block, then linear in log(Re) between the
/// two blocks that bracket Re. Linear in alpha because the tables resolve stall with their own
/// points and any higher-order rule overshoots at the stall break; linear in log(Re) because the
/// blocks are spaced geometrically (1e4, 2e4, 4e4, ..., 1e7) and boundary-layer effects vary with
/// log(Re), so every interval is treated alike. Outside the table's Re range the end block is used
/// (clamping) and the caller counts it; alpha is wrapped to [-180, 180) deg.
///
/// Usage:
///   auto table = vawt::aero::load_airfoil("../shared/data/airfoils/cactus/NACA_0015.dat");
///   vawt::aero::Coefficients c = table.at(vawt::core::deg_to_rad(10.0), 3.6e5);
#include <string>
#include <vector>

namespace vawt::aero {

struct Coefficients {
  double cl = 0.0;     ///< lift coefficient [-]
  double cd = 0.0;     ///< drag coefficient [-]
  double cm = 0.0;     ///< quarter-chord moment coefficient [-]
  int re_clamped = 0;  ///< -1 below the table's Re range, +1 above, 0 inside
};

class AirfoilTable {
 public:
  struct Block {
    double reynolds = 0.0;      ///< [-]
    std::vector<double> alpha;  ///< [rad], non-decreasing, covering [-pi, pi]
    std::vector<double> cl, cd, cm;
  };
  AirfoilTable() = default;
  /// \pre blocks ascending in Re, each validated (see the readers)
  AirfoilTable(std::string name, std::vector<Block> blocks);

  /// Coefficients at angle of attack alpha [rad] and Reynolds number re [-].
  Coefficients at(double alpha, double re) const;
  const std::string& name() const { return name_; }
  const std::vector<Block>& blocks() const { return blocks_; }
  double min_reynolds() const { return blocks_.front().reynolds; }
  double max_reynolds() const { return blocks_.back().reynolds; }
  /// Replaces the Re of a single-block table (for mislabelled files).
  void override_reynolds(double re);

 private:
  std::string name_;
  std::vector<Block> blocks_;
};

/// Reads a CACTUS or AeroDyn table, detecting the format. Throws core::InputError naming the file
/// and line for a missing file, a malformed row, or alpha not ascending.
AirfoilTable load_airfoil(const std::string& path);

}  // namespace vawt::aero
