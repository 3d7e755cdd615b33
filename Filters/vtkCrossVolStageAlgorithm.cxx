// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolStageAlgorithm.h"

#include "CrossVolFieldData.h"
#include "CrossVolGridConversion.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkUnstructuredGrid.h>

vtkCrossVolStageAlgorithm::vtkCrossVolStageAlgorithm()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolStageAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkCrossVolStageAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->NumberOfSplits = 0;

  crossvol::ModelComplex model;
  crossvol::TemplateComplex psi;
  std::string error = bridge::readModelAndTemplate(
    vtkUnstructuredGrid::GetData(inputVector[0]), vtkUnstructuredGrid::GetData(inputVector[1]), model, psi);
  if (error.empty())
  {
    error = this->RunStage(model, psi);
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot " << this->StageDescription() << ": " << error);
    return 1;
  }
  bridge::writeModel(model, output);
  bridge::addFieldValue(output->GetFieldData(), "NumberOfSplits", this->NumberOfSplits);
  this->AddFieldData(output->GetFieldData());
  vtkDebugMacro(<< this->StageDescription() << ": " << this->NumberOfSplits << " splits, "
                << model.curveEdges.size() << " curve edges, " << model.patchFaces.size() << " patch faces");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolStageAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSplits: " << this->NumberOfSplits << "\n";
}
