// SPDX-License-Identifier: AGPL-3.0-or-later
// Mean value interpolation inside a closed triangle mesh (Ju, Schaefer and Warren, "Mean value
// coordinates for closed triangular meshes", SIGGRAPH 2005), evaluated with a tree so that one
// point costs O(log n) triangles instead of all n: the interior points of a C-poly get their
// template positions from it (CrossVolDomainImage.h).
//
// The mean value interpolant of the piecewise-linear values f on the surface S is
//   F(x) = I_f(x) / I_1(x),  I_f(x) = integral over S of f(y) n(y).(y - x) / |y - x|^4 dA(y)
// (the mean over the directions from x of f at the surface, weighted by 1 / distance, written on
// the surface: the solid angle element is n.(y - x) / |y - x|^3 dA). Ju et al.'s closed form
// integrates one triangle exactly; the sum over the triangles is what costs.
//
// Decisions:
// - Near triangles exactly (Ju et al.'s closed form, with their cases for x on a triangle, on its
//   plane outside it and at a vertex); a cluster of triangles seen from x under a small angle
//   (its radius over its distance below `openingRatio`) by the first three terms of the
//   kernel's Taylor expansion about the cluster's centre: per channel (1, f_x, f_y, f_z) a
//   moment vector, a moment matrix and the third moments (reduced to a vector and a cubic
//   form's ten coefficients), whose error falls as the cube of that ratio. With openingRatio = 0
//   every triangle is exact, and the result agrees with vtkMeanValueCoordinatesInterpolator to
//   rounding (tested).
// - Why not VTK's vtkMeanValueCoordinatesInterpolator (which the issue names): it sums every
//   triangle for every point, O(points x triangles) per C-poly. Measured: one domain image of
//   the hand with 21 anchors (1.1M decomposed tets) took 226 s on this machine (under load), the
//   eight's source image (48 anchors, 703k tets) 41-67 s; with this tree the eight's takes 8.5 s
//   (the same machine and load). Per point on a 28,738-triangle hand surface: 3.4 ms for VTK's
//   kind of exact sum as first written here, 2.2 ms with the sines from the half-chords (no
//   trigonometric calls but the three arcsines), 78 us with the tree at the old default ratio
//   (0.2, first order; on the 17,280-triangle hand below, 100 us).
// - Default openingRatio 0.35 with the second-order term (2026-12-24). Measured on a TetGen mesh
//   of the hand (TestMeanValueInterpolation's, 17,280 triangles) with non-linear values spanning
//   about 3 units, against the exact sum: the largest error over its 1,534 inside points, and
//   the time per point.
//     ratio                     0.2     0.25    0.3     0.35    0.4     0.5
//     first order (before)      7.7e-4  1.8e-3  2.8e-3  4.6e-3  7.3e-3  1.3e-2
//     us per point              100     68      49      38      30      19
//     with the second order     5.1e-5  1.2e-4  2.3e-4  5.1e-4  9.2e-4  2.4e-3
//     us per point              111     75      56      42      34      22
//   So 0.35 is both more accurate than the old default (0.2, first order) and 2.4 times
//   faster. In the MVC warp (the hand with 21 anchors into its bent copy, 503k / 598k tets,
//   stretched; two threads), the two domain images' mean value coordinates took 1.84 + 2.44 s
//   before and 1.09 + 1.43 s after. Their inverted tets went 2,125 / 2,631 -> 2,127 / 2,629,
//   and the warp's L2 stretch mean 1.05342 -> 1.05333. On the eight with 48 anchors into its
//   copy bent by 0.6 rad (213k / 207k tets): 0.64 + 0.60 s -> 0.43 + 0.40 s, L2 mean 1.16606
//   -> 1.16443. (The composed warp's folds, and the time its untangling takes, change by
//   chance with any change of the images: LocalUntangling.h.) Before, with the first order at
//   0.2 against the exact sum on cube -> larger sphere, the inverted MVC tets (903 / 252
//   against 904 / 253 exact) and the warp's L2 stretch (1.07765 / 3.55265 against 1.07763 /
//   3.55264) did not change measurably.
// - Tree: a bounding-volume tree over the triangles (median split of their centroids along the
//   longest axis, leaves of at most 8 triangles), each node with its centre (the area-weighted
//   centroid of its triangles), its radius (the farthest triangle vertex from the centre) and
//   its moments. Built once per surface and read-only after that, so points are evaluated in
//   parallel. Ju et al.'s closed form gives twice the integral above, so the moments count twice.
//   Each node's moments are summed from its own triangles (O(n log n) for the tree): with the
//   third moments a node takes 848 bytes instead of 432 and a tree of 88,928 triangles builds
//   in 334 ms instead of 134 (a reviewer's measurement), which the warp's figures above
//   include. Moments combined from the children's would build it in O(n); not worth it yet.
// - A triangle seen edge-on from x (|det(u_0, u_1, u_2)| < 1e-12 for the unit directions to its
//   corners, x not on it) adds nothing: there Ju et al.'s formula divides rounding noise by a
//   vanishing s_i (on the eight one such triangle gave a weight sum of -2.8e10 where VTK's
//   interpolant is fine; tested).
#pragma once

#include "Types.h"

#include <vector>

namespace crossvol
{
class MeanValueInterpolator
{
public:
  static constexpr double DefaultOpeningRatio = 0.35;

  /// A closed surface: `triangles` over `points`, consistently oriented (either way), and one
  /// value per point.
  MeanValueInterpolator(std::vector<Vec3> points, std::vector<Triangle> triangles, std::vector<Vec3> values,
    double openingRatio = DefaultOpeningRatio);

  /// The interpolant at x. Returns false when the weights are degenerate (their sum is not
  /// positive and finite, e.g. x outside the surface or a surface that is not closed), with
  /// weightSum set to that sum (I_1(x): 4 pi at the centre of a unit sphere; infinite when x lies
  /// on the surface).
  bool interpolate(const Vec3& x, Vec3& value, double* weightSum = nullptr) const;

  std::size_t numberOfNodes() const { return Nodes.size(); }

private:
  struct Moments
  {
    std::array<Vec3, 4> first;                  ///< per channel: sum of n_T * integral of f over T
    std::array<std::array<double, 9>, 4> second; ///< per channel: sum of n_T (integral of f (y - c))^T, row-major
    /// Per channel, the third moments T_ijk = sum of n_i integral of f (y - c)_j (y - c)_k,
    /// reduced to what the kernel's second-order term reads: the vector with components
    /// 2 sum_i T_iik + sum_j T_kjj, and the ten coefficients of the cubic form r_i r_j r_k
    /// T_ijk (order: r0^3, r1^3, r2^3, r0^2 r1, r0^2 r2, r1^2 r0, r1^2 r2, r2^2 r0, r2^2 r1,
    /// r0 r1 r2).
    std::array<Vec3, 4> thirdTrace;
    std::array<std::array<double, 10>, 4> thirdCubic;
  };
  struct Node
  {
    Vec3 centre{ 0, 0, 0 };
    double radius = 0;
    Id firstTriangle = 0, triangleCount = 0; ///< in Order
    Id children[2] = { InvalidId, InvalidId };
    Moments moments;
  };

  Id build(Id first, Id count, std::vector<Vec3>& centroids, int depth);
  void computeMoments(Node& node) const;

  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  std::vector<Vec3> Values;
  std::vector<Id> Order; ///< triangle ids, grouped by leaf
  std::vector<Node> Nodes;
  double OpeningRatio;
};
} // namespace crossvol
