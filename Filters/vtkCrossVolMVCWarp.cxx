// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolMVCWarp.h"

#include "BoundarySkeletonLocation.h"
#include "CrossVolDomainImage.h"
#include "CrossVolDomainLocation.h"
#include "CrossVolFieldData.h"
#include "CrossVolGridConversion.h"
#include "CrossVolMapFit.h"
#include "CrossVolMapScores.h"
#include "CrossVolProgress.h"
#include "Stopwatch.h"
#include "WarpUntangling.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSMPThreadLocal.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkCrossVolMVCWarp);

namespace
{
using crossvol::Id;
using crossvol::Vec3;
using crossvol::vtkbridge::DomainImage;

/// Reads and checks both models against the template, and maps each onto it.
std::string prepareModels(vtkUnstructuredGrid* const grids[3],
  crossvol::ModelComplex& source,
  crossvol::ModelComplex& target,
  crossvol::TemplateComplex& psi,
  DomainImage& sourceImage,
  DomainImage& targetImage,
  crossvol::vtkbridge::ImageUntangling untangling,
  vtkAlgorithm* algorithm)
{
  const char* portNames[3] = {
    "source model (port 0)", "target model (port 1)", "template (port 2)"
  };
  for (int port = 0; port < 3; ++port)
  {
    if (!grids[port] || grids[port]->GetNumberOfPoints() == 0)
    {
      return std::string("the ") + portNames[port] + " is missing or empty";
    }
  }
  crossvol::ModelComplex* models[2] = { &source, &target };
  DomainImage* images[2] = { &sourceImage, &targetImage };
  const char* names[2] = { "the source model: ", "the target model: " };
  // Both models are read and checked at once, the target on a second thread: each thread reads
  // only its own grid (a VTK array's tuple getters share a buffer per array, so the template,
  // which both need, is read once before), and builds its own mesh. Measured on the hand with
  // 21 anchors into its bent copy (the source 287,900 tets): 0.44 + 0.46 s one after the other,
  // 0.44 s at once (the same warp bit for bit). The mapping onto the template stays in order:
  // it reports progress, which VTK's observers expect on the calling thread.
  std::string readErrors[2];
  std::string templateError = crossvol::vtkbridge::readTemplate(grids[2], psi);
  if (templateError.empty())
  {
    const auto readAndCheck = [&](int m)
    {
      try // an exception must not leave a thread (std::terminate)
      {
        const std::string error =
          crossvol::vtkbridge::readModelOfTemplate(grids[m], psi, *models[m]);
        readErrors[m] =
          error.empty() ? crossvol::vtkbridge::checkDecomposed(*models[m], psi) : error;
      }
      catch (const std::exception& e)
      {
        readErrors[m] = std::string("cannot read it: ") + e.what();
      }
    };
    std::thread targetReader(readAndCheck, 1);
    readAndCheck(0);
    targetReader.join();
  }
  for (int m = 0; m < 2; ++m)
  {
    std::string error = templateError.empty() ? readErrors[m] : templateError;
    if (error.empty())
    {
      error = crossvol::vtkbridge::mapOntoTemplate(*models[m],
        psi,
        untangling,
        *images[m],
        algorithm,
        0.25 * m,
        0.25 * (m + 1),
        m == 0 ? "source" : "target");
    }
    if (!error.empty())
    {
      return names[m] + error;
    }
  }
  return {};
}

} // namespace

vtkCrossVolMVCWarp::vtkCrossVolMVCWarp()
  : MaximumUntanglingRegions(crossvol::WarpUntanglingRegionsDefault)
  , ShapeSweeps(crossvol::WarpUntanglingOptions{}.shapeSweeps)
{
  this->SetNumberOfInputPorts(3);
}

