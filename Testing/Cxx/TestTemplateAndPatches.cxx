// SPDX-License-Identifier: AGPL-3.0-or-later
// Pipelines mesher -> template builder -> patch decomposition -> oracle (boundary mode) on real
// meshes, the user-template pass-through, and the bad input of issue 3: each must give a clear
// error and an empty output.
#include "FilterTestSupport.h"

#include "vtkCrossVolAnchorReader.h"
#include "vtkCrossVolDecompositionValidator.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolTemplateBuilder.h"
#include "vtkCrossVolTetGenMesher.h"

#include <ExactPredicates.h>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace crossvol::test;

namespace
{
using Points = std::vector<std::array<double, 3>>;

std::vector<long long> idsFrom(long long first, size_t count)
{
  std::vector<long long> ids(count);
  for (size_t k = 0; k < count; ++k)
  {
    ids[k] = first + static_cast<long long>(k);
  }
  return ids;
}

struct FilterRun
{
  std::vector<std::string> errors;
  vtkSmartPointer<vtkUnstructuredGrid> output;
};

template <typename Filter>
FilterRun run(vtkUnstructuredGrid* model, vtkUnstructuredGrid* psi)
{
  vtkNew<Filter> filter;
  filter->SetInputData(model);
  if (psi)
  {
    filter->SetTemplateData(psi);
  }
  FilterRun result;
  result.errors = updateCollectingErrors(filter);
  result.output = vtkSmartPointer<vtkUnstructuredGrid>::New();
  result.output->ShallowCopy(filter->GetOutput());
  return result;
}

FilterRun buildTemplate(vtkUnstructuredGrid* model, vtkUnstructuredGrid* userTemplate = nullptr)
{
  return run<vtkCrossVolTemplateBuilder>(model, userTemplate);
}

FilterRun decompose(vtkUnstructuredGrid* model, vtkUnstructuredGrid* psi)
{
  return run<vtkCrossVolPatchDecomposition>(model, psi);
}

/// The oracle's boundary mode; returns its violations (one string each).
std::vector<std::string> boundaryViolations(vtkUnstructuredGrid* model, vtkUnstructuredGrid* psi)
{
  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputData(model);
  validator->SetTemplateData(psi);
  validator->BoundaryOnlyOn();
  EXPECT_TRUE(updateCollectingErrors(validator).empty());
  std::vector<std::string> violations;
  for (vtkIdType i = 0; i < validator->GetNumberOfViolations(); ++i)
  {
    violations.push_back(validator->GetViolation(i));
  }
  EXPECT_GE(validator->GetNumberOfViolations(), 0) << "the oracle could not read its inputs";
  return violations;
}

long long countCells(vtkUnstructuredGrid* grid, int type)
{
  long long count = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    count += grid->GetCellType(c) == type ? 1 : 0;
  }
  return count;
}

/// Decomposes the model against the template, expects no error, every template boundary face
/// as a patch and no violation of the oracle's boundary mode. Returns the decomposed model.
vtkSmartPointer<vtkUnstructuredGrid> expectBoundaryDecomposes(
  vtkUnstructuredGrid* model, vtkUnstructuredGrid* psi, long long boundaryFaces)
{
  const FilterRun decomposed = decompose(model, psi);
  EXPECT_TRUE(decomposed.errors.empty()) << decomposed.errors.front();
  EXPECT_EQ(static_cast<long long>(domainsOf(decomposed.output, VTK_TRIANGLE).size()), boundaryFaces);
  EXPECT_NE(decomposed.output->GetFieldData()->GetArray("NumberOfSplits"), nullptr);
  const std::vector<std::string> violations = boundaryViolations(decomposed.output, psi);
  EXPECT_TRUE(violations.empty()) << violations.size() << " violations, e.g. " << violations.front();
  return decomposed.output;
}

/// A template grid with only points (AnchorId) and tets: the builder derives edges and faces.
/// Tets are oriented positively here.
vtkSmartPointer<vtkUnstructuredGrid> templateGrid(
  const Points& points, const std::vector<long long>& ids, std::vector<std::array<vtkIdType, 4>> tets)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> anchorIds;
  anchorIds->SetName("AnchorId");
  for (size_t p = 0; p < points.size(); ++p)
  {
    vtkpoints->InsertNextPoint(points[p].data());
    anchorIds->InsertNextValue(static_cast<vtkIdType>(ids[p]));
  }
  grid->SetPoints(vtkpoints);
  grid->GetPointData()->AddArray(anchorIds);
  for (auto& tet : tets)
  {
    if (crossvol::orientation(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]]) < 0)
    {
      std::swap(tet[2], tet[3]);
    }
    grid->InsertNextCell(VTK_TETRA, 4, tet.data());
  }
  return grid;
}

