// SPDX-License-Identifier: AGPL-3.0-or-later
// Image regression test: sphere.off with its 4 farthest-point anchors and a fifth inside, at
// their centroid (four template cells around an interior anchor), meshed, boundary decomposed and
// peeled into C-polys; the C-polys drawn exploded (each moved outward from the model's centroid
// towards its own), coloured by DomainId with a categorical lookup table, with the curves on each
// C-poly's boundary as tubes, against Testing/Data/Baseline/TestCPolysRendering.png.
#include "ImageTestSupport.h"
#include "ModelTestSupport.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolTemplateBuilder.h"
#include "vtkCrossVolTetGenMesher.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataObject.h>
#include <vtkExtractCellsByType.h>
#include <vtkGeometryFilter.h>
#include <vtkIdList.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkThreshold.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace crossvol::test;

namespace
{
/// How far each C-poly moves outward, relative to the model's radius. Each C-poly here is a
/// quarter of the ball reaching to its centre, so the pieces only come apart on the screen when
/// moved by about the radius.
constexpr double ExplodeFactor = 1.3;

using Point = std::array<double, 3>;

/// The centroid of all tets (key -1) and of the tets of each DomainId: the mean of the tets'
/// vertex centroids.
std::map<vtkIdType, Point> tetCentroids(vtkUnstructuredGrid* model)
{
  std::map<vtkIdType, Point> sums;
  std::map<vtkIdType, int> counts;
  vtkDataArray* domain = model->GetCellData()->GetArray("DomainId");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
  {
    if (model->GetCellType(c) != VTK_TETRA)
    {
      continue;
    }
    model->GetCellPoints(c, ids);
    for (const vtkIdType key : { vtkIdType(-1), static_cast<vtkIdType>(domain->GetTuple1(c)) })
    {
      Point& sum = sums[key];
      for (int k = 0; k < 4; ++k)
      {
        const double* p = model->GetPoint(ids->GetId(k));
        for (int axis = 0; axis < 3; ++axis)
        {
          sum[axis] += 0.25 * p[axis];
        }
      }
      ++counts[key];
    }
  }
  for (auto& [key, sum] : sums)
  {
    vtkMath::MultiplyScalar(sum.data(), 1.0 / counts[key]);
  }
  return sums;
}

/// The model's curves (VTK_LINE cells) on the boundary of C-poly `cpoly`: those whose vertices
/// all lie on its tets (in a valid decomposition, a curve not on the C-poly touches it at an
/// anchor at most).
vtkSmartPointer<vtkPolyData> curvesOf(vtkUnstructuredGrid* model, vtkIdType cpoly)
{
  vtkDataArray* domain = model->GetCellData()->GetArray("DomainId");
  std::vector<bool> onCPoly(static_cast<size_t>(model->GetNumberOfPoints()), false);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
  {
    if (model->GetCellType(c) == VTK_TETRA && domain->GetTuple1(c) == cpoly)
    {
      model->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        onCPoly[ids->GetId(k)] = true;
      }
    }
  }
  vtkNew<vtkCellArray> lines;
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
  {
    if (model->GetCellType(c) == VTK_LINE)
    {
      model->GetCellPoints(c, ids);
      if (onCPoly[ids->GetId(0)] && onCPoly[ids->GetId(1)])
      {
        lines->InsertNextCell(ids);
      }
    }
  }
  auto curves = vtkSmartPointer<vtkPolyData>::New();
  curves->SetPoints(model->GetPoints());
  curves->SetLines(lines);
  return curves;
}

/// The outer surface of the tets of one C-poly.
vtkSmartPointer<vtkPolyData> cpolySurface(vtkAlgorithmOutput* tets, vtkIdType cpoly)
{
  vtkNew<vtkThreshold> threshold;
  threshold->SetInputConnection(tets);
  threshold->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "DomainId");
  threshold->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  threshold->SetLowerThreshold(static_cast<double>(cpoly));
  threshold->SetUpperThreshold(static_cast<double>(cpoly));
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputConnection(threshold->GetOutputPort());
  surface->Update();
  return surface->GetOutput();
}
} // namespace

