// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SkeletonRefinement.h"

#include "ExactPredicates.h"
#include "FaceSetTopology.h"
#include "MeshQuality.h"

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

/// The smallest quality of the tets `around` with vertex `replaced` moved to p, one child per
/// tet and replaced vertex (the children of a split at p); -1 when one is not positive.
double worstChild(const TetMesh& mesh,
  const std::vector<Id>& around,
  const std::vector<Id>& replaced,
  const Vec3& p)
{
  double worst = 1.0;
  for (Id t : around)
  {
    const Tet& tet = mesh.tet(t);
    for (Id r : replaced)
    {
      Vec3 q[4];
      bool has = false;
      for (int k = 0; k < 4; ++k)
      {
        q[k] = tet[k] == r ? p : mesh.point(tet[k]);
        has = has || tet[k] == r;
      }
      if (!has)
      {
        continue;
      }
      if (orientation(q[0], q[1], q[2], q[3]) <= 0)
      {
        return -1.0;
      }
      worst = std::min(worst, shapeQuality(q[0], q[1], q[2], q[3]));
    }
  }
  return worst;
}

/// Of `start` and points from it towards each of `towards` (a quarter and a half of the way), the
/// one whose split children are the fattest.
Vec3 fattestSplitPoint(const TetMesh& mesh,
  const std::vector<Id>& around,
  const std::vector<Id>& replaced,
  const Vec3& start,
  const std::vector<Vec3>& towards)
{
  Vec3 best = start;
  double bestQuality = worstChild(mesh, around, replaced, start);
  for (const Vec3& target : towards)
  {
    for (double t : { 0.25, 0.5 })
    {
      const Vec3 p = start + t * (target - start);
      const double q = worstChild(mesh, around, replaced, p);
      if (q > bestQuality)
      {
        bestQuality = q;
        best = p;
      }
    }
  }
  return best;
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
    const std::vector<Id> around = mesh.edgeTets(e);
    Vec3 ring{ 0, 0, 0 };
    int count = 0;
    for (Id t : around)
    {
      for (Id v : mesh.tet(t))
      {
        if (v != ends[0] && v != ends[1])
        {
          ring = ring + mesh.point(v);
          ++count;
        }
      }
    }
    const Vec3 middle = 0.5 * (mesh.point(ends[0]) + mesh.point(ends[1]));
    // Towards the centroid of the edge's link: the midpoint of a chord between two skeleton
    // points lies next to the skeleton (see the header).
    const Vec3 p =
      count > 0
        ? fattestSplitPoint(mesh, around, { ends[0], ends[1] }, middle, { (1.0 / count) * ring })
        : middle;
    result.edgeSplits += record(mesh.splitEdge(e, p));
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
    std::vector<Id> around;
    std::vector<Vec3> opposite;
    for (Id t : mesh.faceTets(f))
    {
      if (t == InvalidId)
      {
        continue;
      }
      around.push_back(t);
      for (Id u : mesh.tet(t))
      {
        if (u != v[0] && u != v[1] && u != v[2])
        {
          opposite.push_back(mesh.point(u));
        }
      }
    }
    // Towards either opposite vertex: the face's centroid makes flat children where the face
    // lies close to the skeleton's other parts.
    const Vec3 p = fattestSplitPoint(mesh, around, { v[0], v[1], v[2] }, centroid, opposite);
    result.faceSplits += record(mesh.splitFace(f, p));
  }
  return result;
}

} // namespace crossvol
