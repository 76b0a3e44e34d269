#include "aero/tree_code.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "aero/biot_savart_kernel.hpp"

#ifdef VAWT_HAVE_OPENMP
#include <omp.h>
#endif

namespace vawt::aero {

namespace {

using clock_type = std::chrono::steady_clock;

/// Distance from point (x, y, z) to the box [lo, hi] (0 inside) [m].
double box_distance(const double lo[3], const double hi[3], double x, double y, double z) {
  const double ex = std::max({lo[0] - x, 0.0, x - hi[0]});
  const double ey = std::max({lo[1] - y, 0.0, y - hi[1]});
  const double ez = std::max({lo[2] - z, 0.0, z - hi[2]});
  return std::sqrt(ex * ex + ey * ey + ez * ez);
}

/// The bounding box [lo, hi] of the targets order[i0..i1) [m].
void target_box(const std::vector<std::size_t>& order, const double* x, const double* y,
                const double* z, std::size_t i0, std::size_t i1, double lo[3], double hi[3]) {
  for (int a = 0; a < 3; ++a) {
    lo[a] = 1e300;
    hi[a] = -1e300;
  }
  for (std::size_t t = i0; t < i1; ++t) {
    const std::size_t i = order[t];
    const double p[3] = {x[i], y[i], z[i]};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
}

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

/// Target cells per target cell one level up (local expansions) [-].
constexpr std::size_t kFanout = 4;

/// Cells are not split below this depth (coincident centres would recurse forever).
constexpr int kMaxDepth = 40;

/// Spreads the low 21 bits of v to every third bit (Morton code).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

/// Fields of a group's far-cell buffer (structure of arrays, one array of `cap` values per field):
/// centre X, then the moments in the order of the header's file comment.
enum FarSlot : std::size_t {
  kCx = 0,
  kCy,
  kCz,
  kM0,           // 3: M0
  kA = kM0 + 3,  // 3: A
  kB = kA + 3,   // 9: B, row-major
  kS = kB + 9,   // 18: S_x, S_y, S_z, upper triangles xx xy xz yy yz zz
  kFarFields = kS + 18
};

/// Adds to (ux, uy, uz) the velocity of the nf cells' expansions of order P (file comment of the
/// header) at P = (px, py, pz); f: the far buffer, field k at f + k cap. One SIMD loop over cells.
template <int P>
inline __attribute__((always_inline)) void far_at(double px, double py, double pz,
                                                  const double* __restrict f, std::size_t cap,
                                                  std::size_t nf, double& ux, double& uy,
                                                  double& uz) {
  const double* __restrict cx = f + kCx * cap;
  const double* __restrict cy = f + kCy * cap;
  const double* __restrict cz = f + kCz * cap;
  const double* __restrict m0 = f + kM0 * cap;
  const double* __restrict a = f + kA * cap;
  const double* __restrict b = f + kB * cap;
  const double* __restrict s = f + kS * cap;
  double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
  for (std::size_t k = 0; k < nf; ++k) {
    const double Rx = px - cx[k], Ry = py - cy[k], Rz = pz - cz[k];
    const double inv_r2 = 1.0 / (Rx * Rx + Ry * Ry + Rz * Rz);
    const double inv_r3 = std::sqrt(inv_r2) * inv_r2;
    // M0 x R / r^3
    double vx = (m0[cap + k] * Rz - m0[2 * cap + k] * Ry) * inv_r3;
    double vy = (m0[2 * cap + k] * Rx - m0[k] * Rz) * inv_r3;
    double vz = (m0[k] * Ry - m0[cap + k] * Rx) * inv_r3;
    if constexpr (P >= 1) {
      // - A / r^3 + 3 (B R) x R / r^5
      const double bx = b[k] * Rx + b[cap + k] * Ry + b[2 * cap + k] * Rz;
      const double by = b[3 * cap + k] * Rx + b[4 * cap + k] * Ry + b[5 * cap + k] * Rz;
      const double bz = b[6 * cap + k] * Rx + b[7 * cap + k] * Ry + b[8 * cap + k] * Rz;
      const double f3 = 3.0 * inv_r3 * inv_r2;
      vx += f3 * (by * Rz - bz * Ry) - a[k] * inv_r3;
      vy += f3 * (bz * Rx - bx * Rz) - a[cap + k] * inv_r3;
      vz += f3 * (bx * Ry - by * Rx) - a[2 * cap + k] * inv_r3;
    }
    if constexpr (P >= 2) {
      const double inv_r5 = inv_r3 * inv_r2;
      const double inv_r7 = inv_r5 * inv_r2;
      double W[3][3];
      for (std::size_t q = 0; q < 3; ++q) {
        const double* S = s + 6 * q * cap + k;  // xx xy xz yy yz zz, stride cap
        const double s0 = S[0], s1 = S[cap], s2 = S[2 * cap], s3 = S[3 * cap], s4 = S[4 * cap],
                     s5 = S[5 * cap];
        const double wx = s0 * Rx + s1 * Ry + s2 * Rz;
        const double wy = s1 * Rx + s3 * Ry + s4 * Rz;
        const double wz = s2 * Rx + s4 * Ry + s5 * Rz;
        const double rsr = Rx * wx + Ry * wy + Rz * wz;
        const double c = 15.0 * rsr * inv_r7 - 3.0 * (s0 + s3 + s5) * inv_r5;
        W[q][0] = c * Rx - 6.0 * wx * inv_r5;
        W[q][1] = c * Ry - 6.0 * wy * inv_r5;
        W[q][2] = c * Rz - 6.0 * wz * inv_r5;
      }
      // 1/2 sum_q e_q x W_q
      vx += 0.5 * (W[1][2] - W[2][1]);
      vy += 0.5 * (W[2][0] - W[0][2]);
      vz += 0.5 * (W[0][1] - W[1][0]);
    }
    sx += vx;
    sy += vy;
    sz += vz;
  }
  ux += sx;
  uy += sy;
  uz += sz;
}

/// A Taylor polynomial of degree 2 in the offset r from an expansion centre (a local expansion of
/// one velocity component): f(Y + r) = v + g.r + h_xx rx^2 + h_xy rx ry + h_xz rx rz + h_yy ry^2
/// + h_yz ry rz + h_zz rz^2 (h: the polynomial's coefficients, upper triangle xx xy xz yy yz zz).
/// Arithmetic truncated at degree 2, so evaluating the expansion formula on Jets gives the exact
/// second-order Taylor polynomial of the cell's field about Y.
struct Jet {
  double v = 0.0;
  double g[3] = {0.0, 0.0, 0.0};
  double h[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};
inline Jet operator+(const Jet& a, const Jet& b) {
  Jet c;
  c.v = a.v + b.v;
  for (int i = 0; i < 3; ++i)
    c.g[i] = a.g[i] + b.g[i];
  for (int i = 0; i < 6; ++i)
    c.h[i] = a.h[i] + b.h[i];
  return c;
}
inline Jet operator*(double s, const Jet& a) {
  Jet c;
  c.v = s * a.v;
  for (int i = 0; i < 3; ++i)
    c.g[i] = s * a.g[i];
  for (int i = 0; i < 6; ++i)
    c.h[i] = s * a.h[i];
  return c;
}
inline Jet operator*(const Jet& a, double s) {
  return s * a;
}
inline Jet operator-(const Jet& a, const Jet& b) {
  return a + (-1.0) * b;
}
/// The pairs (i, j) of the upper triangle, in the order of Jet::h.
constexpr int kPairI[6] = {0, 0, 0, 1, 1, 2}, kPairJ[6] = {0, 1, 2, 1, 2, 2};
inline Jet operator*(const Jet& a, const Jet& b) {
  Jet c;
  c.v = a.v * b.v;
  for (int i = 0; i < 3; ++i)
    c.g[i] = a.v * b.g[i] + a.g[i] * b.v;
  for (int q = 0; q < 6; ++q) {
    const int i = kPairI[q], j = kPairJ[q];
    c.h[q] = a.v * b.h[q] + a.h[q] * b.v + a.g[i] * b.g[j] + (i == j ? 0.0 : a.g[j] * b.g[i]);
  }
  return c;
}
/// f(a) for f with f(a.v) = f0, f'(a.v) = f1, f''(a.v) = f2 (the chain rule to second order).
inline Jet compose(const Jet& a, double f0, double f1, double f2) {
  Jet c;
  c.v = f0;
  for (int i = 0; i < 3; ++i)
    c.g[i] = f1 * a.g[i];
  for (int q = 0; q < 6; ++q) {
    const int i = kPairI[q], j = kPairJ[q];
    c.h[q] = f1 * a.h[q] + f2 * a.g[i] * a.g[j] * (i == j ? 0.5 : 1.0);
  }
  return c;
}
/// 1 / r^2 and 1 / r^3 from r^2.
inline void inverse_powers(double r2, double& inv_r2, double& inv_r3) {
  inv_r2 = 1.0 / r2;
  inv_r3 = std::sqrt(inv_r2) * inv_r2;
}
inline void inverse_powers(const Jet& r2, Jet& inv_r2, Jet& inv_r3) {
  const double x = r2.v, ir = 1.0 / std::sqrt(x), ir2 = ir * ir;
  const Jet inv_r = compose(r2, ir, -0.5 * ir * ir2, 0.75 * ir * ir2 * ir2);  // x^(-1/2)
  inv_r2 = inv_r * inv_r;
  inv_r3 = inv_r2 * inv_r;
}
inline double evaluate(const Jet& a, double rx, double ry, double rz) {
  return a.v + a.g[0] * rx + a.g[1] * ry + a.g[2] * rz +
         rx * (a.h[0] * rx + a.h[1] * ry + a.h[2] * rz) + ry * (a.h[3] * ry + a.h[4] * rz) +
         a.h[5] * rz * rz;
}

/// The same polynomial about the centre moved by d: f(Y + d + r) as a polynomial in r (exact).
inline Jet shift(const Jet& a, double dx, double dy, double dz) {
  Jet c = a;
  c.v = evaluate(a, dx, dy, dz);
  c.g[0] += 2.0 * a.h[0] * dx + a.h[1] * dy + a.h[2] * dz;
  c.g[1] += a.h[1] * dx + 2.0 * a.h[3] * dy + a.h[4] * dz;
  c.g[2] += a.h[2] * dx + a.h[4] * dy + 2.0 * a.h[5] * dz;
  return c;
}

/// The velocity (vx, vy, vz) at R = P - X of one cell's expansion of order P (the header's file
/// comment; m: the cell's kMoments moments), for any number type T (double or Jet): the formula of
/// far_at, written once more over T for the local expansions (far_at keeps its own SIMD loop).
template <int P, class T>
void expansion(const T& Rx, const T& Ry, const T& Rz, const double* m, T& vx, T& vy, T& vz) {
  T inv_r2, inv_r3;
  inverse_powers(Rx * Rx + Ry * Ry + Rz * Rz, inv_r2, inv_r3);
  vx = (m[1] * Rz - m[2] * Ry) * inv_r3;
  vy = (m[2] * Rx - m[0] * Rz) * inv_r3;
  vz = (m[0] * Ry - m[1] * Rx) * inv_r3;
  if constexpr (P >= 1) {
    const double* a = m + 3;
    const double* b = m + 6;
    const T bx = b[0] * Rx + b[1] * Ry + b[2] * Rz;
    const T by = b[3] * Rx + b[4] * Ry + b[5] * Rz;
    const T bz = b[6] * Rx + b[7] * Ry + b[8] * Rz;
    const T f3 = 3.0 * (inv_r3 * inv_r2);
    vx = vx + f3 * (by * Rz - bz * Ry) - a[0] * inv_r3;
    vy = vy + f3 * (bz * Rx - bx * Rz) - a[1] * inv_r3;
    vz = vz + f3 * (bx * Ry - by * Rx) - a[2] * inv_r3;
  }
  if constexpr (P >= 2) {
    const T inv_r5 = inv_r3 * inv_r2;
    const T inv_r7 = inv_r5 * inv_r2;
    T W[3][3];
    for (std::size_t q = 0; q < 3; ++q) {
      const double* S = m + 15 + 6 * q;  // xx xy xz yy yz zz
      const T wx = S[0] * Rx + S[1] * Ry + S[2] * Rz;
      const T wy = S[1] * Rx + S[3] * Ry + S[4] * Rz;
      const T wz = S[2] * Rx + S[4] * Ry + S[5] * Rz;
      const T rsr = Rx * wx + Ry * wy + Rz * wz;
      const T c = 15.0 * (rsr * inv_r7) - (3.0 * (S[0] + S[3] + S[5])) * inv_r5;
      W[q][0] = c * Rx - 6.0 * (wx * inv_r5);
      W[q][1] = c * Ry - 6.0 * (wy * inv_r5);
      W[q][2] = c * Rz - 6.0 * (wz * inv_r5);
    }
    vx = vx + 0.5 * (W[1][2] - W[2][1]);
    vy = vy + 0.5 * (W[2][0] - W[0][2]);
    vz = vz + 0.5 * (W[0][1] - W[1][0]);
  }
}

/// The targets idx[0..nt) of one group: the m segments of `near` (ax, ay, az, dx, dy, dz, g, rcl)
/// directly, then the nf cells of the far buffer f (field k at f + k cap) by their expansions,
/// added to u. Compiled for AVX-512 and AVX2 besides the baseline (as the direct sum).
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void eval_group(const double* const* near, std::size_t m, const double* f, std::size_t cap,
                std::size_t nf, int order, const std::size_t* idx, std::size_t nt, const double* x,
                const double* y, const double* z, double* u) {
  for (std::size_t t = 0; t < nt; ++t) {
    const std::size_t i = idx[t];
    const double px = x[i], py = y[i], pz = z[i];
    double ux = 0.0, uy = 0.0, uz = 0.0;
    detail::sum_at(px, py, pz, m, near[0], near[1], near[2], near[3], near[4], near[5], near[6],
                   near[7], ux, uy, uz);
    if (nf > 0) {
      if (order == 0) {
        far_at<0>(px, py, pz, f, cap, nf, ux, uy, uz);
      } else if (order == 1) {
        far_at<1>(px, py, pz, f, cap, nf, ux, uy, uz);
      } else {
        far_at<2>(px, py, pz, f, cap, nf, ux, uy, uz);
      }
    }
    u[3 * i] += ux;
    u[3 * i + 1] += uy;
    u[3 * i + 2] += uz;
  }
}

/// Target indices in Morton order of their positions (ties by index: deterministic) into out;
/// key: a work buffer.
void morton_order(const double* x, const double* y, const double* z, std::size_t n,
                  std::vector<std::pair<std::uint64_t, std::size_t>>& key,
                  std::vector<std::size_t>& out) {
  double lo[3] = {x[0], y[0], z[0]}, hi[3] = {x[0], y[0], z[0]};
  for (std::size_t i = 1; i < n; ++i) {
    const double p[3] = {x[i], y[i], z[i]};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  const double scale = 2097151.0 / span;
  key.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {x[i], y[i], z[i]};
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double q = std::clamp((p[a] - lo[a]) * scale, 0.0, 2097151.0);
      c[a] = std::isfinite(q) ? static_cast<std::uint64_t>(q) : 0;
    }
    key[i] = {spread3(c[0]) | spread3(c[1]) << 1 | spread3(c[2]) << 2, i};
  }
  std::sort(key.begin(), key.end());
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = key[i].second;
}

}  // namespace

TreeSum::TreeSum(TreeOptions opt) : opt_(opt) {
  opt_.leaf_size = std::max<std::size_t>(opt_.leaf_size, 1);
  opt_.group_size = std::max<std::size_t>(opt_.group_size, 1);
  opt_.order = std::clamp(opt_.order, 0, 2);
  opt_.theta = std::max(opt_.theta, 0.0);
  opt_.theta_max = std::clamp(opt_.theta_max, 0.0, 0.99);
}

void TreeSum::build(const FilamentSet& filaments) {
  const auto t0 = clock_type::now();
  ++stats_.builds;
  const FilamentView v = filaments.view();
  n_src_ = v.n;
  // Long segments split into equal pieces of at most split x the median length (exact: the
  // regularized kernel is additive over the pieces of a straight segment, header comment).
  Scratch& w = scratch_;
  std::vector<double>& len = w.len;
  len.resize(v.n);
  for (std::size_t j = 0; j < v.n; ++j) {
    len[j] = std::sqrt(v.dx[j] * v.dx[j] + v.dy[j] * v.dy[j] + v.dz[j] * v.dz[j]);
  }
  double lmax = 0.0;
  if (opt_.split > 0.0 && v.n > 0) {
    std::vector<double>& sorted = w.sorted;
    sorted.assign(len.begin(), len.end());
    const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(v.n / 2);
    std::nth_element(sorted.begin(), mid, sorted.end());
    lmax = opt_.split * *mid;
  }
  // first[j]: segment j's first piece (a prefix sum of the piece counts)
  std::vector<std::size_t>& first = w.first;
  first.assign(v.n + 1, 0);
  for (std::size_t j = 0; j < v.n; ++j) {
    const double l = len[j];
    first[j + 1] =
        first[j] +
        (lmax > 0.0 && l > lmax ? static_cast<std::size_t>(std::ceil(l / lmax)) : std::size_t{1});
  }
  n_ = first[v.n];
  nodes_.clear();
  moments_.clear();
  for (auto* a : {&ax_, &ay_, &az_, &dx_, &dy_, &dz_, &g_, &rcl_})
    a->resize(n_);
  if (n_ == 0) {
    stats_.build_seconds += seconds_since(t0);
    return;
  }
  std::vector<double>* P = w.piece;
  for (int q = 0; q < 8; ++q)
    P[q].resize(n_);
  // items: the pieces' centres and indices in P, permuted into tree order by the octree below
  std::vector<Item>& items = w.items;
  std::vector<Item>& tmp = w.tmp;
  items.resize(n_);
  tmp.resize(n_);
  for (std::size_t j = 0; j < v.n; ++j) {
    const std::size_t k = first[j + 1] - first[j];
    const double f = 1.0 / static_cast<double>(k);
    for (std::size_t i = 0; i < k; ++i) {
      const double s0 = static_cast<double>(i) * f;
      const std::size_t q = first[j] + i;
      P[0][q] = v.ax[j] + s0 * v.dx[j];
      P[1][q] = v.ay[j] + s0 * v.dy[j];
      P[2][q] = v.az[j] + s0 * v.dz[j];
      P[3][q] = f * v.dx[j];
      P[4][q] = f * v.dy[j];
      P[5][q] = f * v.dz[j];
      P[6][q] = v.g[j];
      P[7][q] = v.rcl[j] * f * f;  // rc^2 |d / k|^2
      items[q] = {{P[0][q] + 0.5 * P[3][q], P[1][q] + 0.5 * P[4][q], P[2][q] + 0.5 * P[5][q]}, q};
    }
  }
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Item& it : items) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], it.c[a]);
      hi[a] = std::max(hi[a], it.c[a]);
    }
  }
  // Octree by breadth, a level at a time: the level's cells are partitioned into octants, then
  // their children appended in order, so that a cell's children are contiguous and the levels are
  // contiguous ranges of nodes_.
  std::vector<Cube>& cells = w.cubes;
  cells.clear();
  const double h0 = 0.5 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-12}) * 1.0001;
  cells.push_back({{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])}, h0});
  nodes_.push_back(Node{0, 0, 0, 0, 0, 0, 0, n_, 0, 0});
  std::vector<std::size_t>& level_begin = w.level_begin;
  level_begin.assign(1, 0);
  std::vector<std::array<std::size_t, 9>>& starts = w.starts;
  for (int depth = 0; depth < kMaxDepth; ++depth) {
    const std::size_t l0 = level_begin.back(), l1 = nodes_.size();
    if (l0 == l1) break;
    starts.assign(l1 - l0, std::array<std::size_t, 9>{});
    for (std::size_t k = l0; k < l1; ++k) {
      const std::size_t b = nodes_[k].begin, e = nodes_[k].end;
      if (e - b <= opt_.leaf_size) continue;
      const Cube cell = cells[k];
      std::array<std::size_t, 9>& start = starts[k - l0];
      auto octant = [&](const Item& it) {
        return static_cast<std::size_t>((it.c[0] >= cell.o[0] ? 1 : 0) |
                                        (it.c[1] >= cell.o[1] ? 2 : 0) |
                                        (it.c[2] >= cell.o[2] ? 4 : 0));
      };
      for (std::size_t i = b; i < e; ++i)
        ++start[octant(items[i]) + 1];
      for (std::size_t q = 1; q < 9; ++q)
        start[q] += start[q - 1];
      std::array<std::size_t, 8> fill{};
      for (std::size_t i = b; i < e; ++i) {
        const std::size_t q = octant(items[i]);
        tmp[b + start[q] + fill[q]++] = items[i];
      }
      std::copy(tmp.begin() + static_cast<std::ptrdiff_t>(b),
                tmp.begin() + static_cast<std::ptrdiff_t>(e),
                items.begin() + static_cast<std::ptrdiff_t>(b));
    }
    level_begin.push_back(l1);
    if (depth + 1 == kMaxDepth) break;  // coincident centres: the deepest cells stay leaves
    for (std::size_t k = l0; k < l1; ++k) {
      const std::array<std::size_t, 9>& start = starts[k - l0];
      if (start[8] == 0) continue;  // a leaf
      const std::size_t b = nodes_[k].begin;
      const Cube cell = cells[k];
      const std::size_t child = nodes_.size();
      std::size_t count = 0;
      for (std::size_t q = 0; q < 8; ++q) {
        if (start[q + 1] == start[q]) continue;
        const double hh = 0.5 * cell.h;
        cells.push_back({{cell.o[0] + ((q & 1) ? hh : -hh), cell.o[1] + ((q & 2) ? hh : -hh),
                          cell.o[2] + ((q & 4) ? hh : -hh)},
                         hh});
        nodes_.push_back(Node{0, 0, 0, 0, 0, 0, b + start[q], b + start[q + 1], 0, 0});
        ++count;
      }
      nodes_[k].child = child;
      nodes_[k].children = count;
    }
  }
  std::vector<double>& plen = w.plen;  // the pieces' lengths, in tree order [m]
  plen.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t j = items[i].j;
    ax_[i] = P[0][j];
    ay_[i] = P[1][j];
    az_[i] = P[2][j];
    dx_[i] = P[3][j];
    dy_[i] = P[4][j];
    dz_[i] = P[5][j];
    g_[i] = P[6][j];
    rcl_[i] = P[7][j];
    plen[i] = std::sqrt(dx_[i] * dx_[i] + dy_[i] * dy_[i] + dz_[i] * dz_[i]);
  }
  // Centres, radii and moments, a level at a time from the leaves up: a leaf from its pieces in
  // tree order; a parent's box, rc_max, sum |alpha| and moments from its children's (the moments
  // shifted from each child's centre Xc to the parent's X, t = Xc - X, y = yc + t: A += Ac + M0c x
  // t, B += Bc + M0c t^T, S_q += Sc_q + Bc_q. t^T + t Bc_q.^T + M0c_q t t^T, exact), its radius
  // from its pieces (exact, not a bound over the children's).
  moments_.assign(nodes_.size() * kMoments, 0.0);
  std::vector<std::array<double, 6>>& box = w.box;
  box.resize(nodes_.size());
  for (std::size_t lv = level_begin.size() - 1; lv-- > 0;) {
    for (std::size_t k = level_begin[lv]; k < level_begin[lv + 1]; ++k) {
      Node& nd = nodes_[k];
      double* m = moments_.data() + k * kMoments;
      std::array<double, 6>& bx = box[k];  // lo x, y, z, hi x, y, z
      bx = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      if (nd.children == 0) {
        for (std::size_t j = nd.begin; j < nd.end; ++j) {
          const double a[3] = {ax_[j], ay_[j], az_[j]};
          const double d[3] = {dx_[j], dy_[j], dz_[j]};
          for (std::size_t q = 0; q < 3; ++q) {
            bx[q] = std::min({bx[q], a[q], a[q] + d[q]});
            bx[3 + q] = std::max({bx[3 + q], a[q], a[q] + d[q]});
          }
        }
      } else {
        for (std::size_t c = nd.child; c < nd.child + nd.children; ++c) {
          for (std::size_t q = 0; q < 3; ++q) {
            bx[q] = std::min(bx[q], box[c][q]);
            bx[3 + q] = std::max(bx[3 + q], box[c][3 + q]);
          }
        }
      }
      nd.cx = 0.5 * (bx[0] + bx[3]);
      nd.cy = 0.5 * (bx[1] + bx[4]);
      nd.cz = 0.5 * (bx[2] + bx[5]);
      if (nd.children == 0) {
        double rho = 0.0, rc = 0.0, aa = 0.0;
        for (std::size_t j = nd.begin; j < nd.end; ++j) {
          const double d[3] = {dx_[j], dy_[j], dz_[j]};
          const double y[3] = {ax_[j] + 0.5 * d[0] - nd.cx, ay_[j] + 0.5 * d[1] - nd.cy,
                               az_[j] + 0.5 * d[2] - nd.cz};
          const double l = plen[j];
          rho = std::max(rho, std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]) + 0.5 * l);
          rc = std::max(rc, std::sqrt(rcl_[j]) / l);
          aa += std::abs(g_[j]) * l;
          const double al[3] = {g_[j] * d[0], g_[j] * d[1], g_[j] * d[2]};
          for (int q = 0; q < 3; ++q)
            m[q] += al[q];
          m[3] += al[1] * y[2] - al[2] * y[1];
          m[4] += al[2] * y[0] - al[0] * y[2];
          m[5] += al[0] * y[1] - al[1] * y[0];
          for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b)
              m[6 + 3 * a + b] += al[a] * y[b];
          }
          // second moments <y y^T> = y y^T + d d^T / 12, upper triangle xx xy xz yy yz zz
          const double yy[6] = {y[0] * y[0] + d[0] * d[0] / 12.0, y[0] * y[1] + d[0] * d[1] / 12.0,
                                y[0] * y[2] + d[0] * d[2] / 12.0, y[1] * y[1] + d[1] * d[1] / 12.0,
                                y[1] * y[2] + d[1] * d[2] / 12.0, y[2] * y[2] + d[2] * d[2] / 12.0};
          for (int q = 0; q < 3; ++q) {
            for (int s = 0; s < 6; ++s)
              m[15 + 6 * q + s] += al[q] * yy[s];
          }
        }
        nd.radius = rho;
        nd.rc_max = rc;
        nd.alpha_abs = aa;
        continue;
      }
      double rho = 0.0;
      for (std::size_t j = nd.begin; j < nd.end; ++j) {
        const double y[3] = {ax_[j] + 0.5 * dx_[j] - nd.cx, ay_[j] + 0.5 * dy_[j] - nd.cy,
                             az_[j] + 0.5 * dz_[j] - nd.cz};
        rho = std::max(rho, std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]) + 0.5 * plen[j]);
      }
      nd.radius = rho;
      double rc = 0.0, aa = 0.0;
      static constexpr int kUpper[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
      for (std::size_t c = nd.child; c < nd.child + nd.children; ++c) {
        const Node& ch = nodes_[c];
        rc = std::max(rc, ch.rc_max);
        aa += ch.alpha_abs;
        const double* mc = moments_.data() + c * kMoments;
        const double t[3] = {ch.cx - nd.cx, ch.cy - nd.cy, ch.cz - nd.cz};
        const double* M0 = mc;
        const double* B = mc + 6;  // B[3 a + b] = sum alpha_a y_b
        for (int q = 0; q < 3; ++q)
          m[q] += M0[q];
        m[3] += mc[3] + (M0[1] * t[2] - M0[2] * t[1]);
        m[4] += mc[4] + (M0[2] * t[0] - M0[0] * t[2]);
        m[5] += mc[5] + (M0[0] * t[1] - M0[1] * t[0]);
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b)
            m[6 + 3 * a + b] += B[3 * a + b] + M0[a] * t[b];
        }
        for (int q = 0; q < 3; ++q) {
          for (int s = 0; s < 6; ++s) {
            const int a = kUpper[s][0], b = kUpper[s][1];
            m[15 + 6 * q + s] += mc[15 + 6 * q + s] + B[3 * q + a] * t[b] + t[a] * B[3 * q + b] +
                                 M0[q] * t[a] * t[b];
          }
        }
      }
      nd.rc_max = rc;
      nd.alpha_abs = aa;
    }
  }
  // the strength criterion's reference: the median of |alpha| / rho^2 over the leaves
  std::vector<double>& sv = w.sorted;
  sv.clear();
  for (const Node& nd : nodes_) {
    if (nd.children == 0 && nd.radius > 0.0) sv.push_back(nd.alpha_abs / (nd.radius * nd.radius));
  }
  if (sv.empty()) {
    strength_ref_ = 0.0;
  } else {
    const auto mid = sv.begin() + static_cast<std::ptrdiff_t>(sv.size() / 2);
    std::nth_element(sv.begin(), mid, sv.end());
    strength_ref_ = *mid;
  }
  stats_.build_seconds += seconds_since(t0);
}

