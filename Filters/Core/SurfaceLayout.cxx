// SPDX-License-Identifier: AGPL-3.0-or-later
// The template's surface layout (paper section 2.4, after Kraevoy & Sheffer 2004): link the
// surface anchors by non-crossing shortest paths until every region is a triangle.
// 1. Candidate pairs are the neighbours of the anchors' geodesic Voronoi diagram on the surface,
//    shortest first; each is traced (any sector) unless the pair is already linked.
// 2. The dual alone is often not a valid layout (thin parts, handles: DESIGN.md section 8), so
//    every region that is not a disk with three corners is then cut by the shortest path between
//    two of its corners (or isolated anchors) that are not linked yet, until all are triangles.
#include "BoundaryDecomposition.h"

#include "SurfacePathNetwork.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>

namespace crossvol
{
namespace
{
using AnchorPair = std::pair<Id, Id>; // anchor vertices, smaller first

AnchorPair makePair(Id a, Id b)
{
  return { std::min(a, b), std::max(a, b) };
}

/// Voronoi-neighbour pairs of the anchor vertices, by the length of the shortest connection
/// through their common Voronoi boundary.
std::vector<AnchorPair> voronoiCandidates(const SurfacePathNetwork& network, const std::vector<Id>& anchors)
{
  const TetMesh& mesh = network.model().mesh;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(static_cast<size_t>(mesh.numberOfPoints()), infinity);
  std::vector<Id> owner(static_cast<size_t>(mesh.numberOfPoints()), InvalidId);
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (Id a : anchors)
  {
    distance[a] = 0;
    owner[a] = a;
    queue.emplace(0.0, a);
  }
  std::map<AnchorPair, double> best;
  while (!queue.empty())
  {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > distance[u])
    {
      continue;
    }
    for (Id w : network.ring(u))
    {
      const double step = crossvol::distance(mesh.point(u), mesh.point(w));
      if (d + step < distance[w])
      {
        distance[w] = d + step;
        owner[w] = owner[u];
        queue.emplace(distance[w], w);
      }
    }
  }
  for (Id u = 0; u < mesh.numberOfPoints(); ++u)
  {
    if (owner[u] == InvalidId)
    {
      continue;
    }
    for (Id w : network.ring(u))
    {
      if (owner[w] != InvalidId && owner[w] != owner[u])
      {
        const double length = distance[u] + crossvol::distance(mesh.point(u), mesh.point(w)) + distance[w];
        auto [it, inserted] = best.emplace(makePair(owner[u], owner[w]), length);
        if (!inserted)
        {
          it->second = std::min(it->second, length);
        }
      }
    }
  }
  std::vector<std::pair<double, AnchorPair>> sorted;
  for (const auto& [pair, length] : best)
  {
    sorted.emplace_back(length, pair);
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<AnchorPair> result;
  for (const auto& entry : sorted)
  {
    result.push_back(entry.second);
  }
  return result;
}

bool isTriangle(const SurfaceRegion& region)
{
  if (region.loops.size() != 1 || !region.isolatedAnchors.empty() || region.eulerCharacteristic != 1)
  {
    return false;
  }
  const std::vector<Id>& c = region.loops[0].corners;
  return c.size() == 3 && c[0] != c[1] && c[1] != c[2] && c[0] != c[2];
}

/// The corners a diagonal may join: every loop corner (with its sector) and every isolated
/// anchor (its whole ring).
std::vector<Sector> cornersOf(const SurfacePathNetwork& network, const SurfaceRegion& region)
{
  std::vector<Sector> corners;
  for (const RegionLoop& loop : region.loops)
  {
    corners.insert(corners.end(), loop.sectors.begin(), loop.sectors.end());
  }
  for (Id v : region.isolatedAnchors)
  {
    corners.push_back(network.sectors(v).front());
  }
  return corners;
}

/// Links between anchor vertices: the live path of each linked pair.
using Links = std::map<AnchorPair, Id>;

void link(SurfacePathNetwork& network, Links& links, const std::vector<Id>& path)
{
  links[makePair(path.front(), path.back())] = network.addPath(path, InvalidId);
}

/// Cuts one non-triangle region by the shortest new link between two of its corners. When every
/// pair of its corners is already linked elsewhere (a quadrilateral whose diagonals both exist),
/// the shortest such link is moved into this region: its old place becomes a non-triangle region
/// that later cuts handle (the caller bounds the number of cuts).
bool cutRegion(SurfacePathNetwork& network, const SurfaceRegion& region, Links& links)
{
  const std::vector<Sector> corners = cornersOf(network, region);
  const TetMesh& mesh = network.model().mesh;
  std::vector<std::pair<double, std::pair<size_t, size_t>>> fresh;
  std::vector<std::pair<double, std::pair<size_t, size_t>>> moved;
  for (size_t i = 0; i < corners.size(); ++i)
  {
    for (size_t j = i + 1; j < corners.size(); ++j)
    {
      const Id a = corners[i].anchorVertex;
      const Id b = corners[j].anchorVertex;
      if (a == b)
      {
        continue;
      }
      auto& options = links.count(makePair(a, b)) ? moved : fresh;
      options.push_back({ distance(mesh.point(a), mesh.point(b)), { i, j } });
    }
  }
  std::sort(fresh.begin(), fresh.end());
  std::sort(moved.begin(), moved.end());
  for (const auto& option : fresh)
  {
    const std::vector<Id> path = network.shortestPath(corners[option.second.first], corners[option.second.second]);
    if (!path.empty())
    {
      link(network, links, path);
      return true;
    }
  }
  for (const auto& option : moved)
  {
    const Sector& a = corners[option.second.first];
    const Sector& b = corners[option.second.second];
    const Id old = links.at(makePair(a.anchorVertex, b.anchorVertex));
    const bool boundsThisRegion = old == a.afterPath || old == a.beforePath || old == b.afterPath || old == b.beforePath;
    if (boundsThisRegion)
    {
      continue; // moving it would reshape this region's own corners
    }
    const std::vector<Id> oldVertices = network.pathVertices(old);
    network.removePath(old);
    const std::vector<Id> path = network.shortestPath(a, b);
    if (!path.empty())
    {
      link(network, links, path);
      return true;
    }
    link(network, links, oldVertices); // put it back: its vertices are still free
  }
  return false;
}

std::string describeRegion(const SurfacePathNetwork& network, const SurfaceRegion& region)
{
  std::set<Id> anchors;
  for (const Sector& corner : cornersOf(network, region))
  {
    anchors.insert(network.model().anchorOfPoint[corner.anchorVertex]);
  }
  std::ostringstream out;
  out << "a surface region of " << region.faces.size() << " triangles with " << region.loops.size()
      << " boundary loop(s), Euler characteristic " << region.eulerCharacteristic << ", anchors {";
  const char* separator = "";
  for (Id a : anchors)
  {
    out << separator << a;
    separator = ", ";
  }
  out << "}";
  return out.str();
}
} // namespace

SurfaceLayoutResult buildSurfaceLayout(ModelComplex& model, const ProgressCallback& progress)
{
  SurfaceLayoutResult result;
  model.curveEdges.clear();
  model.patchFaces.clear();
  SurfacePathNetwork network(model);
  std::vector<Id> anchors;
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    if (model.anchorOfPoint[v] == InvalidId)
    {
      continue;
    }
    const Anchor anchor{ model.anchorOfPoint[v], model.mesh.point(v) };
    if (model.mesh.isBoundaryVertex(v))
    {
      anchors.push_back(v);
      result.layout.surfaceAnchors.push_back(anchor);
    }
    else
    {
      result.layout.interiorAnchors.push_back(anchor);
    }
  }
  result.error = checkLayoutAnchorCount(model);
  if (!result.error.empty())
  {
    return result;
  }

