// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SurfacePathNetwork.h"

#include "CyclicOrder.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace crossvol
{
SurfacePathNetwork::SurfacePathNetwork(ModelComplex& model)
  : Model(model)
{
  Model.anchorOfPoint.resize(static_cast<size_t>(Model.mesh.numberOfPoints()), InvalidId);
  Model.tetDomain.resize(static_cast<size_t>(Model.mesh.numberOfTets()), InvalidId);
  growVertexArrays();
  for (Id f : Model.mesh.boundaryFaces())
  {
    for (Id v : Model.mesh.faceVertices(f))
    {
      OnBoundary[v] = 1;
    }
  }
  // Two anchors joined by an edge leave no room between them: split such edges first.
  std::vector<Id> anchors;
  for (Id v = 0; v < Model.mesh.numberOfPoints(); ++v)
  {
    if (OnBoundary[v])
    {
      BoundaryVertices.push_back(v);
      if (isAnchor(v))
      {
        anchors.push_back(v);
        VertexOfAnchor[Model.anchorOfPoint[v]] = v;
      }
    }
  }
  restoreRoom(anchors);
}

void SurfacePathNetwork::growVertexArrays()
{
  const size_t n = static_cast<size_t>(Model.mesh.numberOfPoints());
  VertexPath.resize(n, FreeVertex);
  AnchorPaths.resize(n);
  OnBoundary.resize(n, 0);
  RingCache.resize(n);
  RingCached.resize(n, 0);
  Model.anchorOfPoint.resize(n, InvalidId);
}

void SurfacePathNetwork::invalidateRingsAround(Id a, Id b)
{
  RingCached[a] = RingCached[b] = 0;
  for (Id f : boundaryFacesAround(a))
  {
    const Triangle& t = Model.mesh.faceVertices(f);
    if (std::count(t.begin(), t.end(), b) == 1)
    {
      for (Id v : t)
      {
        RingCached[v] = 0;
      }
    }
  }
}

Id SurfacePathNetwork::anchorVertex(Id anchorId) const
{
  const auto it = VertexOfAnchor.find(anchorId);
  return it == VertexOfAnchor.end() ? InvalidId : it->second;
}

std::vector<Id> SurfacePathNetwork::boundaryFacesAround(Id v) const
{
  std::vector<Id> faces;
  for (Id t : Model.mesh.vertexTets(v))
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id f = Model.mesh.tetFace(t, i);
      if (Model.mesh.tet(t)[i] != v && Model.mesh.isBoundaryFace(f))
      {
        faces.push_back(f);
      }
    }
  }
  return faces;
}

std::vector<Id> SurfacePathNetwork::ring(Id v) const
{
  if (!RingCached[v])
  {
    std::vector<Triangle> fan;
    for (Id f : boundaryFacesAround(v))
    {
      fan.push_back(Model.mesh.orientedBoundaryFace(f));
    }
    RingCache[v] = fanNeighbors(v, fan);
    RingCached[v] = 1;
  }
  return RingCache[v];
}

Id SurfacePathNetwork::exitVertex(Id anchor, Id path) const
{
  const std::vector<Id>& p = Paths[path].vertices;
  if (p.size() < 2)
  {
    return InvalidId;
  }
  if (p.front() == anchor)
  {
    return p[1];
  }
  return p.back() == anchor ? p[p.size() - 2] : InvalidId;
}

