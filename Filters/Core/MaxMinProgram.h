// SPDX-License-Identifier: AGPL-3.0-or-later
// The small linear program of one local untangling step (LocalUntangling.h): over s in the box
// [-1, 1]^k (k = 1, 2 or 3 unknowns), maximize min_i (a_i . s + b_i).
//
// Decisions:
// - Solved exactly as an LP (maximize t subject to t <= a_i . s + b_i and the box), by a dense
//   primal simplex with Bland's rule: the programs have k + 1 <= 4 unknowns and one row per tet of
//   a vertex's star (20-60), so a dense tableau is small and Bland's rule cannot cycle. Eigen has
//   no LP solver and none of the project's packages does; this is ~100 lines.
// - The rows are scaled so that their largest coefficient is 1 before pivoting, so that the
//   pivot tolerances mean the same on meshes of any size (domain images are ~0.1 across, their
//   6 x volumes ~1e-9).
// - Bounded: at most 50 (rows + k) pivots; a program that hits the bound returns not ok.
#pragma once

#include <array>
#include <vector>

namespace crossvol
{
struct MaxMinRow
{
  std::array<double, 3> a{ 0, 0, 0 }; ///< the first k entries are used
  double b = 0;
};

struct MaxMinResult
{
  bool ok = false;                    ///< false: the pivot bound was hit (s is then 0)
  std::array<double, 3> s{ 0, 0, 0 }; ///< the maximizer, in [-1, 1]^k
  double value = 0;                   ///< min_i (a_i . s + b_i) at s
};

/// Maximizes the smallest of the affine functions `rows` over s in [-1, 1]^k, 1 <= k <= 3.
MaxMinResult maximizeMinimum(const std::vector<MaxMinRow>& rows, int k);
} // namespace crossvol
