// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolPatchDecomposition.h"

#include "BoundaryDecomposition.h"
#include "CrossVolProgress.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkCrossVolPatchDecomposition);

const char* vtkCrossVolPatchDecomposition::StageDescription() const
{
  return "decompose the boundary";
}

std::string vtkCrossVolPatchDecomposition::RunStage(
  crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi)
{
  const crossvol::BoundaryDecompositionResult result =
    crossvol::decomposeBoundary(model, psi, crossvol::vtkbridge::progressOf(this, 0.05, 0.95));
  this->NumberOfSplits = result.splits;
  return result.error;
}

void vtkCrossVolPatchDecomposition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
