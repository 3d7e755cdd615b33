// SPDX-License-Identifier: AGPL-3.0-or-later
#include "WarpUntangling.h"

namespace crossvol
{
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
    for (const LabeledEdge& edge : source.curveEdges)
    {
      for (Id v : edge.vertices)
      {
        fixed[v] = 1;
      }
    }
    for (const LabeledFace& face : source.patchFaces)
    {
      for (Id v : face.vertices)
      {
        fixed[v] = 1;
      }
    }
  }
  return fixed;
}

UntanglingReport untangleWarp(const ModelComplex& source,
  bool fixSkeleton,
  std::vector<Vec3>& warped,
  const ProgressCallback& progress)
{
  UntanglingOptions options;
  options.rings = 4; // see the header
  return untangle(source.mesh, warped, fixedWarpPoints(source, fixSkeleton), options, progress);
}
} // namespace crossvol
