// SPDX-License-Identifier: AGPL-3.0-or-later
// Area-decreasing moves of a patch across single tets of its region (an addition to paper
// section 3.2, whose peeled membrane is one tet thick and so leaves "terrain-like" patches).
//
// A move across tet t replaces the faces F of t that are in the patch P by t's other faces G.
// It keeps P a disk with the same boundary exactly when t meets P only in the closure of F (the
// surface analogue of the mirror growing rule, DESIGN.md section 8): |F| = 1: the vertex opposite
// F is not on P; |F| = 2: the edge joining the vertices opposite the two faces is not on P;
// |F| = 3: always. Loop edges then keep exactly one patch face each (an edge of F's boundary is in
// exactly one face of G). A move is taken only when G has less area than F, so moves cannot cycle.
#pragma once

#include "PatchRegion.h"

#include <vector>

namespace crossvol
{
/// Tightens `patch` (mesh face ids, ascending, a disk whose faces are faces of tets touched by
/// `region`) by moves across touched tets, largest gain first, at most `maxMoves` of them. With
/// `avoidMeshBoundary`, a move never brings in a mesh-boundary face. Returns the number of moves.
int tightenPatch(const PatchRegion& region, std::vector<Id>& patch, bool avoidMeshBoundary,
  int maxMoves);
} // namespace crossvol
