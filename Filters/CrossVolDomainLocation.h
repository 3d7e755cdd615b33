// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of vtkCrossVolMVCWarp: locate a template position in the target's domain image
// and map it back onto the target. One vtkStaticCellLocator per C-poly over the tets of its
// domain image: in each allowed C-poly the tet that contains the position (FindCell), else the
// tet nearest to it (FindClosestPoint), else every tet in the bins of a tiny box around it
// (FindCellsWithinBounds); of those the one with the largest smallest barycentric coordinate
// wins, accepted down to -tolerance, its coordinates clamped to the tet and applied to the
// target's own positions. Tets of non-positive volume are never taken.
// A point that no tet takes within the tolerance but whose best tet misses it by at most
// ClampLimit (1 % of the tet, barycentric) is mapped clamped too, and the caller counts it
// (vtkCrossVolMVCWarp: ClampedPoints, a warning). Where a domain image keeps folds (the local
// untangling leaves some, CrossVolDomainImage.h), a few points fall in a sliver of the cell that
// only flat or inverted tets cover. Measured on the hand with 21 anchors: 6 of 207,808 source
// points, all next to one target tet, missed it by 0.9e-6 to 3.2e-6; they made the whole map
// fail before.
// Why this way: VTK's FindCellsWithinBounds (a tiny box around the position, the first way
// here) gathers its candidates with vtkIdList::InsertUniqueId, quadratic in their number, and
// the bins of a locator over a domain image hold thousands of tets where the MVC image is dense.
// Measured on the hand with 21 anchors (1.1M source tets): the location ran for over 20 minutes,
// 98-99 % in InsertUniqueId (perf), with one locator for the whole image and with one per
// C-poly on shared points alike. FindCell and FindClosestPoint keep no list; the box is left
// for the few points where both find only a flat or inverted tet. Each
// C-poly has its own locator and points: its candidates are its own, and its bins cover its own
// cell of the template.
#pragma once

#include "CellComplex.h"

#include <vtkGenericCell.h>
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
  /// false when no such tet takes it. `miss` gets how far outside the chosen tet d lies (minus
  /// its smallest barycentric coordinate, 0 inside): above the tolerance for a clamped point.
  bool map(const Vec3& d, const std::set<Id>& cpolys, Vec3& mapped, double& miss);

  /// What one call of map needs besides the locators: with one per thread, map runs on many
  /// threads at once (the locators' FindCell, FindClosestPoint and FindCellsWithinBounds with a
  /// caller's cell and list are thread safe in VTK 9.2).
  struct Scratch
  {
    vtkNew<vtkGenericCell> cell;
    vtkNew<vtkIdList> candidates;
  };
  /// The same as map above, with the caller's scratch.
  bool map(const Vec3& d,
    const std::set<Id>& cpolys,
    Vec3& mapped,
    double& miss,
    Scratch& scratch) const;

  /// Nearest tets missed by at most this much (barycentric) are still taken, clamped, when no
  /// tet takes d within the tolerance (see the header).
  static constexpr double ClampLimit = 0.01;

private:
  /// Maps with tet t's barycentric weights (clamped to it); true.
  bool apply(Id t, double weights[4], Vec3& mapped) const;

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
  std::vector<CPolyImage> Images; ///< by C-poly id
  double SearchRadius = 0;
  Scratch Own; ///< the single-threaded map's
};
} // namespace crossvol::vtkbridge