const Points TetrahedronCorners = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

/// tetrahedron.off (the corners above) meshed with `anchors`.
vtkSmartPointer<vtkUnstructuredGrid> tetrahedronModel(const Points& anchors, const std::vector<long long>& ids)
{
  return meshModel(readOff(meshPath("tetrahedron.off")), anchors, ids, 500);
}

/// A one-tet template on the tetrahedron's corners with the given ids.
vtkSmartPointer<vtkUnstructuredGrid> oneTetTemplate(const std::vector<long long>& ids)
{
  return templateGrid(TetrahedronCorners, ids, { { 0, 1, 2, 3 } });
}

/// The only error, which must contain every part; and the output must be empty.
void expectFailure(const FilterRun& run, std::initializer_list<const char*> parts)
{
  ASSERT_EQ(run.errors.size(), 1u);
  for (const char* part : parts)
  {
    EXPECT_NE(run.errors.front().find(part), std::string::npos)
      << "error '" << run.errors.front() << "' lacks '" << part << "'";
  }
  EXPECT_EQ(run.output->GetNumberOfCells(), 0);
  EXPECT_EQ(run.output->GetNumberOfPoints(), 0);
}

/// The anchors of a CSV file (id,x,y,z), the first `count` of them.
void readAnchorCsv(const std::string& path, size_t count, Points& positions, std::vector<long long>& ids)
{
  vtkNew<vtkCrossVolAnchorReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* anchors = reader->GetOutput();
  vtkDataArray* anchorIds = anchors->GetPointData()->GetArray("AnchorId");
  for (vtkIdType p = 0; p < anchors->GetNumberOfPoints() && positions.size() < count; ++p)
  {
    std::array<double, 3> x;
    anchors->GetPoint(p, x.data());
    positions.push_back(x);
    ids.push_back(static_cast<long long>(anchorIds->GetTuple1(p)));
  }
}

/// eight.off (genus 2) meshed with the first `count` anchors of Examples/Data/eight-12.anchors.csv.
vtkSmartPointer<vtkUnstructuredGrid> eightModel(size_t count, std::vector<long long>& ids)
{
  Points positions;
  readAnchorCsv(examplePath("eight-12.anchors.csv"), count, positions, ids);
  return meshModel(readOff(meshPath("eight.off")), positions, ids);
}
} // namespace

// ---- Pipelines ----

TEST(TemplateAndPatches, SphereWithFourAnchorsIsOneTet)
{
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
  const auto model = meshModel(sphere, farthestPoints(sphere, 4), { 0, 1, 2, 3 });

  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputData(model);
  std::vector<double> progress;
  recordProgress(builder, progress);
  const std::vector<std::string> errors = updateCollectingErrors(builder);
  ASSERT_TRUE(errors.empty()) << errors.front();
  vtkUnstructuredGrid* psi = builder->GetOutput();
  EXPECT_EQ(psi->GetNumberOfPoints(), 4);
  EXPECT_EQ(countCells(psi, VTK_TETRA), 1);
  EXPECT_EQ(countCells(psi, VTK_TRIANGLE), 4);
  EXPECT_EQ(countCells(psi, VTK_LINE), 6);
  EXPECT_EQ(countNonPositiveTets(psi), 0);
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);

  expectBoundaryDecomposes(model, psi, 4);
}

namespace
{
/// The 8 corner directions (+-1, +-1, +-1); anchor id = (x > 0) + 2 (y > 0) + 4 (z > 0).
std::array<double, 3> cornerDirection(int id)
{
  return { id & 1 ? 1.0 : -1.0, id & 2 ? 1.0 : -1.0, id & 4 ? 1.0 : -1.0 };
}

/// For each corner direction, the surface vertex farthest along it, then the centre (0,0,0) as
/// anchor 8. On cube.off these are its corners; on larger_sphere.off (an icosphere of radius 1
/// centred at the origin, whose vertices include the 8 directions exactly) the corners' radial
/// images.
Points cornerAnchorsAndCentre(vtkPolyData* surface)
{
  Points anchors;
  for (int id = 0; id < 8; ++id)
  {
    const auto d = cornerDirection(id);
    double best = -1e300;
    std::array<double, 3> chosen{};
    for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
    {
      std::array<double, 3> p;
      surface->GetPoint(v, p.data());
      const double along = p[0] * d[0] + p[1] * d[1] + p[2] * d[2];
      if (along > best)
      {
        best = along;
        chosen = p;
      }
    }
    anchors.push_back(chosen);
  }
  anchors.push_back({ 0, 0, 0 });
  return anchors;
}
} // namespace

