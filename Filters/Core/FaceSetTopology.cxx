// SPDX-License-Identifier: AGPL-3.0-or-later
#include "FaceSetTopology.h"

#include "DisjointSets.h"

#include <algorithm>
#include <utility>

namespace crossvol
{
namespace
{
using Incidence = std::pair<Id, std::size_t>; // (vertex or edge id, index of a face in the set)

/// Calls run(begin, end) for each run of equal keys in a sorted incidence list.
template<typename Run>
void forEachRun(const std::vector<Incidence>& sorted, Run run)
{
  for (std::size_t begin = 0, end = 0; begin < sorted.size(); begin = end)
  {
    for (end = begin + 1; end < sorted.size() && sorted[end].first == sorted[begin].first; ++end)
    {
    }
    run(begin, end);
  }
}

/// Number of fans the faces around vertex v form: faces are linked through the edges at v they
/// share. A manifold vertex has exactly one fan (a disk or half-disk around it).
int fansAround(const TetMesh& mesh,
  Id v,
  const std::vector<Incidence>& vertexFaces,
  std::size_t begin,
  std::size_t end,
  const std::vector<std::array<Id, 3>>& edgesOfFace)
{
  std::vector<Incidence> edgeFaces; // (edge at v, position of the face in the run)
  for (std::size_t k = begin; k < end; ++k)
  {
    for (Id e : edgesOfFace[vertexFaces[k].second])
    {
      const EdgeVertices& ends = mesh.edgeVertices(e);
      if (ends[0] == v || ends[1] == v)
      {
        edgeFaces.emplace_back(e, k - begin);
      }
    }
  }
  std::sort(edgeFaces.begin(), edgeFaces.end());
  DisjointSets fans(end - begin);
  forEachRun(edgeFaces,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t k = b + 1; k < e; ++k)
      {
        fans.unite(edgeFaces[b].second, edgeFaces[k].second);
      }
    });
  return fans.countSets();
}

/// Connected pieces of the boundary edges (a disk's boundary is one loop).
int countBoundaryLoops(const TetMesh& mesh,
  const std::vector<Id>& boundaryEdges,
  const std::vector<Id>& boundaryVertices)
{
  auto indexOf = [&](Id v)
  {
    return static_cast<std::size_t>(
      std::lower_bound(boundaryVertices.begin(), boundaryVertices.end(), v) -
      boundaryVertices.begin());
  };
  DisjointSets loops(boundaryVertices.size());
  for (Id e : boundaryEdges)
  {
    loops.unite(indexOf(mesh.edgeVertices(e)[0]), indexOf(mesh.edgeVertices(e)[1]));
  }
  return loops.countSets();
}
} // namespace

std::array<Id, 3> faceEdges(const TetMesh& mesh, Id f)
{
  const Id t = mesh.faceTets(f)[0];
  int opposite = 0;
  while (opposite < 3 && mesh.tetFace(t, opposite) != f)
  {
    ++opposite;
  }
  // The face's edges are the tet's edges that avoid the local vertex opposite the face.
  std::array<Id, 3> result{};
  int count = 0;
  for (int j = 0; j < 6; ++j)
  {
    if (TetEdgeVertices[j][0] != opposite && TetEdgeVertices[j][1] != opposite)
    {
      result[count++] = mesh.tetEdge(t, j);
    }
  }
  return result;
}

FaceSetTopology analyzeFaceSet(const TetMesh& mesh, const std::vector<Id>& faces)
{
  FaceSetTopology result;
  result.faceCount = static_cast<Id>(faces.size());
  std::vector<std::array<Id, 3>> edgesOfFace(faces.size());
  std::vector<Incidence> edgeFaces, vertexFaces;
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    edgesOfFace[i] = faceEdges(mesh, faces[i]);
    for (int k = 0; k < 3; ++k)
    {
      edgeFaces.emplace_back(edgesOfFace[i][k], i);
      vertexFaces.emplace_back(mesh.faceVertices(faces[i])[k], i);
    }
  }
  std::sort(edgeFaces.begin(), edgeFaces.end());
  std::sort(vertexFaces.begin(), vertexFaces.end());

  DisjointSets pieces(faces.size());
  forEachRun(edgeFaces,
    [&](std::size_t begin, std::size_t end)
    {
      const Id e = edgeFaces[begin].first;
      const std::size_t count = end - begin;
      ++result.edgeCount;
      (count == 1    ? result.boundaryEdges
        : count == 2 ? result.interiorEdges
                     : result.nonManifoldEdges)
        .push_back(e);
      for (std::size_t k = begin + 1; k < end; ++k)
      {
        pieces.unite(edgeFaces[begin].second, edgeFaces[k].second);
      }
    });
  result.components = pieces.countSets();

  std::vector<Id> boundaryVertices;
  for (Id e : result.boundaryEdges)
  {
    boundaryVertices.push_back(mesh.edgeVertices(e)[0]);
    boundaryVertices.push_back(mesh.edgeVertices(e)[1]);
  }
  std::sort(boundaryVertices.begin(), boundaryVertices.end());
  boundaryVertices.erase(
    std::unique(boundaryVertices.begin(), boundaryVertices.end()), boundaryVertices.end());
  result.boundaryLoops = countBoundaryLoops(mesh, result.boundaryEdges, boundaryVertices);

  forEachRun(vertexFaces,
    [&](std::size_t begin, std::size_t end)
    {
      const Id v = vertexFaces[begin].first;
      result.vertices.push_back(v);
      if (!std::binary_search(boundaryVertices.begin(), boundaryVertices.end(), v))
      {
        result.interiorVertices.push_back(v);
      }
      if (fansAround(mesh, v, vertexFaces, begin, end, edgesOfFace) > 1)
      {
        result.nonManifoldVertices.push_back(v);
      }
    });
  result.vertexCount = static_cast<Id>(result.vertices.size());
  return result;
}
} // namespace crossvol
