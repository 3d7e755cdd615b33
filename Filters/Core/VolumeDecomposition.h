// SPDX-License-Identifier: AGPL-3.0-or-later
// The Peeler (paper sections 2.2, 3.2, 3.3; DESIGN.md section 4): from a model whose boundary is
// decomposed, the interior curves, the interior patches in advancing-front order and the C-polys.
//
//   1. repeatedly take a missing face of the template cell adjacent to the front (a cell with a
//      built face) that has the most faces built - the face with fewest curves without a patch
//      first; trace the cell's interior curves that have none yet (traceCurvesOfCell), then build
//      the face: where every curve of the loop has built patches around it, as the least-area
//      cut between the sides of those patches towards the face (PatchCut.h, PatchCutSetup.h);
//      otherwise, or when that cut is no disk bounded by the loop, as the least-area span
//      (PatchSpan.h) or with constructPatch (growing and peeling; only once the cut and span
//      failed on a skeleton made full everywhere, see buildPatch), forbidding the tets next to
//      other curves or patches and the tets in wrong sectors around the loop's curves. A face that
//      fails is skipped for up to MaxAlternatives other faces (another face first can give it
//      patches around all its curves, so that it is cut); grown alternatives only while
//      MaxFailedGrowths lasts (failed growing is the expensive part). The first failure is
//      reported when none succeeds;
//   2. label the pieces between the patches with their cells (labelCPolys);
//   3. check non-blocking: no anchor strictly inside a C-poly it is not a corner of (a last
//      check: step 1 already keeps anchors out of every cell a patch closes, see below).
// A model that came through the CurveTracer filter has all its curves already; step 1 then
// traces none.
//
// Decisions:
// - Curves are traced cell by cell, after the patches built so far, as the paper does (section
//   3.2): a curve cannot pass through a built patch (the tracer's free-vertex rule), so it stays
//   in the part of the solid that the front has not closed yet. Tracing every curve first (this
//   stage's order until 2026-12, and the CurveTracer filter's) routes curves through places that
//   later patches need: on the genus-2 eight with 48 anchors it failed on the base model (a span
//   with a handle, Euler -1: the loop bounds no disk that avoids the other curves) and with 60
//   anchors on both models, where tracing cell by cell passes all four; on the hand (21 anchors)
//   the base model took 61 s instead of 152 s and 1.2M tets instead of 1.9M (benchmark).
// - Where the cell-by-cell order fails, the construction is redone from the input model with all
//   curves traced first (decomposeVolume keeps a copy; the result says which order it used and
//   how long the failed one took; the progress goes on from where the failed order stopped, so it
//   never runs backwards). Each order fails where the other passes: the bent hand fails
//   cell by cell at its face 38 (its last patch of cell 16 is a cut and a span with a handle:
//   the three patches built around the cell leave no disk) and passes with all curves first.
//   Both are valid constructions of the same template (the oracle judges the result), so the
//   second try costs time, never correctness. Where both fail, the paper's order is tried once
//   more with the other coarsening schedule (VolumeDecompositionOptions::retryGrowth): three
//   constructions at most. Not when that schedule coarsens less often and the first attempt
//   ran into the tet bound (it would only be denser; homer's seed 8 spent minutes on it).
// - Room is an invariant, not a repair (SkeletonRefinement.h): the skeleton is made full before
//   tracing, after tracing, and before every patch within RoomRings (3) edge rings of its loop
//   (no mesh edge or face there joins skeleton vertices without being skeleton), so there is a
//   layer of free vertices next to the curves and patches the new patch passes. Everywhere only
//   when a face fails (then it is tried again once) and when all patches are built (the map needs
//   no tet with four points on the skeleton: untangling cannot move them): least-area patches press
//   against each other over their whole area, and making the skeleton full everywhere after every
//   patch split 1.6M tets into the hand's mesh (21 anchors; 93 % of the splits between two interior
//   patches); near the loops it is 1.3M before the final pass (which adds 0.24M), and later patches
//   are cut and spanned on the smaller mesh (measured, benchmark profile).
// - Where the full skeleton's tets come from, and what did not reduce them (measured 2026-12-21
//   on the genus-2 eight with 48 anchors, benchmark --quick: 11,831 tets at the patch stage's
//   start, 702,516 at its end, 654,668 of them from keeping the skeleton full). 85 % of the
//   splits before the patches join two different patches, almost all within one to three edge
//   rings of a curve (ring 1: 78k, ring 2: 58k, ring 3: 22k of 168k splits over both models);
//   the "everywhere" passes after a face's first failure add as much as all near passes
//   together. None of these changed the total by more than 5 %: (a) making faces one edge from
//   the skeleton cost 4 times their area in the cut and span, so patches keep off each other
//   (675,670 / 640,841 tets, base / bent copy); (b) leaving the C-polys already closed alone
//   (flooded pieces whose patches are one cell's faces: 702,176); (c) refining before a patch
//   only the tets its own sectors reach without crossing a patch (697,390 / 631,465; only the
//   sector tets themselves: 702,396 / 689,371, more everywhere passes take their place);
//   (d) making the skeleton full after a failure only within 8 or 20 rings of the loop instead
//   of everywhere (712,776 / 702,525). (Skipping the closed cells by the cells their vertices
//   bound, without flooding, made both models fail: an edge between two patches of a closed
//   cell can run through the open rest of the solid.) The size follows from the patches' area
//   in the refined mesh, not from where the room is made.
// - Coarsening between patches (VolumeDecompositionOptions::coarsenGrowth, 1.25 by default):
//   when a built patch leaves the mesh over 1.25 times the tets it had at the last coarsening (at
//   first: when the patches started), the collapses of FreeVertexCoarsening.h run on the model as
//   it is (no C-poly ids yet), and the skeleton is rebuilt. Each coarsening's first pass tries
//   only the edges whose stars changed since the one before (CoarseningRecord in
//   FreeVertexCoarsening.h: the same collapses). Their rules keep the skeleton
//   full where it is, so the room made near the loops stays, and every later cut, span and
//   refinement pass works on the smaller mesh. Measured (benchmark, hand 125k, 21 anchors, base /
//   bent copy: tets, patch stage, peak; another benchmark beside it):
//     never (only at the end): 561k / 673k tets, 22.2 / 127 s (the bent copy's first
//       order failed), 402 / 711 MB
//     growth 2:    485k / 460k, 14.3 / 12.6 s, 300 / 353 MB
//     growth 1.5:  476k / 432k, 15.7 / 11.3 s, 283 / 335 MB
//     growth 1.25: 427k / 398k, 14.2 /  9.8 s, 254 / 309 MB (8 and 7 coarsenings)
//     growth 1.1:  412k / 364k, 13.7 / 10.8 s, 277 / 312 MB (12 and 17)
// - Before a patch, its loop is made a tube (loopContactsToSplit): consecutive loop vertex stars
//   meet exactly in their edge's ring and other stars not at all, which the growing's sweep needs
//   (PatchGrowth.h). Spokes are split, never loop edges (that only moves a pinch along the loop).
// - Sectors around a loop edge come from the built patches next to f in the template's cyclic
//   order (TetRing, the same walk as the oracle's check 5). Where no patch is built yet the whole
//   ring is f's: halving it by the direction to the loop's centroid (tried) gave inconsistent
//   halves at the anchors. Along a boundary curve the far end tet of the open fan is excluded, so
//   the membrane cannot start with a mesh-boundary face on both sides of the loop.
// - Sectors with fewer than three tets or no face to a free vertex are split at tet centroids,
//   and so is the one-tet-thick wedge of tets with a face on a patch at a loop vertex (the paper's
//   "refine the tetrahedra between the loop and the existing curves or patches").
// - When growing cannot close some loop edges, the stars of their end vertices are split at tet
//   centroids (which subdivides those vertices' links, the room a closing needs) and the patch is
//   tried again, twice at most: whole stars triple per round, and splitting only the ring and its
//   neighbours (tried) did not help.
// - Obstacles: the strict rule (paper Fig. 9: no tet with a vertex off the loop on a curve or
//   patch) first; where that leaves no room (along boundary curves every tet next to the fan
//   touches a boundary patch), the relaxed rule (no tet with a face on an interior patch or an edge
//   on another curve away from f's corners) with contact bans: a skeleton vertex the patch touched
//   off its loop is banned (its tets forbidden, its edges to free vertices split so the room next
//   to it stays connected) and the patch is built again, in bounded rounds. When both disks of the
//   membrane have mesh-boundary faces, the one with less is taken and its surface vertices become
//   contacts.
// - Curves in a patch's way: where a face's span fails (a handle, or no surface avoids the
//   obstacles) and an interior curve near it has no built patch yet, that curve is taken out, the
//   face spanned without it, and the curve traced again before its cell's next patch, around the
//   new patch (spanWithoutACurve). Curves traced before the patches are in the way of later ones
//   often: with every curve traced first (the CurveTracer filter's output) the sphere with 12, 16
//   and 24 anchors and the eight with 48 failed in both coarsening schedules and now pass.
//   Taking out a curve with a built patch would break that patch's loop, so those stay.
// - Patches in a later patch's way: where a face's span has a handle and no curve can be moved,
//   the region left between its loop and the patches of its cells is no ball (an earlier patch of
//   those cells wraps around something). A built interior patch of the face's cells, the one
//   with most faces next to the rejected span first, is taken out, the face spanned without it,
//   and the patch built again later as a missing face (spanWithoutAPatch). On the hand's random
//   seed 6 base model (30 anchors) every attempt failed so (spans with a handle next to
//   patches only); with one patch taken out it passes.
// - Non-blocking (paper section 3.3, NonBlocking.h): when a patch closes a cell (its last face),
//   the cell's tets are flooded; an anchor that is not its corner and lies strictly inside (in the
//   paper's order an interior anchor is no curve's end until its first cell) gets the patch
//   rebuilt inside the cell, as the least-area cut between the cell's other patches and a ball
//   grown from the anchor to the old patch (the paper's Fig. 10 grows from the patch; see
//   NonBlocking.h for why from the anchor). The old patch's faces and the tets beyond them are
//   on the ball's side, so near the loop the new patch keeps them. Where that fails, or leaves an
//   anchor inside, the construction stops there with an error naming the cell and the anchor
//   (then the other curve order is tried). Anchors are skeleton vertices from the start, so no
//   patch passes through one before its curves exist.
#pragma once

