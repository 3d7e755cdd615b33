// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolThinPlateSplineWarp.h"

#include "CrossVolFieldData.h"
#include "CrossVolGridConversion.h"
#include "CrossVolMapFit.h"
#include "CrossVolMapScores.h"
#include "Stopwatch.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkThinPlateSplineTransform.h>
#include <vtkUnstructuredGrid.h>

#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCrossVolThinPlateSplineWarp);

namespace
{
using crossvol::Id;
using crossvol::InvalidId;
using crossvol::Vec3;

/// Points on the target surface count as inside up to this fraction of its diagonal (the scale
/// of the boundary fit a warp onto the target's surface reaches, see vtkCrossVolMVCWarp).
constexpr double OnSurfaceTolerance = 1e-9;

std::map<Id, Vec3> anchorPositions(const crossvol::ModelComplex& model)
{
  std::map<Id, Vec3> anchors;
  for (Id v = 0; v < model.mesh.numberOfPoints(); ++v)
  {
    if (model.anchorOfPoint[v] != InvalidId)
    {
      anchors[model.anchorOfPoint[v]] = model.mesh.point(v);
    }
  }
  return anchors;
}

/// The landmark pairs (source anchor, target anchor of the same id); every anchor id must be on
/// both sides.
std::string pairAnchors(const crossvol::ModelComplex& source, const crossvol::ModelComplex& target,
  vtkPoints* from, vtkPoints* to)
{
  const std::map<Id, Vec3> sourceAnchors = anchorPositions(source);
  const std::map<Id, Vec3> targetAnchors = anchorPositions(target);
  const auto missing = [](const std::map<Id, Vec3>& a, const std::map<Id, Vec3>& b) {
    for (const auto& [id, position] : a)
    {
      if (!b.count(id))
      {
        return id;
      }
    }
    return InvalidId;
  };
  const std::string counts = "the source has " + std::to_string(sourceAnchors.size()) +
    " anchors, the target " + std::to_string(targetAnchors.size());
  if (const Id id = missing(sourceAnchors, targetAnchors); id != InvalidId)
  {
    return "the anchors do not correspond (" + counts + "): source anchor " + std::to_string(id) +
      " has no target anchor";
  }
  if (const Id id = missing(targetAnchors, sourceAnchors); id != InvalidId)
  {
    return "the anchors do not correspond (" + counts + "): target anchor " + std::to_string(id) +
      " has no source anchor";
  }
  // With fewer pairs the spline's affine part is underdetermined and VTK picks one silently.
  if (sourceAnchors.size() < 4)
  {
    return "a thin-plate spline needs at least 4 anchor pairs, " + counts;
  }
  from->SetDataTypeToDouble();
  to->SetDataTypeToDouble();
  for (const auto& [id, position] : sourceAnchors)
  {
    from->InsertNextPoint(position.data());
    to->InsertNextPoint(targetAnchors.at(id).data());
  }
  return {};
}

std::string readModels(vtkUnstructuredGrid* sourceGrid, vtkUnstructuredGrid* targetGrid,
  crossvol::ModelComplex& source, crossvol::ModelComplex& target)
{
  vtkUnstructuredGrid* const grids[2] = { sourceGrid, targetGrid };
  crossvol::ModelComplex* models[2] = { &source, &target };
  const char* names[2] = { "the source model (port 0)", "the target model (port 1)" };
  for (int m = 0; m < 2; ++m)
  {
    if (!grids[m] || grids[m]->GetNumberOfPoints() == 0)
    {
      return std::string(names[m]) + " is missing or empty";
    }
    std::string error = crossvol::vtkbridge::readModel(grids[m], *models[m]);
    if (error.empty() && models[m]->mesh.numberOfTets() == 0)
    {
      error = "it has no tetrahedra";
    }
    if (!error.empty())
    {
      return std::string(names[m]) + ": " + error;
    }
  }
  return {};
}
} // namespace

