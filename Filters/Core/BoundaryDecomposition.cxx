// SPDX-License-Identifier: AGPL-3.0-or-later
// Consistent boundary decomposition (paper section 2.1), after Praun et al. 2001:
// - trace a spanning tree of the template's boundary edges first (a tree cannot cut the surface
//   into pieces, so it cannot block), then the other edges, shortest first;
// - each path leaves and enters its anchors in the sector between its template neighbours
//   (cyclic order equal to the template's), over free vertices only (no crossing, no touching);
// - after each path, every untraced edge must still be traceable (its two sectors in one region);
//   a path that blocks another is withdrawn and the next candidate is tried.
// Finally every region must be a disk bounded by exactly the three curves of one template face.
#include "BoundaryDecomposition.h"

#include "CyclicOrder.h"
#include "DisjointSets.h"
#include "SurfacePathNetwork.h"

#include <algorithm>
#include <sstream>

namespace crossvol
{
namespace
{
std::string describeEdge(const TemplateComplex& psi, Id e)
{
  std::ostringstream out;
  out << "template edge " << e << " (anchors " << psi.edges[e][0] << "-" << psi.edges[e][1] << ")";
  return out.str();
}

/// Traces the template's boundary edges consistently on one model.
class ConsistentTracer
{
public:
  ConsistentTracer(SurfacePathNetwork& network, const TemplateComplex& psi)
    : Network(network), Psi(psi), PathOfEdge(psi.edges.size(), InvalidId)
  {
  }

  /// The sector at anchor `a` where template edge e must leave: between the model paths of e's
  /// nearest traced neighbours in the template's counter-clockwise order around a. `ok` is false
  /// when the model's order around a no longer matches (cannot happen if every path was traced
  /// in its sector; checked anyway).
  Sector requiredSector(Id e, Id anchorId, bool& ok) const
  {
    ok = true;
    const Id v = Network.anchorVertex(anchorId);
    const std::vector<Id> order = Psi.boundaryEdgesAroundAnchor(anchorId);
    const auto at = std::find(order.begin(), order.end(), e);
    if (at == order.end())
    {
      ok = false;
      return {};
    }
    const size_t n = order.size();
    const size_t i = static_cast<size_t>(at - order.begin());
    Id previous = InvalidId;
    Id next = InvalidId;
    for (size_t k = 1; k < n && next == InvalidId; ++k)
    {
      next = PathOfEdge[order[(i + k) % n]];
    }
    for (size_t k = 1; k < n && previous == InvalidId; ++k)
    {
      previous = PathOfEdge[order[(i + n - k) % n]];
    }
    if (next == InvalidId)
    {
      return Network.sectors(v).front(); // nothing traced at this anchor yet: the whole ring
    }
    Sector sector = Network.sectorBefore(v, next);
    ok = sector.afterPath == previous;
    return sector;
  }

  bool traceable(Id e, const std::vector<Id>& components) const
  {
    bool okA = false;
    bool okB = false;
    const Sector a = requiredSector(e, Psi.edges[e][0], okA);
    const Sector b = requiredSector(e, Psi.edges[e][1], okB);
    return okA && okB && Network.sectorsMeet(a, b, components);
  }

  /// Traces e in its sectors; keeps the path unless it blocks one of `pending`.
  std::string tryTrace(Id e, const std::vector<Id>& pending)
  {
    bool okA = false;
    bool okB = false;
    const Sector a = requiredSector(e, Psi.edges[e][0], okA);
    const Sector b = requiredSector(e, Psi.edges[e][1], okB);
    if (!okA || !okB)
    {
      return "the curves already traced around its anchors are not in the template's cyclic order";
    }
    const std::vector<Id> path = Network.shortestPath(a, b);
    if (path.empty())
    {
      return "no free path joins its anchors in the required sectors (blocked)";
    }
    const Id id = Network.addPath(path, e);
    PathOfEdge[e] = id;
    const std::vector<Id> components = Network.freeVertexComponents();
    for (Id other : pending)
    {
      if (other != e && !traceable(other, components))
      {
        Network.removePath(id);
        PathOfEdge[e] = InvalidId;
        return "its shortest path would block " + describeEdge(Psi, other);
      }
    }
    return {};
  }

