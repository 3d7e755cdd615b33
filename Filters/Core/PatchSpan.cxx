// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchSpan.h"

#include "FaceSetTopology.h"
#include "LoopSectors.h"
#include "MinimumCut.h"
#include "PatchRegion.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace crossvol
{
namespace
{
// Orientations: a face is oriented by its sorted vertices (a, b, c), so that its boundary is
// [a,b] + [b,c] - [a,c] with edges oriented from their lower to their higher vertex; a tet by
// its (positive) vertex order, so that two tets sharing a face see it with opposite signs.

/// The coefficient of face f in the boundary of tet t: (-1)^i for the face opposite t's i-th
/// vertex, times the parity of the remaining vertices' order against the sorted one.
int faceSignInTet(const TetMesh& mesh, Id t, Id f)
{
  const Tet& v = mesh.tet(t);
  const Triangle& face = mesh.faceVertices(f);
  int opposite = 0;
  while (opposite < 3 && std::find(face.begin(), face.end(), v[opposite]) != face.end())
  {
    ++opposite;
  }
  Id rest[3];
  for (int i = 0, k = 0; i < 4; ++i)
  {
    if (i != opposite)
    {
      rest[k++] = v[i];
    }
  }
  const int inversions = (rest[0] > rest[1]) + (rest[0] > rest[2]) + (rest[1] > rest[2]);
  return (opposite + inversions) % 2 == 0 ? 1 : -1;
}

/// The coefficient of edge e in the boundary of face f.
int edgeSignInFace(const TetMesh& mesh, Id f, Id e)
{
  const Triangle& face = mesh.faceVertices(f);
  const EdgeVertices& edge = mesh.edgeVertices(e);
  return edge[0] == face[0] && edge[1] == face[2] ? -1 : 1;
}

/// Step 1 of PatchSpan.h: an integer chain of faces (face -> coefficient) with boundary `loop`
/// inside the region, by collapsing it. An error when the loop bounds nothing there.
std::string collapseChain(const TetMesh& mesh, const std::vector<Id>& loop, const std::vector<char>& region,
  const std::vector<Id>& regionTets, std::vector<std::pair<Id, int>>& chain)
{
  // Tets through free faces.
  std::vector<char> faceCount(mesh.numberOfFaces(), 0), faceAlive(mesh.numberOfFaces(), 0);
  std::vector<char> tetAlive(region.begin(), region.end());
  std::vector<Id> regionFaces, queue;
  for (Id t : regionTets)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id f = mesh.tetFace(t, i);
      if (!faceAlive[f])
      {
        faceAlive[f] = 1;
        regionFaces.push_back(f);
      }
      ++faceCount[f];
    }
  }
  for (Id f : regionFaces)
  {
    if (faceCount[f] == 1)
    {
      queue.push_back(f);
    }
  }
  for (std::size_t k = 0; k < queue.size(); ++k)
  {
    const Id f = queue[k];
    if (faceCount[f] != 1 || !faceAlive[f])
    {
      continue;
    }
    const std::array<Id, 2>& tets = mesh.faceTets(f);
    const Id t = tets[0] != InvalidId && tetAlive[tets[0]] ? tets[0] : tets[1];
    tetAlive[t] = 0;
    faceAlive[f] = 0;
    for (int i = 0; i < 4; ++i)
    {
      const Id g = mesh.tetFace(t, i);
      if (--faceCount[g] == 1 && faceAlive[g])
      {
        queue.push_back(g);
      }
    }
  }
  // Faces through free edges; the one face left at an edge is the xor of the faces counted there.
  std::vector<int> edgeCount(mesh.numberOfEdges(), 0);
  std::vector<Id> edgeFaceXor(mesh.numberOfEdges(), 0);
  std::vector<Id> edgesSeen;
  for (Id f : regionFaces)
  {
    for (Id e : faceEdges(mesh, f))
    {
      if (faceAlive[f])
      {
        edgesSeen.push_back(e);
        ++edgeCount[e];
        edgeFaceXor[e] ^= f;
      }
    }
  }
  queue.clear();
  for (Id e : edgesSeen)
  {
    if (edgeCount[e] == 1)
    {
      queue.push_back(e);
    }
  }
  std::vector<std::pair<Id, Id>> collapses; // (face, its free edge), in order
  for (std::size_t k = 0; k < queue.size(); ++k)
  {
    const Id e = queue[k];
    if (edgeCount[e] != 1)
    {
      continue;
    }
    const Id g = edgeFaceXor[e];
    collapses.push_back({ g, e });
    faceAlive[g] = 0;
    for (Id other : faceEdges(mesh, g))
    {
      edgeFaceXor[other] ^= g;
      if (--edgeCount[other] == 1)
      {
        queue.push_back(other);
      }
    }
  }
  // The loop's coefficients, removed edge by edge in collapse order: a collapsed edge lies in no
  // face collapsed after it, so later steps never bring a coefficient back.
  std::vector<int> coefficient(mesh.numberOfEdges(), 0);
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Id a = loop[i], b = loop[(i + 1) % loop.size()];
    coefficient[mesh.findEdge(a, b)] += a < b ? 1 : -1;
  }
  std::vector<int> faceCoefficient;
  for (const auto& [g, e] : collapses)
  {
    const int k = coefficient[e];
    if (k == 0)
    {
      continue;
    }
    const int times = k * edgeSignInFace(mesh, g, e); // the boundary of times * g has k on e
    chain.push_back({ g, times });
    for (Id other : faceEdges(mesh, g))
    {
      coefficient[other] -= times * edgeSignInFace(mesh, g, other);
    }
  }
  const bool bounds = std::all_of(coefficient.begin(), coefficient.end(), [](int k) { return k == 0; });
  return bounds ? std::string() : "the loop bounds no surface in the region";
}

