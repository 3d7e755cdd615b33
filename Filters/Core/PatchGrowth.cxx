// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchGrowth.h"

#include "FaceSetTopology.h"
#include "SurfaceGeometry.h"

#include <algorithm>
#include <queue>
#include <unordered_set>

namespace crossvol
{
bool PatchLoop::hasEdge(Id e) const
{
  return std::binary_search(edges.begin(), edges.end(), e);
}

namespace
{
bool isForbidden(const std::vector<char>& forbidden, Id t)
{
  return !forbidden.empty() && forbidden[t] != 0;
}

Vec3 tetCentroid(const TetMesh& mesh, Id t)
{
  Vec3 sum{ 0, 0, 0 };
  for (Id v : mesh.tet(t))
  {
    sum = sum + 0.25 * mesh.point(v);
  }
  return sum;
}

Vec3 loopCentroid(const TetMesh& mesh, const PatchLoop& loop)
{
  Vec3 sum{ 0, 0, 0 };
  for (Id v : loop.vertices)
  {
    sum = sum + (1.0 / double(loop.vertices.size())) * mesh.point(v);
  }
  return sum;
}

double meanEdgeLength(const TetMesh& mesh, const PatchLoop& loop)
{
  double length = 0;
  for (Id e : loop.edges)
  {
    length += distance(mesh.point(mesh.edgeVertices(e)[0]), mesh.point(mesh.edgeVertices(e)[1]));
  }
  return length / double(std::max<std::size_t>(loop.edges.size(), 1));
}

/// The centric tet: walks from a tet at the loop towards `target`, each step crossing the face
/// that `target` lies farthest beyond. Stops in the tet containing it, or at the mesh boundary
/// when it is outside. The step bound guards against the rare cycles of visibility walks in
/// non-Delaunay meshes.
Id centricTet(const TetMesh& mesh, Id start, const Vec3& target)
{
  Id t = start;
  for (Id step = 0; step < mesh.numberOfTets(); ++step)
  {
    int exit = -1;
    double farthest = 0;
    for (int i = 0; i < 4; ++i)
    {
      const Vec3& a = mesh.point(mesh.tet(t)[TetFaceVertices[i][0]]);
      const Vec3& b = mesh.point(mesh.tet(t)[TetFaceVertices[i][1]]);
      const Vec3& c = mesh.point(mesh.tet(t)[TetFaceVertices[i][2]]);
      const Vec3 outward = cross(b - a, c - a);
      const double beyond = dot(outward, target - a) / norm(outward);
      if (beyond > farthest)
      {
        farthest = beyond;
        exit = i;
      }
    }
    if (exit < 0 || mesh.neighbor(t, exit) == InvalidId)
    {
      return t;
    }
    t = mesh.neighbor(t, exit);
  }
  return t;
}

/// An allowed tet containing a loop edge (the paper's restart seed), or InvalidId.
Id tetOnLoop(const TetMesh& mesh, const PatchLoop& loop, const std::vector<char>& forbidden)
{
  for (Id e : loop.edges)
  {
    for (Id t : mesh.edgeTets(e))
    {
      if (!isForbidden(forbidden, t))
      {
        return t;
      }
    }
  }
  return InvalidId;
}

/// Where p lies relative to the loop's fan (triangles centre, loop[i], loop[i + 1]): its squared
/// distance to the fan, and whether the closest fan point is off the loop (inside the fan).
std::pair<double, bool> fanPosition(const TetMesh& mesh, const PatchLoop& loop, const Vec3& centre, const Vec3& p)
{
  double best = 1e300;
  bool inside = false;
  const std::size_t n = loop.vertices.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const TrianglePoint q =
      closestPointOnTriangle(p, centre, mesh.point(loop.vertices[i]), mesh.point(loop.vertices[(i + 1) % n]));
    const Vec3 d = q.point - p;
    if (dot(d, d) < best)
    {
      best = dot(d, d);
      inside = q.barycentric[0] > 0;
    }
  }
  return { best, inside };
}

std::size_t coveredLoopEdges(const PatchRegion& region, const PatchLoop& loop)
{
  std::size_t covered = 0;
  for (Id e : loop.edges)
  {
    const Id le = region.localEdge(e);
    covered += (le != InvalidId && region.edgeUse(le) > 0) ? 1 : 0;
  }
  return covered;
}

bool sharesFaceWithS(const PatchRegion& region, Id t)
{
  for (int i = 0; i < 4; ++i)
  {
    const Id other = region.mesh().neighbor(t, i);
    if (other != InvalidId && region.contains(other))
    {
      return true;
    }
  }
  return false;
}

bool vertexInS(const PatchRegion& region, Id v)
{
  const Id lv = region.localVertex(v);
  return lv != InvalidId && region.vertexUse(lv) > 0;
}

/// The face-connected piece of `candidates` that contains `seed`.
std::vector<Id> componentOf(const TetMesh& mesh, Id seed, std::vector<Id> candidates)
{
  // Sorted lookups: after closing refinements a star holds thousands of tets.
  std::sort(candidates.begin(), candidates.end());
  std::unordered_set<Id> reached{ seed };
  std::vector<Id> piece{ seed };
  for (std::size_t k = 0; k < piece.size(); ++k)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id c = mesh.neighbor(piece[k], i);
      if (c != InvalidId && std::binary_search(candidates.begin(), candidates.end(), c) && reached.insert(c).second)
      {
        piece.push_back(c);
      }
    }
  }
  return piece;
}

