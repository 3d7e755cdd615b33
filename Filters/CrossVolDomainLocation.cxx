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
  vtkNew<vtkPoints> points; // shared by the C-polys' grids
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.numberOfPoints());
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    points->SetPoint(v, domain[v].data());
  }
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
  for (CPolyImage& image : this->Images)
  {
    if (image.tets.empty())
    {
      continue;
    }
    image.grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    image.grid->SetPoints(points);
    image.grid->Allocate(static_cast<vtkIdType>(image.tets.size()));
    for (Id t : image.tets)
    {
      const Tet& tet = mesh.tet(t);
      const vtkIdType ids[4] = { tet[0], tet[1], tet[2], tet[3] };
      image.grid->InsertNextCell(VTK_TETRA, 4, ids);
    }
    image.locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    image.locator->SetDataSet(image.grid);
    image.locator->BuildLocator();
  }
  double bounds[6];
  points->GetBounds(bounds);
  this->SearchRadius =
    1e-9 * std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
}

DomainImageLocator::~DomainImageLocator() = default;

bool DomainImageLocator::map(const Vec3& d, const std::set<Id>& cpolys, Vec3& mapped)
{
  const double r = this->SearchRadius;
  double box[6] = { d[0] - r, d[0] + r, d[1] - r, d[1] + r, d[2] - r, d[2] + r };
  double best = -std::numeric_limits<double>::infinity();
  double bestWeights[4] = { 0, 0, 0, 0 };
  Id bestTet = InvalidId;
  for (Id c : cpolys)
  {
    if (c < 0 || c >= static_cast<Id>(this->Images.size()) || !this->Images[c].locator)
    {
      continue;
    }
    const CPolyImage& image = this->Images[c];
    image.locator->FindCellsWithinBounds(box, this->Candidates);
    for (vtkIdType k = 0; k < this->Candidates->GetNumberOfIds(); ++k)
    {
      const Id t = image.tets[this->Candidates->GetId(k)];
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