TreeSum::Opening TreeSum::opening(double theta, OpeningCriterion criterion) const {
  if (criterion == OpeningCriterion::kGeometric)
    return {theta, std::numeric_limits<double>::infinity()};
  const double p = opt_.order;
  const double gap = 1.0 - theta;
  const double eps = gap > 0.0 ? strength_ref_ * (p + 2.0) * std::pow(theta, p + 3.0) / (gap * gap)
                               : std::numeric_limits<double>::infinity();
  return {std::min(opt_.theta_max, 1.5 * theta), eps};
}

bool TreeSum::accepted(const Node& nd, double dist, const Opening& op) const {
  if (!(nd.radius + opt_.core_factor * nd.rc_max < op.ratio * dist)) return false;
  if (op.eps == std::numeric_limits<double>::infinity()) return true;
  // the truncation term of the cell's bound E_c at the group's nearest distance (file comment)
  const double q = nd.radius / dist, D = dist - nd.radius;
  double qp = q;
  for (int k = 0; k < opt_.order; ++k)
    qp *= q;
  return nd.alpha_abs * (opt_.order + 2.0) * qp < op.eps * D * D;
}

void TreeSum::make_lists(const double lo[3], const double hi[3],
                         const std::vector<std::size_t>& start, const Opening& op, Lists& l) const {
  l.far.clear();
  l.near.clear();
  std::vector<std::size_t>& stack = l.stack;
  stack.clear();
  for (std::size_t q = start.size(); q-- > 0;)
    stack.push_back(start[q]);
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    const Node& nd = nodes_[k];
    const double dist = box_distance(lo, hi, nd.cx, nd.cy, nd.cz);
    if (accepted(nd, dist, op)) {
      l.far.push_back(k);
    } else if (nd.children == 0) {
      l.near.push_back(k);
    } else {
      // pushed in reverse so that the children are visited in their stored order
      for (std::size_t q = nd.children; q-- > 0;)
        stack.push_back(nd.child + q);
    }
  }
}

