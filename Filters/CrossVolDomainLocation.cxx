// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolDomainLocation.h"

#include "ExactPredicates.h"

#include <vtkCellType.h>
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
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.numberOfPoints());
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    points->SetPoint(v, domain[v].data());
  }
  this->Grid->SetPoints(points);
  this->Grid->Allocate(mesh.numberOfTets());
  for (const Tet& tet : mesh.tets())
  {
    const vtkIdType ids[4] = { tet[0], tet[1], tet[2], tet[3] };
    this->Grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  this->Locator->SetDataSet(this->Grid);
  this->Locator->BuildLocator();
  this->SearchRadius = 1e-9 * std::sqrt(this->Grid->GetLength2());
}

DomainImageLocator::~DomainImageLocator() = default;

bool DomainImageLocator::map(const Vec3& d, const std::set<Id>& cpolys, Vec3& mapped)
{
  const double r = this->SearchRadius;
  double box[6] = { d[0] - r, d[0] + r, d[1] - r, d[1] + r, d[2] - r, d[2] + r };
  this->Locator->FindCellsWithinBounds(box, this->Candidates);
  double best = -std::numeric_limits<double>::infinity();
  double bestWeights[4] = { 0, 0, 0, 0 };
  Id bestTet = InvalidId;
  for (vtkIdType k = 0; k < this->Candidates->GetNumberOfIds(); ++k)
  {
    const Id t = static_cast<Id>(this->Candidates->GetId(k));
    if (!cpolys.count(this->Target.tetDomain[t]))
    {
      continue;
    }
    const Tet& tet = this->Target.mesh.tet(t);
    double w[4];
    if (barycentric(d, this->Domain[tet[0]], this->Domain[tet[1]], this->Domain[tet[2]], this->Domain[tet[3]], w) &&
        *std::min_element(w, w + 4) > best)
    {
      best = *std::min_element(w, w + 4);
      bestTet = t;
      std::copy(w, w + 4, bestWeights);
    }
  }
  if (bestTet == InvalidId || best < -this->Tolerance)
  {
    return false;
  }
  double sum = 0;
  for (double& w : bestWeights)
  {
    w = std::max(w, 0.0);
    sum += w;
  }
  const Tet& tet = this->Target.mesh.tet(bestTet);
  mapped = { 0, 0, 0 };
  for (int k = 0; k < 4; ++k)
  {
    mapped = mapped + (bestWeights[k] / sum) * this->Target.mesh.point(tet[k]);
  }
  return true;
}
} // namespace crossvol::vtkbridge