TEST(TemplateAndPatches, CubeAndSphereShareATemplateOfEightCornersAndTheCentre)
{
  vtkSmartPointer<vtkPolyData> cube = readOff(meshPath("cube.off"));
  vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("larger_sphere.off"));
  const Points cubeAnchors = cornerAnchorsAndCentre(cube), sphereAnchors = cornerAnchorsAndCentre(sphere);
  // The data are as assumed: the cube's corners, and points of the unit sphere along them.
  for (int id = 0; id < 8; ++id)
  {
    const auto d = cornerDirection(id);
    EXPECT_EQ(cubeAnchors[id], d);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(sphereAnchors[id][k], d[k] / std::sqrt(3.0), 1e-12);
    }
  }
  const auto cubeModel = meshModel(cube, cubeAnchors, idsFrom(0, 9));
  const auto sphereModel = meshModel(sphere, sphereAnchors, idsFrom(0, 9));

  // The template comes from the first model: 8 corners triangulated (12 triangles) around the
  // centre, which lies in every Delaunay tet of these cospherical corners: 12 cells.
  const FilterRun psi = buildTemplate(cubeModel);
  ASSERT_TRUE(psi.errors.empty()) << psi.errors.front();
  EXPECT_EQ(psi.output->GetNumberOfPoints(), 9);
  EXPECT_EQ(countCells(psi.output, VTK_TETRA), 12);
  EXPECT_EQ(countNonPositiveTets(psi.output), 0);

  expectBoundaryDecomposes(cubeModel, psi.output, 12);
  expectBoundaryDecomposes(sphereModel, psi.output, 12);
}

TEST(TemplateAndPatches, UserTemplateIsVerifiedAndPassedThroughCanonically)
{
  const std::vector<long long> ids = { 8, 6, 7, 5 };
  const auto model = tetrahedronModel(TetrahedronCorners, ids);
  // The user's grid lists only the tet, with its points in an order unrelated to the ids.
  const FilterRun psi = buildTemplate(model, oneTetTemplate(ids));
  ASSERT_TRUE(psi.errors.empty()) << psi.errors.front();
  vtkUnstructuredGrid* out = psi.output;
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  EXPECT_EQ(countCells(out, VTK_TETRA), 1);
  EXPECT_EQ(countCells(out, VTK_TRIANGLE), 4);
  EXPECT_EQ(countCells(out, VTK_LINE), 6);
  EXPECT_EQ(countNonPositiveTets(out), 0);
  for (size_t k = 0; k < ids.size(); ++k)
  {
    EXPECT_EQ(anchorPosition(out, ids[k]), TetrahedronCorners[k]);
  }
  // Canonical ids: edge e (line with DomainId e) is the e-th anchor pair in sorted order.
  vtkDataArray* anchorIds = out->GetPointData()->GetArray("AnchorId");
  vtkDataArray* domain = out->GetCellData()->GetArray("DomainId");
  const std::vector<std::pair<long long, long long>> sortedPairs = { { 5, 6 }, { 5, 7 }, { 5, 8 },
    { 6, 7 }, { 6, 8 }, { 7, 8 } };
  vtkNew<vtkIdList> points;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (out->GetCellType(c) != VTK_LINE)
    {
      continue;
    }
    out->GetCellPoints(c, points);
    auto a = static_cast<long long>(anchorIds->GetTuple1(points->GetId(0)));
    auto b = static_cast<long long>(anchorIds->GetTuple1(points->GetId(1)));
    const auto e = static_cast<size_t>(domain->GetTuple1(c));
    ASSERT_LT(e, sortedPairs.size());
    EXPECT_EQ(std::make_pair(std::min(a, b), std::max(a, b)), sortedPairs[e]);
  }
  EXPECT_EQ(out->GetFieldData()->GetArray("ConvexRealization")->GetTuple1(0), 0);
}

