// SPDX-License-Identifier: AGPL-3.0-or-later
// TetMesh: a tetrahedral mesh with derived adjacency and local refinement.
//
// Design decisions (why it looks like this):
// - Points, tets, edges and faces live in flat arrays indexed by dense ids. The ids of edges and
//   faces are derived (built by build()) and stay dense after refinement: a split entity keeps its
//   id for one child and the other children get fresh ids appended at the end. Each split returns
//   which new ids descend from which old ones, so callers can carry labels (curve / patch / C-poly
//   ids) over to the children.
// - Refinement only appends points: original point ids never change, because users' attributes
//   and the evaluation rely on them.
// - vertex -> tets and vertex -> edges are per-vertex small vectors rather than one CSR array,
//   because splits insert into them locally; a CSR array would have to be rebuilt per split.
// - Tets are positively oriented in VTK's sense (see ExactPredicates.h); build() refuses meshes
//   with non-positive tets and the splits refuse a point that would make a child non-positive.
#pragma once

#include "Types.h"

#include <string>
#include <utility>
#include <vector>

namespace crossvol
{
namespace detail
{
class StarSplitter; // implements the three splits, in TetMesh.cxx
}

/// Local numbering used throughout: face i of a tet is the face opposite its vertex i; the six
/// edges are (0,1) (0,2) (0,3) (1,2) (1,3) (2,3), in this order.
inline constexpr int TetEdgeVertices[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 },
  { 2, 3 } };
