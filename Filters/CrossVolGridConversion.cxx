// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolGridConversion.h"

#include "TemplateBuilder.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <limits>
#include <sstream>

namespace crossvol::vtkbridge
{
namespace
{
vtkIdTypeArray* idArray(vtkDataSetAttributes* attributes, const char* name)
{
  return vtkIdTypeArray::SafeDownCast(attributes->GetArray(name));
}

vtkSmartPointer<vtkIdTypeArray> newIdArray(const char* name, vtkIdType size)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(size);
  return array;
}

/// The point's integer attribute from any numeric array (users often write AnchorId as int or
/// double); -1 where absent.
Id idValue(vtkDataArray* array, vtkIdType index)
{
  if (!array)
  {
    return InvalidId;
  }
  return static_cast<Id>(array->GetTuple1(index));
}

std::string fitsInCoreIds(vtkIdType count, const char* what)
{
  if (count > static_cast<vtkIdType>(std::numeric_limits<Id>::max()))
  {
    return std::string("too many ") + what + " for the core's 32-bit ids";
  }
  return {};
}

std::vector<Vec3> readPoints(vtkPointSet* input)
{
  std::vector<Vec3> points(static_cast<size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, points[static_cast<size_t>(i)].data());
  }
  return points;
}

void writePoints(const std::vector<Vec3>& points, vtkPointSet* output)
{
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkpoints->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    vtkpoints->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  output->SetPoints(vtkpoints);
}

/// Appends cells of one type with their DomainId values.
template <size_t N, typename Items, typename VerticesOf, typename DomainOf>
void appendCells(vtkUnstructuredGrid* output, vtkIdTypeArray* domain, int cellType,
  const Items& items, VerticesOf verticesOf, DomainOf domainOf)
{
  vtkIdType ids[N];
  for (const auto& item : items)
  {
    const auto& vertices = verticesOf(item);
    for (size_t k = 0; k < N; ++k)
    {
      ids[k] = vertices[k];
    }
    output->InsertNextCell(cellType, static_cast<vtkIdType>(N), ids);
    domain->InsertNextValue(domainOf(item));
  }
}
} // namespace

std::string readModel(vtkUnstructuredGrid* grid, ModelComplex& model)
{
  model = ModelComplex{};
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    return "the model grid is empty";
  }
  std::string error = fitsInCoreIds(grid->GetNumberOfCells(), "cells");
  if (!error.empty())
  {
    return error;
  }
  vtkDataArray* anchorArray = grid->GetPointData()->GetArray(AnchorIdArrayName);
  vtkDataArray* domainArray = grid->GetCellData()->GetArray(DomainIdArrayName);

  std::vector<Tet> tets;
  std::vector<Id> tetDomain;
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const int type = grid->GetCellType(c);
    grid->GetCellPoints(c, cellPoints);
    auto pt = [&](int k) { return static_cast<Id>(cellPoints->GetId(k)); };
    const Id domain = idValue(domainArray, c);
    switch (type)
    {
      case VTK_TETRA:
        tets.push_back({ pt(0), pt(1), pt(2), pt(3) });
        tetDomain.push_back(domain);
        break;
      case VTK_TRIANGLE:
        model.patchFaces.push_back({ { pt(0), pt(1), pt(2) }, domain });
        break;
      case VTK_LINE:
        model.curveEdges.push_back({ { pt(0), pt(1) }, domain });
        break;
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
        break; // anchors are read from AnchorId, the vertex cells are only for display
      default:
      {
        std::ostringstream message;
        message << "cell " << c << " has type " << type
                << "; a model grid holds only tetrahedra, triangles, lines and vertices";
        return message.str();
      }
    }
  }
  if (tets.empty())
  {
    return "the model grid has no tetrahedra";
  }
  error = model.mesh.build(readPoints(grid), std::move(tets));
  if (!error.empty())
  {
    return "the model's tet mesh is invalid: " + error;
  }
  model.tetDomain = std::move(tetDomain);
  model.anchorOfPoint.assign(static_cast<size_t>(grid->GetNumberOfPoints()), InvalidId);
  for (vtkIdType p = 0; anchorArray && p < grid->GetNumberOfPoints(); ++p)
  {
    const Id id = idValue(anchorArray, p);
    model.anchorOfPoint[static_cast<size_t>(p)] = id < 0 ? InvalidId : id;
  }
  return {};
}

