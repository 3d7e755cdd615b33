// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolDecompositionValidator
 * @brief Runs the decomposition oracle (DESIGN.md section 5) on a model against a template.
 *
 * Input port 0: a model grid; input port 1: the template. The output is the model, unchanged,
 * with field data `Violations` (one string per violation, "check N: entity: message") and
 * `NumberOfViolations`. An empty list means the model's skeleton is a faithful copy of the
 * template's. Check `BoundaryOnly` restricts the oracle to the boundary decomposition.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <string>
#include <vector>

class CROSSVOLFILTERS_EXPORT vtkCrossVolDecompositionValidator : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolDecompositionValidator* New();
  vtkTypeMacro(vtkCrossVolDecompositionValidator, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetTemplateConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTemplateData(vtkDataObject* psi) { this->SetInputData(1, psi); }

  ///@{
  /// Only checks 1-3 on the boundary curves/patches and the cyclic order at surface anchors.
  vtkSetMacro(BoundaryOnly, bool);
  vtkGetMacro(BoundaryOnly, bool);
  vtkBooleanMacro(BoundaryOnly, bool);
  ///@}

  /// Violations found by the last update (-1 when the inputs could not be read).
  vtkIdType GetNumberOfViolations() const;
  /// "check N: entity: message"
  const char* GetViolation(vtkIdType i) const;

protected:
  vtkCrossVolDecompositionValidator();
  ~vtkCrossVolDecompositionValidator() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool BoundaryOnly = false;
  bool InputsRead = false;
  std::vector<std::string> Violations;

private:
  vtkCrossVolDecompositionValidator(const vtkCrossVolDecompositionValidator&) = delete;
  void operator=(const vtkCrossVolDecompositionValidator&) = delete;
};