/// The vertices off the loop where a span's faces are not a manifold (at a vertex or along an
/// edge), ascending: where the caller makes room.
std::vector<Id> pinchesOffLoop(const TetMesh& mesh, const FaceSetTopology& topology, const std::vector<Id>& loop)
{
  std::vector<Id> pinches = topology.nonManifoldVertices;
  for (Id e : topology.nonManifoldEdges)
  {
    pinches.insert(pinches.end(), mesh.edgeVertices(e).begin(), mesh.edgeVertices(e).end());
  }
  const std::vector<char> onLoop = loopFlags(mesh, loop);
  pinches.erase(std::remove_if(pinches.begin(), pinches.end(), [&](Id v) { return onLoop[v] != 0; }), pinches.end());
  std::sort(pinches.begin(), pinches.end());
  pinches.erase(std::unique(pinches.begin(), pinches.end()), pinches.end());
  return pinches;
}

/// One face between two potentials: x_f = chain + sign[0] * y(node[0]) + sign[1] * y(node[1]).
/// Kept small (20 bytes; a soft face's area lies in a parallel array): the terms are the span's
/// largest arrays, one per face of the region, and a region can hold most of the mesh (on the
/// hand, 21 anchors, the decomposition's memory peak was a span with 1.2M terms).
struct FaceTerm
{
  Id face;
  Id node[2];
  int chain;
  std::int8_t sign[2]; ///< -1, 0 or 1
};