TEST(TemplateAndPatches, TetrahedronDecomposesAgainstAUserTemplate)
{
  const std::vector<long long> ids = { 0, 1, 2, 3 };
  const auto model = tetrahedronModel(TetrahedronCorners, ids);
  const auto psi = oneTetTemplate(ids);
  const auto decomposed = expectBoundaryDecomposes(model, psi, 4);
  // The model's own points come first, unchanged.
  for (vtkIdType p = 0; p < model->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    model->GetPoint(p, a);
    decomposed->GetPoint(p, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }
}

// ---- Bad input ----

TEST(TemplateAndPatchesBadInput, AnchorIdsDifferBetweenModelAndTemplate)
{
  const auto model = tetrahedronModel(TetrahedronCorners, { 5, 6, 7, 8 });
  const auto psi = oneTetTemplate({ 5, 6, 7, 9 });
  const std::initializer_list<const char*> parts = { "anchor ids of the model and the template differ",
    "only in the model: 8; only in the template: 9" };
  expectFailure(buildTemplate(model, psi), parts);
  expectFailure(decompose(model, psi), parts);
}

TEST(TemplateAndPatchesBadInput, SurfaceAnchorNotOnTheSurface)
{
  // Anchor 3 was meant for the corner (0,0,1) but lies inside the solid.
  Points anchors = TetrahedronCorners;
  anchors[3] = { 0.1, 0.1, 0.1 };
  const auto model = tetrahedronModel(anchors, { 0, 1, 2, 3 });
  const auto psi = oneTetTemplate({ 0, 1, 2, 3 });
  expectFailure(buildTemplate(model, psi), { "anchor 3 is inside the model but on the template's boundary" });
  expectFailure(decompose(model, psi), { "anchor 3 is inside the model but on the template's boundary" });
  expectFailure(buildTemplate(model),
    { "too few surface anchors for a genus 0 boundary: the model has 3", "anchor 3 is inside the solid" });
}

TEST(TemplateAndPatchesBadInput, GenusMismatchBetweenModelAndTemplate)
{
  std::vector<long long> ids;
  const auto eight = eightModel(12, ids);
  // A genus-0 template on the same 12 anchors: a bipyramid with apexes ids[0], ids[1] around a
  // ring of the other ten.
  Points points = { { 0, 0, -1 }, { 0, 0, 1 } };
  std::vector<std::array<vtkIdType, 4>> tets;
  const vtkIdType ring = 10;
  for (vtkIdType k = 0; k < ring; ++k)
  {
    const double angle = 2 * 3.141592653589793 * static_cast<double>(k) / ring;
    points.push_back({ std::cos(angle), std::sin(angle), 0 });
    tets.push_back({ 0, 1, 2 + k, 2 + (k + 1) % ring });
  }
  const auto ball = templateGrid(points, ids, tets);
  const std::initializer_list<const char*> parts = {
    "genus mismatch: the model's boundary has genus 2, the template's boundary genus 0"
  };
  expectFailure(buildTemplate(eight, ball), parts);
  expectFailure(decompose(eight, ball), parts);
}

TEST(TemplateAndPatchesBadInput, TooFewAnchorsForGenusTwo)
{
  std::vector<long long> ids;
  const auto eight = eightModel(4, ids);
  expectFailure(buildTemplate(eight),
    { "too few surface anchors for a genus 2 boundary: the model has 4", "at least 10; add 6" });
}

TEST(TemplateAndPatchesBadInput, UserTemplateBoundaryIsNotAClosedManifold)
{
  // Seven surface anchors: the corners and three face points of the tetrahedron.
  Points anchors = TetrahedronCorners;
  anchors.insert(anchors.end(), { { 0.2, 0.3, 0 }, { 0, 0.2, 0.3 }, { 0.3, 0, 0.2 } });
  const auto model = tetrahedronModel(anchors, idsFrom(0, 7));
  // Two tets that share only anchor 3: their boundary is pinched there.
  const Points points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 },
    { 0, 0, 2 } };
  const auto pinched = templateGrid(points, idsFrom(0, 7), { { 0, 1, 2, 3 }, { 3, 4, 5, 6 } });
  const std::initializer_list<const char*> parts = { "the template's boundary is not a 2-manifold at anchor 3" };
  expectFailure(buildTemplate(model, pinched), parts);
  expectFailure(decompose(model, pinched), parts);
}

TEST(TemplateAndPatchesBadInput, MissingOrInvalidInputs)
{
  const auto model = tetrahedronModel(TetrahedronCorners, { 0, 1, 2, 3 });
  expectFailure(buildTemplate(vtkNew<vtkUnstructuredGrid>()), { "the model grid is empty" });
  // A "template" whose points carry no anchor ids.
  auto noIds = oneTetTemplate({ 0, 1, 2, 3 });
  noIds->GetPointData()->RemoveArray("AnchorId");
  expectFailure(buildTemplate(model, noIds), { "the user template is invalid", "AnchorId" });
  expectFailure(decompose(model, noIds), { "AnchorId" });
}