int TestCPolysRendering(int argc, char* argv[])
{
  vtkNew<vtkCrossVolOFFReader> reader;
  const std::string surface = std::string(CROSSVOL_TEST_MESH_DIR) + "/sphere.off";
  reader->SetFileName(surface.c_str());
  reader->Update();
  // As TestVolumeDecomposition's FourAnchorsAndTheCentreOnASphere: anchor 4 inside the straight
  // tet of the other four (the origin may not be).
  std::vector<Point> anchors = farthestPoints(reader->GetOutput(), 4);
  Point centre{ 0, 0, 0 };
  for (const Point& a : anchors)
  {
    vtkMath::Add(centre.data(), a.data(), centre.data());
  }
  vtkMath::MultiplyScalar(centre.data(), 0.25);
  anchors.push_back(centre);
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetAnchorsData(makeAnchors(anchors, { 0, 1, 2, 3, 4 }));
  // The size FourAnchorsAndTheCentreOnASphere decomposes (about 19500 tets, 2 to 3 s here):
  // the Peeler's success still depends on the mesh, it fails at 5000 and 10000 target tets.
  mesher->SetTargetNumberOfTets(20000);
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputConnection(mesher->GetOutputPort());
  vtkNew<vtkCrossVolPatchDecomposition> patches;
  patches->SetInputConnection(mesher->GetOutputPort());
  patches->SetTemplateConnection(builder->GetOutputPort());
  vtkNew<vtkCrossVolPeeler> peeler;
  peeler->SetInputConnection(patches->GetOutputPort());
  peeler->SetTemplateConnection(builder->GetOutputPort());
  peeler->Update();
  vtkUnstructuredGrid* model = peeler->GetOutput();
  const std::set<vtkIdType> cpolys = domainsOf(model, VTK_TETRA);
  if (cpolys != std::set<vtkIdType>{ 0, 1, 2, 3 })
  {
    std::cerr << "expected the tets in C-polys 0..3, got " << cpolys.size() << " DomainId values\n";
    return EXIT_FAILURE;
  }

  const std::map<vtkIdType, Point> centroids = tetCentroids(model);
  const Point& modelCentroid = centroids.at(-1);
  double radius = 0;
  for (vtkIdType p = 0; p < model->GetNumberOfPoints(); ++p)
  {
    radius = std::max(
      radius, std::sqrt(vtkMath::Distance2BetweenPoints(model->GetPoint(p), modelCentroid.data())));
  }
  vtkNew<vtkExtractCellsByType> tets;
  tets->SetInputData(model);
  tets->AddCellType(VTK_TETRA);
  vtkNew<vtkLookupTable> categories;
  setUpCategories(categories, static_cast<vtkIdType>(cpolys.size()), "C-poly");
  vtkNew<vtkRenderer> renderer;
  for (const vtkIdType cpoly : cpolys)
  {
    Point offset;
    vtkMath::Subtract(centroids.at(cpoly).data(), modelCentroid.data(), offset.data());
    vtkMath::Normalize(offset.data());
    vtkMath::MultiplyScalar(offset.data(), ExplodeFactor * radius);

    vtkSmartPointer<vtkActor> cpolyActor =
      domainActor(cpolySurface(tets->GetOutputPort(), cpoly), categories);
    cpolyActor->SetPosition(offset.data());
    renderer->AddActor(cpolyActor);
    // sphere.off has radius 0.5
    vtkSmartPointer<vtkActor> curves = curveActor(curvesOf(model, cpoly), 0.006);
    curves->SetPosition(offset.data());
    renderer->AddActor(curves);
  }

  // Looking along the line through the midpoints of the opposite anchor edges 0-1 and 2-3: the
  // two near C-polys sit left and right, the two far ones above and below with their inner faces
  // (the interior patches) towards the camera; turned a little so that no piece hides another.
  vtkCamera* camera = renderer->GetActiveCamera();
  Point view;
  Point up;
  for (int axis = 0; axis < 3; ++axis)
  {
    view[axis] = 0.5 * (anchors[0][axis] + anchors[1][axis] - anchors[2][axis] - anchors[3][axis]);
    up[axis] = anchors[0][axis] - anchors[1][axis];
  }
  camera->SetFocalPoint(modelCentroid.data());
  camera->SetPosition(
    modelCentroid[0] + view[0], modelCentroid[1] + view[1], modelCentroid[2] + view[2]);
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  renderer->SetBackground(1, 1, 1);
  renderer->ResetCamera();
  camera->Azimuth(5);
  camera->Elevation(-20);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(1.4);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(400, 400);
  return compareWithBaseline(window, argc, argv);
}
