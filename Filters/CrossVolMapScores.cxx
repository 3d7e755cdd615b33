// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolMapScores.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

namespace crossvol::vtkbridge
{
MapQuality addMapScores(vtkUnstructuredGrid* grid, const std::vector<Vec3>& source, const std::vector<Vec3>& mapped)
{
  std::vector<Tet> tets;
  std::vector<vtkIdType> cellOfTet;
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) == VTK_TETRA)
    {
      grid->GetCellPoints(c, cellPoints);
      tets.push_back({ static_cast<Id>(cellPoints->GetId(0)), static_cast<Id>(cellPoints->GetId(1)),
        static_cast<Id>(cellPoints->GetId(2)), static_cast<Id>(cellPoints->GetId(3)) });
      cellOfTet.push_back(c);
    }
  }
  MapQuality quality = measureMap(source, mapped, tets);
  vtkNew<vtkUnsignedCharArray> inverted;
  inverted->SetName("Inverted");
  inverted->SetNumberOfTuples(grid->GetNumberOfCells());
  inverted->Fill(0);
  vtkNew<vtkDoubleArray> stretch;
  stretch->SetName("L2Stretch");
  stretch->SetNumberOfTuples(grid->GetNumberOfCells());
  stretch->Fill(0.0);
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    inverted->SetValue(cellOfTet[k], quality.inverted[k]);
    stretch->SetValue(cellOfTet[k], quality.l2Stretch[k]);
  }
  grid->GetCellData()->AddArray(inverted);
  grid->GetCellData()->AddArray(stretch);
  return quality;
}
} // namespace crossvol::vtkbridge
