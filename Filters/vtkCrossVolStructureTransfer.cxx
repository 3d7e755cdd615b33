// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolStructureTransfer.h"

#include "CrossVolFieldData.h"
#include "CrossVolProgress.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPThreadLocalObject.h>
#include <vtkStaticCellLocator.h>
#include <vtkTetra.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCrossVolStructureTransfer);

namespace
{
using Point = std::array<double, 3>;

/// The warp's tets at their source positions with a locator: the piecewise-linear map from the
/// source solid to the warped positions.
class SourceTets
{
public:
  /// Reads the warp; returns what is wrong with it (empty when usable). Points are located in
  /// tets down to barycentric -tolerance.
  std::string read(vtkUnstructuredGrid* warp, double tolerance)
  {
    if (!warp || warp->GetNumberOfPoints() == 0)
    {
      return "the warp (port 1) is missing or empty";
    }
    const vtkIdType n = warp->GetNumberOfPoints();
    vtkDataArray* source = warp->GetPointData()->GetArray("SourcePosition");
    if (!source || source->GetNumberOfComponents() != 3 || source->GetNumberOfTuples() != n)
    {
      return "the warp (port 1) has no point-data array 'SourcePosition' of 3 components, one "
             "per point (the output of vtkCrossVolMVCWarp)";
    }
    vtkNew<vtkPoints> sourcePoints;
    sourcePoints->SetDataTypeToDouble();
    sourcePoints->SetNumberOfPoints(n);
    this->Source.resize(static_cast<size_t>(n));
    this->Warped.resize(static_cast<size_t>(n));
    for (vtkIdType v = 0; v < n; ++v)
    {
      source->GetTuple(v, this->Source[v].data());
      sourcePoints->SetPoint(v, this->Source[v].data());
      warp->GetPoint(v, this->Warped[v].data());
    }
    // Only the tets: the warp also carries the model's patch triangles, curve lines and anchor
    // vertices, which are not part of the solid.
    this->Grid->SetPoints(sourcePoints);
    this->Grid->Allocate(warp->GetNumberOfCells());
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < warp->GetNumberOfCells(); ++c)
    {
      if (warp->GetCellType(c) == VTK_TETRA)
      {
        warp->GetCellPoints(c, ids);
        this->Grid->InsertNextCell(VTK_TETRA, ids);
        this->Tets.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) });
      }
    }
    if (this->Tets.empty())
    {
      return "the warp (port 1) has no tetrahedra";
    }
    this->Locator->SetDataSet(this->Grid);
    this->Locator->BuildLocator();
    // The points whose barycentric coordinates are all >= -tolerance form the tet scaled by
    // 1 + 4 tolerance about its centroid, so they are within 4 tolerance times its diameter
    // (at most the grid's diagonal) of it.
    this->Tolerance = tolerance;
    this->SearchRadius = 4 * std::max(tolerance, 1e-12) * std::sqrt(this->Grid->GetLength2());
    // The tets' bounds grown by that radius: a cheap rejection of most of the locator's
    // candidates (those of the bins the point is in, about 80 per point on the test meshes).
    this->Bounds.reserve(this->Tets.size());
    for (const std::array<vtkIdType, 4>& tet : this->Tets)
    {
      std::array<double, 6> box;
      for (int axis = 0; axis < 3; ++axis)
      {
        box[2 * axis] = std::numeric_limits<double>::infinity();
        box[2 * axis + 1] = -std::numeric_limits<double>::infinity();
        for (vtkIdType v : tet)
        {
          box[2 * axis] = std::min(box[2 * axis], this->Source[v][axis] - this->SearchRadius);
          box[2 * axis + 1] = std::max(box[2 * axis + 1], this->Source[v][axis] + this->SearchRadius);
        }
      }
      this->Bounds.push_back(box);
    }
    return {};
  }

  /// Barycentric coordinates of p in tet t; false for a degenerate tet.
  bool barycentric(const double p[3], vtkIdType t, double w[4]) const
  {
    Point x[4];
    for (int k = 0; k < 4; ++k)
    {
      x[k] = this->Source[this->Tets[t][k]];
    }
    double q[3] = { p[0], p[1], p[2] };
    return vtkTetra::BarycentricCoords(q, x[0].data(), x[1].data(), x[2].data(), x[3].data(), w) != 0;
  }

  /// The tet containing p: the candidate with the largest smallest barycentric coordinate,
  /// accepted down to -tolerance (a point on a shared face or edge is in several tets, and all
  /// give the same image). -1 when none.
  vtkIdType locate(const double p[3], vtkIdList* candidates, double w[4]) const
  {
    const double r = this->SearchRadius;
    double box[6] = { p[0] - r, p[0] + r, p[1] - r, p[1] + r, p[2] - r, p[2] + r };
    this->Locator->FindCellsWithinBounds(box, candidates);
    double best = -std::numeric_limits<double>::infinity();
    vtkIdType bestTet = -1;
    for (vtkIdType k = 0; k < candidates->GetNumberOfIds(); ++k)
    {
      double c[4];
      const vtkIdType t = candidates->GetId(k);
      const std::array<double, 6>& b = this->Bounds[t];
      if (p[0] < b[0] || p[0] > b[1] || p[1] < b[2] || p[1] > b[3] || p[2] < b[4] || p[2] > b[5])
      {
        continue;
      }
      if (this->barycentric(p, t, c) && *std::min_element(c, c + 4) > best)
      {
        best = *std::min_element(c, c + 4);
        bestTet = t;
        std::copy(c, c + 4, w);
      }
    }
    return best >= -this->Tolerance ? bestTet : -1;
  }

  /// The nearest tet to p and the barycentric coordinates of its closest point to p.
  vtkIdType nearest(const double p[3], vtkGenericCell* cell, double w[4]) const
  {
    double q[3] = { p[0], p[1], p[2] };
    double closest[3];
    vtkIdType t = -1;
    int subId = 0;
    double distance2 = 0;
    this->Locator->FindClosestPoint(q, closest, cell, t, subId, distance2);
    return t >= 0 && this->barycentric(closest, t, w) ? t : -1;
  }

  /// The image of barycentric coordinates w in tet t, clamped to the tet (the closest point
  /// and the tolerance leave tiny negative coordinates).
  Point map(vtkIdType t, double w[4]) const
  {
    double sum = 0;
    for (int k = 0; k < 4; ++k)
    {
      w[k] = std::max(w[k], 0.0);
      sum += w[k];
    }
    Point image{ 0, 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        image[axis] += (w[k] / sum) * this->Warped[this->Tets[t][k]][axis];
      }
    }
    return image;
  }