/// The candidate pockets around ring tet t of the uncovered loop edge (a, b), in the order tried.
std::vector<std::vector<Id>> pocketCandidates(const PatchRegion& region, const PatchLoop& loop,
  const std::vector<char>& forbidden, Id t, Id a, Id b)
{
  const TetMesh& mesh = region.mesh();
  const auto usable = [&](Id r) { return r != InvalidId && !region.contains(r) && !isForbidden(forbidden, r); };
  const auto offLoop = [&](Id r) {
    const Tet& tet = mesh.tet(r);
    return std::all_of(tet.begin(), tet.end(), [&](Id w) { return !loop.hasVertex(w) || w == a || w == b; });
  };
  std::vector<std::vector<Id>> candidates{ { t } };
  // t with its neighbours whose vertices are all in S already.
  std::vector<Id> filled{ t };
  for (int i = 0; i < 4; ++i)
  {
    const Id c = mesh.neighbor(t, i);
    const bool inside = c != InvalidId && std::all_of(mesh.tet(c).begin(), mesh.tet(c).end(), [&](Id v) { return vertexInS(region, v); });
    if (usable(c) && inside)
    {
      filled.push_back(c);
    }
  }
  candidates.push_back(filled);
  // t with the rest of b's star, of a's star, of both (the end stars next to the closing ring
  // were refused while the other end already held the ring's outer vertices).
  for (int variant = 0; variant < 3; ++variant)
  {
    std::vector<Id> rest{ t };
    for (Id end : { a, b })
    {
      if ((variant == 0 && end != b) || (variant == 1 && end != a))
      {
        continue;
      }
      for (Id r : mesh.vertexTets(end))
      {
        if (r != t && usable(r) && offLoop(r))
        {
          rest.push_back(r);
        }
      }
    }
    candidates.push_back(componentOf(mesh, t, rest));
  }
  // t with the ring of its edge (x, y) opposite (a, b).
  for (int j = 0; j < 6; ++j)
  {
    const Id xy = mesh.tetEdge(t, j);
    const EdgeVertices& ends = mesh.edgeVertices(xy);
    if (ends[0] == a || ends[0] == b || ends[1] == a || ends[1] == b)
    {
      continue;
    }
    std::vector<Id> wrap{ t };
    bool allowed = true;
    for (Id r : mesh.edgeTets(xy))
    {
      if (r != t && !region.contains(r))
      {
        allowed = allowed && !isForbidden(forbidden, r);
        wrap.push_back(r);
      }
    }
    if (allowed)
    {
      candidates.push_back(wrap);
    }
  }
  return candidates;
}