vtkCrossVolThinPlateSplineWarp::vtkCrossVolThinPlateSplineWarp()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolThinPlateSplineWarp::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  // Optional so that a missing input reaches RequestData and gets this filter's own message.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkCrossVolThinPlateSplineWarp::RequestData(vtkInformation*, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  const crossvol::Stopwatch watch;
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->InvertedTets = this->Landmarks = 0;
  this->AnchorError = this->BoundaryFit = this->OutsideShare = 0;
  this->L2StretchMean = this->L2StretchMax = this->MapSeconds = 0;

  vtkUnstructuredGrid* sourceGrid = vtkUnstructuredGrid::GetData(inputVector[0]);
  crossvol::ModelComplex source;
  crossvol::ModelComplex target;
  vtkNew<vtkPoints> from;
  vtkNew<vtkPoints> to;
  std::string error = readModels(sourceGrid, vtkUnstructuredGrid::GetData(inputVector[1]), source, target);
  if (error.empty())
  {
    error = pairAnchors(source, target, from, to);
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot warp by the thin-plate spline: " << error);
    return 1;
  }
  this->Landmarks = from->GetNumberOfPoints();

  vtkNew<vtkThinPlateSplineTransform> spline;
  spline->SetBasisToR();
  spline->SetSourceLandmarks(from);
  spline->SetTargetLandmarks(to);
  const std::vector<Vec3>& sourcePoints = source.mesh.points();
  std::vector<Vec3> warped(sourcePoints.size());
  for (std::size_t v = 0; v < warped.size(); ++v)
  {
    if (v % 1024 == 0)
    {
      this->UpdateProgress(0.8 * static_cast<double>(v) / static_cast<double>(warped.size()));
      if (this->CheckAbort())
      {
        vtkErrorMacro("Cannot warp by the thin-plate spline: aborted");
        return 1;
      }
    }
    spline->TransformPoint(sourcePoints[v].data(), warped[v].data());
  }

  bridge::writeWarpedGrid(sourceGrid, sourcePoints, warped, output);
  const crossvol::MapQuality scores = bridge::addMapScores(output, sourcePoints, warped);
  this->InvertedTets = scores.invertedTets;
  this->L2StretchMean = scores.l2StretchMean;
  this->L2StretchMax = scores.l2StretchMax;
  const bridge::TargetSolid solid(target.mesh, true); // with the inside test, for OutsideShare
  this->AnchorError = bridge::largestAnchorGap(source, target, warped) / solid.diagonal();
  this->UpdateProgress(0.85);
  this->BoundaryFit = bridge::largestBoundaryGap(source.mesh, solid, warped) / solid.diagonal();
  this->UpdateProgress(0.9);
  this->OutsideShare = bridge::outsideShare(solid, warped, OnSurfaceTolerance * solid.diagonal());
  this->MapSeconds = watch.seconds();

  vtkNew<vtkFieldData> fieldData;
  bridge::addFieldValue(fieldData, "InvertedTets", this->InvertedTets);
  bridge::addFieldValue(fieldData, "AnchorError", this->AnchorError);
  bridge::addFieldValue(fieldData, "BoundaryFit", this->BoundaryFit);
  bridge::addFieldValue(fieldData, "OutsideShare", this->OutsideShare);
  bridge::addFieldValue(fieldData, "L2StretchMean", this->L2StretchMean);
  bridge::addFieldValue(fieldData, "L2StretchMax", this->L2StretchMax);
  bridge::addFieldValue(fieldData, "Landmarks", this->Landmarks);
  bridge::addFieldValue(fieldData, "MapSeconds", this->MapSeconds);
  output->SetFieldData(fieldData);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolThinPlateSplineWarp::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Landmarks: " << this->Landmarks << "\n";
  os << indent << "InvertedTets: " << this->InvertedTets << "\n";
  os << indent << "AnchorError: " << this->AnchorError << "\n";
  os << indent << "BoundaryFit: " << this->BoundaryFit << "\n";
  os << indent << "OutsideShare: " << this->OutsideShare << "\n";
  os << indent << "L2StretchMean: " << this->L2StretchMean << "\n";
  os << indent << "L2StretchMax: " << this->L2StretchMax << "\n";
  os << indent << "MapSeconds: " << this->MapSeconds << "\n";
}
