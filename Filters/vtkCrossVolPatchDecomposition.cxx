// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolPatchDecomposition.h"

#include "BoundaryDecomposition.h"
#include "CrossVolGridConversion.h"
#include "CrossVolProgress.h"
#include "TemplateBuilder.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkCrossVolPatchDecomposition);

vtkCrossVolPatchDecomposition::vtkCrossVolPatchDecomposition()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolPatchDecomposition::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkCrossVolPatchDecomposition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkUnstructuredGrid* modelInput = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* templateInput = vtkUnstructuredGrid::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->NumberOfSplits = 0;

  crossvol::ModelComplex model;
  crossvol::TemplateComplex psi;
  std::string error = bridge::readModelAndTemplate(modelInput, templateInput, model, psi);
  crossvol::BoundaryDecompositionResult result;
  if (error.empty())
  {
    result = crossvol::decomposeBoundary(model, psi, bridge::progressOf(this, 0.05, 0.95));
    error = result.error;
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot decompose the boundary: " << error);
    return 1;
  }

  bridge::writeModel(model, output);
  this->NumberOfSplits = result.splits;
  vtkNew<vtkIdTypeArray> splits;
  splits->SetName("NumberOfSplits");
  splits->InsertNextValue(result.splits);
  output->GetFieldData()->AddArray(splits);
  vtkDebugMacro(<< "boundary decomposed with " << result.splits << " splits: "
                << model.curveEdges.size() << " curve edges, " << model.patchFaces.size()
                << " patch faces");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolPatchDecomposition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSplits: " << this->NumberOfSplits << "\n";
}
