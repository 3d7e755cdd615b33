// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolMVCWarp.h"

#include "CrossVolFieldData.h"
#include "CrossVolGridConversion.h"
#include "ExactPredicates.h"
#include "CrossVolMapScores.h"
#include "SkeletonParameterization.h"
#include "Stopwatch.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellLocator.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMeanValueCoordinatesInterpolator.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCrossVolMVCWarp);

// Vec3 arithmetic lives in namespace crossvol (Types.h); std::array does not find it by ADL.
using crossvol::operator+;
using crossvol::operator*;

namespace
{
using crossvol::Id;
using crossvol::InvalidId;
using crossvol::Vec3;

/// One model mapped onto the template's geometry.
struct DomainImage
{
  std::vector<Vec3> domain; ///< per point: its template position
  std::vector<char> mapped; ///< per point: `domain` is set
  vtkIdType inverted = 0;   ///< tets whose domain image is not positive (exact orientation)
};

std::string idText(vtkIdType id)
{
  return std::to_string(static_cast<long long>(id));
}

/// Every tet must carry a C-poly (template cell) id.
std::string checkDecomposed(const crossvol::ModelComplex& model,
  const crossvol::TemplateComplex& psi)
{
  const Id cells = static_cast<Id>(psi.cellFaces.size());
  for (Id t = 0; t < model.mesh.numberOfTets(); ++t)
  {
    const Id c = t < static_cast<Id>(model.tetDomain.size()) ? model.tetDomain[t] : InvalidId;
    if (c < 0 || c >= cells)
    {
      return "tet " + idText(t) + " has DomainId " + idText(c) + ", not a template cell (0.." +
             idText(cells - 1) + "); the model must be decomposed into C-polys (vtkCrossVolPeeler)";
    }
  }
  return {};
}

/// The skeleton by parameterizeSkeleton, every other point of C-poly c by the mean value
/// coordinates of c's boundary mesh (its patch faces, outward from c, in model coordinates).
std::string mapOntoTemplate(const crossvol::ModelComplex& model,
  const crossvol::TemplateComplex& psi,
  DomainImage& image,
  vtkAlgorithm* algorithm,
  double progressBegin,
  double progressEnd)
{
  const crossvol::TetMesh& mesh = model.mesh;
  crossvol::SkeletonParameterization skeleton = crossvol::parameterizeSkeleton(model, psi);
  if (!skeleton.error.empty())
  {
    return "cannot map the skeleton onto the template: " + skeleton.error;
  }
  image.domain = std::move(skeleton.domain);
  image.mapped = std::move(skeleton.mapped);
  image.domain.resize(static_cast<size_t>(mesh.numberOfPoints()));
  image.mapped.resize(static_cast<size_t>(mesh.numberOfPoints()), 0);

  // The C-poly of every point off the skeleton (all its tets must agree).
  std::vector<Id> cellOfPoint(static_cast<size_t>(mesh.numberOfPoints()), InvalidId);
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    for (Id v : mesh.tet(t))
    {
      if (image.mapped[v])
      {
        continue;
      }
      Id& c = cellOfPoint[v];
      if (c != InvalidId && c != model.tetDomain[t])
      {
        return "point " + idText(v) + " is off the skeleton but in C-polys " + idText(c) + " and " +
               idText(model.tetDomain[t]);
      }
      c = model.tetDomain[t];
    }
  }