  Links links;
  const std::vector<AnchorPair> candidates = voronoiCandidates(network, anchors);
  for (size_t k = 0; k < candidates.size(); ++k)
  {
    const auto [a, b] = candidates[k];
    if (links.count({ a, b }))
    {
      continue;
    }
    const std::vector<Id> path = network.shortestPathAnySector(a, b);
    if (!path.empty())
    {
      link(network, links, path);
    }
    if (progress && !progress(0.6 * static_cast<double>(k + 1) / static_cast<double>(candidates.size())))
    {
      result.error = "aborted";
      return result;
    }
  }

  // A cut adds a link or moves one; bounded by a multiple of the possible links n(n-1)/2.
  const size_t maxCuts = 2 * anchors.size() * (anchors.size() - 1);
  for (size_t cut = 0;; ++cut)
  {
    const std::vector<SurfaceRegion> regions = network.regions();
    const auto bad = std::find_if(regions.begin(), regions.end(), [](const SurfaceRegion& r) { return !isTriangle(r); });
    if (bad == regions.end())
    {
      for (const SurfaceRegion& region : regions)
      {
        const std::vector<Id>& c = region.loops[0].corners;
        result.layout.triangles.push_back(
          { model.anchorOfPoint[c[0]], model.anchorOfPoint[c[1]], model.anchorOfPoint[c[2]] });
      }
      break;
    }
    if (cut >= maxCuts || !cutRegion(network, *bad, links))
    {
      result.error = "cannot complete the surface layout: " + describeRegion(network, *bad) +
        " cannot be cut into triangles by new links; add surface anchors there";
      return result;
    }
  }
  result.splits = network.splits();
  if (progress)
  {
    progress(1.0);
  }
  return result;
}
} // namespace crossvol