std::vector<Sector> SurfacePathNetwork::sectors(Id v) const
{
  const std::vector<Id> around = ring(v);
  const Id n = static_cast<Id>(around.size());
  // Ring positions of the exits, sorted counter-clockwise.
  std::vector<std::pair<Id, Id>> exits; // (position, path)
  for (Id p : AnchorPaths[v])
  {
    const Id exit = exitVertex(v, p);
    const auto it = std::find(around.begin(), around.end(), exit);
    if (it != around.end())
    {
      exits.emplace_back(static_cast<Id>(it - around.begin()), p);
    }
  }
  std::sort(exits.begin(), exits.end());
  std::vector<Sector> result;
  if (exits.empty())
  {
    result.push_back({ v, InvalidId, InvalidId, around });
    return result;
  }
  for (size_t k = 0; k < exits.size(); ++k)
  {
    const auto& [from, after] = exits[k];
    const auto& [to, before] = exits[(k + 1) % exits.size()];
    Sector sector{ v, after, before, {} };
    for (Id i = (from + 1) % n; i != to; i = (i + 1) % n)
    {
      sector.ringVertices.push_back(around[i]);
    }
    result.push_back(std::move(sector));
  }
  return result;
}

Sector SurfacePathNetwork::sectorBefore(Id v, Id beforePath) const
{
  for (Sector& s : sectors(v))
  {
    if (s.beforePath == beforePath)
    {
      return s;
    }
  }
  return { v, InvalidId, InvalidId, {} };
}

namespace
{
using QueueEntry = std::pair<double, Id>;
using MinQueue = std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>>;
} // namespace

std::vector<Id> SurfacePathNetwork::shortestPath(const Sector& start, const Sector& end) const
{
  std::vector<Sector> starts{ start };
  std::vector<Sector> ends{ end };
  return shortestPathBetween(starts, ends);
}

std::vector<Id> SurfacePathNetwork::shortestPathAnySector(Id from, Id to) const
{
  return shortestPathBetween(sectors(from), sectors(to));
}