private:
  // The tets and both positions are also kept in plain arrays: the per-point loop runs in
  // parallel, and only the locator's queries touch VTK data there.
  std::vector<std::array<vtkIdType, 4>> Tets;
  std::vector<Point> Source;
  std::vector<Point> Warped;
  vtkNew<vtkUnstructuredGrid> Grid; ///< the tets on Source, for the locator
  std::vector<std::array<double, 6>> Bounds; ///< per tet, grown by SearchRadius
  vtkNew<vtkStaticCellLocator> Locator;
  double Tolerance = 0;
  double SearchRadius = 0;
};

/// Maps a range of structure points (the body of the vtkSMPTools loop): the locator's queries
/// are thread-safe with one candidate list and one cell per thread.
struct TransferPoints
{
  TransferPoints(const SourceTets& tets,
    vtkPoints* input,
    bool clamp,
    std::vector<Point>& output,
    std::vector<unsigned char>& located)
    : Tets(tets)
    , Input(input)
    , Clamp(clamp)
    , Output(output)
    , Located(located)
  {
  }

  const SourceTets& Tets;
  vtkPoints* Input;
  const bool Clamp;
  std::vector<Point>& Output;
  std::vector<unsigned char>& Located;
  vtkSMPThreadLocalObject<vtkIdList> Candidates;
  vtkSMPThreadLocalObject<vtkGenericCell> Cells;

  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    vtkIdList* candidates = this->Candidates.Local();
    vtkGenericCell* cell = this->Cells.Local();
    for (vtkIdType v = begin; v < end; ++v)
    {
      double p[3];
      this->Input->GetPoint(v, p);
      double w[4];
      vtkIdType t = this->Tets.locate(p, candidates, w);
      this->Located[v] = t >= 0 ? 1 : 0;
      if (t < 0 && this->Clamp)
      {
        t = this->Tets.nearest(p, cell, w);
      }
      this->Output[v] = t >= 0 ? this->Tets.map(t, w) : Point{ p[0], p[1], p[2] };
    }
  }
  void Reduce() {}
};

