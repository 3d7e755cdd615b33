// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LoopSectors.h"

#include "TetRing.h"

#include <algorithm>

namespace crossvol
{
std::array<std::pair<Id, bool>, 3> loopEdges(const TemplateComplex& psi, Id f)
{
  const Triangle& a = psi.faces[f];
  return { { { psi.edgeId(a[0], a[1]), false }, { psi.edgeId(a[1], a[2]), false },
    { psi.edgeId(a[0], a[2]), true } } };
}

std::vector<Id> faceLoop(const TemplateComplex& psi, const Skeleton& skeleton, Id f)
{
  std::vector<Id> loop;
  for (const auto& [e, backwards] : loopEdges(psi, f))
  {
    std::vector<Id> path = skeleton.curvePaths[e];
    if (backwards)
    {
      std::reverse(path.begin(), path.end());
    }
    loop.insert(loop.end(), path.begin(), path.end() - 1); // the last vertex starts the next curve
  }
  return loop;
}

std::pair<Id, Id> builtNeighboursAround(const TemplateComplex& psi, const Skeleton& skeleton, Id e, Id f)
{
  const std::vector<Id> order = psi.facesAroundEdge(e);
  const std::size_t n = order.size();
  const std::size_t at = std::find(order.begin(), order.end(), f) - order.begin();
  std::pair<Id, Id> neighbours{ InvalidId, InvalidId };
  for (std::size_t k = 1; k < n && neighbours.second == InvalidId; ++k)
  {
    const Id g = order[(at + k) % n];
    neighbours.second = skeleton.faceBuilt[g] ? g : InvalidId;
  }
  for (std::size_t k = 1; k < n && neighbours.first == InvalidId; ++k)
  {
    const Id g = order[(at + n - k) % n];
    neighbours.first = skeleton.faceBuilt[g] ? g : InvalidId;
  }
  return neighbours;
}

std::string sectorAround(const TetMesh& mesh, const Skeleton& skeleton, Id u, Id v, std::pair<Id, Id> around,
  CurveSector& sector)
{
  sector.ring = tetRingAroundEdge(mesh, u, v);
  const TetRing& ring = sector.ring;
  const std::string where = "around mesh edge " + std::to_string(u) + "-" + std::to_string(v);
  if (!ring.valid)
  {
    return where + " the tets form no single ring or fan";
  }
  const auto position = [&](Id patch) {
    return static_cast<std::size_t>(std::find_if(ring.faces.begin(), ring.faces.end(),
      [&](Id face) { return skeleton.patchOfFace[face] == patch; }) - ring.faces.begin());
  };
  // No built patch around the edge: the whole ring is f's.
  const bool whole = around.first == InvalidId;
  const std::size_t from = whole ? 0 : position(around.first);
  const std::size_t to = whole ? 0 : position(around.second);
  if (from == ring.faces.size() || to == ring.faces.size())
  {
    return where + " patch " + std::to_string(from == ring.faces.size() ? around.first : around.second) +
           " has no face on the curve";
  }
  // tets[k] lies between faces[k] and faces[k + 1] (cyclically in a closed ring); one built patch
  // (from == to) leaves the whole closed ring to f.
  const std::size_t n = ring.tets.size();
  const std::size_t allowed = from < to ? to - from : (ring.closed ? n - from + to : 0);
  if (allowed == 0)
  {
    return where + " patches " + std::to_string(around.first) + " and " + std::to_string(around.second) +
           " are in the wrong order";
  }
  std::vector<char> in(n, 0);
  for (std::size_t k = 0; k < n; ++k)
  {
    in[k] = (k + n - from) % n < allowed ? 1 : 0;
  }
  // Along a boundary curve (an open fan from one boundary patch to the other) the patch must leave
  // the surface: were both end tets of the fan in the grown region, both sides of the loop on its
  // boundary would start with a mesh-boundary face and neither could be the patch. So the far end
  // is kept out (a one-tet fan is split first, see thinSectorTets).
  if (!ring.closed && n >= 2)
  {
    in[n - 1] = 0;
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    (in[k] ? sector.inside : sector.outside).push_back(ring.tets[k]);
  }
  // Face k lies between tets k - 1 and k.
  for (std::size_t k = ring.closed ? 0 : 1; k < n; ++k)
  {
    const Triangle& face = mesh.faceVertices(ring.faces[k]);
    sector.hasFreeFace = sector.hasFreeFace || (in[(k + n - 1) % n] && in[k] &&
      std::any_of(face.begin(), face.end(), [&](Id w) { return w != u && w != v && !skeleton.vertexOnSkeleton[w]; }));
  }
  return {};
}

std::vector<char> loopFlags(const TetMesh& mesh, const std::vector<Id>& loop)
{
  std::vector<char> onLoop(mesh.numberOfPoints(), 0);
  for (Id v : loop)
  {
    onLoop[v] = 1;
  }
  return onLoop;
}
} // namespace crossvol
