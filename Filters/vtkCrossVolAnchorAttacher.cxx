// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolAnchorAttacher.h"

#include "CrossVolGridConversion.h"
#include "TetGenMeshing.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointSet.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkCrossVolAnchorAttacher);

vtkCrossVolAnchorAttacher::vtkCrossVolAnchorAttacher()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolAnchorAttacher::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPointSet");
  return 1;
}

int vtkCrossVolAnchorAttacher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkPointSet* anchorInput = vtkPointSet::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->NumberOfSnappedAnchors = this->NumberOfInsertedAnchors = 0;

  crossvol::ModelComplex model;
  std::string error = bridge::readModel(input, model);
  std::vector<crossvol::Anchor> anchors;
  if (error.empty())
  {
    error = bridge::readAnchors(anchorInput, anchors);
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot attach anchors: " << error);
    return 1;
  }
  crossvol::AttachResult result = crossvol::attachAnchors(model.mesh, anchors, this->SnapTolerance);
  if (!result.error.empty())
  {
    vtkErrorMacro("Cannot attach anchors: " << result.error);
    return 1;
  }
  model.anchorOfPoint = std::move(result.anchorOfPoint);
  // Splits keep the parent tet's id for one child and append the others; C-poly labels are not
  // meaningful before decomposition, so every tet starts unassigned.
  model.tetDomain.assign(static_cast<size_t>(model.mesh.numberOfTets()), crossvol::InvalidId);
  model.curveEdges.clear();
  model.patchFaces.clear();
  bridge::writeModel(model, output);
  this->NumberOfSnappedAnchors = result.snapped;
  this->NumberOfInsertedAnchors = result.inserted;
  return 1;
}

void vtkCrossVolAnchorAttacher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
}