std::vector<Id> SurfacePathNetwork::shortestPathBetween(
  const std::vector<Sector>& starts, const std::vector<Sector>& ends) const
{
  if (starts.empty() || ends.empty())
  {
    return {};
  }
  const Id source = starts.front().anchorVertex;
  const Id target = ends.front().anchorVertex;
  const TetMesh& mesh = Model.mesh;
  // Dijkstra over free vertices; the target is entered only from its allowed ring vertices.
  std::vector<char> entersTarget(static_cast<size_t>(mesh.numberOfPoints()), 0);
  for (const Sector& s : ends)
  {
    for (Id r : s.ringVertices)
    {
      entersTarget[r] = 1;
    }
  }
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(static_cast<size_t>(mesh.numberOfPoints()), infinity);
  std::vector<Id> previous(static_cast<size_t>(mesh.numberOfPoints()), InvalidId);
  MinQueue queue;
  for (const Sector& s : starts)
  {
    for (Id r : s.ringVertices)
    {
      const double d = crossvol::distance(mesh.point(source), mesh.point(r));
      if (isFree(r) && d < distance[r])
      {
        distance[r] = d;
        previous[r] = source;
        queue.emplace(d, r);
      }
    }
  }
  while (!queue.empty())
  {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > distance[u])
    {
      continue;
    }
    if (u == target)
    {
      break;
    }
    for (Id w : ring(u))
    {
      if (!(isFree(w) || (w == target && entersTarget[u])))
      {
        continue;
      }
      const double candidate = d + crossvol::distance(mesh.point(u), mesh.point(w));
      if (candidate < distance[w])
      {
        distance[w] = candidate;
        previous[w] = u;
        queue.emplace(candidate, w);
      }
    }
  }
  if (previous[target] == InvalidId)
  {
    return {};
  }
  std::vector<Id> path{ target };
  while (path.back() != source)
  {
    path.push_back(previous[path.back()]);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

Id SurfacePathNetwork::addPath(const std::vector<Id>& vertices, Id label)
{
  const Id id = static_cast<Id>(Paths.size());
  Paths.push_back({ vertices, label });
  for (size_t i = 1; i + 1 < vertices.size(); ++i)
  {
    VertexPath[vertices[i]] = id;
  }
  AnchorPaths[vertices.front()].push_back(id);
  AnchorPaths[vertices.back()].push_back(id);
  restoreRoom(vertices);
  return id;
}

void SurfacePathNetwork::removePath(Id path)
{
  std::vector<Id>& vertices = Paths[path].vertices;
  for (size_t i = 1; i + 1 < vertices.size(); ++i)
  {
    VertexPath[vertices[i]] = FreeVertex;
  }
  for (Id end : { vertices.front(), vertices.back() })
  {
    auto& list = AnchorPaths[end];
    list.erase(std::remove(list.begin(), list.end(), path), list.end());
  }
  vertices.clear();
}

bool SurfacePathNetwork::isPathEdge(Id a, Id b) const
{
  auto onPathNextTo = [this](Id path, Id u, Id w) {
    const std::vector<Id>& p = Paths[path].vertices;
    for (size_t i = 0; i + 1 < p.size(); ++i)
    {
      if ((p[i] == u && p[i + 1] == w) || (p[i] == w && p[i + 1] == u))
      {
        return true;
      }
    }
    return false;
  };
  if (VertexPath[a] != FreeVertex)
  {
    return onPathNextTo(VertexPath[a], a, b);
  }
  for (Id p : AnchorPaths[a])
  {
    if (exitVertex(a, p) == b)
    {
      return true;
    }
  }
  return false;
}

void SurfacePathNetwork::restoreRoom(const std::vector<Id>& around)
{
  for (Id v : around)
  {
    for (Id w : ring(v))
    {
      if (!isFree(w) && !isFree(v) && !isPathEdge(v, w))
      {
        splitEdgeAtMidpoint(v, w);
      }
    }
  }
}

bool SurfacePathNetwork::splitEdgeAtMidpoint(Id a, Id b)
{
  TetMesh& mesh = Model.mesh;
  const Id e = mesh.findEdge(a, b);
  if (e == InvalidId)
  {
    return false;
  }
  const Vec3 midpoint = 0.5 * (mesh.point(a) + mesh.point(b));
  invalidateRingsAround(a, b);
  const SplitResult split = mesh.splitEdge(e, midpoint);
  if (!split.ok)
  {
    return false;
  }
  ++Splits;
  growVertexArrays();
  OnBoundary[split.newPoint] = 1; // only surface edges are split here
  BoundaryVertices.push_back(split.newPoint);
  Model.tetDomain.resize(static_cast<size_t>(mesh.numberOfTets()), InvalidId);
  for (const auto& [parent, child] : split.tetChildren)
  {
    Model.tetDomain[child] = Model.tetDomain[parent];
  }
  return true;
}

std::vector<Id> SurfacePathNetwork::freeVertexComponents() const
{
  const Id n = Model.mesh.numberOfPoints();
  std::vector<Id> component(static_cast<size_t>(n), InvalidId);
  Id next = 0;
  std::vector<Id> stack;
  for (Id seed : BoundaryVertices)
  {
    if (component[seed] != InvalidId || !isFree(seed))
    {
      continue;
    }
    component[seed] = next;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const Id u = stack.back();
      stack.pop_back();
      for (Id w : ring(u))
      {
        if (isFree(w) && component[w] == InvalidId)
        {
          component[w] = next;
          stack.push_back(w);
        }
      }
    }
    ++next;
  }
  return component;
}

bool SurfacePathNetwork::sectorsMeet(const Sector& a, const Sector& b, const std::vector<Id>& component) const
{
  for (Id u : a.ringVertices)
  {
    if (!isFree(u))
    {
      continue;
    }
    for (Id w : b.ringVertices)
    {
      if (isFree(w) && component[u] == component[w])
      {
        return true;
      }
    }
  }
  return false;
}

