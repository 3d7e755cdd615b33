// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolTetGenMesher.h"

#include "CrossVolGridConversion.h"
#include "CrossVolProgress.h"
#include "MeshQuality.h"
#include "TetGenMeshing.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkCrossVolTetGenMesher);

namespace
{
/// Shape figures as field data, so that the CLI, Python and ParaView's information panel show
/// them without recomputing.
void addQualityFigures(const crossvol::MeshQualityReport& quality, int tetgenPasses, vtkDataObject* output)
{
  auto add = [output](const char* name, double value) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    output->GetFieldData()->AddArray(array);
  };
  add("MinimumDihedralAngle", quality.minDihedralDegrees);
  add("MaximumDihedralAngle", quality.maxDihedralDegrees);
  add("Volume", quality.volume);
  add("TetGenPasses", tetgenPasses);
}
} // namespace

vtkCrossVolTetGenMesher::vtkCrossVolTetGenMesher()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolTetGenMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkCrossVolTetGenMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkPolyData* surfaceInput = vtkPolyData::GetData(inputVector[0]);
  vtkPointSet* anchorInput = vtkPointSet::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();

  crossvol::SurfaceMesh surface;
  std::string error = bridge::readSurface(surfaceInput, surface);
  std::vector<crossvol::Anchor> anchors;
  if (error.empty())
  {
    error = bridge::readAnchors(anchorInput, anchors);
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot mesh: " << error);
    return 1;
  }

  crossvol::MeshingOptions options;
  options.targetTets = static_cast<crossvol::Id>(this->TargetNumberOfTets);
  options.maxVolume = this->MaximumVolume;
  options.radiusEdgeRatio = this->RadiusEdgeRatio;
  options.preserveSurface = this->PreserveSurface;
  options.surfaceTolerance = this->SurfaceTolerance;
  crossvol::MeshingResult result =
    crossvol::tetrahedralizeSurface(surface, anchors, options, bridge::progressOf(this, 0.0, 0.95));
  if (!result.error.empty())
  {
    vtkErrorMacro("Cannot mesh: " << result.error);
    return 1;
  }

  const int passes = result.tetgenPasses;
  const crossvol::ModelComplex model = crossvol::toModel(std::move(result));
  bridge::writeModel(model, output);
  addQualityFigures(crossvol::measureQuality(model.mesh), passes, output);
  vtkDebugMacro(<< "meshed " << model.mesh.numberOfTets() << " tets, " << model.mesh.numberOfPoints()
                << " points in " << passes << " TetGen pass(es)");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolTetGenMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetNumberOfTets: " << this->TargetNumberOfTets << "\n";
  os << indent << "MaximumVolume: " << this->MaximumVolume << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "PreserveSurface: " << this->PreserveSurface << "\n";
  os << indent << "SurfaceTolerance: " << this->SurfaceTolerance << "\n";
}
