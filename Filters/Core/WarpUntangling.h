// SPDX-License-Identifier: AGPL-3.0-or-later
// The last step of the MVC warp (vtkCrossVolMVCWarp, issue 5): untangling the composed map of a
// decomposed source model itself (untangle, Untangling.h). Untangled domain images do not make a
// foldover-free warp: locating a source point in the target's domain image composes two
// piecewise-linear maps, and a source tet whose points land in different target tets can still
// fold, mostly next to the skeleton (measured on the centred sphere: 251 of 26735 warped tets
// inverted with both domain images untangled).
//
// Decisions:
// Two methods (WarpUntanglingMethod), because on large models the better one never finishes:
// - Local (the default): the local sweeps (LocalUntangling.h, with kicks when they stall: see
//   below) take the folds out, Garanzha's
//   regions (4, 8, 16 rings, Untangling.h) get only what the sweeps leave, and the local shape
//   improvement (LocalShapeImprovement.h) then takes out the slivers the sweeps made. Measured on
//   cube -> larger sphere (8 corners + centre, stretched, 106,787 warped tets, 1,487 inverted
//   after composing; domain images with local sweeps only, see CrossVolDomainImage.h): the sweeps
//   leave 20 in 0.05 s, one 4-ring region (2,652 free points, 827 L-BFGS iterations) takes them
//   in 3.5 s, the shape sweeps lower the worst tet energy 164,833 -> 338 in 5 s; L2 stretch
//   1.142 mean / 30.2 max, map stage 9.9 s. Without the shape sweeps 1.175 / 78.0.
//   Since the refinement's fatter split points (SkeletonRefinement.h) the cube decomposes
//   differently (91,628 tets, 1,145 composed folds): Local 0 inverted, L2 1.141 / 87.2, map stage
//   6.5 s; Global 1.078 / 16.5, 29.6 s. The means stayed, both maxima rose. With the
//   stretching's lower shape floor (0.05 instead of 0.1, Stretching.h): 759 composed folds;
//   Local 1.137 / 45.4 in 5.6 s; Global 1.078 / 5.5 in 48 s.
//   Its sweeps run longer than the domain images' (1,500 at most, stall rule 200 instead of 300
//   and 50): on the hand (below) 300 / 50 leave 18,374 folded tets in 33 s, 1,500 / 200 leave
//   6,604 in 55 s; on the cube both leave the same 20 (the sweeps stall after 213).
// - Global: Garanzha's untangling of every free point near the folds, no local sweeps. Its
//   L-BFGS runs reshape the whole interior towards the source tets, which is why its stretch is
//   lower (cube: 1.078 / 3.55) than the composed MVC maps' own (1.164 / 76.7 before untangling),
//   but it costs 49 s on the cube, and on the hand (1.1M tets) it ran for over 39 minutes
//   without finishing.
//   Tried to get its shape from the local result, not adopted: a global L-BFGS run on the same
//   energy with eps at its floor, from the swept warp: energy 9.57 -> 6.92 in 1,000 iterations
//   (29.6 s), L2 1.174 / 77.9 (unchanged); the Global schedule cut to 10 or 20 eps updates and
//   then the sweeps: 1.109 / 15.0 in 30 s and 1.119 / 23.0 in 34 s.
// - Known limit of both until the kicks (below; measured 2026-12-22 on the hand with 21 anchors
//   into its bent copy,
//   stretched): the composed warp folds 161,312 of the decomposed source's 1,087,115 tets. 88 %
//   of those tets touch a curve, patch or the boundary and their median quality is 0.21 (the
//   TetGen mesh they were refined from: 0.65), and the folds are spread over the C-polys (up to
//   26 % of one's tets). The local sweeps (1,500, stall rule 200) leave 6,604 in 55 s, three
//   Garanzha regions 6,588 after 11 more minutes. Tried around it, not adopted:
//   - the same composed map applied to the hand's own TetGen mesh (vtkCrossVolStructureTransfer,
//     131k tets): 1,752 folded, 274 of them with four boundary points (no interior move unfolds
//     them); the sweeps leave 757 in 0.25 s, the regions 344 after 486 s;
//   - fattening the decomposed slivers first, by the local shape sweeps with regular reference
//     shapes and the skeleton held: tets with f > 8 go 728,355 -> 724,486 in 10 sweeps (132 s).
//     The slivers are made by the skeleton points (the decomposition's refinement), which is
//     where the remedy belongs.
//   Since the fatter split points (1,030,523 tets): 120,601 composed folds; the sweeps leave
//   16,413 in 42 s, the three regions 5,459 after 31 minutes in all. With the stretching's shape
//   floor 0.05 (Stretching.h) 103,362, 15,885 after the sweeps (31 s) and 9,315 after the three
//   regions (2,086 s, so more than with 0.1 there). What the sweeps leave is
//   mostly three clusters of 2.6k-8.4k tets next to the refinement's densest spots (Core
//   README.md, "Where the hand's tets come from"). Also tried there, not adopted: the local
//   shape pass on both domain images before composing (poor tets 672k -> 654k, composed folds
//   120,601 -> 119,456, 260 s more); one region of every free point within half a cluster's
//   size around each cluster (90,500 points; not done after 15 minutes; one cluster of 3,598
//   alone, 60,880 points: not done after 10); alternating the shape pass (10 sweeps, the folds'
//   points held) with the sweeps: 16,413 -> 16,107 -> 16,065 in two rounds of 80 s.
//   With the Peeler's coarsening (FreeVertexCoarsening.h; crossvol map, floor 0.05, regions 0):
//   the source has 645,075 tets instead of 1,030,523; 59,278 composed folds, 10,779 after the
//   sweeps (307 sweeps, 11.4 s), map stage 32.7 s, 741 MB peak for the whole run. The leftover
//   folds are still clustered (5.4k, 2.5k and 1.7k in three 0.02 boxes), 86 % of them in tets
//   over 100 times below the median volume, where the skeleton itself is dense. Collapsing patch
//   points too (the default): 556,689 tets, 48,305 composed folds, 9,950 after the sweeps (15 s),
//   **2,396 after the three regions** (575 s of untangling, map stage 591 s, 848 MB peak for the
//   whole run), against 9,315 after 2,086 s without coarsening. 1,952 of them lie in one box
//   0.02 across, 0.02-0.03 from anchor 18, 441 near anchor 0.
//   The genus-2 eight with 48 anchors into its copy bent by 2 rad (crossvol map, 12k source
//   tets, 273,848 after the coarsened decomposition, stretched to convergence): 48,624 composed
//   folds, 12,746 after the sweeps (40 s), 4,569 after the three regions (610 s); its boundary
//   fit was 0.0063 of the diagonal, because the target's domain image keeps 1,720 of its 5,761
//   inverted tets after its sweeps and source surface points were located in them. With the
//   surface points mapped through the target's boundary patches (BoundarySkeletonLocation.h):
//   fit 6.7e-17, and the sweeps leave 9,555 folds instead of 12,746 (regions 0). On the hand the
//   same change gives fit 8.1e-17 (7.1e-15 before) but 5,642 folds after the sweeps instead of
//   5,320 and 1,799 after the three regions instead of 799 (706 s): the surface points near the
//   target image's 38 leftover folds land elsewhere. Kept, because the boundary fit is a
//   guarantee the acceptance asks for and the folds are not gone either way.
//   With one boundary tracing order for both models (BoundaryDecomposition.h, 2026-12-23): the
//   hand's composed warp folds 50,231 tets, the sweeps leave 12,092 (644 sweeps, 14.6 s) and
//   the three regions 945 (1,350 s with two other jobs on the machine), 924 of them within 0.04
//   of anchor 18; allowed five regions, it stops after four with 380 (2,820 s). The eight with 48
//   anchors into its copy bent by 0.6 rad (the benchmark's pair; 273,848 source tets): 38,675
//   composed, 234 after the sweeps, 22 after the three regions (447 s) and still 22 after a fourth
//   (787 s); 10 of the 22 have two or three boundary points. Bent by 2 rad, its copy no longer
//   decomposes (a span with a handle, issue 4).
//
// Decisions:
// - Reference shapes: the source tets (the warp should look like the identity on them, up to
//   scale).
// - Fixed: every anchor (interpolated exactly, surface or interior), points of no tet (no shape
//   to untangle), every source boundary point unless a target surface is given (the composed
//   warp put it on the target surface: the boundary fit must not change), and with
//   `fixSkeleton` every interior skeleton point (curve edges, patch faces) and the boundary
//   too, which keeps the C-poly correspondence exact but leaves the untangler less room;
//   vtkCrossVolMVCWarp.h has the measured choice.
// - With a target surface (`targetSurface`, vtkCrossVolMVCWarp's SlideSurface, on by default)
//   the boundary points other than anchors slide on it in the local sweeps: each step in the
//   tangent plane, then onto the surface (PointFreedom::Surface, LocalUntangling.h), so the
//   boundary fit stays at rounding level. Garanzha's regions still hold them (an L-BFGS step
//   cannot be projected). Why: the composed surface map turns the surface around some anchors
//   within about one edge ring (the two models' curves leave them in different directions,
//   Core README.md), flips a few surface triangles (hand 46 of 33,166, eight 4 of 5,954), and
//   no interior move unfolds a tet on a flipped triangle or under a turned surface. Measured
//   with crossvol map (2026-12-23; the hand with 21 anchors into its bent copy, 556,846 tets,
//   about 50,100 composed folds; the eight with 48 anchors into its copy bent by 0.6 rad,
//   273,848 tets, about 38,600), folds left by the sweeps alone / after the three regions:
//   | rule | hand | eight |
//   |---|---|---|
//   | boundary held (before) | 12,092 / 945 (1,350 s) | 234 / 22 (447 s) |
//   | sliding in the closest triangle's plane, projected | 132 / 105 (518 s) | 60 / 31 |
//   | and no step onto another point (LocalUntangling.h) | 86 / - | 40 / - |
//   | and at a side or corner the interpolated normal's plane | 41 / 41 (439 s) | 30 / 23 |
//   | and there the best of each triangle's plane and it (kept) | 186 / **174** (368 s) | 26 /
//   **13** (261 s) | Sliding in the tangent plane without projecting left 125 and 29 after the
//   sweeps but a boundary fit of 1,007 and 0.0035 of the diagonal; the interpolated normals
//   everywhere 7,033 and 7; the interpolated normal's plane first and the triangles' only when it
//   fails, 2,081 and 22. So the sweeps' outcome depends chaotically on the rule (the order of moves
//   and the stall rule decide where they stop): the figures of nearly equal rules differ by large
//   factors, and the kept rule is the one that unfolds what the others cannot (the eight's
//   last boundary tets, three curve points made collinear on a target edge, are gone with it)
//   rather than the lowest single figure. The boundary fit stays 1.0e-16 (hand) and 6.9e-17
//   (eight). The boundary patches' correspondence is no longer exact where points slid
//   (largestSkeletonMove counts the boundary patches' points too).
// - Kicks (Local; WarpLocalKicks = 200, LocalUntangling.h): when the sweeps stall, the points of
//   the inverted tets are shifted at random by up to 5 % of their star's size (every other kick
//   also by at most half the distance to its nearest point, LocalUntangling.h) and the sweeps go
//   on, at most 200 times (30 until 2026-12-24; see the end of this item). What the sweeps left
//   (the table above) were dead ends of single-point steps, not hard folds: every leftover tet of
//   the hand was exactly flat, each of its points alone could at best make it flat (its step's
//   linear program's optimum), and Garanzha's regions could not leave that either (their energy
//   holds flat tets at det J of about -eps / 2 while eps shrinks, so they took 186 -> 174 in 368
//   s). Measured with crossvol map (2026-12-24, same pairs and settings as the table): the hand's
//   sweeps end with **0** of 50,058 composed folds after 2 kicks (1,111 sweeps, 7.5 s), the eight's
//   with **0** of 38,654 after 1 kick (487 sweeps, 7.2 s), so no region runs and the shape sweeps
//   follow (60 s and 44 s; 31 s and 21 s since they run on both cores, 15 s and 9.4 s with their
//   exact Hessian, LocalShapeImprovement.h). Anchor error and boundary fit stay at rounding level
//   (4.4e-17 / 1.0e-16 and 5.4e-17 / 6.9e-17). On the decompositions coarsened between patches
//   (2026-12-24, VolumeDecomposition.h): the hand 426,122 tets, 26,569 composed folds -> 0 after 28
//   kicks (5 kept, 6,287 sweeps, 13.8 s), shape sweeps 14.3 s, map stage 39.3 s; the eight 183,860
//   tets, 15,555 -> 0 after 1 kick (2.3 s). With the large sweeps in parallel (LocalUntangling.h):
//   the hand 26,437 -> 0 after 9 kicks (4.7 s), the eight 15,503 -> 0 after 1 (0.7 s). Fewer folds
//   can need more kicks: where the sweeps stall is chaotic. Tried first, on the swept warps saved
//   with the boundary held: re-seating the points within 1-4 rings of each fold cluster by mean
//   value interpolation of the ring's own map took the eight to 0 too but the hand from 186 to
//   977-3,805; kicks that shift one or two rings around the folds too, or by 10-30 %, left more
//   (16-45 and 13-24 on the hand).
//   200 kicks instead of 30 (2026-12-24): with the decomposition coarsened by moving both ends
//   (FreeVertexCoarsening.h; the hand 287,900 tets, stretched, about 7,820 composed folds) the
//   30 kicks left 1-12 tets, all exactly flat (volume -1e-23 to -1e-27), in clusters of tets
//   with edges of 1e-6 to 1e-3, each with two or three sliding surface points. Garanzha's
//   regions never took one out: from 3 flat tets the first region's attempts ended with 10 and
//   11 inverted (also with the surface points sliding in the retry's tangent planes and
//   projected after it, tried and dropped), so their result was dropped and only the sweeps'
//   next kicks went on, after 2-5 s per region. A kick's round costs 0.05-0.15 s and about one
//   in 40 finds a new best. Measured over the kick seeds 1-9 (UntanglingOptions::localKickSeed,
//   the same warp): with 30 kicks and 3 regions the untangling took 2.8-23.7 s and seed 4 ended
//   with 3 flat tets after 76 s; with 200 kicks all nine end with 0 inverted and no region, in
//   2.8-17.9 s (mean 8.5 s; seed 1, the default, 11.3 -> 5.1 s, map stage 14.0 -> 9.3 s, these
//   two in a harness with VTK's sequential backend). The eight, the cube and the unstretched
//   hand need at most 24 kicks and are unchanged.
//   Where those clusters come from (measured on the warp's output): 2,382 tets within 0.005 of
//   the stuck spot, 0.03 from anchor 18 in both models, whose source volumes are already 3e-5
//   of the median (the warp changes them by a factor of 1.9 only); 157 of the warp's 181 most
//   compressed tets lie there. hand.off has a surface edge of 0.003 there (its median edge is
//   0.048), and the tets around it are refined further by the skeleton: of the 688 points
//   there 287 are the TetGen mesh's, 356 on patches, 55 on curves, 201 on the boundary, 6
//   C-polys and 14 patches meet. So the dead ends follow the input's short edge.
//   The bound: each local run is at most 201 rounds of at most maxSweeps (1,500) sweeps, and
//   there are at most 1 + maxRegions runs; a failed kick's round usually ends after
//   roundStallSweeps (50) sweeps without a new least of its own. Where the sweeps leave
//   thousands of folds (the eight bent by 2 rad left 9,555 before the kicks) 200 failing rounds
//   would cost minutes, not seconds; no such pair decomposes at present.
// - First region (both methods): 4 vertex rings around the inverted tets instead of untangle's 2.
//   The warp's folds lie along the whole skeleton, and a 2-ring region's held rim leaves too little
//   room: on the centred sphere 2 rings took 15.8 s (79 eps updates), 4 rings 1.7 s (13), the same
//   result as every interior point at once; still a region, for large meshes with few folds.
//   (The domain images keep 2 rings: there 4 rings and the whole image were slower, 6.7 and
//   5.8 s against 4.0 s.) Single-threaded: at 1.7 s a split over this machine's 2 shared cores
//   would save under a second.
// - Global has no local sweeps (UntanglingOptions::localSweeps = 0; LocalUntangling.h): they make
//   the warp valid fast but not like its source. Measured on cube -> larger sphere (8 corners +
//   centre, 94k source tets, 1,481 inverted after composing): with the sweeps the warp untangles in
//   1.7 s but its L2 stretch is 1.174 mean / 75.6 max; weighting each volume by its source
//   volume gives 1.169 / 89.4; the global untangling alone takes 32 s for 1.0776 / 3.554. The
//   warp is the product, so its shape wins here; the domain images keep the sweeps.
// - Tried on cube -> larger sphere (stretched, 1,449 inverted after composing; 86 eps updates of
//   50 L-BFGS iterations, 54.7 s, L2 1.0777 / 3.553 with the defaults), not adopted: 25
//   iterations per eps 30.6 s but L2 max 4.13; 10 iterations 56 s and L2 1.233 / 278 (a retry);
//   a first region of 2 rings 272 s with 9 tets left inverted, of 3 rings 45.6 s with L2 max 6.0.
// - By default at most three regions (4, 8 and 16 rings; WarpUntanglingOptions::maxRegions), as for
// the domain
//   images: each doubling costs more than the one before, up to the whole mesh, and on the
//   largest pairs that took longer than a session. The warp's field data report what is left.
#pragma once

