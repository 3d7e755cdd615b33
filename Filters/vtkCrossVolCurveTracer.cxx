// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolCurveTracer.h"

#include "CrossVolGridConversion.h"
#include "CrossVolProgress.h"
#include "InteriorCurveTracer.h"
#include "TemplateBuilder.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkCrossVolCurveTracer);

vtkCrossVolCurveTracer::vtkCrossVolCurveTracer()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolCurveTracer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkCrossVolCurveTracer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkUnstructuredGrid* modelInput = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* templateInput = vtkUnstructuredGrid::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->NumberOfCurves = 0;
  this->NumberOfSplits = 0;

  crossvol::ModelComplex model;
  crossvol::TemplateComplex psi;
  std::string error = bridge::readModelAndTemplate(modelInput, templateInput, model, psi);
  crossvol::CurveTracingResult result;
  if (error.empty())
  {
    result = crossvol::traceMissingInteriorCurves(model, psi, bridge::progressOf(this, 0.05, 0.95));
    error = result.error;
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot trace the interior curves: " << error);
    return 1;
  }

  bridge::writeModel(model, output);
  this->NumberOfCurves = result.curvesTraced;
  this->NumberOfSplits = static_cast<vtkIdType>(result.newPoints.size());
  vtkNew<vtkIdTypeArray> splits;
  splits->SetName("NumberOfSplits");
  splits->InsertNextValue(this->NumberOfSplits);
  output->GetFieldData()->AddArray(splits);
  vtkDebugMacro(<< this->NumberOfCurves << " interior curves traced with " << this->NumberOfSplits
                << " splits");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolCurveTracer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCurves: " << this->NumberOfCurves << "\n";
  os << indent << "NumberOfSplits: " << this->NumberOfSplits << "\n";
}
