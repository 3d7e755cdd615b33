// SPDX-License-Identifier: AGPL-3.0-or-later
#include "BoundarySkeletonLocation.h"

#include <limits>

namespace crossvol
{
namespace
{
/// Barycentric coordinates of p projected into the plane of triangle (a, b, c).
std::array<double, 3> barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p)
{
  const Vec3 u = b - a, v = c - a, w = p - a;
  const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v);
  const double det = uu * vv - uv * uv;
  if (!(det > 0))
  {
    return { -1, -1, -1 }; // a flat triangle takes nothing
  }
  const double s = (vv * wu - uv * wv) / det;
  const double t = (uu * wv - uv * wu) / det;
  return { 1 - s - t, s, t };
}
} // namespace

BoundarySkeletonLocator::BoundarySkeletonLocator(const ModelComplex& target,
  const std::vector<Vec3>& targetDomain,
  const TemplateComplex& psi)
  : Target(target)
  , Domain(targetDomain)
  , FaceTriangles(psi.faces.size())
  , EdgeSegments(psi.edges.size())
{
  for (const LabeledFace& f : target.patchFaces)
  {
    if (f.domain >= 0 && f.domain < static_cast<Id>(psi.faces.size()) &&
        psi.isBoundaryFace(f.domain))
    {
      FaceTriangles[f.domain].push_back(f.vertices);
    }
  }
  for (const LabeledEdge& e : target.curveEdges)
  {
    if (e.domain >= 0 && e.domain < static_cast<Id>(psi.edges.size()) &&
        psi.isBoundaryEdge(e.domain))
    {
      EdgeSegments[e.domain].push_back(e.vertices);
    }
  }
}

bool BoundarySkeletonLocator::mapOnFace(Id f, const Vec3& p, Vec3& out, double& miss) const
{
  double best = -std::numeric_limits<double>::infinity();
  const Triangle* bestTriangle = nullptr;
  std::array<double, 3> bestWeights{};
  for (const Triangle& t : FaceTriangles[f])
  {
    const std::array<double, 3> w = barycentric(Domain[t[0]], Domain[t[1]], Domain[t[2]], p);
    const double worst = std::min({ w[0], w[1], w[2] });
    if (worst > best)
    {
      best = worst;
      bestTriangle = &t;
      bestWeights = w;
    }
  }
  if (!bestTriangle)
  {
    return false;
  }
  miss = std::max(0.0, -best);
  double sum = 0;
  for (double& w : bestWeights)
  {
    w = std::max(0.0, w);
    sum += w;
  }
  out = { 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
  {
    out = out + (bestWeights[i] / sum) * Target.mesh.point((*bestTriangle)[i]);
  }
  return true;
}

bool BoundarySkeletonLocator::mapOnEdge(Id e, const Vec3& p, Vec3& out, double& miss) const
{
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const EdgeVertices& s : EdgeSegments[e])
  {
    const Vec3& a = Domain[s[0]];
    const Vec3 ab = Domain[s[1]] - a;
    const double length2 = dot(ab, ab);
    if (!(length2 > 0))
    {
      continue;
    }
    const double t = dot(p - a, ab) / length2;
    const double clamped = std::clamp(t, 0.0, 1.0);
    const double d = distance(a + clamped * ab, p);
    if (d < bestDistance)
    {
      bestDistance = d;
      miss = std::abs(t - clamped);
      out = (1 - clamped) * Target.mesh.point(s[0]) + clamped * Target.mesh.point(s[1]);
    }
  }
  return bestDistance < std::numeric_limits<double>::infinity();
}

std::vector<BoundaryPlace> boundaryPlaces(const ModelComplex& model, const TemplateComplex& psi)
{
  const Id n = model.mesh.numberOfPoints();
  std::vector<BoundaryPlace> places(static_cast<size_t>(n));
  constexpr Id Several = -2;
  const auto note = [](Id& slot, Id value)
  { slot = slot == InvalidId || slot == value ? value : Several; };
  for (const LabeledFace& f : model.patchFaces)
  {
    if (f.domain >= 0 && f.domain < static_cast<Id>(psi.faces.size()) &&
        psi.isBoundaryFace(f.domain))
    {
      for (Id v : f.vertices)
      {
        note(places[v].face, f.domain);
      }
    }
  }
  std::vector<Id> edgeOf(static_cast<size_t>(n), InvalidId);
  for (const LabeledEdge& e : model.curveEdges)
  {
    if (e.domain >= 0 && e.domain < static_cast<Id>(psi.edges.size()) &&
        psi.isBoundaryEdge(e.domain))
    {
      for (Id v : e.vertices)
      {
        note(edgeOf[v], e.domain);
      }
    }
  }
  for (Id v = 0; v < n; ++v)
  {
    BoundaryPlace& place = places[v];
    const bool anchor =
      v < static_cast<Id>(model.anchorOfPoint.size()) && model.anchorOfPoint[v] != InvalidId;
    if (anchor)
    {
      place = {};
    }
    else if (edgeOf[v] >= 0)
    {
      place = { InvalidId, edgeOf[v] }; // on a boundary curve (its patches' faces meet there)
    }
    else if (place.face < 0)
    {
      place = {};
    }
  }
  return places;
}
} // namespace crossvol
