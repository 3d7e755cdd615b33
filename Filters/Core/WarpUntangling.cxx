// SPDX-License-Identifier: AGPL-3.0-or-later
#include "WarpUntangling.h"

#include "Stopwatch.h"

#include <algorithm>

namespace crossvol
{
std::vector<char> skeletonPoints(const ModelComplex& source)
{
  std::vector<char> on(static_cast<std::size_t>(source.mesh.numberOfPoints()), 0);
  for (const LabeledEdge& edge : source.curveEdges)
  {
    for (Id v : edge.vertices)
    {
      on[v] = 1;
    }
  }
  for (const LabeledFace& face : source.patchFaces)
  {
    for (Id v : face.vertices)
    {
      on[v] = 1;
    }
  }
  return on;
}

std::vector<char> fixedWarpPoints(const ModelComplex& source, bool fixSkeleton)
{
  const TetMesh& mesh = source.mesh;
  std::vector<char> fixed(static_cast<std::size_t>(mesh.numberOfPoints()), 0);
  for (Id v : mesh.boundaryVertices())
  {
    fixed[v] = 1;
  }
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    const bool anchor = v < static_cast<Id>(source.anchorOfPoint.size()) && source.anchorOfPoint[v] != InvalidId;
    fixed[v] = fixed[v] || anchor || mesh.vertexTets(v).empty();
  }
  if (fixSkeleton)
  {
    const std::vector<char> skeleton = skeletonPoints(source);
    for (std::size_t v = 0; v < fixed.size(); ++v)
    {
      fixed[v] = fixed[v] || skeleton[v];
    }
  }
  return fixed;
}

std::vector<PointFreedom> warpPointFreedom(const ModelComplex& source,
  const WarpUntanglingOptions& settings,
  const std::vector<Vec3>& warped)
{
  std::vector<PointFreedom> freedom = freedomOfFlags(fixedWarpPoints(source, settings.fixSkeleton));
  if (!settings.targetSurface || settings.fixSkeleton)
  {
    return freedom;
  }
  for (Id v : source.mesh.boundaryVertices())
  {
    const bool anchor =
      v < static_cast<Id>(source.anchorOfPoint.size()) && source.anchorOfPoint[v] != InvalidId;
    std::vector<Vec3> normals;
    settings.targetSurface(warped[v], normals);
    if (!anchor && !source.mesh.vertexTets(v).empty() && !normals.empty() &&
        dot(normals[0], normals[0]) > 0)
    {
      freedom[v] = { PointFreedom::Surface, normals[0] };
    }
  }
  return freedom;
}

WarpUntanglingReport untangleWarp(const ModelComplex& source,
  const WarpUntanglingOptions& settings,
  std::vector<Vec3>& warped,
  const ProgressCallback& progress)
{
  const Stopwatch watch;
  const std::vector<char> fixed = fixedWarpPoints(source, settings.fixSkeleton);
  const bool local = settings.method == WarpUntanglingMethod::Local;
  UntanglingOptions options;
  options.rings = 4;                     // see the header
  options.localSweeps = local ? 1500 : 0; // the same
  options.localStallSweeps = 200;          // the same
  options.localKicks = local ? WarpLocalKicks : 0; // the same
  // untangle's maxRegions: 0 means "until the region holds everything", < 0 "none".
  options.maxRegions = settings.maxRegions > 0 ? settings.maxRegions : -1;
  // Local: the untangling reports over the first 80% of the progress, the shape sweeps the rest.
  const auto part = [&progress](double from, double to) -> ProgressCallback
  {
    return [&progress, from, to](double f)
    { return !progress || progress(from + f * (to - from)); };
  };
  WarpUntanglingReport report;
  options.surface = settings.targetSurface;
  report.untangling = untangle(source.mesh.tets(),
    source.mesh.points(),
    warped,
    warpPointFreedom(source, settings, warped),
    options,
    part(0.0, local ? 0.8 : 1.0));
  const UntanglingReport& untangling = report.untangling;
  if (local && settings.shapeSweeps > 0 && untangling.error.empty() &&
      untangling.invertedBefore > 0 && untangling.invertedAfter == 0)
  {
    LocalShapeOptions shapeOptions;
    shapeOptions.maxSweeps = settings.shapeSweeps;
    report.shape = improveShapeLocally(
      source.mesh.tets(), source.mesh.points(), warped, fixed, shapeOptions, part(0.8, 1.0));
  }
  report.seconds = watch.seconds();
  return report;
}

double largestSkeletonMove(const ModelComplex& source, const std::vector<Vec3>& before, const std::vector<Vec3>& after)
{
  const std::vector<char> skeleton = skeletonPoints(source);
  double move = 0;
  for (std::size_t v = 0; v < skeleton.size() && v < before.size() && v < after.size(); ++v)
  {
    move = skeleton[v] ? std::max(move, distance(before[v], after[v])) : move;
  }
  return move;
}
} // namespace crossvol
