// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MaxMinProgram.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol
{
namespace
{
/// A dense simplex tableau for: maximize t subject to t - a_i . z <= r_i, z_j <= 2, z, t >= 0
/// (z = s + 1; r_i >= 0 by a shift of t, so the slack basis is feasible). Columns: z (k), t,
/// the slacks (one per row), then the right-hand side; the last row holds the objective.
class Tableau
{
public:
  Tableau(int rows, int unknowns)
    : Rows(rows)
    , Columns(unknowns + rows)
    , Cells(static_cast<std::size_t>(rows + 1) * (Columns + 1), 0.0)
    , Basis(rows)
  {
  }
  double& at(int i, int j) { return this->Cells[static_cast<std::size_t>(i) * (this->Columns + 1) + j]; }
  double& rhs(int i) { return this->at(i, this->Columns); }
  int rows() const { return this->Rows; }
  int columns() const { return this->Columns; }
  std::vector<int>& basis() { return this->Basis; }

  /// Bland's rule: the lowest column with a negative reduced cost enters, the lowest basic
  /// variable among the tightest ratios leaves. Returns false when optimal (or unbounded, which
  /// the box excludes).
  bool pivot()
  {
    constexpr double tolerance = 1e-12;
    int entering = -1;
    for (int j = 0; j < this->Columns && entering < 0; ++j)
    {
      entering = this->at(this->Rows, j) < -tolerance ? j : -1;
    }
    if (entering < 0)
    {
      return false;
    }
    int leaving = -1;
    double best = 0;
    for (int i = 0; i < this->Rows; ++i)
    {
      const double coefficient = this->at(i, entering);
      if (coefficient <= tolerance)
      {
        continue;
      }
      const double ratio = this->rhs(i) / coefficient;
      if (leaving < 0 || ratio < best - tolerance ||
        (ratio <= best + tolerance && this->Basis[i] < this->Basis[leaving]))
      {
        leaving = i;
        best = ratio;
      }
    }
    if (leaving < 0)
    {
      return false;
    }
    // Only the pivot row's non-zero columns change anything (most of a row is its slack
    // columns' zeros): updating just those gives the same numbers as the whole rows.
    const double p = this->at(leaving, entering);
    this->NonZero.clear();
    for (int j = 0; j <= this->Columns; ++j)
    {
      if (this->at(leaving, j) != 0)
      {
        this->at(leaving, j) /= p;
        this->NonZero.push_back(j);
      }
    }
    for (int i = 0; i <= this->Rows; ++i)
    {
      const double f = this->at(i, entering);
      if (i == leaving || f == 0)
      {
        continue;
      }
      for (int j : this->NonZero)
      {
        this->at(i, j) -= f * this->at(leaving, j);
      }
    }
    this->Basis[leaving] = entering;
    return true;
  }

private:
  int Rows, Columns;
  std::vector<double> Cells;
  std::vector<int> Basis;
  std::vector<int> NonZero; ///< the pivot row's non-zero columns (pivot's scratch)
};
} // namespace

MaxMinResult maximizeMinimum(const std::vector<MaxMinRow>& rows, int k)
{
  MaxMinResult result;
  k = std::clamp(k, 1, 3);
  const int m = static_cast<int>(rows.size());
  if (m == 0)
  {
    result.ok = true;
    return result;
  }
  double scale = 0;
  for (const MaxMinRow& row : rows)
  {
    scale = std::max(scale, std::abs(row.b));
    for (int j = 0; j < k; ++j)
    {
      scale = std::max(scale, std::abs(row.a[j]));
    }
  }
  scale = scale > 0 ? scale : 1.0;
  // With z = s + 1: a . s + b = a . z + c, c = b - sum(a). t = t' - shift with shift = max(0,
  // -min c), so that z = 0, t' = 0 is feasible.
  std::vector<double> c(m);
  double shift = 0;
  for (int i = 0; i < m; ++i)
  {
    c[i] = rows[i].b / scale;
    for (int j = 0; j < k; ++j)
    {
      c[i] -= rows[i].a[j] / scale;
    }
    shift = std::max(shift, -c[i]);
  }
  const int unknowns = k + 1; // z, t'
  Tableau tableau(m + k, unknowns);
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < k; ++j)
    {
      tableau.at(i, j) = -rows[i].a[j] / scale;
    }
    tableau.at(i, k) = 1;
    tableau.at(i, unknowns + i) = 1;
    tableau.rhs(i) = c[i] + shift;
    tableau.basis()[i] = unknowns + i;
  }
  for (int j = 0; j < k; ++j)
  {
    tableau.at(m + j, j) = 1;
    tableau.at(m + j, unknowns + m + j) = 1;
    tableau.rhs(m + j) = 2;
    tableau.basis()[m + j] = unknowns + m + j;
  }
  tableau.at(m + k, k) = -1; // maximize t'
  const int bound = 50 * (m + k);
  int pivots = 0;
  while (pivots < bound && tableau.pivot())
  {
    ++pivots;
  }
  if (pivots >= bound)
  {
    return result;
  }
  std::array<double, 3> z{ 0, 0, 0 };
  for (int i = 0; i < tableau.rows(); ++i)
  {
    if (tableau.basis()[i] < k)
    {
      z[tableau.basis()[i]] = tableau.rhs(i);
    }
  }
  result.ok = true;
  result.value = std::numeric_limits<double>::infinity();
  for (int j = 0; j < k; ++j)
  {
    result.s[j] = std::clamp(z[j] - 1.0, -1.0, 1.0);
  }
  // The value at the clamped maximizer, in the caller's units.
  for (const MaxMinRow& row : rows)
  {
    double g = row.b;
    for (int j = 0; j < k; ++j)
    {
      g += row.a[j] * result.s[j];
    }
    result.value = std::min(result.value, g);
  }
  return result;
}
} // namespace crossvol
