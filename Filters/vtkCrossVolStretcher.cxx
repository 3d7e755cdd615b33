// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolStretcher.h"

#include "CrossVolProgress.h"

#include "CrossVolFieldData.h"
#include "Stretching.h"

#include <vtkObjectFactory.h>

#include <algorithm>

vtkStandardNewMacro(vtkCrossVolStretcher);

// The core's default, in one place (Stretching.h has its reason).
vtkCrossVolStretcher::vtkCrossVolStretcher()
  : MaximumSweeps(crossvol::StretchingOptions{}.maxSweeps)
  , Tolerance(crossvol::StretchingOptions{}.tolerance)
  , ShapeFloor(crossvol::StretchingOptions{}.shapeFloor)
{
}

const char* vtkCrossVolStretcher::StageDescription() const
{
  return "stretch the curves and patches";
}

std::string vtkCrossVolStretcher::RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex&)
{
  if (std::all_of(model.tetDomain.begin(), model.tetDomain.end(), [](crossvol::Id d) { return d == crossvol::InvalidId; }))
  {
    return "the model is not decomposed into C-polys (run vtkCrossVolPeeler first)";
  }
  crossvol::StretchingOptions options;
  options.lambda = this->Lambda;
  options.maxSweeps = this->MaximumSweeps;
  options.tolerance = this->Tolerance;
  options.shapeFloor = this->ShapeFloor;
  const crossvol::StretchingResult result =
    crossvol::stretchSkeleton(model, options, crossvol::vtkbridge::progressOf(this, 0.05, 0.95));
  this->Sweeps = result.sweeps;
  this->Moves = result.moves;
  this->Refused = result.refused;
  return result.aborted ? "aborted" : std::string();
}

void vtkCrossVolStretcher::AddFieldData(vtkFieldData* fieldData) const
{
  namespace bridge = crossvol::vtkbridge;
  bridge::addFieldValue(fieldData, "StretchSweeps", static_cast<vtkIdType>(this->Sweeps));
  bridge::addFieldValue(fieldData, "StretchMoves", this->Moves);
  bridge::addFieldValue(fieldData, "StretchRefused", this->Refused);
}

void vtkCrossVolStretcher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "MaximumSweeps: " << this->MaximumSweeps << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "ShapeFloor: " << this->ShapeFloor << "\n";
  os << indent << "Sweeps: " << this->Sweeps << "\n";
  os << indent << "Moves: " << this->Moves << "\n";
  os << indent << "Refused: " << this->Refused << "\n";
}
