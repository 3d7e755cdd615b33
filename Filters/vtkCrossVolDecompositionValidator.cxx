// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolDecompositionValidator.h"

#include "CrossVolFieldData.h"
#include "CrossVolGridConversion.h"
#include "DecompositionValidator.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkCrossVolDecompositionValidator);

vtkCrossVolDecompositionValidator::vtkCrossVolDecompositionValidator()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolDecompositionValidator::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

vtkIdType vtkCrossVolDecompositionValidator::GetNumberOfViolations() const
{
  return this->InputsRead ? static_cast<vtkIdType>(this->Violations.size()) : -1;
}

const char* vtkCrossVolDecompositionValidator::GetViolation(vtkIdType i) const
{
  return i >= 0 && i < static_cast<vtkIdType>(this->Violations.size()) ? this->Violations[i].c_str()
                                                                          : nullptr;
}

int vtkCrossVolDecompositionValidator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkUnstructuredGrid* modelInput = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* templateInput = vtkUnstructuredGrid::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  this->Violations.clear();
  this->InputsRead = false;
  output->Initialize();

  crossvol::ModelComplex model;
  crossvol::TemplateComplex psi;
  std::string error = bridge::readModel(modelInput, model);
  if (error.empty())
  {
    error = bridge::readTemplate(templateInput, psi);
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot validate: " << error);
    return 1;
  }
  this->InputsRead = true;
  const auto scope =
    this->BoundaryOnly ? crossvol::ValidationScope::BoundaryOnly : crossvol::ValidationScope::Full;
  for (const crossvol::Violation& v : crossvol::validateDecomposition(model, psi, scope))
  {
    this->Violations.push_back("check " + std::to_string(static_cast<int>(v.kind)) + ": " + v.entity +
      ": " + v.message);
  }

  output->ShallowCopy(modelInput);
  vtkNew<vtkStringArray> violations;
  violations->SetName("Violations");
  for (const std::string& v : this->Violations)
  {
    violations->InsertNextValue(v);
  }
  output->GetFieldData()->AddArray(violations);
  bridge::addFieldValue(
    output->GetFieldData(), "NumberOfViolations", static_cast<vtkIdType>(this->Violations.size()));
  return 1;
}

void vtkCrossVolDecompositionValidator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BoundaryOnly: " << this->BoundaryOnly << "\n";
}