/// The least-area span within `region` (PatchSpan.h, steps 1-3).
PatchResult spanInRegion(const TetMesh& mesh, const std::vector<Id>& loop, const std::vector<Id>& loopEdges,
  const std::vector<CutFace>& classes, const std::vector<char>& region)
{
  PatchResult result;
  result.stats.growthStrategy = SpanStrategy;
  Stopwatch stopwatch;
  std::vector<Id> regionTets, nodeOfTet(mesh.numberOfTets(), InvalidId);
  regionTets.reserve(static_cast<std::size_t>(
    std::count_if(region.begin(), region.end(), [](char r) { return r != 0; })));
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    if (region[t])
    {
      nodeOfTet[t] = static_cast<Id>(regionTets.size());
      regionTets.push_back(t);
    }
  }
  result.stats.regionTets = static_cast<Id>(regionTets.size());
  std::vector<std::pair<Id, int>> chain;
  result.error = collapseChain(mesh, loop, region, regionTets, chain);
  if (!result.error.empty())
  {
    return result;
  }
  std::vector<int> chainOfFace(mesh.numberOfFaces(), 0);
  for (const auto& [f, k] : chain)
  {
    chainOfFace[f] += k;
  }
  // Every face of the region as a term; the outside is one more node whose potential stays 0.
  const Id outside = static_cast<Id>(regionTets.size());
  // Counted first and reserved exactly: grown by push_back, the two arrays held up to twice their
  // terms, and three times while reallocating.
  std::vector<FaceTerm> soft, hard;
  std::vector<double> softArea; ///< by soft term
  for (const bool counting : { true, false })
  {
    std::size_t softCount = 0, hardCount = 0;
    for (Id t : regionTets)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Id f = mesh.tetFace(t, i);
        const std::array<Id, 2>& tets = mesh.faceTets(f);
        const Id other = tets[0] == t ? tets[1] : tets[0];
        const bool otherInside = other != InvalidId && region[other];
        if (otherInside && other < t)
        {
          continue; // taken from the other tet
        }
        const bool isSoft = otherInside && classes[f] == CutFace::Cuttable;
        ++(isSoft ? softCount : hardCount);
        if (counting)
        {
          continue;
        }
        const FaceTerm term{ f,
          { nodeOfTet[t], otherInside ? nodeOfTet[other] : outside },
          chainOfFace[f],
          { static_cast<std::int8_t>(faceSignInTet(mesh, t, f)),
            static_cast<std::int8_t>(otherInside ? faceSignInTet(mesh, other, f) : 0) } };
        (isSoft ? soft : hard).push_back(term);
        if (isSoft)
        {
          softArea.push_back(faceArea(mesh, f));
        }
      }
    }
    if (counting)
    {
      soft.reserve(softCount);
      softArea.reserve(softCount);
      hard.reserve(hardCount);
    }
  }
  // Mesh-sized or per region tet, and no longer needed: the terms hold their nodes and chains.
  std::vector<int>().swap(chainOfFace);
  std::vector<Id>().swap(nodeOfTet);
  std::vector<Id>().swap(regionTets);
  std::vector<std::pair<Id, int>>().swap(chain);
  // Step 3: faces that may not be used tie their tets' potentials. Nodes tied together form a
  // group with one shift; the outside's group never moves.
  // The ties as one array by node (CSR), in term order: a vector per node was 2 % of the hand's
  // patch stage in reallocations alone.
  // Id offsets and term indices: two ties per hard face, and a mesh's faces are Ids, so up to
  // a billion faces fit.
  std::vector<Id> firstTie(outside + 2, 0);
  for (const FaceTerm& term : hard)
  {
    ++firstTie[term.node[0] + 1];
    ++firstTie[term.node[1] + 1];
  }
  for (Id u = 0; u <= outside; ++u)
  {
    firstTie[u + 1] += firstTie[u];
  }
  std::vector<std::pair<Id, Id>> tieList(firstTie.back());
  {
    std::vector<Id> next(firstTie.begin(), firstTie.end() - 1);
    for (Id k = 0; k < static_cast<Id>(hard.size()); ++k)
    {
      tieList[next[hard[k].node[0]]++] = { hard[k].node[1], k };
      tieList[next[hard[k].node[1]]++] = { hard[k].node[0], k };
    }
  }
  std::vector<Id> group(outside + 1, InvalidId);
  std::vector<long> potential(outside + 1, 0);
  Id groups = 0;
  std::string untied;
  const auto tieFrom = [&](Id seed) {
    if (group[seed] != InvalidId || !untied.empty())
    {
      return;
    }
    group[seed] = groups;
    std::vector<Id> stack{ seed };
    while (!stack.empty())
    {
      const Id u = stack.back();
      stack.pop_back();
      for (Id i = firstTie[u]; i < firstTie[u + 1]; ++i)
      {
        const auto& [w, k] = tieList[i];
        const FaceTerm& term = hard[k];
        const int su = term.node[0] == u ? term.sign[0] : term.sign[1];
        const int sw = term.node[0] == u ? term.sign[1] : term.sign[0];
        const long known = term.chain + su * potential[u];
        if (group[w] == InvalidId)
        {
          group[w] = groups;
          potential[w] = w == outside ? 0 : -sw * known; // sw is +-1 for region tets
          stack.push_back(w);
        }
        else if (known + sw * potential[w] != 0)
        {
          untied = "no surface spanning the loop in the region avoids the faces it may not use";
          return;
        }
      }
    }
    ++groups;
  };
  tieFrom(outside); // the outside's group first: its potentials are the fixed ones
  for (Id t = 0; t < outside; ++t)
  {
    tieFrom(t);
  }
  if (!untied.empty())
  {
    result.error = untied;
    return result;
  }
  const Id fixedGroup = group[outside];
  std::vector<long> shift(groups, 0);
  const auto value = [&](const FaceTerm& term) {
    long x = term.chain;
    for (int s = 0; s < 2; ++s)
    {
      x += term.sign[s] * (potential[term.node[s]] + shift[group[term.node[s]]]);
    }
    return x;
  };
  double totalArea = 0;
  for (double area : softArea)
  {
    totalArea += area;
  }
  // Step 2: steepest descent over group shifts.
  bool optimal = false;
  std::vector<double> unary(groups);
  for (int step = 0; step < MaxDescentSteps && !optimal; ++step)
  {
    double bestDelta = 0;
    int bestDirection = 0;
    std::vector<char> bestSet;
    // The cut's edges are the soft faces on the surface between two groups (the same for both
    // directions), counted for an exact reservation: reserving one per soft face made the cut
    // the decomposition's memory peak on the hand (33 MB).
    std::size_t edges = 0;
    for (const FaceTerm& term : soft)
    {
      edges += group[term.node[0]] != group[term.node[1]] && value(term) == 0 ? 1 : 0;
    }
    for (int direction : { 1, -1 })
    {
      MinimumCut cut(groups);
      cut.reserveEdges(edges);
      std::fill(unary.begin(), unary.end(), 0.0);
      for (std::size_t k = 0; k < soft.size(); ++k)
      {
        const FaceTerm& term = soft[k];
        const Id a = group[term.node[0]], b = group[term.node[1]];
        if (a == b)
        {
          continue; // both potentials move together: the face's coefficient stays
        }
        const long x = value(term);
        if (x == 0)
        {
          cut.addEdge(a, b, softArea[k]); // the face joins the surface when one side moves alone
        }
        else
        {
          // |x + d| = |x| + sign(x) d for |x| >= 1 and d in {-1, 0, 1}: linear in each side's move.
          const double slope = softArea[k] * (x > 0 ? 1 : -1) * direction;
          unary[a] += slope * term.sign[0];
          unary[b] += slope * term.sign[1];
        }
      }
      double constant = 0;
      for (Id g = 0; g < groups; ++g)
      {
        if (g == fixedGroup)
        {
          cut.addSinkSeed(g);
        }
        else if (unary[g] > 0)
        {
          cut.addSinkEdge(g, unary[g]);
        }
        else if (unary[g] < 0)
        {
          cut.addSourceEdge(g, -unary[g]);
          constant += unary[g];
        }
      }
      const double delta = cut.solve() + constant;
      if (!cut.converged())
      {
        result.error = "the least-area span's minimum cut did not converge within its augmentation bound";
        return result;
      }
      if (delta < bestDelta)
      {
        bestDelta = delta;
        bestDirection = direction;
        bestSet.assign(groups, 0);
        for (Id g = 0; g < groups; ++g)
        {
          bestSet[g] = cut.onSourceSide(g) ? 1 : 0;
        }
      }
    }
    optimal = bestDelta > -1e-9 * totalArea;

    for (Id g = 0; g < groups && !optimal; ++g)
    {
      shift[g] += bestSet[g] ? bestDirection : 0;
    }
  }
  result.stats.growSeconds = stopwatch.seconds();
  if (!optimal)
  {
    result.error = "the least-area span took more than " + std::to_string(MaxDescentSteps) + " descent steps";
    return result;
  }
  std::vector<Id> patch;
  for (const FaceTerm& term : soft)
  {
    const long x = value(term);
    if (std::labs(x) > 1)
    {
      result.error = "the least-area span covers face " + std::to_string(term.face) + " " + std::to_string(std::labs(x)) + " times";
      return result;
    }
    if (x != 0)
    {
      patch.push_back(term.face);
    }
  }
  std::sort(patch.begin(), patch.end());
  const FaceSetTopology topology = analyzeFaceSet(mesh, patch);
  result.stats.extractSeconds = stopwatch.seconds() - result.stats.growSeconds;
  if (!topology.isManifold())
  {
    result.pinchVertices = pinchesOffLoop(mesh, topology, loop);
  }
  const std::string notDisk = notADiskBoundedBy(topology, loopEdges);
  if (!notDisk.empty())
  {
    result.error = "the least-area span is " + notDisk;
    result.rejectedFaces = std::move(patch);
    return result;
  }
  result.faces = std::move(patch);
  return result;
}
} // namespace

PatchResult spanPatch(const TetMesh& mesh, const std::vector<Id>& loop, const std::vector<CutFace>& faces)
{
  PatchResult result;
  result.stats.growthStrategy = SpanStrategy;
  const std::vector<Id> loopEdges = loopEdgeIds(mesh, loop, result.error);
  if (!result.error.empty())
  {
    return result;
  }
  // As for the cut: a span in a smaller region never uses the region's border, so it is a valid
  // patch (least-area among those in the region) or an error; then the region grows.
  Id previousRegion = InvalidId;
  for (double margin : LoopRegionMargins)
  {
    const std::vector<char> region = regionAroundLoop(mesh, loop, margin);
    const Id regionTets = static_cast<Id>(std::count(region.begin(), region.end(), 1));
    if (regionTets == previousRegion)
    {
      continue; // the same tets as the last region (the box already held the whole mesh)
    }
    previousRegion = regionTets;
    result = spanInRegion(mesh, loop, loopEdges, faces, region);
    if (!result.pinchVertices.empty())
    {
      break; // a larger region has the same neck: the mesh is too coarse there (see the header)
    }
    if (result.ok())
    {
      break;
    }
  }
  return result;
}
} // namespace crossvol