void writeModel(const ModelComplex& model, vtkUnstructuredGrid* output)
{
  output->Initialize();
  writePoints(model.mesh.points(), output);
  const vtkIdType numberOfAnchors = static_cast<vtkIdType>(std::count_if(
    model.anchorOfPoint.begin(), model.anchorOfPoint.end(), [](Id a) { return a != InvalidId; }));
  output->Allocate(model.mesh.numberOfTets() + static_cast<vtkIdType>(model.patchFaces.size()) +
    static_cast<vtkIdType>(model.curveEdges.size()) + numberOfAnchors);

  auto domain = newIdArray(DomainIdArrayName, 0);
  appendCells<4>(output, domain, VTK_TETRA, model.mesh.tets(), [](const Tet& t) -> const Tet& { return t; },
    [&, t = Id(0)](const Tet&) mutable {
      const Id c = t < static_cast<Id>(model.tetDomain.size()) ? model.tetDomain[t] : InvalidId;
      ++t;
      return c;
    });
  appendCells<3>(output, domain, VTK_TRIANGLE, model.patchFaces,
    [](const LabeledFace& f) -> const Triangle& { return f.vertices; },
    [](const LabeledFace& f) { return f.domain; });
  appendCells<2>(output, domain, VTK_LINE, model.curveEdges,
    [](const LabeledEdge& e) -> const EdgeVertices& { return e.vertices; },
    [](const LabeledEdge& e) { return e.domain; });

  auto anchors = newIdArray(AnchorIdArrayName, model.mesh.numberOfPoints());
  for (Id p = 0; p < model.mesh.numberOfPoints(); ++p)
  {
    const Id a = p < static_cast<Id>(model.anchorOfPoint.size()) ? model.anchorOfPoint[p] : InvalidId;
    anchors->SetValue(p, a);
    if (a != InvalidId)
    {
      vtkIdType vertex = p;
      output->InsertNextCell(VTK_VERTEX, 1, &vertex);
      domain->InsertNextValue(InvalidId);
    }
  }
  output->GetPointData()->AddArray(anchors);
  output->GetCellData()->AddArray(domain);
}

std::string readTemplate(vtkUnstructuredGrid* grid, TemplateComplex& psi)
{
  psi = TemplateComplex{};
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    return "the template grid is empty";
  }
  vtkDataArray* anchorArray = grid->GetPointData()->GetArray(AnchorIdArrayName);
  if (!anchorArray)
  {
    return "the template has no point data array 'AnchorId'";
  }
  std::vector<Id> anchorIds(static_cast<size_t>(grid->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    anchorIds[static_cast<size_t>(p)] = idValue(anchorArray, p);
    if (anchorIds[static_cast<size_t>(p)] < 0)
    {
      return "template point " + std::to_string(p) + " has no anchor id: every template point is an anchor";
    }
  }
  std::vector<Tet> tets;
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const int type = grid->GetCellType(c);
    if (type == VTK_TETRA)
    {
      grid->GetCellPoints(c, cellPoints);
      tets.push_back({ static_cast<Id>(cellPoints->GetId(0)), static_cast<Id>(cellPoints->GetId(1)),
        static_cast<Id>(cellPoints->GetId(2)), static_cast<Id>(cellPoints->GetId(3)) });
    }
    else if (type == VTK_POLYHEDRON)
    {
      return "template cell " + std::to_string(c) +
        " is a polyhedron; merged polyhedral templates are not supported yet";
    }
    else if (type != VTK_LINE && type != VTK_TRIANGLE && type != VTK_VERTEX)
    {
      return "template cell " + std::to_string(c) + " has unsupported type " + std::to_string(type);
    }
  }
  if (tets.empty())
  {
    return "the template has no tetrahedra";
  }
  // Edges and faces are re-derived from the tets with canonical ids, so a template written by any
  // tool (or edited by hand) gets the same ids as one written by TemplateBuilder.
  return psi.buildFromTets(std::move(anchorIds), readPoints(grid), tets);
}

namespace
{
std::string checkModelAgainst(const TemplateComplex& psi, const ModelComplex& model)
{
  const std::string error = verifyTemplateAgainstModel(psi, model);
  return error.empty() ? error : "the model does not match the template: " + error;
}
} // namespace

std::string readModelOfTemplate(vtkUnstructuredGrid* modelGrid,
  const TemplateComplex& psi,
  ModelComplex& model)
{
  const std::string error = readModel(modelGrid, model);
  return error.empty() ? checkModelAgainst(psi, model) : error;
}

