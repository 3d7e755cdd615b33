// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SkeletonParameterization.h"

#include "CurvePaths.h"

#include <Eigen/SparseLU>

#include <cmath>
#include <map>

namespace crossvol
{
namespace
{
/// Curves onto their template edges, proportionally to arc length.
void mapCurves(const ModelComplex& model, const TemplateComplex& psi, const std::vector<std::vector<Id>>& paths,
  SkeletonParameterization& result)
{
  for (Id e = 0; e < static_cast<Id>(paths.size()); ++e)
  {
    const std::vector<Id>& path = paths[e];
    const Vec3& from = psi.anchorPosition(psi.edges[e][0]);
    const Vec3& to = psi.anchorPosition(psi.edges[e][1]);
    std::vector<double> length(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
    {
      length[i] = length[i - 1] + distance(model.mesh.point(path[i - 1]), model.mesh.point(path[i]));
    }
    for (std::size_t i = 0; i < path.size(); ++i)
    {
      const double s = length.back() > 0 ? length[i] / length.back() : 0.0;
      result.domain[path[i]] = (1.0 - s) * from + s * to;
      result.mapped[path[i]] = 1;
    }
  }
}

/// tan(theta / 2) of the angle at `at` between `p` and `q`, from sin and cos (stable).
double halfAngleTangent(const Vec3& at, const Vec3& p, const Vec3& q)
{
  const Vec3 u = p - at, v = q - at;
  const double sine = norm(cross(u, v));
  const double cosine = dot(u, v);
  return sine / (norm(u) * norm(v) + cosine);
}

/// One patch's interior vertices by Floater's mean-value weights, its boundary (already mapped)
/// fixed. Returns an error or "".
std::string mapPatch(const ModelComplex& model, const std::vector<Triangle>& faces, SkeletonParameterization& result)
{
  const TetMesh& mesh = model.mesh;
  std::map<Id, Id> unknown; // interior vertex -> row
  for (const Triangle& f : faces)
  {
    for (Id v : f)
    {
      if (!result.mapped[v] && !unknown.count(v))
      {
        const Id row = static_cast<Id>(unknown.size());
        unknown[v] = row;
      }
    }
  }
  if (unknown.empty())
  {
    return {};
  }
  const Id n = static_cast<Id>(unknown.size());
  std::map<std::pair<Id, Id>, double> weight; // (i, j) -> w_ij, i interior
  for (const Triangle& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id i = f[k], j = f[(k + 1) % 3], l = f[(k + 2) % 3];
      if (!unknown.count(i))
      {
        continue;
      }
      const Vec3& xi = mesh.point(i);
      const double t = halfAngleTangent(xi, mesh.point(j), mesh.point(l));
      weight[{ i, j }] += t / distance(xi, mesh.point(j));
      weight[{ i, l }] += t / distance(xi, mesh.point(l));
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  std::vector<double> diagonal(n, 0.0);
  for (const auto& [ij, w] : weight)
  {
    const Id row = unknown.at(ij.first);
    diagonal[row] += w;
    const auto column = unknown.find(ij.second);
    if (column != unknown.end())
    {
      entries.emplace_back(row, column->second, -w);
    }
    else
    {
      const Vec3& p = result.domain[ij.second];
      rhs.row(row) += w * Eigen::RowVector3d(p[0], p[1], p[2]);
    }
  }
  for (Id row = 0; row < n; ++row)
  {
    entries.emplace_back(row, row, diagonal[row]);
  }
  Eigen::SparseMatrix<double> system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  solver.compute(system);
  if (solver.info() != Eigen::Success)
  {
    return "the mean-value system of a patch is singular (a patch vertex is not connected to its boundary)";
  }
  const Eigen::MatrixXd solution = solver.solve(rhs);
  for (const auto& [v, row] : unknown)
  {
    result.domain[v] = { solution(row, 0), solution(row, 1), solution(row, 2) };
    result.mapped[v] = 1;
  }
  return {};
}
} // namespace

SkeletonParameterization parameterizeSkeleton(const ModelComplex& model, const TemplateComplex& psi)
{
  SkeletonParameterization result;
  result.domain.assign(model.mesh.numberOfPoints(), { 0, 0, 0 });
  result.mapped.assign(model.mesh.numberOfPoints(), 0);
  std::vector<std::vector<Id>> paths;
  result.error = curvePathsOf(model, psi, paths);
  if (!result.error.empty())
  {
    return result;
  }
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    const Id anchor = model.anchorOfPoint[v];
    if (anchor != InvalidId && psi.pointOfAnchor(anchor) != InvalidId)
    {
      result.domain[v] = psi.anchorPosition(anchor);
      result.mapped[v] = 1;
    }
  }
  mapCurves(model, psi, paths, result);
  std::vector<std::vector<Triangle>> patches(psi.faces.size());
  for (const LabeledFace& f : model.patchFaces)
  {
    if (f.domain >= 0 && f.domain < static_cast<Id>(patches.size()))
    {
      patches[f.domain].push_back(f.vertices);
    }
  }
  for (Id g = 0; g < static_cast<Id>(patches.size()) && result.error.empty(); ++g)
  {
    result.error = mapPatch(model, patches[g], result);
    result.error = result.error.empty() ? "" : "face " + std::to_string(g) + ": " + result.error;
  }
  return result;
}
} // namespace crossvol
