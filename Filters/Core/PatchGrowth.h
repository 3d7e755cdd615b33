// SPDX-License-Identifier: AGPL-3.0-or-later
// Step 1 of patch construction (paper section 3.2): grow a genus-0 solid S of allowed tets until
// every loop edge is an edge of S.
//
// Why it is more than "grow from the centric tet": a ball that grows by single tets under the
// mirror test (PatchRegion::canAdd) can reach both ends a, b of a loop edge before the edge. After
// that a ring tet (a, b, x, y) of the edge can only join once S holds both tets across its faces
// (a, x, y) and (b, x, y), i.e. once S has wrapped all the way around the edge (x, y) opposite the
// loop edge. Growing from the centroid (the paper's order) reaches loop vertices from arbitrary
// directions, and on our meshes left 2-6 loop edges of a 50-edge loop uncovered on most interior
// patches of the cube with its centre (measured). Every order has a last loop edge to close, so
// closing is treated explicitly.
//
// Strategies, tried in this order until one covers the loop (each starts from an empty S):
//  1. "wrap" growth inside a slab around the loop's fan (the triangles from the loop's centroid to
//     its edges, a stand-in for the spanning surface): nearest to the fan first, but the star of a
//     loop vertex S has reached goes first, so the side tets of every ring at that vertex are in S
//     before growth moves on; then the closing pass (below).
//  2. the sweep: S starts on the ring of the loop edge after the roomiest one (most allowed ring
//     tets), takes the allowed part of each loop vertex's star in turn along the loop, then fills
//     the inside of the loop (tets off the loop, nearest to the fan first), then closes the
//     roomiest edge. Tried within the slab and then with the whole allowed region.
//  3. the paper's growth from the centric tet, then from a tet on the loop.
// The closing pass adds, for a still uncovered loop edge, a pocket: a small set P of allowed tets
// around one of its ring tets such that S + P is a ball (P is a ball meeting S in a disk), from a
// few candidate shapes (the ring tet alone; with the rest of one or both end stars; with the ring of
// its outer edge; grown greedily by faces shared with S).
//
// Every loop is bounded by the number of tets (each tet is queued a bounded number of times) or by
// a constant number of passes.
#pragma once

#include "PatchRegion.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace crossvol
{
/// A closed loop of mesh vertices with its edges, for the patch operator.
struct PatchLoop
{
  std::vector<Id> vertices;
  std::vector<Id> edges; ///< mesh edge ids, sorted
  std::unordered_map<Id, std::size_t> position; ///< loop vertex -> index in vertices
  bool hasEdge(Id e) const;
  bool hasVertex(Id v) const { return position.count(v) != 0; }
};

struct GrowthResult
{
  std::size_t covered = 0; ///< loop edges that are edges of S
  std::string strategy;    ///< which strategy produced S (for reports)
};

/// Grows S in `region` (cleared first) from allowed tets (`forbidden`: non-zero = not allowed,
/// empty = all allowed) until every loop edge is covered, trying the strategies above. S is a
/// ball whenever covered == loop.edges.size(); otherwise S is the last attempt's region.
GrowthResult growAroundLoop(PatchRegion& region, const PatchLoop& loop, const std::vector<char>& forbidden,
  Id maxTets);

/// S + pocket stays a ball: the pocket's outer faces form a sphere, its faces shared with S form
/// a disk, and every vertex and edge of the pocket that is in S lies on that disk. For a single
/// tet this agrees with PatchRegion::canAdd (tested).
bool canAddPocket(const PatchRegion& region, const std::vector<Id>& pocket);
} // namespace crossvol
