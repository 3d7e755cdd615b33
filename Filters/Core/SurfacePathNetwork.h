// SPDX-License-Identifier: AGPL-3.0-or-later
// Non-crossing paths of mesh edges on the boundary surface of a tet mesh, between surface anchors:
// the machinery under the boundary decomposition (paper section 2.1, after Praun et al. 2001) and
// the template's surface layout (section 2.4, after Kraevoy & Sheffer 2004).
//
// Model of the state:
// - Every boundary vertex is *free*, an *anchor*, or *on a path* (paths never share a vertex but
//   their end anchors).
// - Around each anchor the boundary faces form a counter-clockwise ring (seen from outside). The
//   paths leaving the anchor cut the ring into *sectors*; a sector is a corner of exactly one
//   *region* (a connected part of the surface cut along all paths).
// - Room invariant (why tracing never gets stuck in a corridor): no non-path edge joins two
//   non-free vertices. After each new path, such edges are split at their midpoints (surface
//   splits carried into the tets; original point ids unchanged). Then every region's free
//   vertices are connected and every sector has a free ring vertex, so a path between two
//   sectors of one region always exists.
#pragma once

#include "CellComplex.h"

#include <map>
#include <string>
#include <vector>

namespace crossvol
{
/// A corner of a region at an anchor: the ring positions strictly between two consecutive path
/// exits, counter-clockwise (all of the ring when no path leaves the anchor).
struct Sector
{
  Id anchorVertex = InvalidId;
  Id afterPath = InvalidId;  ///< path leaving at the clockwise end (InvalidId: no path at anchor)
  Id beforePath = InvalidId; ///< path leaving at the counter-clockwise end
  std::vector<Id> ringVertices; ///< ring vertices strictly inside the sector, ccw
};

/// One boundary loop of a region, with the region on its left (seen from outside): corners
/// (anchor vertices) and the paths between them, in order.
struct RegionLoop
{
  std::vector<Id> corners;        ///< anchor vertices, one per corner sector
  std::vector<Id> paths;          ///< paths[i] runs from corners[i] to corners[i+1]
  std::vector<Sector> sectors;    ///< the corner sectors, parallel to corners
};

struct SurfaceRegion
{
  std::vector<Id> faces;          ///< boundary face ids
  std::vector<RegionLoop> loops;  ///< boundary loops (empty for the whole uncut surface)
  std::vector<Id> isolatedAnchors; ///< anchor vertices inside the region that no path reaches
  long eulerCharacteristic = 0;   ///< of the region as a surface with boundary (disk: 1)
};

class SurfacePathNetwork
{
public:
  /// Works on the model in place: refinement splits model.mesh and extends model.anchorOfPoint
  /// and model.tetDomain (children keep their parent's label).
  explicit SurfacePathNetwork(ModelComplex& model);

  ModelComplex& model() { return Model; }
  const ModelComplex& model() const { return Model; }
  /// Boundary vertex of anchor id a (InvalidId if not a surface anchor).
  Id anchorVertex(Id anchorId) const;
  bool isFree(Id v) const { return VertexPath[v] == FreeVertex && !isAnchor(v); }
  bool isAnchor(Id v) const { return Model.anchorOfPoint[v] != InvalidId; }

  /// Neighbours of boundary vertex v, counter-clockwise seen from outside.
  std::vector<Id> ring(Id v) const;

  /// The sectors at anchor vertex v, counter-clockwise.
  std::vector<Sector> sectors(Id v) const;
  /// The sector at v whose counter-clockwise end is the exit of `beforePath` (InvalidId when v has
  /// no path: the whole ring).
  Sector sectorBefore(Id v, Id beforePath) const;

  /// Shortest path (Euclidean edge lengths) over free vertices, leaving `from` through a ring
  /// vertex of `start` and entering `to` from a ring vertex of `end`. Empty when none exists.
  std::vector<Id> shortestPath(const Sector& start, const Sector& end) const;
  /// Like shortestPath from any sector of `from` to any sector of `to`.
  std::vector<Id> shortestPathAnySector(Id from, Id to) const;
  /// Shortest path leaving through any of `starts` and entering through any of `ends` (all
  /// sectors of one start anchor and one end anchor).
  std::vector<Id> shortestPathBetween(const std::vector<Sector>& starts, const std::vector<Sector>& ends) const;

  /// Records a traced path (vertex sequence from anchor to anchor) and restores the room
  /// invariant around it. Returns the path's index.
  Id addPath(const std::vector<Id>& vertices, Id label);
  /// Forgets a path (its vertices become free again; refinement made for it stays).
  void removePath(Id path);
  Id numberOfPaths() const { return static_cast<Id>(Paths.size()); }
  const std::vector<Id>& pathVertices(Id path) const { return Paths[path].vertices; }
  Id pathLabel(Id path) const { return Paths[path].label; }
  bool pathAlive(Id path) const { return !Paths[path].vertices.empty(); }

  /// Regions of the surface cut along all live paths.
  std::vector<SurfaceRegion> regions() const;
  /// Connected components of the free boundary vertices (InvalidId for other vertices): two
  /// sectors can be joined by a path exactly when they have free ring vertices in one component.
  std::vector<Id> freeVertexComponents() const;
  bool sectorsMeet(const Sector& a, const Sector& b, const std::vector<Id>& components) const;
  /// Whether (a, b) is an edge of a live path.
  bool isPathEdge(Id a, Id b) const;

  Id splits() const { return Splits; }

private:
  static constexpr Id FreeVertex = -1;
  struct Path
  {
    std::vector<Id> vertices;
    Id label = InvalidId;
  };

  void growVertexArrays();
  /// Rings change only around a split edge: its ends and the third vertices of its two boundary
  /// faces (and the new midpoint). Their cached rings are dropped.
  void invalidateRingsAround(Id a, Id b);
  void restoreRoom(const std::vector<Id>& around);
  bool splitEdgeAtMidpoint(Id a, Id b);
  /// Ring position (index into ring(v)) at which path p leaves anchor v; -1 if it does not.
  Id exitVertex(Id anchorVertex, Id path) const;
  std::vector<Id> boundaryFacesAround(Id v) const;

  ModelComplex& Model;
  std::vector<Path> Paths;
  std::vector<Id> VertexPath; ///< per vertex: the path through it (FreeVertex when none)
  std::vector<std::vector<Id>> AnchorPaths; ///< per vertex: paths ending there (anchors only)
  std::vector<char> OnBoundary;                ///< per vertex: lies on the boundary surface
  std::vector<Id> BoundaryVertices;            ///< the vertices with OnBoundary set
  std::map<Id, Id> VertexOfAnchor;             ///< anchor id -> boundary vertex
  // Rings are asked for far more often than they change (Dijkstra, flood fills): cache them.
  mutable std::vector<std::vector<Id>> RingCache;
  mutable std::vector<char> RingCached;
  Id Splits = 0;
};
} // namespace crossvol
