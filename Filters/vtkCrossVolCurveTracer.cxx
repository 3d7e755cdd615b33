// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolCurveTracer.h"

#include "CrossVolProgress.h"
#include "InteriorCurveTracer.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkCrossVolCurveTracer);

const char* vtkCrossVolCurveTracer::StageDescription() const
{
  return "trace the interior curves";
}

std::string vtkCrossVolCurveTracer::RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi)
{
  this->NumberOfCurves = 0;
  const crossvol::CurveTracingResult result =
    crossvol::traceMissingInteriorCurves(model, psi, crossvol::vtkbridge::progressOf(this, 0.05, 0.95));
  this->NumberOfCurves = result.curvesTraced;
  this->NumberOfSplits = static_cast<vtkIdType>(result.newPoints.size());
  return result.error;
}

void vtkCrossVolCurveTracer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCurves: " << this->NumberOfCurves << "\n";
}
