// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of vtkCrossVolMVCWarp: locate a template position in the target's domain image
// and map it back onto the target. One vtkStaticCellLocator per C-poly over the tets of its
// domain image; among the candidate tets of the allowed C-polys the one with the largest
// smallest barycentric coordinate wins, accepted down to -tolerance, its coordinates clamped to
// the tet and applied to the target's own positions. Tets of non-positive volume are never
// candidates.
// Why one locator per C-poly: a single one bins the whole template's box uniformly, and the
// template's cells differ in size by orders of magnitude, so a small cell's whole C-poly falls
// into a few bins; VTK's FindCellsWithinBounds then gathers each query's thousands of candidates
// with vtkIdList::InsertUniqueId, quadratic in their number. Measured on the hand with 21
// anchors (1.1M source tets): the location ran for over 20 minutes, 99 % of it in
// InsertUniqueId (perf). Each C-poly's own locator bins its own cell.
#pragma once

#include "CellComplex.h"

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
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
  /// The domain image of one C-poly: its tets (local cell k is target tet Tets[k]) and their
  /// locator.
  struct CPolyImage
  {
    std::vector<Id> tets;
    vtkSmartPointer<vtkUnstructuredGrid> grid;
    vtkSmartPointer<vtkStaticCellLocator> locator;
  };

  const ModelComplex& Target;
  const std::vector<Vec3>& Domain;
  const double Tolerance;
  double SearchRadius = 0;
  std::vector<CPolyImage> Images; ///< by C-poly id
  vtkNew<vtkIdList> Candidates;
};
} // namespace crossvol::vtkbridge
