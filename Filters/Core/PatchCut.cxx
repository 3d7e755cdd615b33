// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchCut.h"

#include "DisjointSets.h"
#include "FaceSetTopology.h"
#include "MinimumCut.h"
#include "PatchRegion.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace crossvol
{
std::vector<Id> loopEdgeIds(const TetMesh& mesh, const std::vector<Id>& loop, std::string& error)
{
  std::vector<Id> edges;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Id e = mesh.findEdge(loop[i], loop[(i + 1) % loop.size()]);
    if (e == InvalidId)
    {
      error = "loop vertices " + std::to_string(loop[i]) + " and " + std::to_string(loop[(i + 1) % loop.size()]) +
              " are not joined by a mesh edge";
      return {};
    }
    edges.push_back(e);
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

namespace
{

/// The cut faces connected to the loop through edges that are not loop edges.
std::vector<Id> pieceAtLoop(const TetMesh& mesh, const std::vector<Id>& cutFaces, const std::vector<Id>& loopEdges)
{
  const auto onLoop = [&](Id e) { return std::binary_search(loopEdges.begin(), loopEdges.end(), e); };
  std::map<Id, std::vector<std::size_t>> facesOfEdge;
  for (std::size_t k = 0; k < cutFaces.size(); ++k)
  {
    for (Id e : faceEdges(mesh, cutFaces[k]))
    {
      facesOfEdge[e].push_back(k);
    }
  }
  DisjointSets pieces(cutFaces.size() + 1); // the last element stands for the loop
  const std::size_t loop = cutFaces.size();
  for (const auto& [e, faces] : facesOfEdge)
  {
    for (std::size_t k = 0; k < faces.size(); ++k)
    {
      pieces.unite(faces[k], onLoop(e) ? loop : faces[0]);
    }
  }
  std::vector<Id> piece;
  for (std::size_t k = 0; k < cutFaces.size(); ++k)
  {
    if (pieces.find(k) == pieces.find(loop))
    {
      piece.push_back(cutFaces[k]);
    }
  }
  std::sort(piece.begin(), piece.end());
  return piece;
}

/// The cut within `region` (tets outside it are left out of the graph). The graph's nodes are
/// the region's tets only, numbered in tet order, and its arcs come in face order: the same cut
/// as on the whole mesh's numbering, without the mesh-sized arrays per node (a cut near one loop
/// of the hand's 1M-tet mesh allocated and cleared ~40 MB).
PatchResult cutInRegion(const TetMesh& mesh, const std::vector<Id>& loopEdges, const PatchCutInput& input,
  const std::vector<char>& region)
{
  PatchResult result;
  result.stats.growthStrategy = CutStrategy;
  Stopwatch stopwatch;
  std::vector<Id> regionTets, nodeOfTet(mesh.numberOfTets(), InvalidId);
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    if (region[t])
    {
      nodeOfTet[t] = static_cast<Id>(regionTets.size());
      regionTets.push_back(t);
    }
  }
  std::vector<Id> innerFaces; // faces between two region tets, ascending (a scan: sorting was slower)
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const std::array<Id, 2>& tets = mesh.faceTets(f);
    if (tets[1] != InvalidId && region[tets[0]] && region[tets[1]])
    {
      innerFaces.push_back(f);
    }
  }
  MinimumCut cut(static_cast<Id>(regionTets.size()));
  cut.reserveEdges(innerFaces.size());
  bool anySource = false, anySink = false;
  for (Id f : innerFaces)
  {
    const std::array<Id, 2>& tets = mesh.faceTets(f);
    if (input.faces[f] != CutFace::Seam)
    {
      cut.addEdge(nodeOfTet[tets[0]], nodeOfTet[tets[1]],
        input.faces[f] == CutFace::Never ? MinimumCut::Infinity : faceArea(mesh, f));
    }
  }
  for (Id t : regionTets)
  {
    if (input.tets[t] == CutSide::Source)
    {
      cut.addSourceSeed(nodeOfTet[t]);
      anySource = true;
    }
    else if (input.tets[t] == CutSide::Sink)
    {
      cut.addSinkSeed(nodeOfTet[t]);
      anySink = true;
    }
  }
  if (!anySource || !anySink)
  {
    result.error = "the minimum cut has no seed on one side of the loop";
    return result;
  }
  const double value = cut.solve();
  result.stats.growSeconds = stopwatch.seconds();
  result.stats.regionTets = static_cast<Id>(regionTets.size());
  if (!cut.converged())
  {
    result.error = "the minimum cut did not converge within its augmentation bound";
    return result;
  }
  if (value >= MinimumCut::Infinity / 2)
  {
    result.error = "the two sides of the loop are joined without crossing a face the patch may use";
    return result;
  }
  std::vector<Id> cutFaces;
  for (Id f : innerFaces)
  {
    const std::array<Id, 2>& tets = mesh.faceTets(f);
    if (input.faces[f] == CutFace::Cuttable && cut.onSourceSide(nodeOfTet[tets[0]]) != cut.onSourceSide(nodeOfTet[tets[1]]))
    {
      cutFaces.push_back(f);
    }
  }
  std::vector<Id> patch = pieceAtLoop(mesh, cutFaces, loopEdges);
  const FaceSetTopology topology = analyzeFaceSet(mesh, patch);
  result.stats.extractSeconds = stopwatch.seconds() - result.stats.growSeconds;
  const std::string notDisk = notADiskBoundedBy(topology, loopEdges);
  if (!notDisk.empty())
  {
    result.error = "the least-area cut at the loop is " + notDisk;
    return result;
  }
  result.faces = std::move(patch);
  return result;
}
} // namespace

