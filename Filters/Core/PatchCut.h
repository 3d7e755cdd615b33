// SPDX-License-Identifier: AGPL-3.0-or-later
// A patch as a least-area cut (Sullivan's discrete minimal surfaces): the faces of least total area
// that separate the tets on one side of a loop from those on the other, found by a minimum cut on
// the tets (MinimumCut.h). It is tried before the paper's growing and peeling (PatchConstruction.h)
// wherever both sides of every loop edge are known, and needs no growing order.
//
// Why: on the hand and the genus-2 model the first interior patch that fails closes a loop of three
// boundary curves (measured: every failing face's curves lie on the surface). There the two sides
// are known - the boundary patches on either side of each curve - so the patch is the least-area
// surface separating them, which a minimum cut finds exactly. Growing a ball from the centroid
// instead reached both ends of some loop edges from different sides of their rings, and nothing
// closed them (Filters/Core/README.md).
//
// The caller classifies every interior mesh face:
// - Cuttable: may be a patch face; costs its area.
// - Never: may not be cut (it touches the skeleton off the loop, or lies in a wrong sector around a
//   loop edge); its two tets are on the same side.
// - Seam: a face of a patch next to the loop; cut for free and never part of the new patch. Going
//   around a loop edge the long way, through its wrong sectors, the side must change once more
//   without crossing the new patch, and it does so across these patches.
// and seeds tets on the two sides. The cut's cuttable faces that are connected to the loop (through
// edges off the loop) must form a disk bounded by exactly the loop's edges; anything else is an
// error (the caller then grows the patch instead). Cuts elsewhere (around a handle of a genus-2
// model the two sides also meet the long way round) are dropped.
//
// Speed: the cut is first solved among the tets near the loop (its bounding box grown by a tenth,
// then by all, of its diagonal) and only then on the whole mesh. A cut that reaches the border of
// such a region is no disk bounded by the loop, so a region never gives a wrong patch, only a
// retry. (Measured on the 125k-tet hand: the whole mesh took 12 s for one patch.)
#pragma once

#include "FaceSetTopology.h"
#include "PatchConstruction.h"
#include "TetMesh.h"

#include <limits>
#include <string>
#include <vector>

namespace crossvol
{
enum class CutFace : char
{
  Cuttable = 0,
  Never = 1,
  Seam = 2
};

enum class CutSide : char
{
  Free = 0,
  Source = 1,
  Sink = 2
};

struct PatchCutInput
{
  std::vector<CutFace> faces; ///< per mesh face (boundary faces are ignored)
  std::vector<CutSide> tets;  ///< per tet
};

/// PatchStats::growthStrategy of a patch found by cutPatch.
inline constexpr const char* CutStrategy = "minimum cut";

/// The regions a loop's patch is first looked for in: its bounding box grown by these margins
/// times its diagonal (the last, infinite, is the whole mesh). Shared with PatchSpan.h. A tenth
/// first (a least-area surface stays near the convex hull of its loop): on the hand with 21
/// anchors every patch found with a quarter was also found with a tenth, and the patch stage took
/// 167 / 101 s instead of 176 / 120 s (base / bent copy).
inline constexpr double LoopRegionMargins[] = { 0.1, 1.0, std::numeric_limits<double>::infinity() };

/// The bounding box of the loop's points (a non-empty loop).
void loopBox(const TetMesh& mesh, const std::vector<Id>& loop, Vec3& low, Vec3& high);

/// Per tet: 1 when its centroid lies in the loop's bounding box grown by `margin` times the box's
/// diagonal (every tet for an infinite margin).
std::vector<char> regionAroundLoop(const TetMesh& mesh, const std::vector<Id>& loop, double margin);

/// The mesh edges of the closed loop, ascending; an error when two consecutive vertices are not
/// joined by an edge.
std::vector<Id> loopEdgeIds(const TetMesh& mesh, const std::vector<Id>& loop, std::string& error);

/// Empty when the faces analysed in `topology` form a disk bounded exactly by `loopEdges`
/// (ascending); else "no disk bounded by the loop (...)" with the figures that say why.
std::string notADiskBoundedBy(const FaceSetTopology& topology, const std::vector<Id>& loopEdges);

/// Cuts the patch of the closed loop `loopVertices` (consecutive ones, and the last and first,
/// joined by mesh edges). On success `faces` is a disk bounded exactly by the loop's edges, made of
/// Cuttable faces; stats.growthStrategy is CutStrategy.
PatchResult cutPatch(const TetMesh& mesh, const std::vector<Id>& loopVertices, const PatchCutInput& input);

/// The same cut among the tets of `region` alone (per tet, non-zero inside), in one go: for a
/// caller that knows where the patch must lie (the rebuilt last patch of a cell, NonBlocking.h),
/// whose seeds the nested regions around the loop might leave out.
PatchResult cutPatchWithin(const TetMesh& mesh,
  const std::vector<Id>& loopVertices,
  const PatchCutInput& input,
  const std::vector<char>& region);
} // namespace crossvol
