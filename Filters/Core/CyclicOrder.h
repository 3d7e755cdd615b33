// SPDX-License-Identifier: AGPL-3.0-or-later
// Cyclic orders around a vertex or an edge, shared by the template (TemplateComplex) and the
// validator, so that both sides of a comparison are computed by the same code.
#pragma once

#include "Types.h"

#include <vector>

namespace crossvol
{
/// The neighbours of `center` in counter-clockwise order, from triangles that contain `center`
/// and are oriented counter-clockwise seen from the side the order is wanted from (e.g. outward
/// boundary faces: the order seen from outside). Empty when the triangles do not form exactly one
/// closed fan around `center` (an open or non-manifold neighbourhood).
std::vector<Id> fanNeighbors(Id center, const std::vector<Triangle>& triangles);

/// True when `b` is `a` rotated (the same cyclic sequence in the same direction).
bool sameCyclicOrder(const std::vector<Id>& a, const std::vector<Id>& b);
} // namespace crossvol
