// SPDX-License-Identifier: AGPL-3.0-or-later
// attachAnchors() (declared in TetGenMeshing.h): anchors onto an existing tet mesh, by snapping
// to a nearby vertex or by splitting the simplex that contains the anchor.
#include "TetGenMeshing.h"

#include "ExactPredicates.h"
#include "SurfaceGeometry.h"

#include <algorithm>
#include <limits>

namespace crossvol
{
namespace
{
/// signs[i]: exact orientation of tet t with its vertex i replaced by p, i.e. the sign of p's
/// i-th barycentric coordinate. All >= 0: p is in the closed tet; zeros say on which faces.
using BarycentricSigns = std::array<int, 4>;

BarycentricSigns barycentricSigns(const TetMesh& mesh, Id t, const Vec3& p)
{
  BarycentricSigns signs{};
  for (int i = 0; i < 4; ++i)
  {
    std::array<Vec3, 4> corners;
    for (int j = 0; j < 4; ++j)
    {
      corners[j] = j == i ? p : mesh.point(mesh.tet(t)[j]);
    }
    signs[i] = orientation(corners[0], corners[1], corners[2], corners[3]);
  }
  return signs;
}

bool contains(const BarycentricSigns& signs)
{
  return std::all_of(signs.begin(), signs.end(), [](int s) { return s >= 0; });
}

/// Visibility walk from tet `start` towards p: leave through a face p lies beyond. It may cycle
/// in a non-Delaunay mesh, hence the step bound and the rotating choice of exit face; InvalidId
/// when it leaves the mesh or gives up (p may still be inside a non-convex mesh).
Id walkToTet(const TetMesh& mesh, Id start, const Vec3& p, BarycentricSigns& signs)
{
  Id t = start;
  for (Id step = 0; t != InvalidId && step < mesh.numberOfTets(); ++step)
  {
    signs = barycentricSigns(mesh, t, p);
    if (contains(signs))
    {
      return t;
    }
    for (int k = 0; k < 4; ++k)
    {
      const int i = (step + k) % 4;
      if (signs[i] < 0)
      {
        t = mesh.neighbor(t, i);
        break;
      }
    }
  }
  return InvalidId;
}

/// Every tet whose bounding box holds p, tested exactly: the fallback of the walk.
Id scanForTet(const TetMesh& mesh, const Vec3& p, BarycentricSigns& signs)
{
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    std::vector<Vec3> corners;
    for (const Id v : mesh.tet(t))
    {
      corners.push_back(mesh.point(v));
    }
    const BoundingBox box = boundingBox(corners);
    bool inBox = true;
    for (int k = 0; k < 3; ++k)
    {
      inBox = inBox && p[k] >= box.min[k] && p[k] <= box.max[k];
    }
    if (inBox && contains(signs = barycentricSigns(mesh, t, p)))
    {
      return t;
    }
  }
  return InvalidId;
}

Id nearestVertex(const TetMesh& mesh, const Vec3& p)
{
  Id best = InvalidId;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    const double d = distance(p, mesh.point(v));
    if (d < bestDistance && !mesh.vertexTets(v).empty())
    {
      best = v;
      bestDistance = d;
    }
  }
  return best;
}

/// Splits the lowest-dimensional simplex of tet t that contains p (the zeros of `signs` name the
/// faces p lies on): the tet itself, one face, or one edge.
SplitResult splitAt(TetMesh& mesh, Id t, const BarycentricSigns& signs, const Vec3& p)
{
  std::vector<int> off; // local vertices whose barycentric coordinate is not zero
  for (int i = 0; i < 4; ++i)
  {
    if (signs[i] != 0)
    {
      off.push_back(i);
    }
  }
  switch (off.size())
  {
    case 4:
      return mesh.splitTet(t, p);
    case 3:
    {
      const int face = static_cast<int>(std::find(signs.begin(), signs.end(), 0) - signs.begin());
      return mesh.splitFace(mesh.tetFace(t, face), p);
    }
    case 2:
      for (int e = 0; e < 6; ++e)
      {
        if (TetEdgeVertices[e][0] == off[0] && TetEdgeVertices[e][1] == off[1])
        {
          return mesh.splitEdge(mesh.tetEdge(t, e), p);
        }
      }
      break;
    default:
      break; // p is a vertex: attachAnchors snaps those before splitting
  }
  return {};
}

std::string anchorText(const Anchor& anchor)
{
  return "anchor " + std::to_string(anchor.id) + " at " + formatPoint(anchor.position);
}
} // namespace

AttachResult attachAnchors(TetMesh& mesh, const std::vector<Anchor>& anchors, double snapTolerance)
{
  AttachResult result;
  const auto fail = [&result](std::string error)
  {
    result.error = std::move(error);
    return result;
  };
  if (const std::string error = validateAnchors(anchors); !error.empty())
  {
    return fail(error);
  }
  if (!(snapTolerance >= 0))
  {
    return fail("snapTolerance must be >= 0");
  }
  if (mesh.numberOfTets() == 0)
  {
    return fail("cannot attach anchors to an empty mesh");
  }
  const double snapDistance = snapTolerance * boundingBox(mesh.points()).diagonal();
  result.anchorOfPoint.assign(mesh.numberOfPoints(), InvalidId);
  for (const Anchor& anchor : anchors)
  {
    const Vec3& p = anchor.position;
    Id vertex = nearestVertex(mesh, p);
    if (distance(p, mesh.point(vertex)) <= snapDistance)
    {
      ++result.snapped;
    }
    else
    {
      BarycentricSigns signs{};
      Id t = walkToTet(mesh, mesh.vertexTets(vertex).front(), p, signs);
      t = t != InvalidId ? t : scanForTet(mesh, p, signs);
      if (t == InvalidId)
      {
        return fail(anchorText(anchor) + " is outside the mesh");
      }
      const SplitResult split = splitAt(mesh, t, signs, p);
      if (!split.ok)
      {
        return fail("could not insert " + anchorText(anchor) + " into tet " + std::to_string(t));
      }
      vertex = split.newPoint;
      ++result.inserted;
      result.anchorOfPoint.resize(mesh.numberOfPoints(), InvalidId);
    }
    if (result.anchorOfPoint[vertex] != InvalidId)
    {
      return fail("anchors " + std::to_string(result.anchorOfPoint[vertex]) + " and " +
                  std::to_string(anchor.id) + " both take vertex " + std::to_string(vertex));
    }
    result.anchorOfPoint[vertex] = anchor.id;
  }
  return result;
}
} // namespace crossvol
