// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolWarpQuality.h"

#include "CrossVolFieldData.h"
#include "MapQuality.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

vtkStandardNewMacro(vtkCrossVolWarpQuality);

int vtkCrossVolWarpQuality::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->InvertedTets = 0;
  this->L2StretchMean = this->L2StretchMax = 0;
  vtkDataArray* source = input ? input->GetPointData()->GetArray(this->SourcePositionArray.c_str()) : nullptr;
  if (!source || source->GetNumberOfComponents() != 3 || source->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "Cannot score the warp: the input has no point-data array '" << this->SourcePositionArray
                  << "' of 3 components, one per point");
    return 1;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<crossvol::Vec3> sourcePoints(n), warpedPoints(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    source->GetTuple(v, sourcePoints[v].data());
    input->GetPoint(v, warpedPoints[v].data());
  }
  std::vector<crossvol::Tet> tets;
  std::vector<vtkIdType> cellOfTet;
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (input->GetCellType(c) == VTK_TETRA)
    {
      input->GetCellPoints(c, cellPoints);
      tets.push_back({ static_cast<crossvol::Id>(cellPoints->GetId(0)), static_cast<crossvol::Id>(cellPoints->GetId(1)),
        static_cast<crossvol::Id>(cellPoints->GetId(2)), static_cast<crossvol::Id>(cellPoints->GetId(3)) });
      cellOfTet.push_back(c);
    }
  }
  if (tets.empty())
  {
    vtkErrorMacro(<< "Cannot score the warp: the input has no tetrahedra");
    return 1;
  }
  const crossvol::MapQuality quality = crossvol::measureMap(sourcePoints, warpedPoints, tets);
  output->ShallowCopy(input);
  vtkNew<vtkUnsignedCharArray> inverted;
  inverted->SetName("Inverted");
  inverted->SetNumberOfTuples(input->GetNumberOfCells());
  inverted->Fill(0);
  vtkNew<vtkDoubleArray> stretch;
  stretch->SetName("L2Stretch");
  stretch->SetNumberOfTuples(input->GetNumberOfCells());
  stretch->Fill(0.0);
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    inverted->SetValue(cellOfTet[k], quality.inverted[k]);
    stretch->SetValue(cellOfTet[k], quality.l2Stretch[k]);
  }
  output->GetCellData()->AddArray(inverted);
  output->GetCellData()->AddArray(stretch);
  this->InvertedTets = quality.invertedTets;
  this->L2StretchMean = quality.l2StretchMean;
  this->L2StretchMax = quality.l2StretchMax;
  vtkNew<vtkFieldData> fieldData;
  crossvol::vtkbridge::addFieldValue(fieldData, "InvertedTets", this->InvertedTets);
  crossvol::vtkbridge::addFieldValue(fieldData, "InvertedFraction", double(this->InvertedTets) / double(tets.size()));
  crossvol::vtkbridge::addFieldValue(fieldData, "L2StretchMean", this->L2StretchMean);
  crossvol::vtkbridge::addFieldValue(fieldData, "L2StretchMax", this->L2StretchMax);
  output->SetFieldData(fieldData);
  return 1;
}

void vtkCrossVolWarpQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourcePositionArray: " << this->SourcePositionArray << "\n";
  os << indent << "InvertedTets: " << this->InvertedTets << "\n";
  os << indent << "L2StretchMean: " << this->L2StretchMean << "\n";
  os << indent << "L2StretchMax: " << this->L2StretchMax << "\n";
}