std::vector<SurfaceRegion> SurfacePathNetwork::regions() const
{
  const TetMesh& mesh = Model.mesh;
  // Boundary faces, flood-filled across non-path edges.
  std::vector<Id> regionOfFace(static_cast<size_t>(mesh.numberOfFaces()), InvalidId);
  std::vector<SurfaceRegion> result;
  for (Id seed = 0; seed < mesh.numberOfFaces(); ++seed)
  {
    if (!mesh.isBoundaryFace(seed) || regionOfFace[seed] != InvalidId)
    {
      continue;
    }
    const Id region = static_cast<Id>(result.size());
    result.emplace_back();
    std::vector<Id> stack{ seed };
    regionOfFace[seed] = region;
    while (!stack.empty())
    {
      const Id f = stack.back();
      stack.pop_back();
      result[region].faces.push_back(f);
      const Triangle& t = mesh.faceVertices(f);
      for (int k = 0; k < 3; ++k)
      {
        const Id a = t[k];
        const Id b = t[(k + 1) % 3];
        if (isPathEdge(a, b))
        {
          continue;
        }
        for (Id g : boundaryFacesAround(a))
        {
          const Triangle& u = mesh.faceVertices(g);
          if (g != f && regionOfFace[g] == InvalidId && std::count(u.begin(), u.end(), b) == 1)
          {
            regionOfFace[g] = region;
            stack.push_back(g);
          }
        }
      }
    }
  }
  // Euler characteristic of each region cut along the paths: F - E_interior + V_interior (the
  // boundary loops contribute as many vertices as edges, see the header).
  std::vector<char> seenVertex(static_cast<size_t>(mesh.numberOfPoints()), 0);
  for (SurfaceRegion& region : result)
  {
    long interiorEdges2 = 0; // each interior edge is seen from its two faces
    long interiorVertices = 0;
    for (Id f : region.faces)
    {
      const Triangle& t = mesh.faceVertices(f);
      for (int k = 0; k < 3; ++k)
      {
        interiorEdges2 += isPathEdge(t[k], t[(k + 1) % 3]) ? 0 : 1;
        const Id v = t[k];
        const bool interior = VertexPath[v] == FreeVertex && AnchorPaths[v].empty();
        if (interior && !seenVertex[v])
        {
          seenVertex[v] = 1;
          ++interiorVertices;
          if (isAnchor(v))
          {
            region.isolatedAnchors.push_back(v);
          }
        }
      }
    }
    region.eulerCharacteristic =
      static_cast<long>(region.faces.size()) - interiorEdges2 / 2 + interiorVertices;
  }
  // Boundary loops: leave each corner along its `afterPath`, arrive at the path's other end and
  // continue from the sector there whose `beforePath` is the same path.
  std::vector<std::pair<Id, Id>> visited; // (anchor vertex, afterPath) of corners done
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (AnchorPaths[v].empty())
    {
      continue;
    }
    for (const Sector& start : sectors(v))
    {
      if (std::find(visited.begin(), visited.end(), std::make_pair(v, start.afterPath)) != visited.end())
      {
        continue;
      }
      RegionLoop loop;
      Sector corner = start;
      for (Id guard = 0; guard <= numberOfPaths() * 2 + 1; ++guard)
      {
        visited.emplace_back(corner.anchorVertex, corner.afterPath);
        loop.corners.push_back(corner.anchorVertex);
        loop.paths.push_back(corner.afterPath);
        loop.sectors.push_back(corner);
        const std::vector<Id>& p = Paths[corner.afterPath].vertices;
        const Id other = p.front() == corner.anchorVertex ? p.back() : p.front();
        corner = sectorBefore(other, corner.afterPath);
        if (corner.anchorVertex == start.anchorVertex && corner.afterPath == start.afterPath)
        {
          break;
        }
      }
      // The loop's region: the face between the sector's first two ring positions.
      const Id exit = exitVertex(v, start.afterPath);
      const Id firstInside =
        start.ringVertices.empty() ? exitVertex(v, start.beforePath) : start.ringVertices.front();
      const Id face = mesh.findFace(v, exit, firstInside);
      if (face != InvalidId && regionOfFace[face] != InvalidId)
      {
        result[regionOfFace[face]].loops.push_back(std::move(loop));
      }
    }
  }
  return result;
}
} // namespace crossvol
