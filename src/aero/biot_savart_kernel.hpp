#pragma once
/// \file
/// The regularized segment kernel of aero/biot_savart.hpp over a contiguous range of filaments
/// for one target, as an inline function, so that the direct sum (biot_savart.cpp) and the tree
/// code's near field (tree_code.cpp) evaluate the same formula in the same vectorized loop.
/// Internal (detail): include only from aero's .cpp files, compiled with -fno-math-errno.
#include <cmath>
#include <cstddef>

namespace vawt::aero::detail {

// Guards for a target on a filament end (|r1| = 0) and an unregularized target on the axis:
// n1, n2 >= 1e-100 and the core's denominator >= 1e-100, so the one denominator n1 n2 den >=
// 1e-300 stays a normal double (no underflow to 0, no inf times 0).
inline constexpr double kTiny2 = 1e-200;
inline constexpr double kTinyDen = 1e-100;

/// Adds to (ux, uy, uz) the velocity induced at (px, py, pz) by the m filaments of the arrays
/// (start a, r0 = d, g = Gamma / (4 pi), rcl = rc^2 |r0|^2), summed in order (SIMD partial sums).
inline __attribute__((always_inline)) void sum_at(
    double px, double py, double pz, std::size_t m, const double* __restrict ax,
    const double* __restrict ay, const double* __restrict az, const double* __restrict dx,
    const double* __restrict dy, const double* __restrict dz, const double* __restrict g,
    const double* __restrict rcl, double& ux, double& uy, double& uz) {
  double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
  for (std::size_t j = 0; j < m; ++j) {
    const double r1x = px - ax[j];
    const double r1y = py - ay[j];
    const double r1z = pz - az[j];
    const double r2x = r1x - dx[j];
    const double r2y = r1y - dy[j];
    const double r2z = r1z - dz[j];
    // r1 x r2 = r0 x r1
    const double cx = dy[j] * r1z - dz[j] * r1y;
    const double cy = dz[j] * r1x - dx[j] * r1z;
    const double cz = dx[j] * r1y - dy[j] * r1x;
    const double c2 = cx * cx + cy * cy + cz * cz;
    const double n1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z + kTiny2);
    const double n2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z + kTiny2);
    // d.r1 / n1 - d.r2 / n2 over one denominator: one division instead of three
    const double num = (dx[j] * r1x + dy[j] * r1y + dz[j] * r1z) * n2 -
                       (dx[j] * r2x + dy[j] * r2y + dz[j] * r2z) * n1;
    const double f = g[j] * num / (n1 * n2 * (std::sqrt(c2 * c2 + rcl[j] * rcl[j]) + kTinyDen));
    sx += f * cx;
    sy += f * cy;
    sz += f * cz;
  }
  ux += sx;
  uy += sy;
  uz += sz;
}

}  // namespace vawt::aero::detail