/// Grows {t} greedily by the neighbour with most faces on S until S + pocket is a ball or the
/// pocket reaches maxTets. Returns the pocket, empty when none was found.
std::vector<Id> greedyPocket(const PatchRegion& region, const PatchLoop& loop, const std::vector<char>& forbidden,
  Id t, Id a, Id b, std::size_t maxTets)
{
  const TetMesh& mesh = region.mesh();
  std::vector<Id> pocket{ t };
  while (pocket.size() < maxTets)
  {
    Id best = InvalidId;
    int bestShared = 0;
    for (Id p : pocket)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Id c = mesh.neighbor(p, i);
        if (c == InvalidId || region.contains(c) || isForbidden(forbidden, c) ||
          std::find(pocket.begin(), pocket.end(), c) != pocket.end())
        {
          continue;
        }
        const Tet& tet = mesh.tet(c);
        if (std::any_of(tet.begin(), tet.end(), [&](Id w) { return loop.hasVertex(w) && w != a && w != b; }))
        {
          continue;
        }
        int shared = 0;
        for (int j = 0; j < 4; ++j)
        {
          const Id o = mesh.neighbor(c, j);
          shared += (o != InvalidId && region.contains(o)) ? 1 : 0;
        }
        if (shared > bestShared)
        {
          best = c;
          bestShared = shared;
        }
      }
    }
    if (best == InvalidId)
    {
      return {};
    }
    pocket.push_back(best);
    if (canAddPocket(region, pocket))
    {
      return pocket;
    }
  }
  return {};
}

/// The closing pass: a pocket for each still uncovered loop edge (see the header).
void closeByPockets(PatchRegion& region, const PatchLoop& loop, const std::vector<char>& forbidden)
{
  constexpr std::size_t MaxGreedyPocketTets = 16;
  constexpr std::size_t MaxPocketTets = 256;
  const TetMesh& mesh = region.mesh();
  const std::size_t n = loop.vertices.size();
  for (std::size_t q = 0; q < n; ++q)
  {
    const Id a = loop.vertices[q], b = loop.vertices[(q + 1) % n];
    const Id e = mesh.findEdge(a, b);
    const Id le = region.localEdge(e);
    if (le != InvalidId && region.edgeUse(le) > 0)
    {
      continue;
    }
    for (Id t : mesh.edgeTets(e))
    {
      if (isForbidden(forbidden, t) || region.contains(t))
      {
        continue;
      }
      std::vector<Id> pocket;
      for (const std::vector<Id>& candidate : pocketCandidates(region, loop, forbidden, t, a, b))
      {
        // After closing refinements an end star holds thousands of tets; checking such pockets
        // took minutes on the genus-2 model and never closed a loop edge.
        if (candidate.size() <= MaxPocketTets && canAddPocket(region, candidate))
        {
          pocket = candidate;
          break;
        }
      }
      pocket = pocket.empty() ? greedyPocket(region, loop, forbidden, t, a, b, MaxGreedyPocketTets) : pocket;
      for (Id p : pocket)
      {
        region.add(p);
      }
      if (!pocket.empty())
      {
        break;
      }
    }
  }
}

