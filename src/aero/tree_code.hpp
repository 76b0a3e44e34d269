#pragma once
/// \file
/// A Barnes-Hut tree code for the far-field Biot-Savart sum (aero/far_field.hpp), the accelerated
/// alternative to DirectSum.
///
/// Sources: the filaments of a FilamentSet, segment j from a_j to a_j + d_j with g_j = Gamma_j /
/// (4 pi), centre c_j = a_j + d_j / 2, core rc_j. Far from the segment its velocity is that of a
/// line of vortex elements, u(P) = g_j d_j x <K(P - c_j - s d_j)>_s, K(R) = R / |R|^3, s uniform
/// on [-1/2, 1/2] (SPEC.md §3 eq. 3.13, the Vatistas core dropped: see the bound below).
///
/// Pieces: a segment longer than `split` times the set's median length is cut into equal pieces
/// first (a real wake's old filaments stretch: on the 17-m reference run after 10 revolutions the
/// median is 2.8 m and the longest 36 m, and a long segment makes its cell's radius large and its
/// near field wide). Exact: the regularized kernel of a straight segment is the sum of its
/// pieces', its Vatistas factor 1 / sqrt(1 + (rc/h)^4) depending on the distance h to the line
/// alone (with rcl = rc^2 |d|^2 per piece). The tree below holds the pieces.
///
/// Octree: over the segment centres, rebuilt at every build() (a step), cells split into octants
/// until a cell holds at most `leaf_size` segments; the segments are stored permuted in tree order
/// so that a cell is a contiguous range. Each cell has a centre X (of the box of its segments'
/// end points), a radius rho (every point of its segments within rho of X), the largest core
/// rc_max, and the moments of its vector strengths alpha_j = g_j d_j about X, y_j = c_j - X:
///     order 0: M0 = sum alpha_j                                  (monopole)
///     order 1: B = sum alpha_j y_j^T                             (dipole; A_i = eps_ijk B_jk)
///     order 2: S_k = sum alpha_jk (y_j y_j^T + d_j d_j^T / 12)   (quadrupole, k = x, y, z)
/// and, with R = P - X, r = |R|, the Taylor series of K(R - y) gives
///     u = M0 x R / r^3 - A / r^3 + 3 (B R) x R / r^5
///         + 1/2 sum_k e_k x ([-6 S_k R - 3 tr(S_k) R] / r^5 + 15 R (R.S_k R) / r^7).
///
/// Opening criterion: a cell is summed by its expansion for a group of targets (nearby targets,
/// grouped in Morton order, `group_size` at a time, with their bounding box) if
///     rho + c rc_max < theta_g dist,   dist = distance from X to the group's box, c = core_factor
///     = 2,
/// and, with the strength criterion (`criterion`, the default), if also the truncation term of its
/// error bound at dist (E_c below, its first term) is under
///     eps = s (p + 2) theta^(p+3) / (1 - theta)^2,   s = the median of |alpha|_c / rho^2 over the
///     leaves,
/// i.e. the bound of a cell of the median strength at the geometric limit rho = theta dist; then
/// theta_g = min(theta_max, 1.5 theta): a weak cell may be taken from nearer than theta allows,
/// by at most 1.5 times the geometric ratio (at the default 0.85 the cap 0.95 binds; below it
/// the factor keeps a small theta a small geometric ratio). The geometric criterion (Barnes-Hut
/// with the core term) takes theta_g = theta alone. The median (over the leaves, of |alpha| /
/// rho^2; a few small leaves cannot move it) was measured against the mean: on the two wakes of
/// the test below at theta 0.85 it gives smaller largest and rms errors for the same work
/// (VDART3 8.1e-3 and 3.7e-3 against 8.9e-3 and 4.1e-3, the 17-m 1.52e-2 and 8.5e-3 against
/// 1.58e-2 and 8.9e-3); on the 17-m reference wake at 0.8, the median, the mean and sum |alpha|
/// / sum rho^2 gave rms errors 5.8e-3, 6.2e-3, 6.5e-3 for 0.117, 0.112, 0.115 s. Otherwise the
/// cell's children are visited; a leaf that is not accepted is summed directly with the regularized
/// kernel of aero/biot_savart_kernel.hpp. theta = 0 accepts nothing: the direct sum in another
/// order (equal to round-off). The strength term lets weak cells (an old wake's, a blade root's) be
/// summed from nearer and keeps strong ones (the tip vortices, the newest rows) farther: on a 17-m
/// and a VDART3 wake at theta 0.85 it takes 8 % and 14 % less work than the geometric criterion,
/// with smaller largest and rms errors
/// (TreeCode.StrengthCriterionTakesLessWorkForTheSameError). The core term keeps the cores'
/// smoothing out of the expansions where cores are large for the wake's spacing: without it (c = 0)
/// the error on a VDART3 wake at theta 0.6 is 2.3e-2 of the largest velocity against 8.6e-4 with it
/// (geometric criterion). Local expansions (below, off by default) take cells into a target cell's
/// expansion by the geometric criterion; the cells they pass on to the groups are tested by each
/// group's criterion.
///
/// Evaluation: per group, the near leaves are opened once more for each near group of
/// `near_group` targets (the next ones in Morton order, with their own box): the leaves a near
/// group accepts join the group's far cells, the rest are gathered into one contiguous buffer (the
/// gather shared by the near group's targets); the far cells' centres and moments go into one
/// array per field (shared by the group), so that each target runs one long SIMD loop over each
/// (the direct sum's kernel, aero/biot_savart_kernel.hpp, and a SIMD loop over the expansions).
/// Small near groups shrink the near field (a box of 8 targets is closer to each of them than a
/// box of 32: 32 % fewer pair evaluations on the 17-m reference wake after 10 revolutions) but
/// add per-target expansions and gathers: measured about even at leaf 32, 4 % faster at leaf 64
/// (BENCHMARKS.md, one thread, loaded machine); leaves of 48-64 against 24 save 8 % (the
/// build and the traversal shorter, the near field a little larger).
///
/// Local expansions (optional, local_size > 0; off by default: measured not to pay, below): the
/// targets in Morton order form a hierarchy of target cells (a group, kFanout groups, ...; top
/// cells of at most local_size targets, one OpenMP task each). A source cell with
///     rho + c rc_max + r_t < theta |X - Y|     (Y, r_t: the target cell's box centre and radius)
/// enters the target cell's local expansion: the second-order Taylor polynomial of its
/// expansion's velocity about Y, exact to that order (the expansion formula evaluated on
/// truncated Taylor arithmetic, Jet in tree_code.cpp), shifted exactly to each sub-cell's centre
/// and evaluated at the targets. Source cells that are leaves, accepted by the whole box or no
/// larger than r_t are passed to the sub-cells, larger ones are opened. Its error is that of the
/// expansion plus the Taylor remainder, of order (r_t / |X - Y|)^3; error_bound() does not cover
/// it. Why it does not pay here: one cell's local expansion costs about 40 SIMD expansion
/// evaluations (estimated from the operation count: scalar arithmetic on 10-term polynomials),
/// and on a wake sheet most far cells are leaves just outside a group's near field, accepted by
/// the group but not by a target cell large enough to share the cost.
///
/// Error bound (per target, of the velocity): each accepted cell adds at most
///     E_c = |alpha|_c [(p + 2) (rho/r)^(p+1) / (r - rho)^2 + rc_max / (r - rho)^3],
/// |alpha|_c = sum |alpha_j|, p the order: the first term is Salmon and Warren's bound on the
/// truncation of an order-p multipole expansion of the gradient of 1/r (J. Comput. Phys. 111
/// (1994) 136, eq. 8, with B_n <= |alpha| rho^n), the second bounds the Vatistas core dropped in
/// the far field (|u_plain - u_reg| <= |u_plain| min(1, rc^2/h^2) and |u_plain| <= g L h / D^3
/// for a segment at distance >= D give g L rc / D^3). With the geometric criterion, rho / r <
/// theta, so the bound falls like theta^(p+1); with the strength criterion each accepted cell's
/// first term is below eps at the group's nearest distance. error_bound() sums it over the
/// accepted cells for each target.
///
/// Threads: OpenMP over target groups (top target cells with local expansions; dynamic schedule);
/// each target's sum is taken by one thread over its lists in tree order, so the result does not
/// depend on the thread count, bit for bit. The build is serial: parallel, by levels, it was
/// measured 1.5x faster on 2 idle cores but 5-8x slower on 2 oversubscribed ones (a level's
/// barrier waits for a descheduled thread: 17-23 s of builds against 2.3-3.5 s serial on the
/// 17-m reference run at load 5). The octree is built a level at a time and the moments from the
/// leaves up: a leaf's summed over its pieces, a parent's its children's shifted to its centre
/// (exact: y = y_c + t, t = X_c - X), its radius taken over its pieces (exact, not the bound over
/// its children's).
///
/// Usage:
///   vawt::aero::TreeSum tree({.theta = 0.5});
///   tree.build(filaments);
///   tree.add_velocities(x, y, z, n, u, threads);
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "aero/biot_savart.hpp"
#include "aero/far_field.hpp"
#include "aero/params.hpp"