  const Id cells = static_cast<Id>(psi.cellFaces.size());
  Id done = 0;
  const Id toMap = static_cast<Id>(
    std::count_if(cellOfPoint.begin(), cellOfPoint.end(), [](Id c) { return c != InvalidId; }));
  for (Id c = 0; c < cells; ++c)
  {
    std::vector<Id> interior;
    for (Id v = 0; v < mesh.numberOfPoints(); ++v)
    {
      if (cellOfPoint[v] == c)
      {
        interior.push_back(v);
      }
    }
    if (interior.empty())
    {
      continue;
    }
    // c's boundary mesh, outward from c, on local point ids.
    const std::set<Id> faces(psi.cellFaces[c].begin(), psi.cellFaces[c].end());
    std::map<Id, vtkIdType> local;
    vtkNew<vtkPoints> boundaryPoints;
    boundaryPoints->SetDataTypeToDouble();
    std::vector<Vec3> boundaryDomain;
    vtkNew<vtkIdList> triangles;
    for (const crossvol::LabeledFace& face : model.patchFaces)
    {
      if (!faces.count(face.domain))
      {
        continue;
      }
      const Id f = mesh.findFace(face.vertices[0], face.vertices[1], face.vertices[2]);
      if (f == InvalidId)
      {
        return "a patch face of template face " + idText(face.domain) +
               " is not a face of the tet mesh";
      }
      Id inside = InvalidId;
      for (Id t : mesh.faceTets(f))
      {
        if (t != InvalidId && model.tetDomain[t] == c)
        {
          inside = t;
        }
      }
      if (inside == InvalidId)
      {
        return "a patch face of template face " + idText(face.domain) + " is on no tet of C-poly " +
               idText(c);
      }
      const crossvol::Tet& tet = mesh.tet(inside);
      int opposite = 0;
      while (opposite < 4 && std::find(face.vertices.begin(), face.vertices.end(), tet[opposite]) !=
                               face.vertices.end())
      {
        ++opposite;
      }
      for (int k = 0; k < 3; ++k)
      {
        const Id v = tet[crossvol::TetFaceVertices[opposite][k]];
        if (!image.mapped[v])
        {
          return "patch point " + idText(v) + " has no template position";
        }
        auto it = local.find(v);
        if (it == local.end())
        {
          it = local.emplace(v, boundaryPoints->InsertNextPoint(mesh.point(v).data())).first;
          boundaryDomain.push_back(image.domain[v]);
        }
        triangles->InsertNextId(it->second);
      }
    }
    if (triangles->GetNumberOfIds() == 0)
    {
      return "C-poly " + idText(c) + " has interior points but no patch faces";
    }
    std::vector<double> weights(boundaryDomain.size());
    for (Id v : interior)
    {
      vtkMeanValueCoordinatesInterpolator::ComputeInterpolationWeights(
        mesh.point(v).data(), boundaryPoints, triangles, weights.data());
      Vec3 p{ 0, 0, 0 };
      double sum = 0;
      for (size_t i = 0; i < weights.size(); ++i)
      {
        p = p + weights[i] * boundaryDomain[i];
        sum += weights[i];
      }
      if (!(std::abs(sum - 1.0) < 1e-6) || !std::isfinite(p[0] + p[1] + p[2]))
      {
        return "the mean value coordinates of point " + idText(v) + " in C-poly " + idText(c) +
               " are degenerate (their sum is " + std::to_string(sum) + ")";
      }
      image.domain[v] = p;
      image.mapped[v] = 1;
      if (++done % 1024 == 0)
      {
        algorithm->UpdateProgress(progressBegin + (progressEnd - progressBegin) *
                                                    static_cast<double>(done) /
                                                    static_cast<double>(std::max<Id>(toMap, 1)));
        if (algorithm->CheckAbort())
        {
          return "aborted";
        }
      }
    }
  }
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const crossvol::Tet& tet = mesh.tet(t);
    image.inverted +=
      crossvol::orientation(
        image.domain[tet[0]], image.domain[tet[1]], image.domain[tet[2]], image.domain[tet[3]]) <= 0
        ? 1
        : 0;
  }
  algorithm->UpdateProgress(progressEnd);
  return {};
}

double boundingBoxDiagonal(const crossvol::TetMesh& mesh)
{
  Vec3 low{ std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  Vec3 high = -1.0 * low;
  for (const Vec3& p : mesh.points())
  {
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], p[k]);
      high[k] = std::max(high[k], p[k]);
    }
  }
  return crossvol::distance(low, high);
}

