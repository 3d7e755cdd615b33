// SPDX-License-Identifier: AGPL-3.0-or-later
#include "InteriorCurveTracer.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace crossvol
{
namespace
{
/// Rounds of "split the virtual nodes of the path, search again". One round suffices unless two
/// virtual nodes of one path share a tet (the first split then changes the second's tet); the
/// bound only keeps a pathological case from looping.
constexpr int MaxVirtualRounds = 8;


/// What a path must keep away from, computed once per trace from the current skeleton.
struct Obstacles
{
  std::vector<char> blocked;           ///< per vertex: boundary, anchor, on a curve or patch
  std::set<EdgeVertices> skeletonEdges; ///< curve edges and edges of patch faces
  std::set<Triangle> patchFaces;
};

Obstacles obstaclesOf(const ModelComplex& model)
{
  const TetMesh& mesh = model.mesh;
  Obstacles obstacles;
  obstacles.blocked.assign(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    const bool anchor = v < static_cast<Id>(model.anchorOfPoint.size()) && model.anchorOfPoint[v] != InvalidId;
    obstacles.blocked[v] = anchor || mesh.isBoundaryVertex(v);
  }
  for (const LabeledEdge& edge : model.curveEdges)
  {
    obstacles.skeletonEdges.insert(sortedIds(edge.vertices));
    for (Id v : edge.vertices)
    {
      obstacles.blocked[v] = 1;
    }
  }
  for (const LabeledFace& face : model.patchFaces)
  {
    const Triangle t = sortedIds(face.vertices);
    obstacles.patchFaces.insert(t);
    obstacles.skeletonEdges.insert({ t[0], t[1] });
    obstacles.skeletonEdges.insert({ t[0], t[2] });
    obstacles.skeletonEdges.insert({ t[1], t[2] });
    for (Id v : t)
    {
      obstacles.blocked[v] = 1;
    }
  }
  return obstacles;
}

/// The search graph of one trace. Nodes: mesh vertices [0, P), then (with virtual edges) the
/// centroids of faces [P, P + F). Only free vertices and the two end anchors are reachable, and
/// only centroids of interior non-patch faces, so every path found obeys the rules of the header.
class CurveGraph
{
public:
  CurveGraph(const TetMesh& mesh, const Obstacles& obstacles, Id source, Id target, bool withVirtual)
    : Mesh(mesh), Obs(obstacles), Source(source), Target(target), WithVirtual(withVirtual),
      Points(mesh.numberOfPoints())
  {
  }

  Id numberOfNodes() const { return Points + (WithVirtual ? Mesh.numberOfFaces() : 0); }
  bool isFaceNode(Id n) const { return n >= Points; }
  Id faceOf(Id n) const { return n - Points; }

  Vec3 position(Id n) const
  {
    if (!isFaceNode(n))
    {
      return Mesh.point(n);
    }
    const Triangle& f = Mesh.faceVertices(faceOf(n));
    return (1.0 / 3.0) * (Mesh.point(f[0]) + Mesh.point(f[1]) + Mesh.point(f[2]));
  }

  /// Calls visit(m) for every node m reachable from n in one step.
  void forEachNeighbour(Id n, const std::function<void(Id)>& visit) const
  {
    if (isFaceNode(n))
    {
      forEachNeighbourOfFace(faceOf(n), visit);
      return;
    }
    for (Id e : Mesh.vertexEdges(n))
    {
      const Id w = Mesh.otherVertex(e, n);
      if (enterable(w) && (w != Target || n != Source || directEdgeAllowed(e)))
      {
        visit(w);
      }
    }
    if (!WithVirtual)
    {
      return;
    }
    for (Id t : Mesh.vertexTets(n))
    {
      forEachUsableFaceOf(t, InvalidId, visit);
    }
  }

private:
  bool enterable(Id v) const { return v == Target || !Obs.blocked[v]; }

  /// The anchor-to-anchor edge: through the solid, not along the existing skeleton.
  bool directEdgeAllowed(Id e) const
  {
    return !Mesh.isBoundaryEdge(e) && Obs.skeletonEdges.count(Mesh.edgeVertices(e)) == 0;
  }

  /// A face centroid is free unless the face is on the boundary or on a patch.
  bool usableFace(Id f) const
  {
    return !Mesh.isBoundaryFace(f) && Obs.patchFaces.count(Mesh.faceVertices(f)) == 0;
  }

  void forEachUsableFaceOf(Id t, Id except, const std::function<void(Id)>& visit) const
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id f = Mesh.tetFace(t, i);
      if (f != except && usableFace(f))
      {
        visit(Points + f);
      }
    }
  }

  /// A face centroid reaches the face's vertices and, in each of its tets, the opposite vertex
  /// and the centroids of the other faces: after splitting the faces in path order, the earlier
  /// centroid is the vertex opposite the later face, so those steps become mesh edges too. Chains
  /// of centroids cross tets whose vertices are all taken (e.g. at a corner anchor whose
  /// neighbours all lie on the surface).
  void forEachNeighbourOfFace(Id f, const std::function<void(Id)>& visit) const
  {
    const auto visitVertex = [&](Id v) {
      if (enterable(v))
      {
        visit(v);
      }
    };
    for (Id v : Mesh.faceVertices(f))
    {
      visitVertex(v);
    }
    for (Id t : Mesh.faceTets(f))
    {
      for (int i = 0; t != InvalidId && i < 4; ++i)
      {
        if (Mesh.tetFace(t, i) == f)
        {
          visitVertex(Mesh.tet(t)[i]); // face i is opposite vertex i
        }
      }
      if (t != InvalidId)
      {
        forEachUsableFaceOf(t, f, visit);
      }
    }
  }

  const TetMesh& Mesh;
  const Obstacles& Obs;
  Id Source;
  Id Target;
  bool WithVirtual;
  Id Points;
};