namespace vawt::aero {

/// The opening criterion (file comment): geometric (Barnes-Hut with the core term) or weighted by
/// the cell's strength.
enum class OpeningCriterion { kGeometric, kStrength };

struct TreeOptions {
  double theta = 0.5;           ///< opening parameter (0: exact) [-]
  int order = 2;                ///< expansion order p: 0 monopole, 1 + dipole, 2 + quadrupole [-]
  std::size_t leaf_size = 64;   ///< most segments in a leaf [-]
  std::size_t group_size = 32;  ///< targets per traversal group [-]
  /// Targets per near-field group (a group's near leaves opened once more for each; 0: the
  /// group's) [-].
  std::size_t near_group = 8;
  double core_factor = 2.0;  ///< c in the opening criterion rho + c rc_max < theta_g dist [-]
  OpeningCriterion criterion = OpeningCriterion::kStrength;  ///< the file comment's criterion
  /// The strength criterion's largest geometric ratio: theta_g = min(theta_max, 1.5 theta),
  /// clamped to [0, 0.99] (below 1: a cell never holds its targets) [-].
  double theta_max = 0.95;
  /// Segments longer than split x the median length are cut into equal pieces (0: none) [-].
  double split = 2.0;
  /// Targets in a top target cell of the local expansions (0: none; the evaluation section of
  /// the file comment) [-].
  std::size_t local_size = 0;
  /// theta of add_velocities_accurate, for the few targets whose velocities enter the model's
  /// results directly (the blade's load points: AeroParams::wake_theta_loads); 0: the exact sum
  /// over the pieces (each target's sum in tree order, OpenMP over the targets) [-].
  double theta_accurate = 0.3;
};

class TreeSum final : public FarField {
 public:
  explicit TreeSum(TreeOptions opt = {});
  void build(const FilamentSet& filaments) override;
  double add_velocities(const double* x, const double* y, const double* z, std::size_t n,
                        Eigen::Matrix3Xd& u, int threads) const override;
  /// The sum at theta_accurate (TreeOptions), the exact sum over the pieces where it is 0.
  double add_velocities_accurate(const double* x, const double* y, const double* z, std::size_t n,
                                 Eigen::Matrix3Xd& u, int threads) const override;
  std::size_t size() const override { return n_src_; }
  /// The pieces the tree holds (segments after the split) [-].
  std::size_t pieces() const { return n_; }
  std::unique_ptr<FarField> clone() const override { return std::make_unique<TreeSum>(*this); }
  FarFieldStats stats() const override { return stats_; }