/// Strategy 1 and 3: growth from a seed, nearest to the fan first (with `wrap`, the stars of loop
/// vertices already in S first), then the closing pass. A refused tet is queued again whenever a
/// face neighbour joins S, the only event that can make it acceptable; so each tet is queued at
/// most five times.
void growFromSeed(PatchRegion& region, const PatchLoop& loop, const std::vector<char>& allowed, Id seed,
  const Vec3& centre, Id maxTets, bool wrap)
{
  const TetMesh& mesh = region.mesh();
  region.clear();
  if (seed == InvalidId || isForbidden(allowed, seed))
  {
    return;
  }
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> nearestFirst;
  std::size_t covered = 0;
  const auto addTet = [&](Id t) {
    const Id lt = region.add(t);
    for (Id le : region.tetEdges(lt))
    {
      covered += (region.edgeUse(le) == 1 && loop.hasEdge(region.globalEdge(le))) ? 1 : 0;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Id other = mesh.neighbor(t, i);
      if (other == InvalidId || region.contains(other) || isForbidden(allowed, other))
      {
        continue;
      }
      const double d2 = fanPosition(mesh, loop, centre, tetCentroid(mesh, other)).first;
      const Tet& tet = mesh.tet(other);
      const bool atReachedLoopVertex = wrap &&
        std::any_of(tet.begin(), tet.end(), [&](Id v) { return loop.hasVertex(v) && vertexInS(region, v); });
      nearestFirst.emplace(atReachedLoopVertex ? -1.0 / (1.0 + d2) : d2, other);
    }
  };
  addTet(seed);
  while (covered < loop.edges.size() && !nearestFirst.empty() && region.sizeOfS() < maxTets)
  {
    const Id t = nearestFirst.top().second;
    nearestFirst.pop();
    if (!region.contains(t) && region.canAdd(t))
    {
      addTet(t);
    }
  }
  // Before the pockets, single tets: wrap S around the edge (x, y) opposite each uncovered loop
  // edge in its ring tets, then the ring tet itself. Bounded passes.
  for (int pass = 0; pass < 8 && covered < loop.edges.size(); ++pass)
  {
    const std::size_t before = covered;
    for (Id e : loop.edges)
    {
      const Id le = region.localEdge(e);
      if (le != InvalidId && region.edgeUse(le) > 0)
      {
        continue;
      }
      const EdgeVertices& ends = mesh.edgeVertices(e);
      for (Id t : mesh.edgeTets(e))
      {
        if (isForbidden(allowed, t) || region.contains(t))
        {
          continue;
        }
        std::array<Id, 2> opposite{};
        int k = 0;
        for (Id v : mesh.tet(t))
        {
          if (v != ends[0] && v != ends[1])
          {
            opposite[k++] = v;
          }
        }
        const std::vector<Id> around = mesh.edgeTets(mesh.findEdge(opposite[0], opposite[1]));
        for (std::size_t round = 0; round < around.size(); ++round)
        {
          bool added = false;
          for (Id r : around)
          {
            if (r != t && !region.contains(r) && !isForbidden(allowed, r) && region.canAdd(r))
            {
              addTet(r);
              added = true;
            }
          }
          if (!added)
          {
            break;
          }
        }
        if (!region.contains(t) && region.canAdd(t))
        {
          addTet(t);
          break;
        }
      }
    }
    if (covered == before)
    {
      break;
    }
  }
  if (covered < loop.edges.size())
  {
    closeByPockets(region, loop, allowed);
  }
}

