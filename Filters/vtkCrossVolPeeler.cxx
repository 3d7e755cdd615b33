// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolPeeler.h"

#include "CrossVolFieldData.h"
#include "CrossVolProgress.h"
#include "VolumeDecomposition.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkCrossVolPeeler);

vtkCrossVolPeeler::vtkCrossVolPeeler()
  : CoarseningGrowth(crossvol::VolumeDecompositionOptions{}.coarsenGrowth)
{
}

const char* vtkCrossVolPeeler::StageDescription() const
{
  return "decompose the interior";
}

std::string vtkCrossVolPeeler::RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi)
{
  // Counted from the mesh rather than taken from the result's newPoints, which are the curve
  // tracer's only: the patch step refines the mesh too.
  const crossvol::Id pointsBefore = model.mesh.numberOfPoints();
  crossvol::VolumeDecompositionOptions options;
  options.coarsen = this->CoarsenFreeVertices;
  options.coarsenGrowth = this->CoarseningGrowth;
  const crossvol::VolumeDecompositionResult result = crossvol::decomposeVolume(
    model, psi, crossvol::vtkbridge::progressOf(this, 0.05, 0.95), options);
  this->NumberOfSplits = model.mesh.numberOfPoints() - pointsBefore;
  this->NumberOfCurves = result.curvesTraced;
  this->NumberOfPatches = result.patchesBuilt;
  this->PatchesRebuiltForAnchors = result.patchesRebuiltForAnchors;
  this->CurvesMoved = result.profile.curvesMoved;
  this->PatchesTakenOut = result.profile.patchesTakenOut;
  this->CurveSeconds = result.curveSeconds;
  this->PatchSeconds = result.patchSeconds;
  this->LabelSeconds = result.labelSeconds;
  this->CurvesTracedFirst = result.curveOrder == crossvol::CurveOrder::AllFirst;
  this->FailedOrderSeconds = result.failedOrderSeconds;
  this->CoarseningGrowthUsed = result.coarsenGrowthUsed;
  this->TetsBeforeCoarsening = result.tetsBeforeCoarsening;
  this->NumberOfCollapses = result.coarseningCollapses;
  this->CoarsenSeconds = result.coarsenSeconds;
  this->CoarseningsBetweenPatches = result.profile.coarsenings;
  return result.error;
}

void vtkCrossVolPeeler::AddFieldData(vtkFieldData* fieldData) const
{
  namespace bridge = crossvol::vtkbridge;
  bridge::addFieldValue(fieldData, "NumberOfCurves", this->NumberOfCurves);
  bridge::addFieldValue(fieldData, "NumberOfPatches", this->NumberOfPatches);
  bridge::addFieldValue(fieldData, "PatchesRebuiltForAnchors", this->PatchesRebuiltForAnchors);
  bridge::addFieldValue(fieldData, "CurvesMoved", this->CurvesMoved);
  bridge::addFieldValue(fieldData, "PatchesTakenOut", this->PatchesTakenOut);
  bridge::addFieldValue(fieldData, "CurveSeconds", this->CurveSeconds);
  bridge::addFieldValue(fieldData, "PatchSeconds", this->PatchSeconds);
  bridge::addFieldValue(fieldData, "LabelSeconds", this->LabelSeconds);
  bridge::addFieldValue(fieldData, "CurvesTracedFirst", static_cast<vtkIdType>(this->CurvesTracedFirst));
  bridge::addFieldValue(fieldData, "FailedOrderSeconds", this->FailedOrderSeconds);
  bridge::addFieldValue(fieldData, "CoarseningGrowthUsed", this->CoarseningGrowthUsed);
  bridge::addFieldValue(fieldData, "TetsBeforeCoarsening", this->TetsBeforeCoarsening);
  bridge::addFieldValue(fieldData, "NumberOfCollapses", this->NumberOfCollapses);
  bridge::addFieldValue(fieldData, "CoarsenSeconds", this->CoarsenSeconds);
  bridge::addFieldValue(fieldData,
    "CoarseningsBetweenPatches",
    static_cast<vtkIdType>(this->CoarseningsBetweenPatches));
}

void vtkCrossVolPeeler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCurves: " << this->NumberOfCurves << "\n";
  os << indent << "NumberOfPatches: " << this->NumberOfPatches << "\n";
  os << indent << "PatchesRebuiltForAnchors: " << this->PatchesRebuiltForAnchors << "\n";
  os << indent << "CurvesMoved: " << this->CurvesMoved << "\n";
  os << indent << "PatchesTakenOut: " << this->PatchesTakenOut << "\n";
  os << indent << "CurveSeconds: " << this->CurveSeconds << "\n";
  os << indent << "PatchSeconds: " << this->PatchSeconds << "\n";
  os << indent << "LabelSeconds: " << this->LabelSeconds << "\n";
  os << indent << "CurvesTracedFirst: " << this->CurvesTracedFirst << "\n";
  os << indent << "FailedOrderSeconds: " << this->FailedOrderSeconds << "\n";
  os << indent << "CoarseningGrowthUsed: " << this->CoarseningGrowthUsed << "\n";
  os << indent << "CoarsenFreeVertices: " << this->CoarsenFreeVertices << "\n";
  os << indent << "TetsBeforeCoarsening: " << this->TetsBeforeCoarsening << "\n";
  os << indent << "NumberOfCollapses: " << this->NumberOfCollapses << "\n";
  os << indent << "CoarsenSeconds: " << this->CoarsenSeconds << "\n";
  os << indent << "CoarseningGrowth: " << this->CoarseningGrowth << "\n";
  os << indent << "CoarseningsBetweenPatches: " << this->CoarseningsBetweenPatches << "\n";
}
