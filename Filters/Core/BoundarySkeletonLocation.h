// SPDX-License-Identifier: AGPL-3.0-or-later
// The composed warp for the source's surface points: through the target's boundary curves and
// patches instead of its tets.
//
// Why: a surface point's template position lies on a boundary face (or edge) of the template, and
// the target's boundary patch of that face is mapped onto the same face by a bijective mean-value
// parameterization (SkeletonParameterization.h). Locating the point among that patch's
// triangles (in the face's plane) and applying the barycentric coordinates to the target's own
// surface triangle puts it on the target surface exactly, whatever the target's domain image does
// in its tets. Through the tets (the general location, CrossVolDomainLocation.h), a fold of that
// image next to the surface took points off it: on the genus-2 eight with 48 anchors bent by 2
// rad, 1,975 of 2,975 surface points missed the target surface by over 1e-9 of the diagonal, the
// worst by 0.0063 (its image kept 1,720 inverted tets).
// Curve points go through the target's curve of the same template edge (the segment whose
// template image holds the point's projection), anchors are exact already and are left alone.
#pragma once

#include "CellComplex.h"

#include <vector>

namespace crossvol
{
class BoundarySkeletonLocator
{
public:
  /// `targetDomain`: the target's template position per point (its domain image).
  BoundarySkeletonLocator(const ModelComplex& target,
    const std::vector<Vec3>& targetDomain,
    const TemplateComplex& psi);

  /// The target surface point of template position p on boundary face f (false when the
  /// target has no patch of f). `miss`: how far outside the best triangle p lies (barycentric;
  /// 0 inside); the coordinates are clamped to it.
  bool mapOnFace(Id f, const Vec3& p, Vec3& out, double& miss) const;
  /// The same on boundary edge e, through the target's curve of e.
  bool mapOnEdge(Id e, const Vec3& p, Vec3& out, double& miss) const;

private:
  const ModelComplex& Target;
  const std::vector<Vec3>& Domain;
  std::vector<std::vector<Triangle>> FaceTriangles; ///< per template face: the target's patch faces
  std::vector<std::vector<EdgeVertices>>
    EdgeSegments; ///< per template edge: the target's curve edges
};

/// Where a source point lies on the template's boundary: a boundary face (interior to one
/// boundary patch), a boundary edge (on one boundary curve), or neither (an anchor, an interior
/// point, or a point of the model's skeleton it cannot place).
struct BoundaryPlace
{
  Id face = InvalidId;
  Id edge = InvalidId;
};
/// Per point of `model`.
std::vector<BoundaryPlace> boundaryPlaces(const ModelComplex& model, const TemplateComplex& psi);
} // namespace crossvol