#include "CellComplex.h"
#include "LocalShapeImprovement.h"
#include "Untangling.h"

#include <vector>

namespace crossvol
{
/// Per source point: on a curve edge or a patch face (boundary patches included).
std::vector<char> skeletonPoints(const ModelComplex& source);

/// Per source point: stays where the composed warp put it (see above).
std::vector<char> fixedWarpPoints(const ModelComplex& source, bool fixSkeleton);

enum class WarpUntanglingMethod
{
  Local, ///< local sweeps, Garanzha's regions for what they leave, local shape improvement
  Global ///< Garanzha's regions around every fold (see above)
};

/// Kicks of the local sweeps when they stall (LocalUntangling.h); see above.
constexpr int WarpLocalKicks = 200;

/// Garanzha's regions after the sweeps (4, 8, 16 rings) by default; see above.
constexpr int WarpUntanglingRegionsDefault = 3;

struct WarpUntanglingOptions
{
  bool fixSkeleton = false; ///< hold the interior skeleton points too (see above)
  WarpUntanglingMethod method = WarpUntanglingMethod::Local;
  /// At most this many of Garanzha's regions; 0: none (Local: the sweeps only, and the shape pass
  /// when they leave no fold; Global: nothing is moved). Measured on the hand (21 anchors, 1.03M
  /// tets, shape floor 0.1): 0 regions leave 16,413 of the 120,601 folds in 42 s, 3 regions
  /// 5,459 after 31 minutes. On the cube (shape floor 0.05) the sweeps take all 759 folds, so no
  /// region runs either way; on its older decomposition (2026-12-21, 1,487 folds) one region
  /// took the sweeps' last 20 in 3.5 s.
  int maxRegions = WarpUntanglingRegionsDefault;
  /// Local only: at most this many sweeps of the shape pass after the folds are gone (0: none).
  /// The time/stretch trade-off, measured (genus-2 eight, 48 anchors, 274k tets, exact Hessian):
  /// 10 sweeps give L2 mean 1.1915, 20 give 1.1672, 30 (the default) 1.1555. The hand with 21
  /// anchors (426k tets, 2026-12-24): 10 sweeps 4.9 s, map stage 30.1 s, L2 1.0539 / 12,273;
  /// 30 sweeps 14.3 s, map stage 39.3 s, L2 1.0533 / 8,059.
  int shapeSweeps = LocalShapeOptions{}.maxSweeps;
  /// The target surface: when set (and the skeleton is not held), the local sweeps let the
  /// source's boundary points other than anchors slide on it (PointFreedom::Surface; see above).
  SurfaceProjection targetSurface;
};

/// Per source point, how the untangling may move it: fixedWarpPoints() held, the others free,
/// except that with `targetSurface` set (and the skeleton free) the boundary points other than
/// anchors slide on the target surface.
std::vector<PointFreedom> warpPointFreedom(const ModelComplex& source,
  const WarpUntanglingOptions& settings,
  const std::vector<Vec3>& warped);

struct WarpUntanglingReport
{
  UntanglingReport untangling; ///< invertedBefore: the composed warp's count
  LocalShapeReport shape;      ///< Local only (0 sweeps otherwise)
  double seconds = 0;          ///< both
};

/// Untangles `warped` (per source point: its warped position) in place; a warp with no inverted
/// tet is returned unchanged.
WarpUntanglingReport untangleWarp(const ModelComplex& source,
  const WarpUntanglingOptions& settings,
  std::vector<Vec3>& warped,
  const ProgressCallback& progress = {});

/// Largest distance between `before[v]` and `after[v]` over the skeleton points v of `source`:
/// how far untangling with the skeleton free moved it (what that costs the C-poly
/// correspondence; 0 with the skeleton fixed).
double largestSkeletonMove(const ModelComplex& source, const std::vector<Vec3>& before, const std::vector<Vec3>& after);
} // namespace crossvol