void TreeSum::make_local_lists(const double Y[3], double r_t, const double lo[3],
                               const double hi[3], const std::vector<std::size_t>& start,
                               double theta, Lists& l) const {
  l.far.clear();
  l.near.clear();
  std::vector<std::size_t>& stack = l.stack;
  stack.clear();
  for (std::size_t q = start.size(); q-- > 0;)
    stack.push_back(start[q]);
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    const Node& nd = nodes_[k];
    const double dc = std::sqrt((Y[0] - nd.cx) * (Y[0] - nd.cx) + (Y[1] - nd.cy) * (Y[1] - nd.cy) +
                                (Y[2] - nd.cz) * (Y[2] - nd.cz));
    const double dist = box_distance(lo, hi, nd.cx, nd.cy, nd.cz);
    const double rr = nd.radius + opt_.core_factor * nd.rc_max;
    if (rr + r_t < theta * dc) {
      l.far.push_back(k);  // into the local expansion
    } else if (nd.children == 0 || rr < theta * dist || rr <= r_t) {
      // a leaf, geometrically accepted by every group, or smaller than the target cell: the
      // groups take it from here, by their own criterion (a larger cell is split here, so that
      // its children may enter the expansion)
      l.near.push_back(k);
    } else {
      for (std::size_t q = nd.children; q-- > 0;)
        stack.push_back(nd.child + q);
    }
  }
}