  /// The bound E of the file comment at n targets (x, y, z [m]) [m/s], n values.
  std::vector<double> error_bound(const double* x, const double* y, const double* z,
                                  std::size_t n) const;
  const TreeOptions& options() const { return opt_; }
  std::size_t cells() const { return nodes_.size(); }

 private:
  struct Node {
    double cx, cy, cz;         ///< centre X [m]
    double radius;             ///< rho [m]
    double rc_max;             ///< largest core radius [m]
    double alpha_abs;          ///< sum |alpha_j| [m^3/s]
    std::size_t begin, end;    ///< segments [begin, end) in tree order
    std::size_t child = 0;     ///< first child (children contiguous); 0: leaf
    std::size_t children = 0;  ///< number of children
  };
  /// Per group: the accepted cells and the leaves summed directly.
  struct Lists {
    std::vector<std::size_t> far, near, stack;
  };
  static constexpr std::size_t kMoments = 3 + 3 + 9 + 18;  ///< M0, A, B, S_x..S_z (upper, 6 each)
  /// A piece's centre [m] and its index before the octree's permutation.
  struct Item {
    double c[3];
    std::size_t j;
  };
  /// An octree cell's cube: centre [m] and half side [m].
  struct Cube {
    double o[3];
    double h;
  };
  /// Work buffers kept from call to call, so that their memory is reused: allocating the wake's
  /// size afresh at every step costs its page faults (measured on the 17-m reference run at
  /// theta 0.8: 1.3 s of the builds' 2.1 s, BENCHMARKS.md).
  struct Scratch {
    std::vector<double> len, sorted, piece[8], plen;
    std::vector<std::size_t> first, level_begin, order, all;
    std::vector<Item> items, tmp;
    std::vector<Cube> cubes;
    std::vector<std::array<std::size_t, 9>> starts;
    std::vector<std::array<double, 6>> box;
    std::vector<std::pair<std::uint64_t, std::size_t>> key;
  };
  /// One OpenMP thread's buffers in add_velocities: its lists, the gathered near pieces (ax, ay,
  /// az, dx, dy, dz, g, rcl) and the far cells (kFarFields arrays of cap values).
  struct ThreadScratch {
    Lists l, l2;
    std::vector<Lists> cl;
    std::vector<double> near[8], far;
    std::size_t cap = 0;
  };

