// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolStageAlgorithm
 * @brief Base of the decomposition stages: a model grid on port 0, its template on port 1, the
 * model with the stage's work added as output.
 *
 * Every stage reads both inputs, checks that they belong together (same anchors, surface
 * anchors on the template's boundary, same genus), runs its core operator, and writes the model
 * with field data `NumberOfSplits` (refinements the stage made; input point ids stay valid).
 * Subclasses implement RunStage (and AddFieldData for figures of their own); failures raise one
 * vtkErrorMacro naming the problem and leave the output empty.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <string>

class vtkFieldData;

namespace crossvol
{
struct ModelComplex;
struct TemplateComplex;
}

class CROSSVOLFILTERS_EXPORT vtkCrossVolStageAlgorithm : public vtkUnstructuredGridAlgorithm
{
public:
  vtkTypeMacro(vtkCrossVolStageAlgorithm, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetTemplateConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTemplateData(vtkDataObject* psi) { this->SetInputData(1, psi); }

  /// Refinements made by the last update.
  vtkGetMacro(NumberOfSplits, vtkIdType);

protected:
  vtkCrossVolStageAlgorithm();
  ~vtkCrossVolStageAlgorithm() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The stage's work on the model: returns an error message (empty on success) and sets
  /// NumberOfSplits.
  virtual std::string RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi) = 0;
  /// "Cannot <StageDescription()>: <error>"
  virtual const char* StageDescription() const = 0;
  /// Called after a successful RunStage, once the model is written: a stage adds its own figures
  /// here (CrossVolFieldData.h), next to NumberOfSplits.
  virtual void AddFieldData(vtkFieldData*) const {}

  vtkIdType NumberOfSplits = 0;

private:
  vtkCrossVolStageAlgorithm(const vtkCrossVolStageAlgorithm&) = delete;
  void operator=(const vtkCrossVolStageAlgorithm&) = delete;
};
