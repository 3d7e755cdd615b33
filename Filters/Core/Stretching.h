// SPDX-License-Identifier: AGPL-3.0-or-later
// The stretching operators of paper section 4 (issue 5): straighten the interior curves and
// smooth the interior patches of a decomposed model, so that its C-polys are closer to the
// template's straight cells and the mean-value maps distort less.
//
//   curve stretching (eq. 2): v_k <- v_k + lambda ((v_{k-1} + v_{k+1}) / 2 - v_k) on each curve;
//   patch stretching (eq. 3): v <- v + lambda (avg of v's one-ring on its patch - v);
//   both followed by the relaxed uniform Laplacian of the free vertices within three rings.
//
// Decisions:
// - lambda = 0.25 (the paper's). Vertices on the model's surface never move (paper), nor do
//   anchors. Curve vertices move by eq. 2 only, patch vertices (off curves) by eq. 3 only, free
//   vertices (on no curve or patch) by the Laplacian only, so every skeleton element keeps its
//   own rule.
// - A move that would make any tet around the vertex non-positive (exact orientation) is refused
//   (TetMesh::tryMovePoint), which also keeps curves and patches from crossing (paper).
// - Sweeps alternate curves, patches and free vertices until the largest move of a sweep is below
//   `tolerance` times the bounding-box diagonal, or `maxSweeps` sweeps: every loop is bounded.
// - Tolerance 1e-4 since 2026-12-24 (1e-5 before): the sweeps after that change nothing the map
//   measures. Measured with the MVC warp (vtkCrossVolStretcher, then vtkCrossVolMVCWarp; L2
//   stretch mean of the warp, its composed folds before untangling, stretching seconds per model):
//     hand, 21 anchors into its bent copy (503k / 598k tets)
//       1e-5: 327 / 330 sweeps, 10.6 / 11.1 s, L2 1.05334, 26,491 folds
//       1e-4: 181 / 179 sweeps,  5.6 /  5.9 s, L2 1.05337, 27,086 folds
//       (3e-5: 1.05344; at most 100 sweeps: 1.05306; no stretching: 1.08397, 40,167 folds)
//     eight, 48 anchors into its copy bent by 0.6 rad (213k / 207k tets)
//       1e-5: 274 / 560 sweeps, 3.6 / 5.1 s, L2 1.16356, 15,707 folds
//       1e-4: 168 / 249 sweeps, 2.3 / 2.6 s, L2 1.16083, 15,935 folds
//       (no stretching: 1.20591, 27,524 folds)
//   Every warp had 0 inverted tets after its untangling. On the hand, 1e-4 of the diagonal
//   (1.55) is 0.75 % of the input mesh's median edge (0.0207). (The 324 sweeps below were needed
//   when the warp's untangling was Garanzha's regions, before the kicks: LocalUntangling.h.)
// - A move is also refused when it leaves a tet around the vertex with a shape below min(its
//   shape before the move, shapeFloor = 0.05) (MeshQuality.h: 6 sqrt(2) V / l_rms^3). Without it
//   the stretching flattened tets into slivers (source volumes 1e-13 where tets are 6e-5): they
//   were the L2 stretch spikes of the map (max 38k-47k).
// - Each tet's shape is kept in an array and updated when a move of one of its points is taken,
//   so a move computes the shapes of its star once (after the move) instead of before and after:
//   the check was three quarters of the stage's time in perf. The same result bit for bit;
//   measured with crossvol map (2026-12-24): the eight with 48 anchors 36.0 s -> 19.8 s, the
//   mapped mesh identical; the hand with 21 anchors 95.4 s -> 53.6 s, the same figures.
// - Quiet points are skipped (2026-12-24): a point whose last visit moved it by less than the
//   tolerance (or was refused) is not visited again until its neighbours have moved by the
//   tolerance in all since (summed over their moves). Its target and its star then differ from
//   that visit's by less than the tolerance, so its move would be trivial too; and a refused
//   move is refused again on an unchanged star. Measured on the hand with 21 anchors (426,122
//   tets, vtkCrossVolStretcher): 22.3 s -> 11.0 s (340 -> 327 sweeps), the bent copy 26.1 s ->
//   11.3 s; the map after it: 26,558 composed folds (26,437), 0 after the untangling, L2 stretch
//   1.0534 mean. Only the points' own moves counted, not the sum (a quiet point woke when a
//   neighbour moved by more than the tolerance): 6.4 s, but one full sweep after convergence
//   moved a point of the centred sphere by 7.6 tolerances (under 4 with the sum). Since the
//   coarsening's relocations (FreeVertexCoarsening.h) the sphere decomposes differently, and one
//   full sweep after the converged run moves a point by 7.2 tolerances with the skipping and by
//   9.1 without it (skipQuietPoints off): a point whose move the shape guard refused in the last
//   sweep may pass in the next one after a neighbour's small move, and the tolerance rule does
//   not see refused points. So the test compares the skipping with no skipping.
//   Tried after it and dropped: each role's points in colour classes (IndependentPoints.h, as
//   the shape sweeps), a class's active points on two threads: 10.7 s and 11.9 s, no faster (a
//   class's points lie all over the mesh, so each visit misses the cache that id order hits).
// - The floor trades smooth patches against fat tets, and smooth patches matter more to the
//   composed warp: a jagged patch (made of tet faces) must be flattened onto its template face
//   by both models' maps, each in its own way, and the tets next to it fold when those are
//   composed. Measured 2026-12-22 (vtkCrossVolMVCWarp, local untangling, stretched; floor 0.1 /
//   0.05 / 0):
//   - cube -> larger sphere (8 corners + centre, 91,628 tets; 200 sweeps): composed warp
//     1,145 / 759 / 305 inverted; after untangling 0 each; L2 stretch 1.141 / 1.137 / 1.130 mean,
//     87.2 / 45.4 / 7.1e7 max (the floor-0 spike is a source tet flattened to almost nothing);
//   - hand -> bent hand (21 anchors, 1.03M tets; 200 sweeps, floor 0 with 400): neighbouring
//     interior patch triangles more than 30 degrees apart 14 % / 10 % / 3.7 % (25 % before
//     stretching); composed warp 120,601 / 103,362 / 64,502 inverted; the warp's local sweeps
//     leave 16,413 / 15,885 / 18,628 (floor 0.05 with 400 sweeps, where the stretching converges
//     after 354-368: 103,107 and 12,105).
//   With the Peeler's coarsening (FreeVertexCoarsening.h, 556k tets) and the sweeps run until
//   they converge (324): composed 48,379, the local sweeps leave 5,320 (9,492 after 200 sweeps),
//   the three regions 799 (2,396).
//   After the warp's three Garanzha regions the hand keeps 9,315 folds with 0.05 (2,086 s of
//   untangling) and 5,459 with 0.1 (1,881 s): valid with neither. 0.05 because it is the
//   better one on the cube in every figure and on the hand after the sweeps; 0 leaves the most
//   folds the sweeps cannot take out and the L2 spike. (vtkCrossVolStretcher::ShapeFloor sets it.)
//
// Measured (crossvol map, cube -> larger sphere, 8 corners + centre, 19.5k source tets, 94k after
// the decomposition; 2026-12-21, untangling by groups): with the guard, stretching halves the
// inversions the untangling repairs (2,036 -> 1,094 in the warp, 1,160 -> 903 in the source
// domain image) and lowers the L2 stretch max from 3.83 to 3.56; the mean is 1.0784 against
// 1.0765 without stretching (0.2 % higher). Without the guard the max was 38,197. The paper's
// claim (stretching lowers the L2 stretch) holds for the max there, not for the mean.
#pragma once

