// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of the map filters: the scores of crossvol::measureMap (Filters/Core/MapQuality.h)
// written onto a grid's cells, shared by vtkCrossVolMVCWarp and vtkCrossVolWarpQuality.
#pragma once

#include "MapQuality.h"

#include <vector>

class vtkUnstructuredGrid;

namespace crossvol::vtkbridge
{
/// Scores the map taking `source[v]` to `mapped[v]` on the VTK_TETRA cells of `grid` and adds
/// cell data `Inverted` (unsigned char) and `L2Stretch` (double), 0 on other cells. Returns the
/// scores (per tet in the order of the grid's tets).
MapQuality addMapScores(vtkUnstructuredGrid* grid, const std::vector<Vec3>& source, const std::vector<Vec3>& mapped);
} // namespace crossvol::vtkbridge