/// Dijkstra from graph source to target; the node sequence, empty when target is unreachable.
std::vector<Id> shortestPath(const CurveGraph& graph, Id source, Id target)
{
  const std::size_t n = static_cast<std::size_t>(graph.numberOfNodes());
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<Id> previous(n, InvalidId);
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[source] = 0;
  heap.push({ 0.0, source });
  while (!heap.empty())
  {
    const auto [d, node] = heap.top();
    heap.pop();
    if (d > dist[node])
    {
      continue; // stale entry
    }
    if (node == target)
    {
      break;
    }
    const Vec3 p = graph.position(node);
    graph.forEachNeighbour(node, [&](Id next) {
      const double candidate = d + distance(p, graph.position(next));
      if (candidate < dist[next])
      {
        dist[next] = candidate;
        previous[next] = node;
        heap.push({ candidate, next });
      }
    });
  }
  std::vector<Id> path;
  if (previous[target] == InvalidId)
  {
    return path;
  }
  for (Id node = target; node != InvalidId; node = previous[node])
  {
    path.push_back(node);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// Extends the per-point and per-tet labels after a split (children keep their parent's C-poly).
void adoptSplit(ModelComplex& model, const SplitResult& split)
{
  model.anchorOfPoint.resize(static_cast<std::size_t>(model.mesh.numberOfPoints()), InvalidId);
  model.tetDomain.resize(static_cast<std::size_t>(model.mesh.numberOfTets()), InvalidId);
  for (const auto& [parent, child] : split.tetChildren)
  {
    model.tetDomain[child] = model.tetDomain[parent];
  }
}

/// The faces of a found path's centroid nodes, by vertices: splitting one face cuts its tets,
/// which changes the ids of later faces' tets but not the later faces' vertices.
std::vector<Triangle> virtualFacesOf(const CurveGraph& graph, const TetMesh& mesh, const std::vector<Id>& path)
{
  std::vector<Triangle> faces;
  for (Id n : path)
  {
    if (graph.isFaceNode(n))
    {
      faces.push_back(mesh.faceVertices(graph.faceOf(n)));
    }
  }
  return faces;
}

/// Splits the face with these vertices at its centroid; the new point, or InvalidId.
Id splitAtCentroid(ModelComplex& model, const Triangle& vertices)
{
  TetMesh& mesh = model.mesh;
  const Id f = mesh.findFace(vertices[0], vertices[1], vertices[2]);
  if (f == InvalidId)
  {
    return InvalidId;
  }
  const Vec3 centroid =
    (1.0 / 3.0) * (mesh.point(vertices[0]) + mesh.point(vertices[1]) + mesh.point(vertices[2]));
  const SplitResult split = mesh.splitFace(f, centroid);
  if (!split.ok)
  {
    return InvalidId;
  }
  adoptSplit(model, split);
  return split.newPoint;
}

void recordCurve(ModelComplex& model, const std::vector<Id>& path, Id templateEdge)
{
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
  {
    model.curveEdges.push_back({ sortedIds(EdgeVertices{ path[k], path[k + 1] }), templateEdge });
  }
}

Id vertexOfAnchor(const ModelComplex& model, Id anchorId)
{
  const auto found = std::find(model.anchorOfPoint.begin(), model.anchorOfPoint.end(), anchorId);
  return found == model.anchorOfPoint.end() ? InvalidId : static_cast<Id>(found - model.anchorOfPoint.begin());
}

bool hasCurve(const ModelComplex& model, Id templateEdge)
{
  return std::any_of(model.curveEdges.begin(), model.curveEdges.end(),
    [&](const LabeledEdge& e) { return e.domain == templateEdge; });
}

/// Why edge e cannot be traced at all, or "".
std::string precondition(const ModelComplex& model, const TemplateComplex& psi, Id e, Id source, Id target)
{
  if (e < 0 || e >= static_cast<Id>(psi.edges.size()))
  {
    return "template edge " + std::to_string(e) + ": no such edge";
  }
  if (psi.isBoundaryEdge(e))
  {
    return describeTemplateEdge(psi, e) + ": a boundary edge (traced by the boundary decomposition)";
  }
  if (hasCurve(model, e))
  {
    return describeTemplateEdge(psi, e) + ": already has a curve";
  }
  if (source == InvalidId || target == InvalidId)
  {
    return describeTemplateEdge(psi, e) + ": an anchor is not a vertex of the model";
  }
  return "";
}
} // namespace

std::string describeTemplateEdge(const TemplateComplex& psi, Id templateEdge)
{
  const EdgeVertices& anchors = psi.edges[templateEdge];
  return "template edge " + std::to_string(templateEdge) + " (anchors " + std::to_string(anchors[0]) + "-" +
    std::to_string(anchors[1]) + ")";
}

TraceResult traceInteriorCurve(ModelComplex& model, const TemplateComplex& psi, Id templateEdge)
{
  TraceResult result;
  const bool known = templateEdge >= 0 && templateEdge < static_cast<Id>(psi.edges.size());
  const Id source = known ? vertexOfAnchor(model, psi.edges[templateEdge][0]) : InvalidId;
  const Id target = known ? vertexOfAnchor(model, psi.edges[templateEdge][1]) : InvalidId;
  result.error = precondition(model, psi, templateEdge, source, target);
  if (!result.error.empty())
  {
    return result;
  }
  // Splits make new free vertices but do not change what is blocked: the obstacles of the
  // original points stay valid, new points are appended as free.
  Obstacles obstacles = obstaclesOf(model);
  for (int round = 0; round < MaxVirtualRounds; ++round)
  {
    const CurveGraph real(model.mesh, obstacles, source, target, false);
    result.path = shortestPath(real, source, target);
    if (!result.path.empty())
    {
      recordCurve(model, result.path, templateEdge);
      return result;
    }
    const CurveGraph withVirtual(model.mesh, obstacles, source, target, true);
    const std::vector<Id> virtualPath = shortestPath(withVirtual, source, target);
    if (virtualPath.empty())
    {
      result.error = describeTemplateEdge(psi, templateEdge) +
        ": no interior path avoids the existing curves and patches";
      return result;
    }
    Id made = 0;
    for (const Triangle& face : virtualFacesOf(withVirtual, model.mesh, virtualPath))
    {
      const Id point = splitAtCentroid(model, face);
      if (point != InvalidId)
      {
        result.newPoints.push_back(point);
        obstacles.blocked.push_back(0);
        ++made;
      }
    }
    if (made == 0)
    {
      break;
    }
    obstacles.blocked.resize(static_cast<std::size_t>(model.mesh.numberOfPoints()), 0);
  }
  result.error = describeTemplateEdge(psi, templateEdge) +
    ": splitting along virtual edges did not open a path of mesh edges";
  return result;
}

CurveTracingResult traceInteriorCurves(
  ModelComplex& model, const TemplateComplex& psi, const std::vector<Id>& templateEdges, const ProgressCallback& progress)
{
  std::vector<std::pair<double, Id>> pending;
  for (Id e : templateEdges)
  {
    if (!psi.isBoundaryEdge(e) && !hasCurve(model, e))
    {
      // Model positions, not the template's: a convex realization moves the template's anchors.
      const Id a = vertexOfAnchor(model, psi.edges[e][0]);
      const Id b = vertexOfAnchor(model, psi.edges[e][1]);
      const bool found = a != InvalidId && b != InvalidId;
      pending.push_back({ found ? distance(model.mesh.point(a), model.mesh.point(b)) : 0.0, e });
    }
  }
  std::sort(pending.begin(), pending.end());
  pending.erase(std::unique(pending.begin(), pending.end()), pending.end());
  CurveTracingResult result;
  for (const auto& [length, e] : pending)
  {
    TraceResult traced = traceInteriorCurve(model, psi, e);
    result.newPoints.insert(result.newPoints.end(), traced.newPoints.begin(), traced.newPoints.end());
    if (!traced.error.empty())
    {
      result.error = traced.error;
      return result;
    }
    ++result.curvesTraced;
    if (progress && !progress(static_cast<double>(result.curvesTraced) / static_cast<double>(pending.size())))
    {
      result.error = "aborted";
      return result;
    }
  }
  if (progress)
  {
    progress(1.0);
  }
  return result;
}

CurveTracingResult traceMissingInteriorCurves(
  ModelComplex& model, const TemplateComplex& psi, const ProgressCallback& progress)
{
  std::vector<Id> all(psi.edges.size());
  for (Id e = 0; e < static_cast<Id>(all.size()); ++e)
  {
    all[e] = e;
  }
  return traceInteriorCurves(model, psi, all, progress);
}
} // namespace crossvol