/// Strategy 2, the sweep (see the header). `fanSlab` bounds the filling's distance to the fan.
void sweepThenFill(PatchRegion& region, const PatchLoop& loop, const std::vector<char>& allowed, const Vec3& centre,
  Id maxTets, double fanSlab)
{
  const TetMesh& mesh = region.mesh();
  region.clear();
  const std::size_t n = loop.vertices.size();
  const auto touchesLoop = [&](Id t) {
    const Tet& tet = mesh.tet(t);
    return std::any_of(tet.begin(), tet.end(), [&](Id v) { return loop.hasVertex(v); });
  };
  // Adds the admissible tets of loop vertex i's star that reach no further along the loop than
  // its two neighbours (and not the one on an "open" side, which keeps the closing edge for
  // last); repeated passes, each adding at least one tet or stopping.
  const auto sweepStar = [&](std::size_t i, bool openAfter, bool openBefore) {
    const Id v = loop.vertices[i];
    const Id before = loop.vertices[(i + n - 1) % n], after = loop.vertices[(i + 1) % n];
    const std::vector<Id>& star = mesh.vertexTets(v);
    for (std::size_t pass = 0; pass < star.size(); ++pass)
    {
      bool added = false;
      for (Id t : star)
      {
        if (region.contains(t) || isForbidden(allowed, t) || !sharesFaceWithS(region, t))
        {
          continue;
        }
        const Tet& tet = mesh.tet(t);
        const bool local = std::all_of(tet.begin(), tet.end(), [&](Id w) {
          return !loop.hasVertex(w) || w == v || (w == before && !openBefore) || (w == after && !openAfter);
        });
        if (local && region.canAdd(t))
        {
          region.add(t);
          added = true;
        }
      }
      if (!added)
      {
        break;
      }
    }
  };
  // The filling: tets off the loop within fanSlab of the fan, nearest first, from all of S.
  const auto fill = [&]() {
    using Entry = std::pair<double, Id>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> nearestFirst;
    const double slab2 = fanSlab * fanSlab;
    const auto queueNeighbours = [&](Id t) {
      for (int i = 0; i < 4; ++i)
      {
        const Id other = mesh.neighbor(t, i);
        if (other != InvalidId && !region.contains(other) && !isForbidden(allowed, other) && !touchesLoop(other))
        {
          const double d2 = fanPosition(mesh, loop, centre, tetCentroid(mesh, other)).first;
          if (d2 <= slab2)
          {
            nearestFirst.emplace(d2, other);
          }
        }
      }
    };
    for (Id lt = 0; lt < region.tetCount(); ++lt)
    {
      if (region.inS(lt))
      {
        queueNeighbours(region.globalTet(lt));
      }
    }
    while (!nearestFirst.empty() && region.sizeOfS() < maxTets)
    {
      const Id t = nearestFirst.top().second;
      nearestFirst.pop();
      if (!region.contains(t) && region.canAdd(t))
      {
        region.add(t);
        queueNeighbours(t);
      }
    }
  };
  std::size_t closing = 0, roomiest = 0;
  for (std::size_t q = 0; q < n; ++q)
  {
    std::size_t room = 0;
    for (Id t : mesh.edgeTets(mesh.findEdge(loop.vertices[q], loop.vertices[(q + 1) % n])))
    {
      room += isForbidden(allowed, t) ? 0 : 1;
    }
    if (room > roomiest)
    {
      closing = q;
      roomiest = room;
    }
  }
  const std::size_t first = (closing + 1) % n;
  Id start = InvalidId;
  for (Id t : mesh.edgeTets(mesh.findEdge(loop.vertices[first], loop.vertices[(first + 1) % n])))
  {
    start = (start == InvalidId && !isForbidden(allowed, t)) ? t : start;
  }
  if (start == InvalidId)
  {
    return;
  }
  region.add(start);
  for (std::size_t k = 0; k < n && region.sizeOfS() < maxTets; ++k)
  {
    sweepStar((first + k) % n, k + 1 == n, k == 0);
  }
  fill();
  sweepStar(closing, false, false);
  sweepStar(first, false, false);
  closeByPockets(region, loop, allowed);
}

/// The allowed tets within `slab` of the fan whose closest fan point is inside the fan, plus,
/// for every loop edge, the allowed ring tet facing the centre most (the slab test alone can
/// miss all of a thin ring). Returned as forbidden flags (non-zero = outside).
std::vector<char> slabAround(const TetMesh& mesh, const PatchLoop& loop, const std::vector<char>& forbidden,
  const Vec3& centre, double slab)
{
  std::vector<char> outside(mesh.numberOfTets(), 1);
  // A centroid farther than the slab from the fan's box is farther from the fan: skipped without
  // measuring it against every fan triangle (that was 22 % of the hand's run in perf).
  std::vector<Vec3> fanPoints{ centre };
  for (Id v : loop.vertices)
  {
    fanPoints.push_back(mesh.point(v));
  }
  const BoundingBox fanBox = boundingBox(fanPoints);
  const auto nearFanBox = [&](const Vec3& p) {
    for (int k = 0; k < 3; ++k)
    {
      if (p[k] < fanBox.min[k] - slab || p[k] > fanBox.max[k] + slab)
      {
        return false;
      }
    }
    return true;
  };
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const Vec3 centroid = tetCentroid(mesh, t);
    if (!isForbidden(forbidden, t) && nearFanBox(centroid))
    {
      const auto [d2, inside] = fanPosition(mesh, loop, centre, centroid);
      outside[t] = (inside && d2 <= slab * slab) ? 0 : 1;
    }
  }
  const std::size_t n = loop.vertices.size();
  for (std::size_t q = 0; q < n; ++q)
  {
    const Vec3& a = mesh.point(loop.vertices[q]);
    const Vec3 axis = mesh.point(loop.vertices[(q + 1) % n]) - a;
    const auto across = [&](const Vec3& p) {
      const Vec3 d = p - a;
      return d - (dot(d, axis) / dot(axis, axis)) * axis;
    };
    const Vec3 towards = across(centre);
    Id best = InvalidId;
    double bestCos = -2;
    for (Id t : mesh.edgeTets(mesh.findEdge(loop.vertices[q], loop.vertices[(q + 1) % n])))
    {
      const Vec3 d = across(tetCentroid(mesh, t));
      const double c = dot(d, towards) / std::max(1e-300, norm(d) * norm(towards));
      if (!isForbidden(forbidden, t) && c > bestCos)
      {
        best = t;
        bestCos = c;
      }
    }
    if (best != InvalidId)
    {
      outside[best] = 0;
    }
  }
  return outside;
}
} // namespace