#include "CellComplex.h"

namespace crossvol
{
struct StretchingOptions
{
  double lambda = 0.25;
  int rings = 3;          ///< free vertices within this many rings of the skeleton move too
  /// A bound, not a budget: the sweeps stop once the moves are trivial. 1000 since 2026-12-22:
  /// the coarsened hand (556k tets) converges after 324 sweeps (46 s), and its composed warp
  /// keeps 799 folds after the untangling instead of 2,396 with 200 sweeps (9,492 -> 5,320
  /// after the local sweeps).
  int maxSweeps = 1000;
  double tolerance = 1e-4; ///< of the bounding-box diagonal (see above)
  /// A move may not leave a tet around the vertex with a shape (MeshQuality.h: 1 regular, 0
  /// flat) below min(its shape before, shapeFloor).
  double shapeFloor = 0.05;
  bool skipQuietPoints = true; ///< skip the quiet points' visits (see above)
};

struct StretchingResult
{
  int sweeps = 0;
  Id moves = 0;      ///< accepted moves
  Id refused = 0;    ///< moves refused by the orientation or the shape guard
  Id skipped = 0;    ///< visits skipped at quiet points (see above)
  double lastMove = 0; ///< largest move of the last sweep, over the diagonal
  bool aborted = false; ///< the progress callback asked to stop (the moves so far are kept)
};

/// Stretches the interior curves and patches of a decomposed model in place (points only; the
/// mesh connectivity and all labels stay as they are). `progress` is called after each sweep with
/// the share of maxSweeps done; when it returns false the sweeps stop (result.aborted).
StretchingResult stretchSkeleton(ModelComplex& model,
  const StretchingOptions& options = {},
  const ProgressCallback& progress = {});
} // namespace crossvol