double TreeSum::add_velocities(const double* x, const double* y, const double* z, std::size_t n,
                               Eigen::Matrix3Xd& u, int threads) const {
  return sum(x, y, z, n, u, threads, opt_.theta, opt_.criterion);
}

double TreeSum::add_velocities_accurate(const double* x, const double* y, const double* z,
                                        std::size_t n, Eigen::Matrix3Xd& u, int threads) const {
  // the geometric criterion: at small theta the strength criterion saves little work for a
  // larger error (TreeCode.StrengthCriterionTakesLessWorkForTheSameError), and these velocities
  // enter the loads directly
  return opt_.theta_accurate > 0.0
             ? sum(x, y, z, n, u, threads, opt_.theta_accurate, OpeningCriterion::kGeometric)
             : exact_sum(x, y, z, n, u, threads);
}

double TreeSum::exact_sum(const double* x, const double* y, const double* z, std::size_t n,
                          Eigen::Matrix3Xd& u, int threads) const {
  if (n == 0 || n_ == 0) return 0.0;
  const auto t0 = clock_type::now();
  const double* src[8] = {ax_.data(), ay_.data(), az_.data(), dx_.data(),
                          dy_.data(), dz_.data(), g_.data(),  rcl_.data()};
  // a few targets per chunk: the load points are about a hundred, the pieces tens of thousands
  constexpr std::size_t kChunk = 4;
  const long chunks = static_cast<long>((n + kChunk - 1) / kChunk);
  std::vector<std::size_t>& all = scratch_.all;
  all.resize(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  double* out = u.data();
#ifdef VAWT_HAVE_OPENMP
  const int nt = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for num_threads(nt) schedule(static)
#endif
  for (long c = 0; c < chunks; ++c) {
    const std::size_t i0 = static_cast<std::size_t>(c) * kChunk;
    eval_group(src, n_, nullptr, 0, 0, opt_.order, all.data() + i0, std::min(kChunk, n - i0), x, y,
               z, out);
  }
  (void)threads;
  const double pairs = static_cast<double>(n) * static_cast<double>(n_);
  stats_.pairs += pairs;
  stats_.sum_seconds += seconds_since(t0);
  return pairs;
}

double TreeSum::sum(const double* x, const double* y, const double* z, std::size_t n,
                    Eigen::Matrix3Xd& u, int threads, double theta,
                    OpeningCriterion criterion) const {
  if (n == 0 || n_ == 0) return 0.0;
  const auto t0 = clock_type::now();
  std::vector<std::size_t>& order = scratch_.order;
  morton_order(x, y, z, n, scratch_.key, order);
  const Opening op = opening(theta, criterion);
  const std::size_t G = opt_.group_size;
  // Target cells: runs of consecutive targets in Morton order, a group (G targets) at the finest
  // level, kFanout groups (then kFanout cells) at each level above, up to local_size targets (the
  // top cells, one per OpenMP task; a top cell of one group when local_size is 0: no local
  // expansions).
  const std::size_t Gn = opt_.near_group > 0 ? std::min(opt_.near_group, G) : G;
  std::size_t C = G;
  int levels = 0;
  while (opt_.local_size > 0 && C * kFanout <= opt_.local_size) {
    C *= kFanout;
    ++levels;
  }
  const long chunks = static_cast<long>((n + C - 1) / C);
  double* out = u.data();
  double pairs = 0.0, expansions = 0.0;
  static_assert(kFarFields == 3 + kMoments, "the far buffer holds the centre and the moments");
  const double* src[8] = {ax_.data(), ay_.data(), az_.data(), dx_.data(),
                          dy_.data(), dz_.data(), g_.data(),  rcl_.data()};
  auto box_of = [&](std::size_t i0, std::size_t i1, double lo[3], double hi[3]) {
    target_box(order, x, y, z, i0, i1, lo, hi);
  };
#ifdef VAWT_HAVE_OPENMP
  const int nt = threads > 0 ? threads : omp_get_max_threads();
#else
  const int nt = 1;
#endif
  if (thread_scratch_.size() < static_cast<std::size_t>(nt))
    thread_scratch_.resize(static_cast<std::size_t>(nt));
#ifdef VAWT_HAVE_OPENMP
#pragma omp parallel num_threads(nt) reduction(+ : pairs, expansions)
#endif
  {
#ifdef VAWT_HAVE_OPENMP
    ThreadScratch& buf = thread_scratch_[static_cast<std::size_t>(omp_get_thread_num())];
#else
    ThreadScratch& buf = thread_scratch_[0];
#endif
    Lists& l = buf.l;
    Lists& l2 = buf.l2;
    std::vector<Lists>& cl = buf.cl;
    cl.resize(static_cast<std::size_t>(levels) + 1);
    const double* gathered[8];
    // the cells `cells` into the far buffer from position at on (field k at f + k cap)
    auto fill_far = [&](const std::vector<std::size_t>& cells, std::size_t at) {
      double* f = buf.far.data();
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const Node& nd = nodes_[cells[c]];
        f[kCx * buf.cap + at + c] = nd.cx;
        f[kCy * buf.cap + at + c] = nd.cy;
        f[kCz * buf.cap + at + c] = nd.cz;
        const double* mo = moments_.data() + cells[c] * kMoments;
        for (std::size_t q = 0; q < kMoments; ++q)
          f[(kM0 + q) * buf.cap + at + c] = mo[q];
      }
    };
    // A group: its lists from the cells `start`; its far cells summed per target by their
    // expansions; its near leaves split once more for each near group (Gn targets): the leaves a
    // near group accepts join its far cells, the rest is summed directly; then the local
    // expansion L about Y (when given) evaluated at its targets.
    auto group = [&](std::size_t i0, std::size_t i1, const std::vector<std::size_t>& start,
                     const Jet* L, const double* Y) {
      double lo[3], hi[3];
      box_of(i0, i1, lo, hi);
      make_lists(lo, hi, start, op, l);
      const std::size_t nf = l.far.size();
      const std::size_t cap = nf + l.near.size();
      if (buf.cap < cap) {
        buf.cap = cap;
        buf.far.resize(kFarFields * cap);
      }
      fill_far(l.far, 0);
      for (std::size_t j0 = i0; j0 < i1; j0 += Gn) {
        const std::size_t j1 = std::min(i1, j0 + Gn);
        const Lists* sub = &l;
        if (Gn < G) {
          box_of(j0, j1, lo, hi);
          make_lists(lo, hi, l.near, op, l2);
          fill_far(l2.far, nf);
          sub = &l2;
        }
        const std::size_t ne = sub == &l ? 0 : l2.far.size();
        // the near leaves' segments, gathered in tree order into one contiguous range
        std::size_t m = 0;
        for (std::size_t k : sub->near)
          m += nodes_[k].end - nodes_[k].begin;
        for (int q = 0; q < 8; ++q) {
          std::vector<double>& dst = buf.near[q];
          if (dst.size() < m) dst.resize(m);
          std::size_t at = 0;
          for (std::size_t k : sub->near) {
            std::copy(src[q] + nodes_[k].begin, src[q] + nodes_[k].end, dst.data() + at);
            at += nodes_[k].end - nodes_[k].begin;
          }
          gathered[q] = dst.data();
        }
        eval_group(gathered, m, buf.far.data(), buf.cap, nf + ne, opt_.order, order.data() + j0,
                   j1 - j0, x, y, z, out);
        pairs += static_cast<double>(m) * static_cast<double>(j1 - j0);
        expansions += static_cast<double>((nf + ne) * (j1 - j0));
      }
      if (L != nullptr) {
        for (std::size_t t = i0; t < i1; ++t) {
          const std::size_t i = order[t];
          const double r[3] = {x[i] - Y[0], y[i] - Y[1], z[i] - Y[2]};
          for (std::size_t a = 0; a < 3; ++a)
            out[3 * i + a] += evaluate(L[a], r[0], r[1], r[2]);
        }
      }
    };
    // A target cell of `size` targets at depth `depth`: its local expansion (the parent's, Lp
    // about Yp, shifted to its centre Y, plus its own cells'), then its sub-cells or groups.
    auto cell = [&](auto& self, std::size_t c0, std::size_t c1, std::size_t size, std::size_t depth,
                    const std::vector<std::size_t>& start, const Jet* Lp,
                    const double* Yp) -> void {
      if (size == G) {
        group(c0, c1, start, Lp, Yp);
        return;
      }
      double lo[3], hi[3], Y[3];
      box_of(c0, c1, lo, hi);
      double r_t = 0.0;
      for (int a = 0; a < 3; ++a)
        Y[a] = 0.5 * (lo[a] + hi[a]);
      for (std::size_t t = c0; t < c1; ++t) {
        const std::size_t i = order[t];
        r_t =
            std::max(r_t, std::sqrt((x[i] - Y[0]) * (x[i] - Y[0]) + (y[i] - Y[1]) * (y[i] - Y[1]) +
                                    (z[i] - Y[2]) * (z[i] - Y[2])));
      }
      Lists& cd = cl[depth];
      make_local_lists(Y, r_t, lo, hi, start, theta, cd);
      Jet L[3];
      if (Lp != nullptr) {
        for (int a = 0; a < 3; ++a)
          L[a] = shift(Lp[a], Y[0] - Yp[0], Y[1] - Yp[1], Y[2] - Yp[2]);
      }
      for (std::size_t k : cd.far) {
        const Node& nd = nodes_[k];
        Jet R[3];
        R[0].v = Y[0] - nd.cx;
        R[1].v = Y[1] - nd.cy;
        R[2].v = Y[2] - nd.cz;
        for (int a = 0; a < 3; ++a)
          R[a].g[a] = 1.0;
        Jet v[3];
        const double* mo = moments_.data() + k * kMoments;
        if (opt_.order == 0) {
          expansion<0>(R[0], R[1], R[2], mo, v[0], v[1], v[2]);
        } else if (opt_.order == 1) {
          expansion<1>(R[0], R[1], R[2], mo, v[0], v[1], v[2]);
        } else {
          expansion<2>(R[0], R[1], R[2], mo, v[0], v[1], v[2]);
        }
        for (int a = 0; a < 3; ++a)
          L[a] = L[a] + v[a];
      }
      expansions += static_cast<double>(cd.far.size());
      const bool has = Lp != nullptr || !cd.far.empty();
      const std::size_t sub = size / kFanout;
      for (std::size_t s0 = c0; s0 < c1; s0 += sub)
        self(self, s0, std::min(c1, s0 + sub), sub, depth + 1, cd.near, has ? L : nullptr, Y);
    };
    const std::vector<std::size_t> root(1, 0);
#ifdef VAWT_HAVE_OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
    for (long ci = 0; ci < chunks; ++ci) {
      const std::size_t c0 = static_cast<std::size_t>(ci) * C;
      cell(cell, c0, std::min(n, c0 + C), C, 0, root, nullptr, nullptr);
    }
  }
  (void)threads;
  stats_.pairs += pairs;
  stats_.expansions += expansions;
  stats_.sum_seconds += seconds_since(t0);
  return pairs + expansions;
}

