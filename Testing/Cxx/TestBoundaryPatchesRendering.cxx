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
#include <vtkExtractCellsByType.h>
#include <vtkGeometryFilter.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVariant.h>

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

/// One distinct colour per patch id (a fixed qualitative palette, cycled), so that neighbouring
/// patches differ and the picture does not depend on a colour-map range.
void setUpCategories(vtkLookupTable* table, vtkIdType categories)
{
  static const double Palette[10][3] = { { 0.12, 0.47, 0.71 }, { 1.00, 0.50, 0.05 },
    { 0.17, 0.63, 0.17 }, { 0.84, 0.15, 0.16 }, { 0.58, 0.40, 0.74 }, { 0.55, 0.34, 0.29 },
    { 0.89, 0.47, 0.76 }, { 0.50, 0.50, 0.50 }, { 0.74, 0.74, 0.13 }, { 0.09, 0.75, 0.81 } };
  table->IndexedLookupOn();
  table->SetNumberOfTableValues(categories);
  for (vtkIdType id = 0; id < categories; ++id)
  {
    const double* rgb = Palette[id % 10];
    table->SetTableValue(id, rgb[0], rgb[1], rgb[2]);
    table->SetAnnotation(vtkVariant(id), "patch " + std::to_string(id));
  }
}

/// The model's cells of one type as polydata.
vtkSmartPointer<vtkPolyData> cellsOfType(vtkUnstructuredGrid* model, int type)
{
  vtkNew<vtkExtractCellsByType> extract;
  extract->SetInputData(model);
  extract->AddCellType(type);
  vtkNew<vtkGeometryFilter> geometry;
  geometry->SetInputConnection(extract->GetOutputPort());
  geometry->Update();
  return geometry->GetOutput();
}
} // namespace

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
  setUpCategories(categories, cellsOfType(builder->GetOutput(), VTK_TRIANGLE)->GetNumberOfCells());
  vtkNew<vtkPolyDataMapper> patchMapper;
  patchMapper->SetInputData(cellsOfType(model, VTK_TRIANGLE));
  patchMapper->SetScalarModeToUseCellFieldData();
  patchMapper->SelectColorArray("DomainId");
  patchMapper->SetLookupTable(categories);
  patchMapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> patchActor;
  patchActor->SetMapper(patchMapper);

  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(cellsOfType(model, VTK_LINE));
  tubes->SetRadius(0.006); // sphere.off has radius 0.5
  tubes->SetNumberOfSides(8);
  vtkNew<vtkPolyDataMapper> curveMapper;
  curveMapper->SetInputConnection(tubes->GetOutputPort());
  curveMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> curveActor;
  curveActor->SetMapper(curveMapper);
  curveActor->GetProperty()->SetColor(0.05, 0.05, 0.05);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(patchActor);
  renderer->AddActor(curveActor);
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
  return crossvol::test::compareWithBaseline(window, argc, argv);
}