std::string notADiskBoundedBy(const FaceSetTopology& topology, const std::vector<Id>& loopEdges)
{
  if (topology.isDisk() && topology.boundaryEdges == loopEdges)
  {
    return {};
  }
  return "no disk bounded by the loop (" + std::to_string(topology.faceCount) + " faces, " +
         std::to_string(topology.boundaryEdges.size()) + " boundary edges for " + std::to_string(loopEdges.size()) +
         " loop edges, Euler " + std::to_string(topology.eulerCharacteristic()) +
         (topology.isManifold() ? "" : ", non-manifold") + ")";
}

void loopBox(const TetMesh& mesh, const std::vector<Id>& loop, Vec3& low, Vec3& high)
{
  low = high = mesh.point(loop.front());
  for (Id v : loop)
  {
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], mesh.point(v)[k]);
      high[k] = std::max(high[k], mesh.point(v)[k]);
    }
  }
}

std::vector<char> regionAroundLoop(const TetMesh& mesh, const std::vector<Id>& loop, double margin)
{
  std::vector<char> inside(mesh.numberOfTets(), 1);
  if (!std::isfinite(margin))
  {
    return inside;
  }
  Vec3 low, high;
  loopBox(mesh, loop, low, high);
  const double grow = margin * distance(low, high);
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    Vec3 c{ 0, 0, 0 };
    for (Id v : mesh.tet(t))
    {
      c = c + 0.25 * mesh.point(v);
    }
    for (int k = 0; k < 3; ++k)
    {
      inside[t] = inside[t] && c[k] >= low[k] - grow && c[k] <= high[k] + grow;
    }
  }
  return inside;
}

PatchResult cutPatch(const TetMesh& mesh, const std::vector<Id>& loop, const PatchCutInput& input)
{
  PatchResult result;
  const std::vector<Id> loopEdges = loopEdgeIds(mesh, loop, result.error);
  if (!result.error.empty())
  {
    result.stats.growthStrategy = CutStrategy;
    return result;
  }
  // The region grows until the cut is a disk bounded by the loop: a cut that reaches the
  // region's border is no such disk, so a small region never gives a wrong patch, only a retry.
  for (double margin : LoopRegionMargins)
  {
    result = cutInRegion(mesh, loopEdges, input, regionAroundLoop(mesh, loop, margin));
    if (result.ok())
    {
      break;
    }
  }
  return result;
}
PatchResult cutPatchWithin(const TetMesh& mesh,
  const std::vector<Id>& loop,
  const PatchCutInput& input,
  const std::vector<char>& region)
{
  PatchResult result;
  const std::vector<Id> loopEdges = loopEdgeIds(mesh, loop, result.error);
  if (!result.error.empty())
  {
    result.stats.growthStrategy = CutStrategy;
    return result;
  }
  return cutInRegion(mesh, loopEdges, input, region);
}
} // namespace crossvol
