// SPDX-License-Identifier: AGPL-3.0-or-later
// The first half of each model's map onto the template's geometry (paper section 4; issue 5):
// the skeleton. Anchors go to their template positions, each curve onto its template edge by arc
// length, and each patch onto its template triangle by Floater's mean-value parameterization with
// that fixed boundary. The interior of each C-poly (3D mean value coordinates of its boundary)
// is the second half (MeanValueInterpolation.h, used by the VTK layer's CrossVolDomainImage).
//
// Decisions:
// - Mean-value weights (tan(a/2) + tan(b/2)) / |e| are positive on any triangle mesh, so with a
//   convex fixed boundary (a triangle) the map is a bijection onto it (Floater 2003) - unlike
//   cotangent weights, which go negative on obtuse triangles. The system is not symmetric:
//   SparseLU.
// - Every patch is solved on its own, in 3D: the solution is a convex combination of boundary
//   positions, so it lies in the template triangle's plane without projecting.
#pragma once

#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
struct SkeletonParameterization
{
  std::string error;         ///< empty on success
  std::vector<Vec3> domain;  ///< per mesh point: its position on the template (skeleton points)
  std::vector<char> mapped;  ///< per mesh point: on the skeleton, so `domain` is set
};

/// Maps the skeleton of a fully or boundary-decomposed model onto the template's geometry.
SkeletonParameterization parameterizeSkeleton(const ModelComplex& model, const TemplateComplex& psi);
} // namespace crossvol