  /// The opening criterion at one theta: the geometric ratio and the strength bound eps [m/s]
  /// (infinite for the geometric criterion).
  struct Opening {
    double ratio;  ///< theta_g: rho + c rc_max < ratio dist [-]
    double eps;    ///< the bound's truncation term must be below it [m/s]
  };
  Opening opening(double theta, OpeningCriterion criterion) const;
  /// Whether cell nd is summed by its expansion for a group at distance dist [m] from its centre.
  bool accepted(const Node& nd, double dist, const Opening& op) const;
  /// The lists of a group with the box [box_lo, box_hi], its traversal started from the cells
  /// `start` (in order).
  void make_lists(const double box_lo[3], const double box_hi[3],
                  const std::vector<std::size_t>& start, const Opening& op, Lists& l) const;
  /// The lists of a local-expansion cell (centre Y, radius r_t, box [lo, hi]): l.far the cells
  /// taken into its local expansion, l.near the cells where its groups start their traversal.
  void make_local_lists(const double Y[3], double r_t, const double lo[3], const double hi[3],
                        const std::vector<std::size_t>& start, double theta, Lists& l) const;
  /// add_velocities at opening parameter theta by the given criterion.
  double sum(const double* x, const double* y, const double* z, std::size_t n, Eigen::Matrix3Xd& u,
             int threads, double theta, OpeningCriterion criterion) const;
  /// The direct sum over the pieces.
  double exact_sum(const double* x, const double* y, const double* z, std::size_t n,
                   Eigen::Matrix3Xd& u, int threads) const;

  TreeOptions opt_;
  std::size_t n_src_ = 0;                                      ///< filaments given to build()
  std::size_t n_ = 0;                                          ///< pieces in the tree
  std::vector<double> ax_, ay_, az_, dx_, dy_, dz_, g_, rcl_;  ///< tree order, as FilamentSet
  std::vector<Node> nodes_;                                    ///< [0]: root
  std::vector<double> moments_;                                ///< kMoments per node
  mutable Scratch scratch_;
  mutable std::vector<ThreadScratch> thread_scratch_;  ///< one per OpenMP thread
  mutable FarFieldStats stats_;
  double strength_ref_ = 0.0;  ///< the median of |alpha| / rho^2 over the leaves [m/s]
};

/// The far field AeroParams asks for: DirectSum or TreeSum at params.wake_theta.
std::unique_ptr<FarField> make_far_field(const AeroParams& params);

}  // namespace vawt::aero
