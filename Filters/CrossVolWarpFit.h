// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of vtkCrossVolMVCWarp: how well a warped source fits its target - where the
// anchors land and how far the warped boundary is from the target's surface.
#pragma once

#include "CellComplex.h"

#include <vector>

namespace crossvol::vtkbridge
{
double boundingBoxDiagonal(const TetMesh& mesh);

/// Largest distance of a warped source anchor to the target anchor of the same id (+inf when the
/// target lacks one).
double largestAnchorGap(const ModelComplex& source, const ModelComplex& target, const std::vector<Vec3>& warped);

/// Largest distance of a warped source boundary point to the target's boundary triangles.
double largestBoundaryGap(const TetMesh& sourceMesh, const TetMesh& targetMesh, const std::vector<Vec3>& warped);
} // namespace crossvol::vtkbridge