/// Barycentric coordinates of p in tet (a, b, c, d); false for a tet of non-positive volume.
bool barycentric(const Vec3& p,
  const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  const Vec3& d,
  double w[4])
{
  const double volume = crossvol::signedVolume(a, b, c, d);
  if (!(volume > 0))
  {
    return false;
  }
  // With p equal to a corner these are exactly (1, 0, 0, 0) in some order.
  w[0] = crossvol::signedVolume(p, b, c, d) / volume;
  w[1] = crossvol::signedVolume(a, p, c, d) / volume;
  w[2] = crossvol::signedVolume(a, b, p, d) / volume;
  w[3] = crossvol::signedVolume(a, b, c, p) / volume;
  return true;
}

/// Reads and checks both models against the template, and maps each onto it.
std::string prepareModels(vtkUnstructuredGrid* const grids[3],
  crossvol::ModelComplex& source,
  crossvol::ModelComplex& target,
  DomainImage& sourceImage,
  DomainImage& targetImage,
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
  crossvol::TemplateComplex psi;
  crossvol::ModelComplex* models[2] = { &source, &target };
  DomainImage* images[2] = { &sourceImage, &targetImage };
  const char* names[2] = { "the source model: ", "the target model: " };
  for (int m = 0; m < 2; ++m)
  {
    std::string error =
      crossvol::vtkbridge::readModelAndTemplate(grids[m], grids[2], *models[m], psi);
    if (error.empty())
    {
      error = checkDecomposed(*models[m], psi);
    }
    if (error.empty())
    {
      error = mapOntoTemplate(*models[m], psi, *images[m], algorithm, 0.3 * m, 0.3 * (m + 1));
    }
    if (!error.empty())
    {
      return names[m] + error;
    }
  }
  return {};
}

/// The target's domain image (its tets on the template positions) with a locator, and the
/// location of a template position in it.
class DomainImageLocator
{
public:
  DomainImageLocator(const crossvol::ModelComplex& target,
    const DomainImage& image,
    double tolerance)
    : Target(target)
    , Image(image)
    , Tolerance(tolerance)
  {
    const crossvol::TetMesh& mesh = target.mesh;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(mesh.numberOfPoints());
    for (Id v = 0; v < mesh.numberOfPoints(); ++v)
    {
      points->SetPoint(v, image.domain[v].data());
    }
    this->Grid->SetPoints(points);
    this->Grid->Allocate(mesh.numberOfTets());
    for (const crossvol::Tet& tet : mesh.tets())
    {
      const vtkIdType ids[4] = { tet[0], tet[1], tet[2], tet[3] };
      this->Grid->InsertNextCell(VTK_TETRA, 4, ids);
    }
    this->Locator->SetDataSet(this->Grid);
    this->Locator->BuildLocator();
    this->SearchRadius = 1e-9 * std::sqrt(this->Grid->GetLength2());
  }

  /// The target position of template position d, searching the tets of the given C-polys: the
  /// candidate tet with the largest smallest barycentric coordinate, accepted down to
  /// -Tolerance, its coordinates clamped to the tet. False when no tet takes it.
  bool map(const Vec3& d, const std::set<Id>& cpolys, Vec3& mapped)
  {
    const double r = this->SearchRadius;
    double box[6] = { d[0] - r, d[0] + r, d[1] - r, d[1] + r, d[2] - r, d[2] + r };
    this->Locator->FindCellsWithinBounds(box, this->Candidates);
    double best = -std::numeric_limits<double>::infinity();
    double bestWeights[4] = { 0, 0, 0, 0 };
    Id bestTet = InvalidId;
    for (vtkIdType k = 0; k < this->Candidates->GetNumberOfIds(); ++k)
    {
      const Id t = static_cast<Id>(this->Candidates->GetId(k));
      if (!cpolys.count(this->Target.tetDomain[t]))
      {
        continue;
      }
      const crossvol::Tet& tet = this->Target.mesh.tet(t);
      double w[4];
      if (barycentric(d,
            this->Image.domain[tet[0]],
            this->Image.domain[tet[1]],
            this->Image.domain[tet[2]],
            this->Image.domain[tet[3]],
            w) &&
          *std::min_element(w, w + 4) > best)
      {
        best = *std::min_element(w, w + 4);
        bestTet = t;
        std::copy(w, w + 4, bestWeights);
      }
    }
    if (bestTet == InvalidId || best < -this->Tolerance)
    {
      return false;
    }
    double sum = 0;
    for (double& w : bestWeights)
    {
      w = std::max(w, 0.0);
      sum += w;
    }
    const crossvol::Tet& tet = this->Target.mesh.tet(bestTet);
    mapped = { 0, 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      mapped = mapped + (bestWeights[k] / sum) * this->Target.mesh.point(tet[k]);
    }
    return true;
  }

private:
  const crossvol::ModelComplex& Target;
  const DomainImage& Image;
  const double Tolerance;
  double SearchRadius = 0;
  vtkNew<vtkUnstructuredGrid> Grid;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkIdList> Candidates;
};

