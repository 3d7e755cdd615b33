// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolWarpQuality.h"

#include "CrossVolFieldData.h"
#include "CrossVolMapScores.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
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
  output->ShallowCopy(input);
  const crossvol::MapQuality quality = crossvol::vtkbridge::addMapScores(output, sourcePoints, warpedPoints);
  if (quality.inverted.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< "Cannot score the warp: the input has no tetrahedra");
    return 1;
  }
  this->InvertedTets = quality.invertedTets;
  this->L2StretchMean = quality.l2StretchMean;
  this->L2StretchMax = quality.l2StretchMax;
  vtkNew<vtkFieldData> fieldData;
  crossvol::vtkbridge::addFieldValue(fieldData, "InvertedTets", this->InvertedTets);
  crossvol::vtkbridge::addFieldValue(fieldData, "InvertedFraction", double(this->InvertedTets) / double(quality.inverted.size()));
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
