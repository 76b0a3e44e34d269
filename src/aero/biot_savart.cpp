#include "aero/biot_savart.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

#ifdef VAWT_HAVE_OPENMP
#include <omp.h>
#endif

namespace vawt::aero {

namespace {
// Guards for a target on a filament end (|r1| = 0) and an unregularized target on the axis.
constexpr double kTiny2 = 1e-300;
constexpr double kTinyDen = 1e-300;
}  // namespace

void FilamentSet::clear() {
  for (auto* v : {&ax_, &ay_, &az_, &dx_, &dy_, &dz_, &g_, &rcl_})
    v->clear();
}

void FilamentSet::reserve(std::size_t n) {
  for (auto* v : {&ax_, &ay_, &az_, &dx_, &dy_, &dz_, &g_, &rcl_})
    v->reserve(n);
}

void FilamentSet::add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma, double rc) {
  const Eigen::Vector3d d = b - a;
  const double l2 = d.squaredNorm();
  if (!(l2 > 0.0)) return;
  ax_.push_back(a.x());
  ay_.push_back(a.y());
  az_.push_back(a.z());
  dx_.push_back(d.x());
  dy_.push_back(d.y());
  dz_.push_back(d.z());
  g_.push_back(gamma / (4.0 * core::pi));
  rcl_.push_back(rc * rc * l2);
}

namespace {

/// The kernel over all filaments for one target (vectorized inner loop).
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
    const double dot = (dx[j] * r1x + dy[j] * r1y + dz[j] * r1z) / n1 -
                       (dx[j] * r2x + dy[j] * r2y + dz[j] * r2z) / n2;
    const double f = g[j] * dot / (std::sqrt(c2 * c2 + rcl[j] * rcl[j]) + kTinyDen);
    sx += f * cx;
    sy += f * cy;
    sz += f * cz;
  }
  ux += sx;
  uy += sy;
  uz += sz;
}

/// Targets [i0, i1): compiled for AVX-512 and AVX2 as well as the baseline, the best picked at
/// load time (GCC function multi-versioning), so a portable build still runs the wide kernel.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void sum_range(std::size_t i0, std::size_t i1, const double* x, const double* y, const double* z,
               std::size_t m, const double* ax, const double* ay, const double* az,
               const double* dx, const double* dy, const double* dz, const double* g,
               const double* rcl, double* u) {
  for (std::size_t i = i0; i < i1; ++i) {
    double ux = 0.0, uy = 0.0, uz = 0.0;
    sum_at(x[i], y[i], z[i], m, ax, ay, az, dx, dy, dz, g, rcl, ux, uy, uz);
    u[3 * i] += ux;
    u[3 * i + 1] += uy;
    u[3 * i + 2] += uz;
  }
}

}  // namespace

Eigen::Vector3d FilamentSet::velocity_at(const Eigen::Vector3d& p) const {
  double ux = 0.0, uy = 0.0, uz = 0.0;
  sum_at(p.x(), p.y(), p.z(), size(), ax_.data(), ay_.data(), az_.data(), dx_.data(), dy_.data(),
         dz_.data(), g_.data(), rcl_.data(), ux, uy, uz);
  return {ux, uy, uz};
}

double FilamentSet::add_velocities(const double* x, const double* y, const double* z, std::size_t n,
                                   Eigen::Matrix3Xd& u, int threads) const {
  const std::size_t m = size();
  // Chunks of targets per thread; each target's sum is computed whole by one thread, in filament
  // order, so the result does not depend on the thread count.
  constexpr long kChunk = 64;
  const long chunks = (static_cast<long>(n) + kChunk - 1) / kChunk;
  double* out = u.data();
#ifdef VAWT_HAVE_OPENMP
  const int nt = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
#endif
  for (long c = 0; c < chunks; ++c) {
    const auto i0 = static_cast<std::size_t>(c * kChunk);
    const std::size_t i1 = std::min(n, i0 + static_cast<std::size_t>(kChunk));
    sum_range(i0, i1, x, y, z, m, ax_.data(), ay_.data(), az_.data(), dx_.data(), dy_.data(),
              dz_.data(), g_.data(), rcl_.data(), out);
  }
  (void)threads;
  return static_cast<double>(n) * static_cast<double>(m);
}

Eigen::Vector3d segment_velocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                                 double rc, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r0 = b - a;
  const Eigen::Vector3d r1 = p - a;
  const Eigen::Vector3d r2 = p - b;
  const Eigen::Vector3d c = r1.cross(r2);
  const double n1 = r1.norm();
  const double n2 = r2.norm();
  if (n1 == 0.0 || n2 == 0.0) return Eigen::Vector3d::Zero();
  const double c2 = c.squaredNorm();
  const double l2 = r0.squaredNorm();
  const double den = std::sqrt(c2 * c2 + std::pow(rc, 4) * l2 * l2);
  if (den == 0.0) return Eigen::Vector3d::Zero();
  return gamma / (4.0 * core::pi) * r0.dot(r1 / n1 - r2 / n2) / den * c;
}

}  // namespace vawt::aero