/// Writes the source grid with the warped points and SourcePosition.
void writeWarped(vtkUnstructuredGrid* sourceGrid,
  const std::vector<Vec3>& sourcePoints,
  const std::vector<Vec3>& warped,
  vtkUnstructuredGrid* output)
{
  const vtkIdType n = static_cast<vtkIdType>(warped.size());
  output->CopyStructure(sourceGrid);
  output->GetPointData()->PassData(sourceGrid->GetPointData());
  output->GetCellData()->PassData(sourceGrid->GetCellData());
  vtkNew<vtkPoints> warpedPoints;
  warpedPoints->SetDataTypeToDouble();
  warpedPoints->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> sourcePosition;
  sourcePosition->SetName("SourcePosition");
  sourcePosition->SetNumberOfComponents(3);
  sourcePosition->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    warpedPoints->SetPoint(v, warped[v].data());
    sourcePosition->SetTypedTuple(v, sourcePoints[v].data());
  }
  output->SetPoints(warpedPoints);
  output->GetPointData()->AddArray(sourcePosition);
}

/// Largest distance of a warped source anchor to the target anchor of the same id.
double largestAnchorGap(const crossvol::ModelComplex& source,
  const crossvol::ModelComplex& target,
  const std::vector<Vec3>& warped)
{
  std::map<Id, Id> targetAnchor;
  for (Id v = 0; v < target.mesh.numberOfPoints(); ++v)
  {
    if (target.anchorOfPoint[v] != InvalidId)
    {
      targetAnchor[target.anchorOfPoint[v]] = v;
    }
  }
  double gap = 0;
  for (size_t v = 0; v < warped.size(); ++v)
  {
    const Id a = source.anchorOfPoint[v];
    if (a != InvalidId)
    {
      const auto it = targetAnchor.find(a);
      gap = std::max(gap,
        it == targetAnchor.end() ? std::numeric_limits<double>::infinity()
                                 : crossvol::distance(warped[v], target.mesh.point(it->second)));
    }
  }
  return gap;
}

/// Largest distance of a warped source boundary point to the target's boundary triangles.
double largestBoundaryGap(const crossvol::TetMesh& sourceMesh,
  const crossvol::TetMesh& targetMesh,
  const std::vector<Vec3>& warped)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(targetMesh.numberOfPoints());
  for (Id v = 0; v < targetMesh.numberOfPoints(); ++v)
  {
    points->SetPoint(v, targetMesh.point(v).data());
  }
  vtkNew<vtkCellArray> triangles;
  for (Id f : targetMesh.boundaryFaces())
  {
    const crossvol::Triangle tri = targetMesh.orientedBoundaryFace(f);
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  double gap = 0;
  for (Id v : sourceMesh.boundaryVertices())
  {
    double closest[3];
    vtkIdType cell = -1;
    int subId = 0;
    double distance2 = 0;
    locator->FindClosestPoint(warped[v].data(), closest, cell, subId, distance2);
    gap = std::max(gap, std::sqrt(distance2));
  }
  return gap;
}
} // namespace

