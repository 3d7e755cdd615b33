// SPDX-License-Identifier: AGPL-3.0-or-later
// The untangling test cases shared by TestUntangling and TestLocalUntangling: a TetGen ball of
// sphere.off, smoothly deformed, with interior vertices pushed through their stars, or with its
// boundary mirrored (which no interior can untangle).
#pragma once

#include "ExactPredicates.h"
#include "TestMeshes.h"

#include <vector>

namespace crossvol::test
{
inline Id countNonPositive(const std::vector<Tet>& tets, const std::vector<Vec3>& points)
{
  Id count = 0;
  for (const Tet& t : tets)
  {
    count += orientation(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) <= 0 ? 1 : 0;
  }
  return count;
}

inline std::vector<char> boundaryFlags(const TetMesh& mesh)
{
  std::vector<char> fixed(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id v : mesh.boundaryVertices())
  {
    fixed[v] = 1;
  }
  return fixed;
}

/// The ball of sphere.off at about 4000 tets.
inline TetMesh ball()
{
  return test::meshedModel(test::loadSurface("sphere.off"), {}, 4000).mesh;
}

/// The mesh's points with the fixed ones mirrored in x, the others left: the fixed boundary then
/// encloses negative volume, so some tet stays inverted wherever the interior goes.
inline std::vector<Vec3> mirroredBoundary(const TetMesh& mesh, const std::vector<char>& fixed)
{
  std::vector<Vec3> points = mesh.points();
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (fixed[v])
    {
      points[v][0] = -points[v][0];
    }
  }
  return points;
}

/// A smooth injective deformation of the ball's points.
inline std::vector<Vec3> deformed(const TetMesh& mesh)
{
  std::vector<Vec3> points = mesh.points();
  for (Vec3& p : points)
  {
    p = { 1.3 * p[0] + 0.2 * p[1] * p[1], p[1], 0.8 * p[2] };
  }
  return points;
}

/// The deformed ball with every interior point (not `fixed`) at the centre: every tet with two
/// interior points is flat, and single-point steps stall there (a case for the kicks).
inline std::vector<Vec3> collapsedInterior(const TetMesh& mesh, const std::vector<char>& fixed)
{
  std::vector<Vec3> points = deformed(mesh);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    points[v] = fixed[v] ? points[v] : Vec3{ 0, 0, 0 };
  }
  return points;
}

/// The deformed ball with up to `count` interior vertices pushed through their stars.
inline std::vector<Vec3> tangled(const TetMesh& mesh, int count, std::vector<Id>& pushed)
{
  std::vector<Vec3> points = deformed(mesh);
  std::vector<char> interior(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    interior[v] = !mesh.isBoundaryVertex(v) && !mesh.vertexTets(v).empty();
  }
  pushed = test::pushThroughStars(mesh, interior, count, points);
  return points;
}
} // namespace crossvol::test