#include "CellComplex.h"
#include "FreeVertexCoarsening.h"

#include <string>
#include <vector>

namespace crossvol
{
/// Where the patch construction spends its tets and its time (the benchmark prints it): tets
/// added by each kind of refinement, and seconds per kind of work.
struct ConstructionProfile
{
  Id tetsAtStart = 0;         ///< when the interior patches start (after the curves)
  Id tetsFullSkeleton = 0;    ///< keeping the skeleton full after each patch (SkeletonRefinement.h)
  Id tetsLoopTubes = 0;       ///< making each loop a tube (loopContactsToSplit)
  Id tetsThinSectors = 0;     ///< thin sectors and patch wedges at loop vertices
  Id tetsClosing = 0;         ///< stars of loop edges a growth could not close
  Id tetsSpanRoom = 0;        ///< room where a span touched itself
  Id tetsContactRoom = 0;     ///< room next to contacts of a grown patch
  double cutSeconds = 0, spanSeconds = 0, growSeconds = 0;
  double refineSeconds = 0;   ///< all of the above refinements, with the skeleton rebuilds after them
  int coarsenings = 0; ///< coarsenings between patches (VolumeDecompositionOptions::coarsenGrowth)
  Id tetsCoarsenedAway = 0;  ///< tets those removed
  double coarsenSeconds = 0; ///< and their time (with the skeleton rebuilds after them)
  Id largestTets = 0; ///< the most tets a built patch left (before a coarsening between patches)
  Id largestKeptTets = 0; ///< the most tets after a patch and its coarsening: what the bound sees
  /// Curves taken out because a face's span failed around them, to be traced again around the
  /// new patch (spanWithoutACurve in VolumeDecomposition.cxx)
  Id curvesMoved = 0;
  /// Built patches taken out because a face's span had a handle around them, to be built again
  /// later (spanWithoutAPatch in VolumeDecomposition.cxx)
  Id patchesTakenOut = 0;
  /// Spans with a handle where a patch could have been taken out but the construction takes none
  /// (decomposeVolume's attempts before the last)
  Id patchTakeOutChances = 0;
};

/// When the interior curves are traced (VolumeDecomposition.h).
enum class CurveOrder
{
  WithTheirCells, ///< a cell's missing curves just before its first patch (the paper's order)
  AllFirst        ///< every missing curve before any interior patch (the CurveTracer filter's)
};

struct VolumeDecompositionResult
{
  std::string error; ///< empty on success; else the template face / cell that failed and why
  CurveOrder curveOrder = CurveOrder::WithTheirCells; ///< the order of the construction that gave the result
  std::string
    failedOrderError; ///< when a later attempt gave the result: why the ones before it failed
  double failedOrderSeconds = 0; ///< and how long they took (not in the stage times below; on a
                                 ///< failure: the attempts before the last)
  double coarsenGrowthUsed = 0;  ///< the coarsening growth of the construction that gave the result
  bool stoppedAtTetBound =
    false; ///< the last construction ran into the tet bound (its error says which)
  Id curvesTraced = 0;
  Id patchesBuilt = 0;
  Id patchesCut = 0; ///< of those, found as a least-area cut (PatchCut.h) rather than grown
  Id patchesSpanned = 0; ///< of those, found as a least-area span (PatchSpan.h)
  /// Patches rebuilt because they closed a cell around an anchor that is not its corner (paper
  /// section 3.3; keepAnchorsOutside in VolumeDecomposition.cxx, NonBlocking.h)
  Id patchesRebuiltForAnchors = 0;
  Id newPoints = 0; ///< points created by the curve tracer's refinements
  double curveSeconds = 0, patchSeconds = 0, labelSeconds = 0;
  ConstructionProfile profile;
  Id tetsBeforeCoarsening = 0; ///< tets when every C-poly was labelled (FreeVertexCoarsening.h)
  Id coarseningCollapses = 0;  ///< points (free and patch-interior) the coarsening removed
  /// The last coarsening between patches (none: 0 points), for the final one's first pass
  /// (FreeVertexCoarseningOptions::previous).
  CoarseningRecord coarsened;
  double coarsenSeconds = 0;
};

struct VolumeDecompositionOptions
{
  /// Collapse the short edges at free and patch-interior points the construction added, once every
  /// C-poly is labelled (FreeVertexCoarsening.h). Off: the mesh as the construction left it.
  bool coarsen = true;
  /// Also coarsen between patches (the same collapses, with no C-poly ids yet) whenever the
  /// construction's refinements have taken the mesh over coarsenGrowth times the tets it had at
  /// the last coarsening (at first: when the patches started). 0: only at the end.
  /// Why: keeping the room next to the curves and patches splits the same patch-vertex stars again
  /// and again, and every later cut, span and refinement pass works on that mesh; on some models
  /// it ran into the construction's tet bound (Filters/Core/README.md). The collapses keep the
  /// skeleton full where it is, so the room made for the next patches stays.
  double coarsenGrowth = 1.25;
  /// Rounds of smoothing the removable points within each coarsening between patches, and within
  /// the one at the end (FreeVertexCoarseningOptions::smoothingRounds; with its measurements in
  /// FreeVertexCoarsening.h: 2 between patches, none at the end, gave the hand's map the fewest
  /// tets for the time; smoothing at the end too cost the construction a second for 2 % fewer).
  int betweenPatchSmoothingRounds = 2;
  int finalSmoothingRounds = 0;
  /// Where both curve orders fail, the paper's order once more with this growth instead (0 or
  /// equal to coarsenGrowth: no third try; nor when it is larger and the first try ran into the
  /// tet bound: it coarsens less often, so it would only be denser). Why: which faces fail depends
  /// chaotically on the mesh, and the coarsening schedule changes it; on the benchmark's random
  /// sets the growths 1.25 and 2 each passed models the other failed (the hand's seed 7 base passes
  /// only with 1.25, its seed 9 bent copy only with 2).
  double retryGrowth = 2.0;
  /// Stop a construction with an error once a built patch leaves more tets than this (after the
  /// coarsening between patches), on top of the built-in bound (8 times the tets at the start
  /// and over 2M; 3M without coarsening between patches). 0: the built-in bound only. A memory
  /// cap for the caller.
  Id maxTets = 0;
  /// When built patches may be taken out of a later span's way (spanWithoutAPatch in
  /// VolumeDecomposition.cxx): by default only in a last attempt, after every other failed, so
  /// that a model that passes without it keeps its construction; in every attempt, which
  /// decomposes some models faster or with fewer tets and others with many more (benchmark,
  /// 2026-12-24); or never.
  enum class PatchTakeOut
  {
    LastAttempt,
    EveryAttempt,
    Never
  };
  PatchTakeOut patchTakeOut = PatchTakeOut::LastAttempt;
};

/// Decomposes the interior of `model` after decomposeBoundary: interior curves and patches are
/// appended to model.curveEdges / model.patchFaces, and model.tetDomain gets the C-poly ids.
VolumeDecompositionResult decomposeVolume(ModelComplex& model,
  const TemplateComplex& psi,
  const ProgressCallback& progress = {},
  const VolumeDecompositionOptions& options = {});

/// "face 17 (anchors 3,8,11)": how errors name a template face.
std::string describeTemplateFace(const TemplateComplex& psi, Id templateFace);
} // namespace crossvol
