// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SkeletonRefinement.h"

#include "FaceSetTopology.h"

#include <algorithm>

namespace crossvol
{
namespace
{
/// The skeleton as flags on mesh vertices, edges and faces.
struct SkeletonSets
{
  std::vector<char> vertex, edge, face;
};

SkeletonSets collect(const ModelComplex& model, const std::vector<Id>& faceGuesses)
{
  const TetMesh& mesh = model.mesh;
  SkeletonSets sets;
  sets.vertex.assign(mesh.numberOfPoints(), 0);
  sets.edge.assign(mesh.numberOfEdges(), 0);
  sets.face.assign(mesh.numberOfFaces(), 0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    sets.vertex[v] = model.anchorOfPoint[v] != InvalidId ? 1 : 0;
  }
  for (const LabeledEdge& c : model.curveEdges)
  {
    sets.vertex[c.vertices[0]] = sets.vertex[c.vertices[1]] = 1;
    const Id e = mesh.findEdge(c.vertices[0], c.vertices[1]);
    if (e != InvalidId)
    {
      sets.edge[e] = 1;
    }
  }
  for (std::size_t k = 0; k < model.patchFaces.size(); ++k)
  {
    const Triangle& t = model.patchFaces[k].vertices;
    const Id f = mesh.findFace(t, k < faceGuesses.size() ? faceGuesses[k] : InvalidId);
    for (int i = 0; i < 3; ++i)
    {
      sets.vertex[t[i]] = 1;
    }
    if (f == InvalidId)
    {
      for (int i = 0; i < 3; ++i) // no mesh face (a broken model): its edges still count
      {
        const Id e = mesh.findEdge(t[i], t[(i + 1) % 3]);
        if (e != InvalidId)
        {
          sets.edge[e] = 1;
        }
      }
      continue;
    }
    sets.face[f] = 1;
    for (Id e : faceEdges(mesh, f))
    {
      sets.edge[e] = 1;
    }
  }
  return sets;
}

void followMesh(ModelComplex& model, const SplitResult& split)
{
  model.anchorOfPoint.resize(model.mesh.numberOfPoints(), InvalidId);
  model.tetDomain.resize(model.mesh.numberOfTets(), InvalidId);
  for (const auto& [parent, child] : split.tetChildren)
  {
    model.tetDomain[child] = model.tetDomain[parent];
  }
}
} // namespace

SkeletonRefinementResult makeSkeletonFull(
  ModelComplex& model, const std::vector<char>& near, const std::vector<Id>& faceGuesses)
{
  // New points are never flagged: the splits of this pass never need splitting again.
  const auto isNear = [&](Id v) { return near.empty() || (v < static_cast<Id>(near.size()) && near[v]); };
  TetMesh& mesh = model.mesh;
  model.anchorOfPoint.resize(mesh.numberOfPoints(), InvalidId);
  model.tetDomain.resize(mesh.numberOfTets(), InvalidId);
  SkeletonSets sets = collect(model, faceGuesses);
  SkeletonRefinementResult result;
  // Carries the model's arrays over a split; the new point is free. Returns 1 when it split.
  const auto record = [&](const SplitResult& split) {
    result.refused += split.ok ? 0 : 1;
    if (split.ok)
    {
      followMesh(model, split);
      sets.vertex.push_back(0);
      sets.edge.resize(mesh.numberOfEdges(), 0);
      sets.face.resize(mesh.numberOfFaces(), 0);
    }
    return split.ok ? Id(1) : Id(0);
  };
  // Edges first: a split edge's halves end at the free midpoint, so they never qualify again.
  const Id edgeCount = mesh.numberOfEdges();
  for (Id e = 0; e < edgeCount; ++e)
  {
    const EdgeVertices ends = mesh.edgeVertices(e);
    if (sets.edge[e] || !sets.vertex[ends[0]] || !sets.vertex[ends[1]] || (!isNear(ends[0]) && !isNear(ends[1])))
    {
      continue;
    }
    result.edgeSplits += record(mesh.splitEdge(e, 0.5 * (mesh.point(ends[0]) + mesh.point(ends[1]))));
  }
  // Then faces: after the edge pass, a face with three skeleton vertices has skeleton edges.
  sets.face.resize(mesh.numberOfFaces(), 0);
  const Id faceCount = mesh.numberOfFaces();
  for (Id f = 0; f < faceCount; ++f)
  {
    const Triangle v = mesh.faceVertices(f);
    if (sets.face[f] || !sets.vertex[v[0]] || !sets.vertex[v[1]] || !sets.vertex[v[2]] ||
        (!isNear(v[0]) && !isNear(v[1]) && !isNear(v[2])))
    {
      continue;
    }
    const Vec3 centroid = (1.0 / 3.0) * (mesh.point(v[0]) + mesh.point(v[1]) + mesh.point(v[2]));
    result.faceSplits += record(mesh.splitFace(f, centroid));
  }
  return result;
}

} // namespace crossvol