/// The structure with the transferred points, SourcePosition, Located and UnlocatedPoints.
void writeTransferred(vtkPointSet* input,
  const std::vector<Point>& transferred,
  const std::vector<unsigned char>& located,
  vtkIdType unlocated,
  vtkPointSet* output)
{
  const vtkIdType n = input->GetNumberOfPoints();
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> sourcePosition;
  sourcePosition->SetName("SourcePosition");
  sourcePosition->SetNumberOfComponents(3);
  sourcePosition->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> locatedArray;
  locatedArray->SetName("Located");
  locatedArray->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    points->SetPoint(v, transferred[v].data());
    double p[3];
    input->GetPoint(v, p);
    sourcePosition->SetTypedTuple(v, p);
    locatedArray->SetValue(v, located[v]);
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(sourcePosition);
  output->GetPointData()->AddArray(locatedArray);
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  crossvol::vtkbridge::addFieldValue(fieldData, "UnlocatedPoints", unlocated);
  output->SetFieldData(fieldData);
}
} // namespace

vtkCrossVolStructureTransfer::vtkCrossVolStructureTransfer()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolStructureTransfer::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPointSet" : "vtkUnstructuredGrid");
  // Optional so that a missing input reaches RequestData and gets this filter's own message.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkCrossVolStructureTransfer::RequestDataObject(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (vtkPointSet::GetData(inputVector[0], 0))
  {
    return this->Superclass::RequestDataObject(request, inputVector, outputVector);
  }
  // Without a structure the output type is unknown; an empty polydata carries the error.
  vtkInformation* info = outputVector->GetInformationObject(0);
  if (!vtkPointSet::GetData(info))
  {
    vtkNew<vtkPolyData> empty;
    info->Set(vtkDataObject::DATA_OBJECT(), empty);
  }
  return 1;
}

int vtkCrossVolStructureTransfer::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  output->Initialize();
  this->UnlocatedPoints = 0;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Cannot transfer: the structure (port 0) is missing or has no points");
    return 1;
  }
  SourceTets tets;
  const std::string error =
    tets.read(vtkUnstructuredGrid::GetData(inputVector[1], 0), this->LocationTolerance);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot transfer: " << error);
    return 1;
  }
  this->UpdateProgress(0.1);

  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<Point> transferred(static_cast<size_t>(n));
  std::vector<unsigned char> located(static_cast<size_t>(n), 0);
  TransferPoints body(
    tets, input->GetPoints(), this->OutsidePolicy == ClampToNearestTet, transferred, located);
  // In batches, so that progress and abort are handled between the parallel loops (neither is
  // thread-safe inside them).
  const auto between = [progress = crossvol::vtkbridge::progressOf(this, 0.1, 0.95), n](
                         vtkIdType, vtkIdType last)
  { return progress(static_cast<double>(last) / static_cast<double>(n)); };
  if (!crossvol::vtkbridge::forInBatches(n, 4096, body, between))
  {
    vtkErrorMacro("Cannot transfer: aborted");
    return 1;
  }
  this->UnlocatedPoints = static_cast<vtkIdType>(std::count(located.begin(), located.end(), 0));

  writeTransferred(input, transferred, located, this->UnlocatedPoints, output);
  if (this->UnlocatedPoints > 0 && this->OutsidePolicy == ErrorOnOutside)
  {
    vtkErrorMacro("Cannot transfer " << this->UnlocatedPoints << " of " << n
                                     << " structure points: they lie in no source tet (outside the "
                                        "source solid); they keep their positions (Located = 0). "
                                        "OutsidePolicy ClampToNearestTet maps them from the "
                                        "nearest tet instead");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolStructureTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutsidePolicy: "
     << (this->OutsidePolicy == ClampToNearestTet ? "ClampToNearestTet" : "ErrorOnOutside") << "\n";
  os << indent << "LocationTolerance: " << this->LocationTolerance << "\n";
  os << indent << "UnlocatedPoints: " << this->UnlocatedPoints << "\n";
}