std::string readModelAndTemplate(
  vtkUnstructuredGrid* modelGrid, vtkUnstructuredGrid* templateGrid, ModelComplex& model, TemplateComplex& psi)
{
  std::string error = readModel(modelGrid, model);
  if (error.empty())
  {
    error = readTemplate(templateGrid, psi);
  }
  return error.empty() ? checkModelAgainst(psi, model) : error;
}

void writeTemplate(const TemplateComplex& psi, vtkUnstructuredGrid* output)
{
  output->Initialize();
  writePoints(psi.positions, output);
  output->Allocate(static_cast<vtkIdType>(psi.cellTets.size() + psi.faces.size() + psi.edges.size()));
  auto domain = newIdArray(DomainIdArrayName, 0);
  std::vector<Tet> tets;
  std::vector<Id> tetCell;
  for (size_t c = 0; c < psi.cellTets.size(); ++c)
  {
    for (const Id* t = psi.cellTets[c].data(); t + 3 < psi.cellTets[c].data() + psi.cellTets[c].size(); t += 4)
    {
      tets.push_back({ t[0], t[1], t[2], t[3] });
      tetCell.push_back(static_cast<Id>(c));
    }
  }
  appendCells<4>(output, domain, VTK_TETRA, tets, [](const Tet& t) -> const Tet& { return t; },
    [&, i = size_t(0)](const Tet&) mutable { return tetCell[i++]; });
  // Edges and faces are stored by anchor id; the grid needs point indices.
  auto toPoints = [&](auto anchorTuple) {
    for (auto& a : anchorTuple)
    {
      a = psi.pointOfAnchor(a);
    }
    return anchorTuple;
  };
  std::vector<Triangle> faces;
  for (const Triangle& f : psi.faces)
  {
    faces.push_back(toPoints(f));
  }
  std::vector<EdgeVertices> edges;
  for (const EdgeVertices& e : psi.edges)
  {
    edges.push_back(toPoints(e));
  }
  appendCells<3>(output, domain, VTK_TRIANGLE, faces, [](const Triangle& f) -> const Triangle& { return f; },
    [i = Id(0)](const Triangle&) mutable { return i++; });
  appendCells<2>(output, domain, VTK_LINE, edges, [](const EdgeVertices& e) -> const EdgeVertices& { return e; },
    [i = Id(0)](const EdgeVertices&) mutable { return i++; });
  auto anchors = newIdArray(AnchorIdArrayName, static_cast<vtkIdType>(psi.anchorIds.size()));
  for (size_t p = 0; p < psi.anchorIds.size(); ++p)
  {
    anchors->SetValue(static_cast<vtkIdType>(p), psi.anchorIds[p]);
  }
  output->GetPointData()->AddArray(anchors);
  output->GetCellData()->AddArray(domain);
}

std::string readSurface(vtkPolyData* input, SurfaceMesh& surface)
{
  surface = SurfaceMesh{};
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the surface is empty (no points)";
  }
  std::string error = fitsInCoreIds(input->GetNumberOfPoints(), "points");
  if (!error.empty())
  {
    return error;
  }
  surface.points = readPoints(input);
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      surface.triangles.push_back({ static_cast<Id>(pts[0]), static_cast<Id>(pts[k]), static_cast<Id>(pts[k + 1]) });
    }
  }
  auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(npts, pts);
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      // Every other triangle of a strip is reversed to keep a consistent orientation.
      const bool even = (k % 2) == 0;
      surface.triangles.push_back({ static_cast<Id>(pts[k]), static_cast<Id>(pts[even ? k + 1 : k + 2]),
        static_cast<Id>(pts[even ? k + 2 : k + 1]) });
    }
  }
  if (surface.triangles.empty())
  {
    return "the surface has no polygons";
  }
  return {};
}

std::string readAnchors(vtkDataSet* input, std::vector<Anchor>& anchors)
{
  anchors.clear();
  if (!input)
  {
    return {};
  }
  vtkDataArray* ids = input->GetPointData()->GetArray(AnchorIdArrayName);
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    Anchor anchor;
    input->GetPoint(p, anchor.position.data());
    anchor.id = ids ? idValue(ids, p) : static_cast<Id>(p);
    if (anchor.id < 0)
    {
      continue; // points without an anchor id are not anchors
    }
    anchors.push_back(anchor);
  }
  return {};
}
} // namespace crossvol::vtkbridge
