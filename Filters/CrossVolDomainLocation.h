// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of vtkCrossVolMVCWarp: locate a template position in the target's domain image
// and map it back onto the target. A vtkStaticCellLocator over the domain image's tets; among
// the candidate tets of the allowed C-polys the one with the largest smallest barycentric
// coordinate wins, accepted down to -tolerance, its coordinates clamped to the tet and applied
// to the target's own positions. Tets of non-positive volume are never candidates.
#pragma once

#include "CellComplex.h"

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>

#include <set>
#include <vector>

namespace crossvol::vtkbridge
{
class DomainImageLocator
{
public:
  /// `domain`: the target's template position per point (its domain image).
  DomainImageLocator(const ModelComplex& target, const std::vector<Vec3>& domain, double tolerance);
  ~DomainImageLocator();

  /// The target position of template position d within the tets of `cpolys` into `mapped`;
  /// false when no such tet takes it.
  bool map(const Vec3& d, const std::set<Id>& cpolys, Vec3& mapped);

private:
  const ModelComplex& Target;
  const std::vector<Vec3>& Domain;
  const double Tolerance;
  double SearchRadius = 0;
  vtkNew<vtkUnstructuredGrid> Grid;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkIdList> Candidates;
};
} // namespace crossvol::vtkbridge
