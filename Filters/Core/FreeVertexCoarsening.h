// SPDX-License-Identifier: AGPL-3.0-or-later
// Coarsening after the Peeler: collapses short edges at free and patch-interior points that the
// decomposition's refinements added, so that the C-polys keep their curves, anchors and template
// faces but lose the dense tet clusters that keeping the skeleton full leaves next to the patches.
// Precondition: a model whose boundary is decomposed (every surface face a patch face), as the
// Peeler leaves it (C-polys labelled, skeleton full: the rules below keep it full) or while it
// builds the interior patches (no C-poly ids yet; where the skeleton is full the rules keep it so,
// and the construction makes it full again near each loop anyway: VolumeDecomposition.h).
//
// Why: keeping the skeleton full (SkeletonRefinement.h) splits every chord between two patches,
// and least-area patches are built one edge from earlier ones, so the same patch-vertex stars are
// split again and again. On the hand with 21 anchors 19 % of the decomposed tets are over 100x
// smaller than the median, 85 % of them in 8 spots 0.02 across (Filters/Core/README.md), and the
// composed warp's folds that no untangling removes sit in those spots (WarpUntangling.h). Once
// every patch is built the room is no longer needed, only the invariant itself (the map needs no
// tet with four skeleton corners), and that is what each collapse keeps.
//
// One collapse moves a point a onto a neighbour b (b keeps its place: a half-edge collapse) and
// deletes the tets around the edge ab. It is done only when
// - a was added by a refinement (id >= firstRemovablePoint: the input's points keep their ids)
//   and is either free (on no curve edge, patch face or anchor, hence interior and inside one
//   C-poly) or, with patchPoints, inside one interior patch (on no curve, anchor or boundary
//   face, its patch faces all of one template face) with ab a patch edge: the two patch faces at
//   ab go, the others take b for a, so the patch stays a disk of the same template face (no new
//   face or edge may be a patch or curve one already) and only its shape changes;
// - the edge is shorter than edgeLengthFactor x the median length of the edges between input
//   points (those the refinements left unsplit);
// - the link condition holds (Lk(a) n Lk(b) = Lk(ab): vertices, edges, no triangle), so the mesh
//   stays a 3-manifold with the same boundary;
// - every changed tet stays positive (exact orientation) and the smallest shape quality over the
//   changed tets does not drop below the smallest one over a's star before;
// - the skeleton stays full: no changed tet gets an edge between two skeleton vertices that is
//   no curve or patch edge, or a face of three skeleton vertices that is no patch face.
// Where moving a onto b breaks the geometry rules (an inverted or worse tet) and b is of a's kind
// (both free, or both inside the same patch), b moves as well (`relocate`): to the middle of ab,
// a quarter of the way from b or from a, or the centroid of both points' neighbours (of their
// patch faces' points for patch points), the first place where a's changed tets with b for a
// and b's tets without a are all positive and none is worse than the worse of the two stars'
// worst (a full edge collapse, as mesh simplification does it). Input points never move, nor do
// curve, anchor or boundary points; a free point moving keeps every C-poly's volume, a patch
// point moving changes its patch's shape (and the volumes of the C-polys beside it, not their
// sum), as a patch collapse does. An edge that such a move has made as long as the bound is not
// collapsed.
// With `smoothingRounds`, the passes go in rounds: once a pass collapses less than a twentieth
// of its round's first, every free and patch-interior removable point moves towards the
// centroid of its neighbours (star, or patch faces) by the first of the steps 1, 1/2, 1/4 that
// keeps its star positive and makes the star's worst shape better, and a new round starts.
// Why both (measured 2026-12-24, the hand with 21 anchors, 125k TetGen tets; crossvol decompose,
// then crossvol map into its bent copy): the half-edge collapses left 52,195 of the
// refinements' points, 80 % of the free ones and 99 % of the patch ones with an edge under half
// the median, refused as inverted 216k times: their stars are slivers between two patches, and
// moving a onto b flips one whatever b is, while a point between the two often keeps them all.
// clang-format off
//   | rule | tets | decompose | map stage | composed folds | peak |
//   |---|---|---|---|---|---|
//   | half-edge collapses (before) | 426,122 | 15.6 s | 16.6 s | 27,086 | 699 MB |
//   | b to the middle, free points | 363,736 | 12.8 s | | | |
//   | and patch points | 349,929 | 12.9 s | | | |
//   | and 1/4, 3/4, centroid (relocate) | 312,429 | 13.4 s | 9.9 s | 13,576 | 529 MB |
//   | and 2 smoothing rounds between patches (default) | 287,627 | 13.6 s | 6.6 s | 7,806 | 478 MB |
//   | and 2 at the end too | 281,187 | 14.5 s | 9.3 s | 7,199 | 469 MB |
//   | smoothing alone (3 rounds, both) | 350,345 | 16.7 s | 10.4 s | 14,219 | 603 MB |
// clang-format on
// (decompose: one model, idle machine; map stage, folds and peak from crossvol map, whose
// untangling time varies chaotically with the warp: with 1 smoothing round between patches its
// kicks failed and three Garanzha regions left 1 flat tet after 85 s.) The L2 stretch mean went
// 1.0534 -> 1.0520, its max 13,828 -> 9,446. With the rule that an edge lengthened to the bound
// by a move is not collapsed (review): 287,900 tets, 7,820 composed folds, and everything in the
// map stage but their untangling 4.6 s instead of 10.1 s; the untangling took 34 s there
// (two dead ends left to the kicks and regions), so the stage 39 s. The eight with 48 anchors:
// 183,860 -> 97,426 tets, map stage 5.5 -> 2.4 s (Filters/Core/README.md).
// Edges are taken shortest first, in passes over the candidates, until a pass collapses nothing
// (and no smoothing round is left or the last one moved nothing) or maxPasses is reached.
// Points are renumbered at the end (the input's first firstRemovablePoint ids stay), curve
// edges, patch faces, anchors and C-poly ids follow.
//
// Why patch points too: after the free points alone 22 % of the hand's tets are still over 100x
// below the median volume, and 63 % of those have a tiny skeleton edge (patch triangles split
// again and again); 38k of the hand's 115k interior patch edges are under a tenth of the input's
// median edge. Curve points stay (59 short interior curve edges on the hand: not worth the
// curve's own rules).
#pragma once