bool canAddPocket(const PatchRegion& region, const std::vector<Id>& pocket)
{
  const TetMesh& mesh = region.mesh();
  std::vector<Id> sorted = pocket;
  std::sort(sorted.begin(), sorted.end());
  const auto inPocket = [&](Id t) { return std::binary_search(sorted.begin(), sorted.end(), t); };
  std::vector<Id> shared, outer;
  for (Id t : pocket)
  {
    if (region.contains(t))
    {
      return false;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Id other = mesh.neighbor(t, i);
      if (other != InvalidId && region.contains(other))
      {
        shared.push_back(mesh.tetFace(t, i));
      }
      if (other == InvalidId || !inPocket(other))
      {
        outer.push_back(mesh.tetFace(t, i));
      }
    }
  }
  if (shared.empty() || !analyzeFaceSet(mesh, outer).isSphere())
  {
    return false;
  }
  const FaceSetTopology disk = analyzeFaceSet(mesh, shared);
  if (!disk.isDisk())
  {
    return false;
  }
  for (Id t : pocket)
  {
    for (Id v : mesh.tet(t))
    {
      if (vertexInS(region, v) && !std::binary_search(disk.vertices.begin(), disk.vertices.end(), v))
      {
        return false; // S touches the pocket at a vertex off the shared disk
      }
    }
    for (int j = 0; j < 6; ++j)
    {
      const Id e = mesh.tetEdge(t, j);
      const Id le = region.localEdge(e);
      const bool onDisk = std::binary_search(disk.boundaryEdges.begin(), disk.boundaryEdges.end(), e) ||
        std::binary_search(disk.interiorEdges.begin(), disk.interiorEdges.end(), e);
      if (le != InvalidId && region.edgeUse(le) > 0 && !onDisk)
      {
        return false; // ... or along an edge off it
      }
    }
  }
  return true;
}

GrowthResult growAroundLoop(PatchRegion& region, const PatchLoop& loop, const std::vector<char>& forbidden, Id maxTets)
{
  const TetMesh& mesh = region.mesh();
  const Vec3 centre = loopCentroid(mesh, loop);
  const double h = meanEdgeLength(mesh, loop);
  const Id centric = centricTet(mesh, mesh.vertexTets(loop.vertices.front()).front(), centre);
  GrowthResult result;
  const auto done = [&](const std::string& strategy) {
    result.covered = coveredLoopEdges(region, loop);
    result.strategy = strategy;
    return result.covered == loop.edges.size();
  };
  for (double slab : { 1.5, 2.0, 3.0, 4.0 })
  {
    const std::vector<char> inSlab = slabAround(mesh, loop, forbidden, centre, slab * h);
    growFromSeed(region, loop, inSlab, centric, centre, maxTets, true);
    if (done("wrap growth in a slab of " + std::to_string(slab) + " loop edges"))
    {
      return result;
    }
    sweepThenFill(region, loop, inSlab, centre, maxTets, 1e300);
    if (done("sweep in a slab of " + std::to_string(slab) + " loop edges"))
    {
      return result;
    }
  }
  for (double slab : { 2.0, 4.0, 8.0 })
  {
    sweepThenFill(region, loop, forbidden, centre, maxTets, slab * h);
    if (done("sweep filling " + std::to_string(slab) + " loop edges from the fan"))
    {
      return result;
    }
  }
  growFromSeed(region, loop, forbidden, centric, centre, maxTets, false);
  if (done("growth from the centric tet"))
  {
    return result;
  }
  growFromSeed(region, loop, forbidden, tetOnLoop(mesh, loop, forbidden), centre, maxTets, false);
  done("growth from a tet on the loop");
  return result;
}
} // namespace crossvol
