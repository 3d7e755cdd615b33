// SPDX-License-Identifier: AGPL-3.0-or-later
// PatchRegion: the genus-0 solid S of patch construction (paper section 3.2) with the bookkeeping
// that the growing and peeling topology tests need, restricted to the tets S has ever touched.
//
// Design decisions:
// - S gets its own dense numbering of the tets, vertices and edges it has touched ("local ids"),
//   so that every per-patch array (counts, LMF values, heap keys) is the size of the region, not of
//   the mesh. The global -> local maps are mesh-sized but are allocated once and reset by clear()
//   through the touched lists, so a PatchRegion reused across patches costs O(region) per patch.
// - A tet, once touched, keeps its local id after it is peeled (flag inS), so that LMF values and
//   heap entries stay valid while S shrinks.
// - "On the boundary of S" for a vertex or edge means: some tet of S contains it and either some
//   tet of its star / ring is not in S or it is on the mesh boundary. Counts of S tets per vertex
//   and edge, compared with the star / ring sizes, answer that in O(1).
#pragma once

#include "TetMesh.h"

#include <vector>

namespace crossvol
{
/// Index (0..5, see TetEdgeVertices) of the tet edge joining local vertices a and b.
int tetEdgeIndex(int a, int b);
/// Area of mesh face f.
double faceArea(const TetMesh& mesh, Id f);

class PatchRegion
{
public:
  explicit PatchRegion(const TetMesh& mesh);

  const TetMesh& mesh() const { return *Mesh; }
  /// Forgets everything (O(touched entities)); the next patch starts from an empty S.
  void clear();

  /// Adds tet t (global id) to S; returns its local id. t must not be in S.
  Id add(Id t);
  /// Removes the tet of local id lt from S (it keeps its local id).
  void remove(Id lt);

  bool contains(Id t) const { return TetLocal[t] != InvalidId && InS[TetLocal[t]]; }
  Id localTet(Id t) const { return TetLocal[t]; }
  Id localVertex(Id v) const { return VertexLocal[v]; }
  Id localEdge(Id e) const { return EdgeLocal[e]; }

  Id tetCount() const { return static_cast<Id>(Tets.size()); } ///< touched tets, in S or not
  Id vertexCount() const { return static_cast<Id>(Vertices.size()); }
  Id edgeCount() const { return static_cast<Id>(Edges.size()); }
  Id sizeOfS() const { return TetsInS; }
  Id globalTet(Id lt) const { return Tets[lt]; }
  Id globalVertex(Id lv) const { return Vertices[lv]; }
  Id globalEdge(Id le) const { return Edges[le]; }
  bool inS(Id lt) const { return InS[lt] != 0; }
  const std::array<Id, 4>& tetVertices(Id lt) const { return TetVertices[lt]; }
  const std::array<Id, 6>& tetEdges(Id lt) const { return TetEdgesLocal[lt]; }

  /// Number of tets of S containing a local vertex / edge.
  Id vertexUse(Id lv) const { return VertexUse[lv]; }
  Id edgeUse(Id le) const { return EdgeUse[le]; }
  bool vertexOnBoundary(Id lv) const;
  bool edgeOnBoundary(Id le) const;
  /// Face i of the tet of local id lt is on the boundary of S (its other side is not in S).
  bool faceOnBoundary(Id lt, int i) const;
  /// Number of faces of tet lt (in S) on the boundary of S: the k of DESIGN.md section 8.
  int boundaryFaceCount(Id lt) const;

  /// Growing rule (DESIGN.md section 8, the mirror of peeling): S + t stays a ball exactly when
  /// t meets S in a disk. t is a global id not in S with at least one face shared with S.
  bool canAdd(Id t) const;
  /// Peeling rule: S - t stays a ball exactly when t meets the boundary of S in a disk and S - t is
  /// not empty. lt is a local id in S.
  bool canRemove(Id lt) const;

private:
  Id touchVertex(Id v);
  Id touchEdge(Id e);
  void countTet(Id lt, int delta);

  const TetMesh* Mesh;
  std::vector<Id> TetLocal, VertexLocal, EdgeLocal; // mesh-sized, InvalidId when untouched
  std::vector<Id> Tets, Vertices, Edges;            // local -> global
  std::vector<char> InS;
  std::vector<std::array<Id, 4>> TetVertices;       // local vertex ids per local tet
  std::vector<std::array<Id, 6>> TetEdgesLocal;     // local edge ids per local tet
  std::vector<Id> VertexUse, VertexStar;            // S tets at a vertex / all its tets
  std::vector<Id> EdgeUse, EdgeRing;                // S tets at an edge / all its tets
  std::vector<char> VertexOnMeshBoundary, EdgeOnMeshBoundary;
  Id TetsInS = 0;
};
} // namespace crossvol