int vtkCrossVolMVCWarp::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  // Optional so that a missing input reaches RequestData and gets this filter's own message.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkCrossVolMVCWarp::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  const crossvol::Stopwatch watch;
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->InvertedTets = 0;
  this->InvertedTetsBefore = 0;
  this->WarpUntangleSeconds = 0;
  this->SkeletonDrift = 0;
  this->UnlocatedPoints = 0;
  this->ClampedPoints = 0;
  this->LargestClampedMiss = 0;
  this->SourceDomainInverted = 0;
  this->TargetDomainInverted = 0;
  this->SourceDomainInvertedBefore = 0;
  this->TargetDomainInvertedBefore = 0;
  this->UntangleSeconds = 0;
  this->AnchorError = 0;
  this->BoundaryFit = 0;
  this->MapSeconds = 0;
  this->L2StretchMean = 0;
  this->L2StretchMax = 0;

  vtkUnstructuredGrid* const grids[3] = { vtkUnstructuredGrid::GetData(inputVector[0]),
    vtkUnstructuredGrid::GetData(inputVector[1]),
    vtkUnstructuredGrid::GetData(inputVector[2]) };
  crossvol::ModelComplex source;
  crossvol::ModelComplex target;
  crossvol::TemplateComplex psi;
  DomainImage sourceImage;
  DomainImage targetImage;
  const std::string error = prepareModels(grids,
    source,
    target,
    psi,
    sourceImage,
    targetImage,
    !this->Untangle          ? bridge::ImageUntangling::None
    : this->GlobalUntangling ? bridge::ImageUntangling::Global
                             : bridge::ImageUntangling::Local,
    this);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot warp: " << error);
    return 1;
  }
  this->SourceDomainInvertedBefore = sourceImage.invertedBefore;
  this->TargetDomainInvertedBefore = targetImage.invertedBefore;
  this->SourceDomainInverted = sourceImage.inverted;
  this->TargetDomainInverted = targetImage.inverted;
  this->UntangleSeconds = sourceImage.untangling.seconds + targetImage.untangling.seconds;
  if (targetImage.inverted > 0)
  {
    // Never silently: a location in a folded domain image is ambiguous.
    std::string why = this->Untangle ? "" : ", untangling off";
    if (targetImage.untangling.invertedFixed > 0)
    {
      why += ", " + std::to_string(targetImage.untangling.invertedFixed) +
             " with all four points on the skeleton, which untangling cannot move";
    }
    vtkWarningMacro("The target's domain image has "
      << targetImage.inverted << " inverted or degenerate tets (" << targetImage.invertedBefore
      << " before untangling" << why << "): locations near them are ambiguous");
  }

  // Locate every source point in the target's domain image, within its C-polys; surface points
  // through the target's boundary patches and curves instead, so that no fold of the target's
  // image takes one off the target surface (BoundarySkeletonLocation.h).
  this->SetProgressText("locating the source points in the target's domain image");
  bridge::DomainImageLocator locator(target, targetImage.domain, this->LocationTolerance);
  const std::vector<crossvol::BoundaryPlace> places = crossvol::boundaryPlaces(source, psi);
  const crossvol::BoundarySkeletonLocator surface(target, targetImage.domain, psi);
  const crossvol::TetMesh& sourceMesh = source.mesh;
  const Id n = sourceMesh.numberOfPoints();
  std::vector<Vec3> warped(sourceMesh.points());
  // Each point on its own (the locators are read-only, each thread has its scratch), so they run
  // in parallel on vtkSMPTools' backend, in batches so that progress and abort are checked
  // between them; the counts are summed afterwards, so the result is the same on any backend.
  // Measured on the hand with 21 anchors (102,339 points): 5.1 s on one thread, 3.7 s on two.
  std::vector<double> misses(static_cast<std::size_t>(n), 0.0);
  std::vector<char> located(static_cast<std::size_t>(n), 0);
  vtkSMPThreadLocal<std::shared_ptr<bridge::DomainImageLocator::Scratch>> scratches;
  const auto locate = [&](vtkIdType begin, vtkIdType end)
  {
    std::shared_ptr<bridge::DomainImageLocator::Scratch>& scratch = scratches.Local();
    if (!scratch)
    {
      scratch = std::make_shared<bridge::DomainImageLocator::Scratch>();
    }
    for (vtkIdType k = begin; k < end; ++k)
    {
      const Id v = static_cast<Id>(k);
      const crossvol::BoundaryPlace& place = places[v];
      const bool onSurface =
        sourceImage.mapped[v] &&
        (place.face != crossvol::InvalidId
            ? surface.mapOnFace(place.face, sourceImage.domain[v], warped[v], misses[v])
            : place.edge != crossvol::InvalidId &&
                surface.mapOnEdge(place.edge, sourceImage.domain[v], warped[v], misses[v]));
      std::set<Id> cpolys;
      for (Id t : sourceMesh.vertexTets(v))
      {
        cpolys.insert(source.tetDomain[t]);
      }
      // A point of no tet has no template position.
      located[v] =
        onSurface || (sourceImage.mapped[v] &&
                       locator.map(sourceImage.domain[v], cpolys, warped[v], misses[v], *scratch));
    }
  };
  const auto between = [progress = bridge::progressOf(this, 0.5, 0.7), n](vtkIdType, vtkIdType last)
  { return progress(static_cast<double>(last) / static_cast<double>(n)); };
  if (!bridge::forInBatches(n, 8192, locate, between))
  {
    vtkErrorMacro("Cannot warp: aborted");
    return 1;
  }
  for (Id v = 0; v < n; ++v)
  {
    if (!located[v])
    {
      ++this->UnlocatedPoints;
    }
    else if (misses[v] > this->LocationTolerance)
    {
      ++this->ClampedPoints;
      this->LargestClampedMiss = std::max(this->LargestClampedMiss, misses[v]);
    }
  }

  const bridge::TargetSolid solid(target.mesh);
  std::vector<Vec3> composed;
  if (this->UntangleWarp)
  {
    // The composed warp can fold where both domain images are valid (WarpUntangling.h).
    composed = warped;
    this->SetProgressText("untangling the composed warp");
    crossvol::WarpUntanglingOptions settings;
    settings.fixSkeleton = this->FixSkeleton;
    if (this->SlideSurface)
    {
      settings.targetSurface = [&solid](const Vec3& x, std::vector<Vec3>& normals)
      { return solid.closestBoundaryPoint(x, normals); };
    }
    settings.method = this->GlobalUntangling ? crossvol::WarpUntanglingMethod::Global
                                             : crossvol::WarpUntanglingMethod::Local;
    settings.maxRegions = this->MaximumUntanglingRegions;
    settings.shapeSweeps = this->ShapeSweeps;
    const crossvol::WarpUntanglingReport report =
      crossvol::untangleWarp(source, settings, warped, bridge::progressOf(this, 0.7, 0.95));
    const crossvol::UntanglingReport& untangling = report.untangling;
    std::string text = "composed warp: " + bridge::describeUntangling(untangling);
    if (report.shape.sweeps > 0)
    {
      text += "; shape: " + std::to_string(report.shape.poorBefore) + " -> " +
              std::to_string(report.shape.poorAfter) + " poor tets in " +
              std::to_string(report.shape.sweeps) + " sweeps (" +
              std::to_string(report.shape.seconds) + " s)";
    }
    this->SetProgressText(text.c_str());
    const bool aborted = untangling.error == "aborted" || report.shape.aborted;
    if (!untangling.error.empty() || aborted)
    {
      vtkErrorMacro(
        "Cannot warp: " << (aborted ? "aborted" : "cannot untangle the warp: " + untangling.error));
      return 1;
    }
    this->InvertedTetsBefore = untangling.invertedBefore;
    this->WarpUntangleSeconds = report.seconds;
  }

  // Every score is of the final warp, after its untangling.
  bridge::writeWarpedGrid(grids[0], sourceMesh.points(), warped, output);
  const crossvol::MapQuality scores = bridge::addMapScores(output, sourceMesh.points(), warped);
  this->InvertedTets = scores.invertedTets;
  if (!this->UntangleWarp)
  {
    this->InvertedTetsBefore = this->InvertedTets;
  }
  this->L2StretchMean = scores.l2StretchMean;
  this->L2StretchMax = scores.l2StretchMax;
  this->AnchorError = bridge::largestAnchorGap(source, target, warped) / solid.diagonal();
  this->BoundaryFit = bridge::largestBoundaryGap(sourceMesh, solid, warped) / solid.diagonal();
  this->SkeletonDrift =
    composed.empty() ? 0.0 : crossvol::largestSkeletonMove(source, composed, warped) / solid.diagonal();

  this->MapSeconds = watch.seconds();
  vtkNew<vtkFieldData> fieldData;
  bridge::addFieldValue(fieldData, "InvertedTets", this->InvertedTets);
  bridge::addFieldValue(fieldData, "InvertedTetsBefore", this->InvertedTetsBefore);
  bridge::addFieldValue(fieldData, "WarpUntangleSeconds", this->WarpUntangleSeconds);
  bridge::addFieldValue(fieldData, "SkeletonDrift", this->SkeletonDrift);
  bridge::addFieldValue(fieldData, "AnchorError", this->AnchorError);
  bridge::addFieldValue(fieldData, "UnlocatedPoints", this->UnlocatedPoints);
  bridge::addFieldValue(fieldData, "ClampedPoints", this->ClampedPoints);
  bridge::addFieldValue(fieldData, "LargestClampedMiss", this->LargestClampedMiss);
  bridge::addFieldValue(fieldData, "BoundaryFit", this->BoundaryFit);
  bridge::addFieldValue(fieldData, "SourceDomainInverted", this->SourceDomainInverted);
  bridge::addFieldValue(fieldData, "TargetDomainInverted", this->TargetDomainInverted);
  bridge::addFieldValue(fieldData, "SourceDomainInvertedBefore", this->SourceDomainInvertedBefore);
  bridge::addFieldValue(fieldData, "TargetDomainInvertedBefore", this->TargetDomainInvertedBefore);
  bridge::addFieldValue(fieldData, "UntangleSeconds", this->UntangleSeconds);
  bridge::addFieldValue(fieldData, "L2StretchMean", this->L2StretchMean);
  bridge::addFieldValue(fieldData, "L2StretchMax", this->L2StretchMax);
  bridge::addFieldValue(fieldData, "MapSeconds", this->MapSeconds);
  output->SetFieldData(fieldData);
  if (this->ClampedPoints > 0)
  {
    vtkWarningMacro(<< this->ClampedPoints << " of " << n
                    << " source points lie outside every positive tet of their C-poly in the "
                       "target's domain image, by up to "
                    << this->LargestClampedMiss
                    << " (barycentric): each is mapped from its nearest tet, clamped");
  }
  if (this->UnlocatedPoints > 0)
  {
    vtkErrorMacro(
      "Cannot warp " << this->UnlocatedPoints << " of " << n
                     << " source points: their template positions lie in no tet of their "
                        "C-poly in the target's domain image; they keep their source positions");
  }
  vtkDebugMacro(<< "warp: " << this->InvertedTets << " inverted tets, anchor error "
                << this->AnchorError << ", boundary fit " << this->BoundaryFit << ", "
                << this->MapSeconds << " s");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolMVCWarp::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LocationTolerance: " << this->LocationTolerance << "\n";
  os << indent << "Untangle: " << this->Untangle << "\n";
  os << indent << "UntangleWarp: " << this->UntangleWarp << "\n";
  os << indent << "FixSkeleton: " << this->FixSkeleton << "\n";
  os << indent << "SlideSurface: " << this->SlideSurface << "\n";
  os << indent << "GlobalUntangling: " << this->GlobalUntangling << "\n";
  os << indent << "MaximumUntanglingRegions: " << this->MaximumUntanglingRegions << "\n";
  os << indent << "ShapeSweeps: " << this->ShapeSweeps << "\n";
  os << indent << "InvertedTets: " << this->InvertedTets << "\n";
  os << indent << "InvertedTetsBefore: " << this->InvertedTetsBefore << "\n";
  os << indent << "WarpUntangleSeconds: " << this->WarpUntangleSeconds << "\n";
  os << indent << "SkeletonDrift: " << this->SkeletonDrift << "\n";
  os << indent << "L2StretchMean: " << this->L2StretchMean << "\n";
  os << indent << "L2StretchMax: " << this->L2StretchMax << "\n";
  os << indent << "UnlocatedPoints: " << this->UnlocatedPoints << "\n";
  os << indent << "ClampedPoints: " << this->ClampedPoints << "\n";
  os << indent << "LargestClampedMiss: " << this->LargestClampedMiss << "\n";
  os << indent << "SourceDomainInverted: " << this->SourceDomainInverted << "\n";
  os << indent << "TargetDomainInverted: " << this->TargetDomainInverted << "\n";
  os << indent << "SourceDomainInvertedBefore: " << this->SourceDomainInvertedBefore << "\n";
  os << indent << "TargetDomainInvertedBefore: " << this->TargetDomainInvertedBefore << "\n";
  os << indent << "UntangleSeconds: " << this->UntangleSeconds << "\n";
  os << indent << "AnchorError: " << this->AnchorError << "\n";
  os << indent << "BoundaryFit: " << this->BoundaryFit << "\n";
  os << indent << "MapSeconds: " << this->MapSeconds << "\n";
}