std::vector<double> TreeSum::error_bound(const double* x, const double* y, const double* z,
                                         std::size_t n) const {
  std::vector<double> e(n, 0.0);
  if (n == 0 || n_ == 0) return e;
  const double p = opt_.order;
  // the groups, near groups and lists of add_velocities (without local expansions)
  std::vector<std::size_t>& order = scratch_.order;
  morton_order(x, y, z, n, scratch_.key, order);
  const Opening op = opening(opt_.theta, opt_.criterion);
  const std::size_t G = opt_.group_size;
  const std::size_t Gn = opt_.near_group > 0 ? std::min(opt_.near_group, G) : G;
  auto box_of = [&](std::size_t i0, std::size_t i1, double lo[3], double hi[3]) {
    target_box(order, x, y, z, i0, i1, lo, hi);
  };
  auto add = [&](std::size_t i, const std::vector<std::size_t>& cells) {
    for (std::size_t k : cells) {
      const Node& nd = nodes_[k];
      const double r = std::sqrt((x[i] - nd.cx) * (x[i] - nd.cx) + (y[i] - nd.cy) * (y[i] - nd.cy) +
                                 (z[i] - nd.cz) * (z[i] - nd.cz));
      const double D = r - nd.radius;
      e[i] += nd.alpha_abs *
              ((p + 2.0) * std::pow(nd.radius / r, p + 1.0) / (D * D) + nd.rc_max / (D * D * D));
    }
  };
  Lists l, l2;
  const std::vector<std::size_t> root(1, 0);
  for (std::size_t i0 = 0; i0 < n; i0 += G) {
    const std::size_t i1 = std::min(n, i0 + G);
    double lo[3], hi[3];
    box_of(i0, i1, lo, hi);
    make_lists(lo, hi, root, op, l);
    for (std::size_t j0 = i0; j0 < i1; j0 += Gn) {
      const std::size_t j1 = std::min(i1, j0 + Gn);
      l2.far.clear();
      if (Gn < G) {
        box_of(j0, j1, lo, hi);
        make_lists(lo, hi, l.near, op, l2);
      }
      for (std::size_t t = j0; t < j1; ++t) {
        add(order[t], l.far);
        add(order[t], l2.far);
      }
    }
  }
  return e;
}

std::unique_ptr<FarField> make_far_field(const AeroParams& params) {
  if (params.wake_sum == WakeSum::kTree) {
    TreeOptions o;
    o.theta = params.wake_theta;
    o.theta_accurate = params.wake_theta_loads;
    return std::make_unique<TreeSum>(o);
  }
  return std::make_unique<DirectSum>();
}

}  // namespace vawt::aero
