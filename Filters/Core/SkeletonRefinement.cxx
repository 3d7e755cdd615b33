// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SkeletonRefinement.h"

#include <algorithm>
#include <cstdint>
#include <unordered_set>

namespace crossvol
{
namespace
{
std::uint64_t edgeKey(Id a, Id b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

/// The skeleton as vertex flags and edge keys; faces are looked up on the mesh.
struct SkeletonSets
{
  std::vector<char> vertex;
  std::unordered_set<std::uint64_t> edges;
  std::vector<char> face; // per mesh face
};

SkeletonSets collect(const ModelComplex& model)
{
  const TetMesh& mesh = model.mesh;
  SkeletonSets sets;
  sets.vertex.assign(mesh.numberOfPoints(), 0);
  sets.face.assign(mesh.numberOfFaces(), 0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    sets.vertex[v] = model.anchorOfPoint[v] != InvalidId ? 1 : 0;
  }
  for (const LabeledEdge& c : model.curveEdges)
  {
    sets.vertex[c.vertices[0]] = sets.vertex[c.vertices[1]] = 1;
    sets.edges.insert(edgeKey(c.vertices[0], c.vertices[1]));
  }
  for (const LabeledFace& p : model.patchFaces)
  {
    const Triangle& t = p.vertices;
    for (int i = 0; i < 3; ++i)
    {
      sets.vertex[t[i]] = 1;
      sets.edges.insert(edgeKey(t[i], t[(i + 1) % 3]));
    }
    const Id f = mesh.findFace(t[0], t[1], t[2]);
    if (f != InvalidId)
    {
      sets.face[f] = 1;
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

SkeletonRefinementResult makeSkeletonFull(ModelComplex& model, const std::vector<char>& near)
{
  // New points are never flagged: the splits of this pass never need splitting again.
  const auto isNear = [&](Id v) { return near.empty() || (v < static_cast<Id>(near.size()) && near[v]); };
  TetMesh& mesh = model.mesh;
  model.anchorOfPoint.resize(mesh.numberOfPoints(), InvalidId);
  model.tetDomain.resize(mesh.numberOfTets(), InvalidId);
  SkeletonSets sets = collect(model);
  SkeletonRefinementResult result;
  // Carries the model's arrays over a split; the new point is free. Returns 1 when it split.
  const auto record = [&](const SplitResult& split) {
    result.refused += split.ok ? 0 : 1;
    if (split.ok)
    {
      followMesh(model, split);
      sets.vertex.push_back(0);
      sets.face.resize(mesh.numberOfFaces(), 0);
    }
    return split.ok ? Id(1) : Id(0);
  };
  // Edges first: a split edge's halves end at the free midpoint, so they never qualify again.
  const Id edgeCount = mesh.numberOfEdges();
  for (Id e = 0; e < edgeCount; ++e)
  {
    const EdgeVertices ends = mesh.edgeVertices(e);
    if (!sets.vertex[ends[0]] || !sets.vertex[ends[1]] || (!isNear(ends[0]) && !isNear(ends[1])) ||
        sets.edges.count(edgeKey(ends[0], ends[1])))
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