/// Local vertices of face i (opposite vertex i), ordered so that they are seen counter-clockwise
/// from outside the tet for a positively oriented tet.
inline constexpr int TetFaceVertices[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

/// What a split did, so that callers can carry labels over. "Parent -> child" pairs list every
/// new id together with the old id it was cut from (the old id itself lives on as one child).
struct SplitResult
{
  bool ok = false;        ///< false: nothing changed (e.g. the point would invert a child tet)
  Id newPoint = InvalidId;
  std::vector<std::pair<Id, Id>> edgeChildren; ///< (parent edge, new edge) for split edges
  std::vector<std::pair<Id, Id>> faceChildren; ///< (parent face, new face) for split faces
  std::vector<std::pair<Id, Id>> tetChildren;  ///< (parent tet, new tet) for split tets
  std::vector<Id> newEdges;  ///< edges that are not part of any old edge (interior to old faces/tets)
  std::vector<Id> newFaces;  ///< faces that are not part of any old face (interior to old tets)
};

class TetMesh
{
public:
  TetMesh() = default;

  /// Takes points and tets and derives all adjacency in O(n). Returns an empty string on
  /// success, else a message naming the problem (index out of range, repeated vertex in a tet,
  /// non-positive tet, a face shared by more than two tets, two tets on the same side of their
  /// shared face); the mesh is then empty. Face and edge ids are canonical: ordered by their
  /// sorted vertex ids. Points used by no tet are allowed (they have no adjacency).
  std::string build(std::vector<Vec3> points, std::vector<Tet> tets);

  Id numberOfPoints() const { return static_cast<Id>(Points.size()); }
  Id numberOfTets() const { return static_cast<Id>(Tets.size()); }
  Id numberOfEdges() const { return static_cast<Id>(Edges.size()); }
  Id numberOfFaces() const { return static_cast<Id>(Faces.size()); }

  const Vec3& point(Id v) const { return Points[v]; }
  const std::vector<Vec3>& points() const { return Points; }
  const Tet& tet(Id t) const { return Tets[t]; }
  const std::vector<Tet>& tets() const { return Tets; }

  /// Tet across face i of tet t (InvalidId on the boundary).
  Id neighbor(Id t, int i) const { return TetNeighbors[t][i]; }
  /// Face id of face i of tet t.
  Id tetFace(Id t, int i) const { return TetFaces[t][i]; }
  /// Edge id of local edge j of tet t (see TetEdgeVertices).
  Id tetEdge(Id t, int j) const { return TetEdges[t][j]; }

  /// Vertices of face f, sorted ascending.
  const Triangle& faceVertices(Id f) const { return Faces[f]; }
  /// The one or two tets of face f; the second is InvalidId for a boundary face.
  const std::array<Id, 2>& faceTets(Id f) const { return FaceTets[f]; }
  bool isBoundaryFace(Id f) const { return FaceTets[f][1] == InvalidId; }
  /// Vertices of a boundary face oriented counter-clockwise seen from outside the solid.
  Triangle orientedBoundaryFace(Id f) const;

  /// Vertices of edge e, sorted ascending.
  const EdgeVertices& edgeVertices(Id e) const { return Edges[e]; }
  bool isBoundaryEdge(Id e) const;   ///< lies on a boundary face
  bool isBoundaryVertex(Id v) const; ///< lies on a boundary face

  /// Tets incident to vertex v / edges incident to vertex v (unordered).
  const std::vector<Id>& vertexTets(Id v) const { return VertexTets[v]; }
  const std::vector<Id>& vertexEdges(Id v) const { return VertexEdges[v]; }
  /// The other end of edge e seen from v.
  Id otherVertex(Id e, Id v) const { return Edges[e][0] == v ? Edges[e][1] : Edges[e][0]; }
  /// Tets containing edge e (unordered).
  std::vector<Id> edgeTets(Id e) const;

  /// InvalidId when absent.
  Id findEdge(Id a, Id b) const;
  Id findFace(Id a, Id b, Id c) const;
  /// The face of these vertices (any order): `guess` when it is that face (a check of its
  /// vertices: callers that keep face ids over refinements, which keep most of them), else findFace.
  Id findFace(const Triangle& vertices, Id guess) const;
  /// The same for an edge: `guess` when it joins these two vertices, else findEdge.
  Id findEdge(const EdgeVertices& vertices, Id guess) const;
  /// Local index (0..3) of vertex v in tet t, -1 when absent.
  int localIndex(Id t, Id v) const;

  /// Boundary faces (ids) / vertices, in increasing id order.
  std::vector<Id> boundaryFaces() const;
  std::vector<Id> boundaryVertices() const;

  // ---- Moving points (no connectivity change). ----
  /// Moves point v to p without any check: tests use it to build broken meshes, and callers that
  /// must keep tets positive use tryMovePoint.
  void setPoint(Id v, const Vec3& p) { Points[v] = p; }
  /// Moves point v to p only if every tet around v stays positive (exact orientation); returns
  /// whether it moved. This is the guard of the stretching operators (paper section 4).
  bool tryMovePoint(Id v, const Vec3& p);

  // ---- Local refinement. Adjacency, ids and orientation stay valid after each call. ----
  // All three are one operation: each tet around the split simplex S (an edge, a face or a tet,
  // with vertices s0 < s1 < ...) is replaced by the tets obtained by putting the new point in place
  // of one vertex of S; the child without s0 keeps the old tet id, and likewise for the split
  // faces and the split edge (the piece without s0 keeps the id). Cost: O(size of S's star).
  // Invalid ids or a point that would make a child non-positive give ok = false, mesh unchanged.
  /// Splits edge e at p (every tet around e becomes two). p must make all children positive.
  SplitResult splitEdge(Id e, const Vec3& p);
  /// Splits face f at p (each of its one or two tets becomes three).
  SplitResult splitFace(Id f, const Vec3& p);
  /// Splits tet t at an interior point p into four.
  SplitResult splitTet(Id t, const Vec3& p);

  /// Full re-derivation check for tests and debugging: compares the incremental adjacency with a
  /// fresh build and checks orientation. Returns the problems found (empty when consistent).
  std::vector<std::string> checkConsistency() const;

private:
  friend class detail::StarSplitter;

  // build() steps, in this order.
  std::string buildFaces(); ///< returns an error message or ""
  void buildEdges();
  void buildVertexIncidence();
  bool isValidPoint(Id v) const;
  /// Local index (0..3) of face f in tet t, -1 when absent.
  int localIndexOfFace(Id t, Id f) const;

  std::vector<Vec3> Points;
  std::vector<Tet> Tets;
  std::vector<std::array<Id, 4>> TetNeighbors;
  std::vector<std::array<Id, 4>> TetFaces;
  std::vector<std::array<Id, 6>> TetEdges;
  std::vector<Triangle> Faces;
  std::vector<std::array<Id, 2>> FaceTets;
  std::vector<EdgeVertices> Edges;
  std::vector<std::vector<Id>> VertexTets;
  std::vector<std::vector<Id>> VertexEdges;
};
} // namespace crossvol
