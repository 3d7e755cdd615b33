// SPDX-License-Identifier: AGPL-3.0-or-later
// Image regression test: sphere.off with six anchors at its axis extremes (an octahedral layout,
// eight patches), template built from it, boundary decomposed; the patches coloured by DomainId
// with a categorical lookup table and the curves drawn as tubes, against
// Testing/Data/Baseline/TestBoundaryPatchesRendering.png.
#include "ImageTestSupport.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolTemplateBuilder.h"
#include "vtkCrossVolTetGenMesher.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellType.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnstructuredGrid.h>

#include <string>

namespace
{
/// The surface vertex farthest along each of +-x, +-y, +-z, as anchors 0..5.
vtkSmartPointer<vtkPolyData> axisAnchors(vtkPolyData* surface)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("AnchorId");
  for (int id = 0; id < 6; ++id)
  {
    const int axis = id / 2;
    const double sign = id % 2 == 0 ? 1.0 : -1.0;
    vtkIdType best = 0;
    for (vtkIdType v = 1; v < surface->GetNumberOfPoints(); ++v)
    {
      if (sign * surface->GetPoint(v)[axis] > sign * surface->GetPoint(best)[axis])
      {
        best = v;
      }
    }
    points->InsertNextPoint(surface->GetPoint(best));
    ids->InsertNextValue(id);
  }
  auto anchors = vtkSmartPointer<vtkPolyData>::New();
  anchors->SetPoints(points);
  anchors->GetPointData()->AddArray(ids);
  return anchors;
}
} // namespace

using namespace crossvol::test;

int TestBoundaryPatchesRendering(int argc, char* argv[])
{
  vtkNew<vtkCrossVolOFFReader> reader;
  const std::string surface = std::string(CROSSVOL_TEST_MESH_DIR) + "/sphere.off";
  reader->SetFileName(surface.c_str());
  reader->Update();
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetAnchorsData(axisAnchors(reader->GetOutput()));
  // Surface preserved: the picture shows sphere.off's own triangles whatever TetGen does inside.
  mesher->PreserveSurfaceOn();
  mesher->SetTargetNumberOfTets(3000);
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputConnection(mesher->GetOutputPort());
  vtkNew<vtkCrossVolPatchDecomposition> decomposition;
  decomposition->SetInputConnection(mesher->GetOutputPort());
  decomposition->SetTemplateConnection(builder->GetOutputPort());
  decomposition->Update();
  vtkUnstructuredGrid* model = decomposition->GetOutput();
  if (model->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }

  // Patch ids are template face ids: one category per template face.
  vtkNew<vtkLookupTable> categories;
  setUpCategories(
    categories, cellsOfType(builder->GetOutput(), VTK_TRIANGLE)->GetNumberOfCells(), "patch");
  vtkSmartPointer<vtkActor> patchActor = domainActor(cellsOfType(model, VTK_TRIANGLE), categories);
  // sphere.off has radius 0.5
  vtkSmartPointer<vtkActor> curves = curveActor(cellsOfType(model, VTK_LINE), 0.006);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(patchActor);
  renderer->AddActor(curves);
  renderer->SetBackground(1, 1, 1);
  renderer->ResetCamera();
  // Oblique, so that four anchors and parts of all eight patches are in view.
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->GetActiveCamera()->Zoom(1.5);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(400, 400);
  return compareWithBaseline(window, argc, argv);
}
