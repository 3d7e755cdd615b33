// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolDomainLocation.h"

#include "ExactPredicates.h"

#include <vtkCellType.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol::vtkbridge
{
namespace
{
/// Barycentric coordinates of p in tet (a, b, c, d); false for a tet of non-positive volume.
bool barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double w[4])
{
  const double volume = signedVolume(a, b, c, d);
  if (!(volume > 0))
  {
    return false;
  }
  // With p equal to a corner these are exactly (1, 0, 0, 0) in some order.
  w[0] = signedVolume(p, b, c, d) / volume;
  w[1] = signedVolume(a, p, c, d) / volume;
  w[2] = signedVolume(a, b, p, d) / volume;
  w[3] = signedVolume(a, b, c, p) / volume;
  return true;
}
} // namespace

DomainImageLocator::DomainImageLocator(const ModelComplex& target, const std::vector<Vec3>& domain, double tolerance)
  : Target(target)
  , Domain(domain)
  , Tolerance(tolerance)
{
  const TetMesh& mesh = target.mesh;
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const Id c = t < static_cast<Id>(target.tetDomain.size()) ? target.tetDomain[t] : InvalidId;
    if (c < 0)
    {
      continue;
    }
    if (c >= static_cast<Id>(this->Images.size()))
    {
      this->Images.resize(c + 1);
    }
    this->Images[c].tets.push_back(t);
  }
  // Each C-poly's grid has its own points, so that its locator bins its own box (a grid's bounds
  // are those of all its points).
  std::vector<vtkIdType> local(mesh.numberOfPoints(), -1);
  Vec3 low{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  Vec3 high = -1.0 * low;
  for (CPolyImage& image : this->Images)
  {
    if (image.tets.empty())
    {
      continue;
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    image.grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    image.grid->Allocate(static_cast<vtkIdType>(image.tets.size()));
    std::vector<Id> used;
    for (Id t : image.tets)
    {
      const Tet& tet = mesh.tet(t);
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k)
      {
        if (local[tet[k]] < 0)
        {
          local[tet[k]] = points->InsertNextPoint(domain[tet[k]].data());
          used.push_back(tet[k]);
        }
        ids[k] = local[tet[k]];
      }
      image.grid->InsertNextCell(VTK_TETRA, 4, ids);
    }
    for (Id v : used)
    {
      local[v] = -1;
    }
    image.grid->SetPoints(points);
    image.locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    image.locator->SetDataSet(image.grid);
    image.locator->BuildLocator();
    double bounds[6];
    points->GetBounds(bounds);
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], bounds[2 * a]);
      high[a] = std::max(high[a], bounds[2 * a + 1]);
    }
  }
  this->SearchRadius = 1e-9 * distance(low, high);
}

DomainImageLocator::~DomainImageLocator() = default;

bool DomainImageLocator::map(const Vec3& d, const std::set<Id>& cpolys, Vec3& mapped, double& miss)
{
  return this->map(d, cpolys, mapped, miss, this->Own);
}

bool DomainImageLocator::map(const Vec3& d,
  const std::set<Id>& cpolys,
  Vec3& mapped,
  double& miss,
  Scratch& scratch) const
{
  miss = 0;
  double best = -std::numeric_limits<double>::infinity();
  double bestWeights[4] = { 0, 0, 0, 0 };
  Id bestTet = InvalidId;
  const auto consider = [&](Id t) {
    const Tet& tet = this->Target.mesh.tet(t);
    double w[4];
    if (barycentric(d, this->Domain[tet[0]], this->Domain[tet[1]], this->Domain[tet[2]], this->Domain[tet[3]], w) &&
        *std::min_element(w, w + 4) > best)
    {
      best = *std::min_element(w, w + 4);
      bestTet = t;
      std::copy(w, w + 4, bestWeights);
    }
  };
  const auto imageOf = [&](Id c) -> const CPolyImage* {
    return c >= 0 && c < static_cast<Id>(this->Images.size()) && this->Images[c].locator ? &this->Images[c] : nullptr;
  };
  // First the tet that contains d (FindCell walks d's bin), then, for a point that none
  // contains (on a face or the boundary up to rounding), the tet nearest to it. Both
  // without candidate lists: see the header.
  Vec3 query = d;
  for (Id c : cpolys)
  {
    if (const CPolyImage* image = imageOf(c))
    {
      int subId = 0;
      double pcoords[3], weights[4];
      const vtkIdType cell =
        image->locator->FindCell(query.data(), 0.0, scratch.cell, subId, pcoords, weights);
      if (cell >= 0)
      {
        consider(image->tets[cell]);
      }
    }
  }
  if (best >= 0)
  {
    return this->apply(bestTet, bestWeights, mapped);
  }
  for (Id c : cpolys)
  {
    if (const CPolyImage* image = imageOf(c))
    {
      double closest[3], dist2 = 0;
      vtkIdType cell = -1;
      int subId = 0;
      image->locator->FindClosestPoint(query.data(), closest, scratch.cell, cell, subId, dist2);
      if (cell >= 0)
      {
        consider(image->tets[cell]);
      }
    }
  }
  if (best >= -this->Tolerance)
  {
    miss = std::max(-best, 0.0);
    return this->apply(bestTet, bestWeights, mapped);
  }
  // Last, rare (3 of 807 points on the bent sphere): the nearest tet is flat or inverted. Every
  // tet in the bins of a tiny box around d.
  const double r = this->SearchRadius;
  double box[6] = { d[0] - r, d[0] + r, d[1] - r, d[1] + r, d[2] - r, d[2] + r };
  for (Id c : cpolys)
  {
    if (const CPolyImage* image = imageOf(c))
    {
      image->locator->FindCellsWithinBounds(box, scratch.candidates);
      for (vtkIdType k = 0; k < scratch.candidates->GetNumberOfIds(); ++k)
      {
        consider(image->tets[scratch.candidates->GetId(k)]);
      }
    }
  }
  if (bestTet == InvalidId || best < -ClampLimit)
  {
    return false;
  }
  miss = std::max(-best, 0.0);
  return this->apply(bestTet, bestWeights, mapped);
}

bool DomainImageLocator::apply(Id t, double weights[4], Vec3& mapped) const
{
  // Clamped to the tet, renormalized, applied to the target's own positions.
  double sum = 0;
  for (int k = 0; k < 4; ++k)
  {
    weights[k] = std::max(weights[k], 0.0);
    sum += weights[k];
  }
  const Tet& tet = this->Target.mesh.tet(t);
  mapped = { 0, 0, 0 };
  for (int k = 0; k < 4; ++k)
  {
    mapped = mapped + (weights[k] / sum) * this->Target.mesh.point(tet[k]);
  }
  return true;
}
} // namespace crossvol::vtkbridge
