// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchTightening.h"

#include "FaceSetTopology.h"

#include <algorithm>
#include <queue>
#include <unordered_set>

namespace crossvol
{
namespace
{
/// The patch as a face set with, per local vertex and edge of the region, its number of faces.
class PatchSurface
{
public:
  PatchSurface(const PatchRegion& region, const std::vector<Id>& patch)
    : Region(region)
    , Faces(patch.begin(), patch.end())
    , VertexUse(region.vertexCount(), 0)
    , EdgeUse(region.edgeCount(), 0)
  {
    for (Id f : patch)
    {
      for (Id v : region.mesh().faceVertices(f))
      {
        ++VertexUse[region.localVertex(v)];
      }
      for (Id e : faceEdges(region.mesh(), f))
      {
        ++EdgeUse[region.localEdge(e)];
      }
    }
  }

  bool has(Id f) const { return Faces.count(f) != 0; }
  std::vector<Id> faces() const
  {
    std::vector<Id> result(Faces.begin(), Faces.end());
    std::sort(result.begin(), result.end());
    return result;
  }

  /// Mask of the faces of tet lt that are in the patch (bit i: face i).
  int facesIn(Id lt) const
  {
    int mask = 0;
    for (int i = 0; i < 4; ++i)
    {
      mask |= has(Region.mesh().tetFace(Region.globalTet(lt), i)) ? (1 << i) : 0;
    }
    return mask;
  }

  /// Area of the faces of lt outside the patch minus that of those in it, or +1 (no move) when
  /// the move across lt would not keep a disk with the same boundary (see the header).
  double moveCost(Id lt, bool avoidMeshBoundary) const
  {
    const int in = facesIn(lt);
    int count = 0, first = -1, second = -1;
    double cost = 0;
    for (int i = 0; i < 4; ++i)
    {
      const Id f = Region.mesh().tetFace(Region.globalTet(lt), i);
      const bool inPatch = (in >> i) & 1;
      if (!inPatch && avoidMeshBoundary && Region.mesh().isBoundaryFace(f))
      {
        return 1;
      }
      cost += inPatch ? -faceArea(Region.mesh(), f) : faceArea(Region.mesh(), f);
      if (inPatch)
      {
        (count++ == 0 ? first : second) = i;
      }
    }
    const bool valid = (count == 1 && VertexUse[Region.tetVertices(lt)[first]] == 0) ||
      (count == 2 && EdgeUse[Region.tetEdges(lt)[tetEdgeIndex(first, second)]] == 0) ||
      count == 3;
    return valid ? cost : 1;
  }

  /// Replaces lt's faces in the patch by its other faces.
  void move(Id lt)
  {
    const int in = facesIn(lt);
    for (int i = 0; i < 4; ++i)
    {
      const int delta = ((in >> i) & 1) ? -1 : +1;
      const Id f = Region.mesh().tetFace(Region.globalTet(lt), i);
      if (delta < 0)
      {
        Faces.erase(f);
      }
      else
      {
        Faces.insert(f);
      }
      for (int c = 0; c < 3; ++c)
      {
        VertexUse[Region.tetVertices(lt)[TetFaceVertices[i][c]]] += delta;
      }
      for (int j = 0; j < 6; ++j)
      {
        // The face's edges are the tet's edges that avoid vertex i.
        if (TetEdgeVertices[j][0] != i && TetEdgeVertices[j][1] != i)
        {
          EdgeUse[Region.tetEdges(lt)[j]] += delta;
        }
      }
    }
  }

private:
  const PatchRegion& Region;
  std::unordered_set<Id> Faces;
  std::vector<Id> VertexUse, EdgeUse;
};
} // namespace

int tightenPatch(const PatchRegion& region, std::vector<Id>& patch, bool avoidMeshBoundary,
  int maxMoves)
{
  const TetMesh& mesh = region.mesh();
  PatchSurface surface(region, patch);
  using Entry = std::pair<double, Id>; // (gain, local tet)
  std::priority_queue<Entry> largestGain;
  // A tiny gain threshold keeps rounding from making moves that change nothing real.
  const double minimumGain = 1e-12 * std::max(1.0, double(patch.size()));
  auto consider = [&](Id lt)
  {
    if (surface.facesIn(lt) != 0)
    {
      const double gain = -surface.moveCost(lt, avoidMeshBoundary);
      if (gain > minimumGain)
      {
        largestGain.emplace(gain, lt);
      }
    }
  };
  for (Id lt = 0; lt < region.tetCount(); ++lt)
  {
    consider(lt);
  }
  int moves = 0;
  while (!largestGain.empty() && moves < maxMoves)
  {
    const auto [stored, lt] = largestGain.top();
    largestGain.pop();
    const double gain = -surface.moveCost(lt, avoidMeshBoundary);
    if (gain <= minimumGain || surface.facesIn(lt) == 0)
    {
      continue;
    }
    if (gain < stored - minimumGain)
    {
      largestGain.emplace(gain, lt); // stale entry: the surface changed around lt
      continue;
    }
    surface.move(lt);
    ++moves;
    // Validity and gains change only for tets sharing a vertex with lt.
    for (Id v : mesh.tet(region.globalTet(lt)))
    {
      for (Id t : mesh.vertexTets(v))
      {
        if (region.localTet(t) != InvalidId)
        {
          consider(region.localTet(t));
        }
      }
    }
  }
  patch = surface.faces();
  return moves;
}
} // namespace crossvol
