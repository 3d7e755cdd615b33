// SPDX-License-Identifier: AGPL-3.0-or-later
// Untangling a tet map with fixed vertices (issue 5): moves the free vertices of a map until no
// tet is inverted: local sweeps (LocalUntangling.h) first, then, for what they leave, Garanzha,
// Kaporin, Kudryavtseva, Protais, Ray and Sokolov, "Foldover-free maps in 50 lines of code"
// (SIGGRAPH 2021).
//
// Per tet, with J the Jacobian of the affine map from the tet's reference shape to its current
// position and D = det J,
//   f_eps(J) = tr(J^T J) / chi(D, eps)^(2/3) + lambda (D^2 + 1) / chi(D, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// and the energy is the reference-volume-weighted mean of f_eps over the tets that have a free
// vertex. chi > 0 for every D once eps > 0, so the energy is finite and smooth on tangled maps
// too; as eps -> 0 it becomes the barrier tr/D^(2/3) + lambda (D^2 + 1) / D of untangled maps.
//
// The energy itself, with its gradient, is in UntanglingEnergy.h.
//
// Decisions:
// - Reference shape (first attempt): each tet's own shape in `reference` (for a domain image: the
// model's own
//   geometry), scaled uniformly so that the reference solid has the volume of the current one
//   (|total signed volume| of `positions`): then D = 1 is reachable on average, and the volume
//   term asks for the model's volume distribution rather than a uniform one.
// - Weights: each tet's reference volume (the energy is an integral over the reference solid).
//   Measured against equal weights on the centred sphere's domain images (148 and 76 inverted
//   MVC tets): volume weights untangle both, equal weights leave 22 and 39 at the bounds.
// - lambda = 1 (default): the shape term (scale-invariant in 3D) and the volume term weigh the
//   same at J = I; the volume term is what pulls D up from 0.
// - eps schedule (the paper's): eps_0 = sqrt(1e-12 + 0.04 min(D_min, 0)^2); after each L-BFGS
//   run, with E the energy after it and E_prev the one before it (same eps),
//   sigma = max(1 - E / E_prev, 0.1), mu = (1 - sigma) chi(D_min, eps), and
//   eps = 2 sqrt(mu (mu - D_min)) while D_min < mu, else 1e-10 (the floor). D_min is over the
//   tets with a free vertex (only those can change).
// - Region: most of a domain image is valid, and a global optimization would move (and cost)
//   all of it. The free vertices within `rings` vertex rings of the inverted tets move, the
//   others are held; if inverted tets remain, the region grows to twice the rings around the
//   remaining ones, and so on until it holds every free vertex (the last, global, stage).
// - Groups: within a region, the free vertices fall into groups that share no tet (separate
//   folds); no tet's energy depends on two groups, so each is untangled on its own, with its own
//   eps schedule and stopping, on its own part of the map (the reference scale stays the whole
//   map's). One schedule for all made every small fold wait for the hardest one. Groups without
//   an inverted tet are left as they are. Measured on cube -> larger sphere (stretched, 2 rings):
//   the two domain images have 24 and 15 groups (the largest 1,258 of 9,650 and 641 of 4,240
//   free vertices) and untangle in 24 s instead of 96 s (same load); the composed warp's 4-ring
//   region is one group of 16,100, no gain there. Each group's result is kept only when it has
//   fewer inverted tets than before it.
// - Stall rule: a group's eps schedule stops when for `stallIterations` (30) eps updates neither
//   has its count of folded tets (det J <= 0, floating point) gone below its best nor has D_min
//   risen by more than 1% above its best. While eps is large the count stays flat and D_min rises,
//   so both are watched. Measured on the eight with 48 anchors (source domain image, no
//   stretching, 703k tets, 26,397 inverted): some groups never untangle, and before this rule each
//   paid the whole 200 x 50 bound (60-125 s) and paid it again after the region doubled.
// - Retry: a group still tangled after its schedule is untangled once more from where it started,
//   with two changes, and the result with fewer inverted tets on the wider part is kept.
//   - Regular reference shapes (ReferenceShapes::Regular in UntanglingEnergy.h: a regular tet of
//     the part's mean reference volume, equal weights). The model's own shapes make slivers of
//     the model mesh dominate: on the eight's largest C-poly (83k tets) the MVC image starts at
//     min det -326 on reference tets of quality ~1e-3, and its group never untangles.
//   - Its sliding points are free to slide (PointFreedom): for a domain image, the curve and
//     patch points next to the group, along their template edge or in their template face. The
//     fixed skeleton image can leave a group no room (free vertices squeezed flat against it,
//     min det -1e-11 for hundreds of updates).
//   Measured on four of the eight's C-polys untangled alone (6.5k-17k tets, 430-539 inverted):
//   model shapes with the skeleton fixed untangle two (35, 37) and leave 49 and 12 in the others
//   (5, 3) after 600 updates; regular shapes with sliding untangle 5 and 3 in 74 and 61 updates
//   but leave 54 in 37. Neither alone does all four; the retry does (145-292 updates each).
//   Sliding points taken by one group's retry are held by the later groups of the region, and
//   each group starts from the positions the earlier groups left, so two groups never move the
//   same point.
// - Local sweeps first (`localSweeps`, LocalUntangling.h; with `localKicks` random kicks when
//   they stall, which the warp and the domain images turn on): per-vertex max-min-volume steps,
//   with the sliding points sliding, are cheap and take most folds; the regions below get what
//   they leave (the fixed-vertex count invertedFixed is taken after them), and the sweeps run
//   again before each larger region, from what the smaller one left. Each run's kicks have
//   their own seed (`localKickSeed` plus the run's index): when a run ends where it started
//   (no kick kept) and the region after it is not kept either, the next run starts from the
//   same positions, and the same seed would repeat its kicks exactly (measured on the hand's
//   composed warp: two runs of 30 kicks, 3 -> 3 in 2,827 sweeps both times). Measured on the eight
//   with 48 anchors (source domain image, no stretching, 703k tets, 26,397 inverted): the
//   regions alone were still untangling after 45 minutes; the sweeps leave 158-518 in 3 s. On
//   cube -> larger sphere the two domain images go from 903 and 255 inverted to 0 and 7 in
//   0.1 s. The warp's untangling turns them off (WarpUntangling.h: they cost its shape).
// - Known limit (measured 2026-12-21): what the sweeps leave on the eight still takes the
//   regions minutes: 46 groups of 20-2,000 free vertices in the first region (518 inverted, 160
//   s), about 3 s each with the stall rule and the retry, and the regions double while any stays
//   tangled (the larger ones cost more: the last holds the whole image). `maxRegions` bounds
//   that; the domain images use it (CrossVolDomainImage.h). On the bent eight (target image,
//   848k tets, 27,103 inverted) the sweeps stop at 8,481 (their best is at sweep 12; 10,000 of
//   the rest lie in four C-polys whose MVC images fold on a large scale, which no per-vertex
//   step undoes), and one region takes them to 5,083 in 346 s.
// - Stopping: D_min > 0 and |E_prev - E| / E < `energyTolerance` (the paper's 1e-5), or
//   `maxOuterIterations` eps updates per group; each L-BFGS run (Lbfgs.h) is bounded by
//   `maxInnerIterations` (short runs: the eps schedule, not the inner convergence, is what
//   untangles; measured on the centred sphere, 50 x 200 takes a third of the time of 300 x 60).
//   Unless `polish` is set, a region also stops as soon as D_min > 0 with eps at its floor
//   (the map is foldover-free and the energy a true barrier): the paper's remaining iterations
//   only improve the shape: on the centred sphere they took 74 s instead of 26 s for min det
//   0.032 -> 0.036 and no better warp (L2 stretch mean 1.113 against 1.108).
//   A map with no inverted tet is returned unchanged (this is an untangler, not a smoother: a
//   valid input map is kept bit for bit).
// - Counting: a tet is inverted when its exact orientation (ExactPredicates.h) is <= 0, so
//   degenerate tets count too; the optimizer's floating-point determinants only steer.
// - Never worse: a region's result is kept only when it has fewer inverted tets than before it
//   (in an impossible case, e.g. an inverted fixed boundary, the input stays). Fixed vertices are
//   never written.
#pragma once