vtkCrossVolMVCWarp::vtkCrossVolMVCWarp()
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
  this->UnlocatedPoints = 0;
  this->SourceDomainInverted = 0;
  this->TargetDomainInverted = 0;
  this->AnchorError = 0;
  this->BoundaryFit = 0;
  this->MapSeconds = 0;

  vtkUnstructuredGrid* const grids[3] = { vtkUnstructuredGrid::GetData(inputVector[0]),
    vtkUnstructuredGrid::GetData(inputVector[1]),
    vtkUnstructuredGrid::GetData(inputVector[2]) };
  crossvol::ModelComplex source;
  crossvol::ModelComplex target;
  DomainImage sourceImage;
  DomainImage targetImage;
  const std::string error = prepareModels(grids, source, target, sourceImage, targetImage, this);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot warp: " << error);
    return 1;
  }
  this->SourceDomainInverted = sourceImage.inverted;
  this->TargetDomainInverted = targetImage.inverted;
  if (targetImage.inverted > 0)
  {
    vtkWarningMacro("The target's domain image has "
                    << targetImage.inverted
                    << " inverted or degenerate tets: locations near them are "
                       "ambiguous (no untangling yet)");
  }

  // Locate every source point in the target's domain image, within its C-polys.
  DomainImageLocator locator(target, targetImage, this->LocationTolerance);
  const crossvol::TetMesh& sourceMesh = source.mesh;
  const Id n = sourceMesh.numberOfPoints();
  std::vector<Vec3> warped(sourceMesh.points());
  for (Id v = 0; v < n; ++v)
  {
    if (v % 1024 == 0)
    {
      this->UpdateProgress(0.6 + 0.3 * static_cast<double>(v) / static_cast<double>(n));
      if (this->CheckAbort())
      {
        vtkErrorMacro("Cannot warp: aborted");
        return 1;
      }
    }
    std::set<Id> cpolys;
    for (Id t : sourceMesh.vertexTets(v))
    {
      cpolys.insert(source.tetDomain[t]);
    }
    // A point of no tet has no template position.
    if (!sourceImage.mapped[v] || !locator.map(sourceImage.domain[v], cpolys, warped[v]))
    {
      ++this->UnlocatedPoints;
    }
  }

  writeWarped(grids[0], sourceMesh.points(), warped, output);
  const crossvol::MapQuality scores = bridge::addMapScores(output, sourceMesh.points(), warped);
  this->InvertedTets = scores.invertedTets;
  this->L2StretchMean = scores.l2StretchMean;
  this->L2StretchMax = scores.l2StretchMax;
  const double diagonal = boundingBoxDiagonal(target.mesh);
  this->AnchorError = largestAnchorGap(source, target, warped) / diagonal;
  this->BoundaryFit = largestBoundaryGap(sourceMesh, target.mesh, warped) / diagonal;

  this->MapSeconds = watch.seconds();
  vtkNew<vtkFieldData> fieldData;
  bridge::addFieldValue(fieldData, "InvertedTets", this->InvertedTets);
  bridge::addFieldValue(fieldData, "AnchorError", this->AnchorError);
  bridge::addFieldValue(fieldData, "UnlocatedPoints", this->UnlocatedPoints);
  bridge::addFieldValue(fieldData, "BoundaryFit", this->BoundaryFit);
  bridge::addFieldValue(fieldData, "SourceDomainInverted", this->SourceDomainInverted);
  bridge::addFieldValue(fieldData, "TargetDomainInverted", this->TargetDomainInverted);
  bridge::addFieldValue(fieldData, "L2StretchMean", this->L2StretchMean);
  bridge::addFieldValue(fieldData, "L2StretchMax", this->L2StretchMax);
  bridge::addFieldValue(fieldData, "MapSeconds", this->MapSeconds);
  output->SetFieldData(fieldData);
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
  os << indent << "InvertedTets: " << this->InvertedTets << "\n";
  os << indent << "L2StretchMean: " << this->L2StretchMean << "\n";
  os << indent << "L2StretchMax: " << this->L2StretchMax << "\n";
  os << indent << "UnlocatedPoints: " << this->UnlocatedPoints << "\n";
  os << indent << "SourceDomainInverted: " << this->SourceDomainInverted << "\n";
  os << indent << "TargetDomainInverted: " << this->TargetDomainInverted << "\n";
  os << indent << "AnchorError: " << this->AnchorError << "\n";
  os << indent << "BoundaryFit: " << this->BoundaryFit << "\n";
  os << indent << "MapSeconds: " << this->MapSeconds << "\n";
}