#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
/// What a coarsening leaves for a later one of the same model, whose first pass then skips an
/// edge when neither end's star changed since (no new point in it, no new patch face or curve edge
/// at either end, not left unsettled, not changed by a collapse in this pass) and it is shorter
/// than the bound used then. Why: a refused collapse has no side effect, and what could let it
/// pass since then touches an end of the edge: a new point in a star, a new patch face or curve
/// edge that the collapse would create or that makes an end a patch point (new skeleton points
/// elsewhere in the stars only refuse more). So that edge was tried then against what it sees
/// now and would be refused again. The collapses are the same as when every edge is tried (tested
/// bit for bit), from fewer attempts: on the hand (21 anchors) the first pass of the coarsenings
/// between patches tried up to 290k edges to collapse 8k.
/// The ids are the model's as that coarsening left it; later changes must only append points,
/// patch faces and curve edges, or change entries through new points (as the splits do). Both
/// coarsenings must run the same rules (relocate, patchPoints): with b allowed to move, an edge
/// refused before could pass.
struct CoarseningRecord
{
  Id points = 0; ///< points after it (0: none, or none to go by: no pass ran or it was aborted)
  Id patchFaces = 0;            ///< patch faces after it
  Id curveEdges = 0;            ///< curve edges after it
  double maximumEdgeLength = 0; ///< its length bound
  std::vector<Id>
    unsettledPoints; ///< when it stopped at maxPasses: the stars its last pass changed
};

struct FreeVertexCoarseningOptions
{
  Id firstRemovablePoint = 0; ///< points below this id are never removed (the input's points)
  double edgeLengthFactor =
    0.5;              ///< collapse edges shorter than this x the input's median edge length
  int maxPasses = 10; ///< passes over the candidate edges (each is O(candidates x star))
  bool patchPoints = true; ///< also collapse patch-interior points along their patch (see above)
  bool relocate = true; ///< move b too where a onto b alone is refused by the geometry (see above)
  /// Rounds of smoothing the removable points between rounds of passes (see above; 0: none).
  /// The passes' bound holds for all rounds together.
  int smoothingRounds = 0;
  /// The coarsening of this model before this one, when there was one (previous.points > 0):
  /// its first pass then tries only the edges that coarsening could not have refused against
  /// the same stars (CoarseningRecord).
  CoarseningRecord previous;
};

struct FreeVertexCoarseningResult
{
  /// Empty on success. "aborted" (progress returned false): the model is valid, coarsened as far
  /// as the passes got. tetDomain neither empty nor one id per tet: unchanged. "coarsening broke
  /// the mesh" (a bug: the rebuilt mesh was refused): the model is empty.
  std::string error;
  Id collapses = 0;
  Id tetsBefore = 0, tetsAfter = 0;
  int passes = 0;
  double maximumEdgeLength = 0; ///< the length bound used
  /// Collapse attempts refused, by the first rule that refused them (in the order checked).
  Id refusedPatch = 0, refusedInverted = 0, refusedShape = 0, refusedSkeleton = 0, refusedLink = 0;
  Id patchCollapses = 0; ///< of the collapses, those of patch-interior points
  Id relocations = 0;    ///< of the collapses, those that moved b too (relocate)
  Id smoothedPoints = 0; ///< point moves of the smoothing rounds, all rounds together
  CoarseningRecord record; ///< for a later coarsening of the coarsened model (options.previous)
};

/// Coarsens `model` in place, see above. Its tetDomain is either one C-poly id per tet (they
/// follow the tets) or empty (it stays empty).
FreeVertexCoarseningResult coarsenFreeVertices(ModelComplex& model,
  const FreeVertexCoarseningOptions& options,
  const ProgressCallback& progress = {});
} // namespace crossvol