#include "TetMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace crossvol
{
/// How a point may move while untangling. Sliding points stay on the line or plane through their
/// input position: skeleton points of a domain image on their template edge or face. Surface
/// points stay on a curved surface (a warp's boundary points on the target surface): only the
/// local sweeps move them, each step in the tangent plane and then onto the surface by a
/// SurfaceProjection; Garanzha's regions and their retries hold them, because an L-BFGS step
/// cannot be projected without losing its descent.
struct PointFreedom
{
  enum Kind : char
  {
    Fixed,
    Free,
    Line,   ///< along `axis`
    Plane,  ///< perpendicular to `axis`
    Surface ///< on the projection's surface; `axis`: its normal at the input position
  };
  Kind kind = Free;
  Vec3 axis{ 0, 0, 0 }; ///< Line: the direction, Plane and Surface: the normal (any length > 0)
};

/// The point of the surface that Surface points slide on closest to `x`, and in `normals` the
/// normals (any length > 0) of the planes a point there may step in: on a triangulated surface
/// the triangle's inside a triangle, and on a side or at a corner each triangle's there and
/// their mean (a step in one triangle's plane towards another would be projected back). It must
/// replace what `normals` held (the caller reuses the vector). It is called on the calling thread
/// only (LocalUntangling.h), so it need not be thread-safe.
using SurfaceProjection = std::function<Vec3(const Vec3& x, std::vector<Vec3>& normals)>;

/// The input checks of untangle (sizes alike, sliding axes non-zero, tet points in range,
/// reference tets positive, positions finite): a message naming the first problem, or empty.
std::string checkUntanglingInput(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom);

/// Fixed for the flagged points, free for the others.
std::vector<PointFreedom> freedomOfFlags(const std::vector<char>& fixed);

/// LocalUntanglingOptions::stallSweeps's default (LocalUntangling.h).
constexpr int LocalStallSweepsDefault = 50;

struct UntanglingOptions
{
  double lambda = 1.0;
  int maxOuterIterations = 200; ///< eps updates
  int maxInnerIterations = 50;  ///< L-BFGS iterations per eps
  double energyTolerance = 1e-5;
  bool polish = false; ///< go on to the paper's energy criterion once untangled
  int rings = 2; ///< first region: free vertices within this many rings of inverted tets; <= 0: all
  /// Stop a group's eps schedule when its count of folded tets has not gone below its best for
  /// this many eps updates (<= 0: never).
  int stallIterations = 30;
  bool retry = true; ///< retry a group left tangled with regular shapes and its sliding points free
  /// Local sweeps before the global untangling (LocalUntangling.h; <= 0: none).
  int localSweeps = 300;
  /// The local sweeps stop after this many sweeps without a new best (LocalUntangling.h).
  int localStallSweeps = LocalStallSweepsDefault;
  /// Kicks of the local sweeps when they stall (LocalUntangling.h; 0: none), each time they run.
  int localKicks = 0;
  /// The first local run's kick seed; run k (0, 1, ...) uses localKickSeed + k.
  unsigned localKickSeed = 1;
  /// At most this many regions (2, 4, 8, ... `rings`; 0: until the region holds everything;
  /// < 0: none, the local sweeps only).
  int maxRegions = 0;
  /// Where the local sweeps put PointFreedom::Surface points (required when there are any).
  SurfaceProjection surface;
};

struct UntanglingReport
{
  std::string error;          ///< non-empty: bad input (nothing moved)
  Id invertedBefore = 0;      ///< tets with exact orientation <= 0 in the input positions
  Id invertedAfter = 0;       ///< the same in the output positions
  Id invertedFixed = 0;       ///< inverted tets with four held vertices after the last local sweeps
  Id invertedAfterLocal = 0;  ///< inverted tets after the first local sweeps (= invertedBefore without)
  int localSweeps = 0;        ///< local sweeps run (LocalUntangling.h), before each region too
  Id localSteps = 0;          ///< vertex moves of the local sweeps
  int localKicks = 0;         ///< kicks of the local sweeps (LocalUntangling.h)
  int localKicksKept = 0;     ///< kicks that led to fewer inverted tets
  double localSeconds = 0;
  int regions = 0;            ///< regions optimized (see above)
  int iterations = 0;         ///< outer (eps) iterations, all regions together
  int innerIterations = 0;    ///< L-BFGS iterations, all outer iterations together
  double finalEps = 0;
  double minDeterminant = 0;  ///< smallest det J after (over the last region's tets)
  Id movedVertices = 0;       ///< free vertices of the last region
  Id groups = 0;              ///< groups of the last region untangled on their own (see above)
  int rings = 0;              ///< rings of the last region (0: all free vertices connected to the inverted tets)
  Id stalled = 0;             ///< eps schedules stopped because they stalled (all regions)
  Id retries = 0;             ///< groups retried (all regions)
  Id retriesKept = 0;         ///< retries whose result was kept
  double seconds = 0;
};

/// Moves the free vertices (fixed[v] == 0) of the map `positions` on `tets` so that no tet is
/// inverted, each tet's reference shape taken from `reference` (positive tets). All three point
/// arrays are indexed alike.
UntanglingReport untangle(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options = {},
  const ProgressCallback& progress = {});

/// The same with each point's freedom: fixed, free, or sliding on a line or in a plane (see
/// PointFreedom). A sliding point's gradient is projected onto its line or plane, and its new
/// position is projected onto it too, so rounding does not make it drift off.
UntanglingReport untangle(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom,
  const UntanglingOptions& options = {},
  const ProgressCallback& progress = {});

/// The same with the mesh's own points as reference shapes.
UntanglingReport untangle(const TetMesh& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options = {},
  const ProgressCallback& progress = {});
} // namespace crossvol