  std::vector<Id> PathOfEdgeIds() const { return PathOfEdge; }

private:
  SurfacePathNetwork& Network;
  const TemplateComplex& Psi;
  std::vector<Id> PathOfEdge;
};

/// Labels every region with the template face bounded by its three curves.
std::string labelPatches(const SurfacePathNetwork& network, const TemplateComplex& psi, ModelComplex& model)
{
  std::vector<char> faceUsed(psi.faces.size(), 0);
  for (const SurfaceRegion& region : network.regions())
  {
    const bool triangle = region.loops.size() == 1 && region.loops[0].corners.size() == 3 &&
      region.isolatedAnchors.empty() && region.eulerCharacteristic == 1;
    if (!triangle)
    {
      std::ostringstream out;
      out << "a boundary region of " << region.faces.size() << " triangles is not a disk with three curves ("
          << region.loops.size() << " boundary loops, Euler characteristic " << region.eulerCharacteristic
          << ", " << region.isolatedAnchors.size() << " anchors inside)";
      return out.str();
    }
    const RegionLoop& loop = region.loops[0];
    const Id a = model.anchorOfPoint[loop.corners[0]];
    const Id b = model.anchorOfPoint[loop.corners[1]];
    const Id c = model.anchorOfPoint[loop.corners[2]];
    const Id f = psi.faceId(a, b, c);
    if (f == InvalidId || !psi.isBoundaryFace(f) || faceUsed[f])
    {
      std::ostringstream out;
      out << "a boundary region has corners " << a << ", " << b << ", " << c
          << " but the template has no (other) boundary face on them";
      return out.str();
    }
    const Triangle oriented = psi.orientedBoundaryFace(f);
    if (!sameCyclicOrder({ a, b, c }, { oriented[0], oriented[1], oriented[2] }))
    {
      std::ostringstream out;
      out << "the boundary region on anchors " << a << ", " << b << ", " << c
          << " is oriented against the template's face " << f << " (mirrored layout)";
      return out.str();
    }
    faceUsed[f] = 1;
    for (Id face : region.faces)
    {
      model.patchFaces.push_back({ model.mesh.faceVertices(face), f });
    }
  }
  return {};
}

void writeCurves(const SurfacePathNetwork& network, ModelComplex& model)
{
  for (Id p = 0; p < network.numberOfPaths(); ++p)
  {
    if (!network.pathAlive(p))
    {
      continue;
    }
    const std::vector<Id>& vertices = network.pathVertices(p);
    for (size_t i = 0; i + 1 < vertices.size(); ++i)
    {
      model.curveEdges.push_back({ { std::min(vertices[i], vertices[i + 1]), std::max(vertices[i], vertices[i + 1]) },
        network.pathLabel(p) });
    }
  }
}

/// Drops earlier boundary curves and patches (the decomposition is recomputed).
void clearBoundarySkeleton(ModelComplex& model, const TemplateComplex& psi)
{
  auto boundaryEdge = [&](const LabeledEdge& e) { return e.domain >= 0 && psi.isBoundaryEdge(e.domain); };
  auto boundaryFace = [&](const LabeledFace& f) { return f.domain >= 0 && psi.isBoundaryFace(f.domain); };
  model.curveEdges.erase(std::remove_if(model.curveEdges.begin(), model.curveEdges.end(), boundaryEdge),
    model.curveEdges.end());
  model.patchFaces.erase(std::remove_if(model.patchFaces.begin(), model.patchFaces.end(), boundaryFace),
    model.patchFaces.end());
}
} // namespace

std::vector<Id> boundaryTracingOrder(const TemplateComplex& psi)
{
  // The template's geometry, not the model's: every model must trace its curves in one order
  // (the order decides which curve has to bend around which), and a deformed model's anchor
  // distances sort differently (the hand and its bent copy differ from the first edge on).
  std::vector<double> length(psi.edges.size(), 0.0);
  std::vector<Id> edges;
  for (Id e = 0; e < static_cast<Id>(psi.edges.size()); ++e)
  {
    if (psi.isBoundaryEdge(e))
    {
      edges.push_back(e);
      length[e] =
        distance(psi.anchorPosition(psi.edges[e][0]), psi.anchorPosition(psi.edges[e][1]));
    }
  }
  std::sort(edges.begin(), edges.end(), [&](Id a, Id b) { return length[a] < length[b]; });
  // Kruskal: an edge joining two trees of the forest so far goes into the spanning tree.
  DisjointSets forest(psi.anchorIds.size());
  std::vector<Id> tree;
  std::vector<Id> rest;
  for (Id e : edges)
  {
    const size_t a = forest.find(static_cast<size_t>(psi.pointOfAnchor(psi.edges[e][0])));
    const size_t b = forest.find(static_cast<size_t>(psi.pointOfAnchor(psi.edges[e][1])));
    (a != b ? tree : rest).push_back(e);
    forest.unite(a, b);
  }
  tree.insert(tree.end(), rest.begin(), rest.end());
  return tree;
}

BoundaryDecompositionResult decomposeBoundary(
  ModelComplex& model, const TemplateComplex& psi, const ProgressCallback& progress)
{
  BoundaryDecompositionResult result;
  clearBoundarySkeleton(model, psi);
  if (!model.curveEdges.empty() || !model.patchFaces.empty())
  {
    result.error = "the model already has interior curves or patches; decompose its boundary first";
    return result;
  }
  SurfacePathNetwork network(model);
  for (Id e = 0; e < static_cast<Id>(psi.edges.size()); ++e)
  {
    if (!psi.isBoundaryEdge(e))
    {
      continue;
    }
    const Id a = network.anchorVertex(psi.edges[e][0]);
    const Id b = network.anchorVertex(psi.edges[e][1]);
    if (a == InvalidId || b == InvalidId)
    {
      result.error = describeEdge(psi, e) + ": its anchors must be vertices on the model's boundary surface";
      return result;
    }
  }

  ConsistentTracer tracer(network, psi);
  std::vector<Id> pending = boundaryTracingOrder(psi);
  const size_t total = pending.size();
  // Each round traces one edge or fails: at most `total` rounds of at most `total` attempts.
  while (!pending.empty())
  {
    std::string firstReason;
    bool traced = false;
    for (size_t k = 0; k < pending.size() && !traced; ++k)
    {
      const std::string reason = tracer.tryTrace(pending[k], pending);
      if (reason.empty())
      {
        pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(k));
        traced = true;
      }
      else if (firstReason.empty())
      {
        firstReason = describeEdge(psi, pending[k]) + ": " + reason;
      }
    }
    if (!traced)
    {
      result.error = "cannot trace the boundary curves consistently; " + firstReason;
      result.splits = network.splits();
      return result;
    }
    if (progress && !progress(0.9 * static_cast<double>(total - pending.size()) / static_cast<double>(total)))
    {
      result.error = "aborted";
      return result;
    }
  }
  writeCurves(network, model);
  result.error = labelPatches(network, psi, model);
  result.splits = network.splits();
  if (!result.error.empty())
  {
    model.curveEdges.clear();
    model.patchFaces.clear();
  }
  if (progress)
  {
    progress(1.0);
  }
  return result;
}
} // namespace crossvol
