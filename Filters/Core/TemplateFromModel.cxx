// SPDX-License-Identifier: AGPL-3.0-or-later
// buildTemplate: layout -> straight embedding -> TetGen, with a convex realization of the layout
// as the remedy for genus-0 straight layouts that self-intersect.
#include "BoundaryDecomposition.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace crossvol
{
/// Moves the surface anchors of a genus-0 layout onto a convex polyhedron with the layout's
/// triangles as faces: Tutte's embedding of the layout in the plane with one triangle as the
/// outer face, lifted by Maxwell-Cremona (the Tutte weights are an equilibrium stress positive on
/// every interior edge, so the lifted terrain folds the same way along every edge: a dome over the
/// outer triangle, closed by that triangle). Orientation is kept: faces stay counter-clockwise
/// seen from outside. Returns false when the layout is not a triangulated sphere.
bool realizeConvexly(AnchorLayout& layout)
{
  std::map<Id, Id> index;
  for (const Anchor& a : layout.surfaceAnchors)
  {
    index.emplace(a.id, static_cast<Id>(index.size()));
  }
  const Id n = static_cast<Id>(index.size());
  std::vector<Triangle> faces;
  for (const Triangle& t : layout.triangles)
  {
    faces.push_back({ index.at(t[0]), index.at(t[1]), index.at(t[2]) });
  }
  // Directed edge -> face on its left.
  std::map<std::pair<Id, Id>, Id> leftFace;
  for (Id f = 0; f < static_cast<Id>(faces.size()); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!leftFace.emplace(std::make_pair(faces[f][k], faces[f][(k + 1) % 3]), f).second)
      {
        return false;
      }
    }
  }
  // Tutte: the outer face's corners clockwise on a unit triangle (so that the other faces come out
  // counter-clockwise), every other vertex at the mean of its neighbours.
  const Triangle outer = faces[0];
  std::vector<char> fixed(static_cast<size_t>(n), 0);
  std::vector<std::array<double, 2>> plane(static_cast<size_t>(n), { 0.0, 0.0 });
  for (int k = 0; k < 3; ++k)
  {
    const double angle = -2.0 * M_PI * k / 3.0;
    plane[outer[k]] = { std::cos(angle), std::sin(angle) };
    fixed[outer[k]] = 1;
  }
  std::vector<std::vector<Id>> neighbours(static_cast<size_t>(n));
  for (const auto& entry : leftFace)
  {
    neighbours[entry.first.first].push_back(entry.first.second);
  }
  std::vector<Id> unknown(static_cast<size_t>(n), InvalidId);
  Id unknowns = 0;
  for (Id v = 0; v < n; ++v)
  {
    if (!fixed[v])
    {
      unknown[v] = unknowns++;
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
  for (Id v = 0; v < n; ++v)
  {
    if (fixed[v])
    {
      continue;
    }
    entries.emplace_back(unknown[v], unknown[v], static_cast<double>(neighbours[v].size()));
    for (Id w : neighbours[v])
    {
      if (fixed[w])
      {
        rhs(unknown[v], 0) += plane[w][0];
        rhs(unknown[v], 1) += plane[w][1];
      }
      else
      {
        entries.emplace_back(unknown[v], unknown[w], -1.0);
      }
    }
  }
  if (unknowns > 0)
  {
    Eigen::SparseMatrix<double> system(unknowns, unknowns);
    system.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    const Eigen::MatrixX2d solution = solver.solve(rhs);
    for (Id v = 0; v < n; ++v)
    {
      if (!fixed[v])
      {
        plane[v] = { solution(unknown[v], 0), solution(unknown[v], 1) };
      }
    }
  }
  // Maxwell-Cremona lifting: face planes z = g.x + h, crossing interior edge i->j from its left
  // face to its right face changes g by the stress (1) times the edge rotated by 90 degrees.
  const Id faceCount = static_cast<Id>(faces.size());
  std::vector<std::array<double, 3>> lift(static_cast<size_t>(faceCount), { 0.0, 0.0, 0.0 });
  std::vector<char> lifted(static_cast<size_t>(faceCount), 0);
  const Id start = leftFace.at({ outer[1], outer[0] }); // the inner face across an outer edge
  lifted[start] = 1;
  std::vector<Id> queue{ start };
  for (size_t q = 0; q < queue.size(); ++q)
  {
    const Id f = queue[q];
    for (int k = 0; k < 3; ++k)
    {
      const Id i = faces[f][k];
      const Id j = faces[f][(k + 1) % 3];
      const Id g = leftFace.at({ j, i });
      if (g == 0 || lifted[g])
      {
        continue; // the outer face is not part of the terrain
      }
      const double ex = plane[j][0] - plane[i][0];
      const double ey = plane[j][1] - plane[i][1];
      std::array<double, 3> next = lift[f];
      next[0] += -ey;
      next[1] += ex;
      // Continuity along the edge: both planes agree at x_i.
      next[2] = lift[f][0] * plane[i][0] + lift[f][1] * plane[i][1] + lift[f][2] - next[0] * plane[i][0] -
        next[1] * plane[i][1];
      lift[g] = next;
      lifted[g] = 1;
      queue.push_back(g);
    }
  }
  std::vector<double> height(static_cast<size_t>(n), 0.0);
  std::vector<int> seen(static_cast<size_t>(n), 0);
  for (Id f = 1; f < faceCount; ++f)
  {
    for (Id v : faces[f])
    {
      height[v] += lift[f][0] * plane[v][0] + lift[f][1] * plane[v][1] + lift[f][2];
      ++seen[v];
    }
  }
  for (Id v = 0; v < n; ++v)
  {
    height[v] /= std::max(seen[v], 1);
  }
  // A dome over the outer triangle: heights measured from the outer corners' plane (subtracting
  // an affine function keeps the folds), negated if the lifting came out as a bowl. Seen from
  // above the dome, the inner faces are counter-clockwise as in the plane, and the outer face,
  // clockwise in the plane, is counter-clockwise seen from below: the orientation is kept.
  auto cornerPlane = [&](const std::array<double, 2>& x) {
    // Heights at the outer corners interpolated linearly (barycentric in the plane).
    const auto& a = plane[outer[0]];
    const auto& b = plane[outer[1]];
    const auto& c = plane[outer[2]];
    const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    const double u = ((x[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (x[1] - a[1])) / det;
    const double w = ((b[0] - a[0]) * (x[1] - a[1]) - (x[0] - a[0]) * (b[1] - a[1])) / det;
    return (1 - u - w) * height[outer[0]] + u * height[outer[1]] + w * height[outer[2]];
  };
  double sign = 0;
  for (Id v = 0; v < n && sign == 0; ++v)
  {
    if (!fixed[v])
    {
      sign = height[v] > cornerPlane(plane[v]) ? 1.0 : -1.0;
    }
  }
  for (Anchor& a : layout.surfaceAnchors)
  {
    const Id v = index.at(a.id);
    // The dome's height above the outer triangle (cornerPlane reads the unchanged heights).
    a.position = { plane[v][0], plane[v][1], sign * (height[v] - cornerPlane(plane[v])) };
  }
  return true;
}

TemplateBuildResult buildTemplate(const ModelComplex& base, const ProgressCallback& progress)
{
  TemplateBuildResult result;
  ModelComplex copy = base;
  const SurfaceLayoutResult layout = buildSurfaceLayout(copy, [&](double f) { return !progress || progress(0.8 * f); });
  if (!layout.error.empty())
  {
    result.error = layout.error;
    return result;
  }
  LayoutTetrahedralization tets = tetrahedralizeLayout(layout.layout);
  if (tets.error.empty())
  {
    result.psi = std::move(tets.psi);
    return result;
  }
  // The straight layout fails where long paths curl around the surface (their triangles fold
  // over each other). A genus-0 layout without interior anchors can always be realized as a
  // convex polyhedron instead (Steinitz), which embeds and tetrahedralizes without Steiner points.
  const bool sphere = layout.layout.triangles.size() + 4 == 2 * layout.layout.surfaceAnchors.size();
  if (sphere && layout.layout.interiorAnchors.empty())
  {
    // The dome of the convex realization is flat and its anchors crowd towards the middle
    // (Tutte), so TetGen's tetrahedralization of it has many thin cells and anchors at many
    // faces: on homer's random seed 8 (26 anchors, benchmark, 2026-12-24) 55 cells and 45
    // template faces at anchor 2, where the construction's refinements crowded until both models
    // stopped at the tet bound in every attempt (about 300 s each). Reduced by 3-2 flips
    // (tetrahedralizeLayout's fewestCells) it has 34 cells and at most 27 faces at an anchor, and
    // both models decompose in the first attempt (1.10M and 1.26M tets, 48 s and 63 s of
    // patches, the full oracle passing). The straight layout's tetrahedralization follows the
    // model's shape and is kept as TetGen makes it (its effect there is not measured yet).
    AnchorLayout convex = layout.layout;
    if (realizeConvexly(convex))
    {
      LayoutTetrahedralization convexTets = tetrahedralizeLayout(convex, true);
      if (convexTets.error.empty())
      {
        result.psi = std::move(convexTets.psi);
        result.convexRealization = true;
        return result;
      }
    }
  }
  result.error = tets.error;
  if (sphere && !layout.layout.interiorAnchors.empty())
  {
    result.error += " (a convex realization of the layout would embed, but interior anchors need the straight one)";
  }
  if (progress)
  {
    progress(1.0);
  }
  return result;
}
} // namespace crossvol
