// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolScene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkExtractCellsByType.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>

namespace crossvol::scene
{
namespace
{
vtkSmartPointer<vtkPolyData> anchorPoints(vtkUnstructuredGrid* model)
{
  auto anchors = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkDataArray* ids = model->GetPointData()->GetArray("AnchorId");
  for (vtkIdType p = 0; ids && p < model->GetNumberOfPoints(); ++p)
  {
    if (ids->GetTuple1(p) >= 0)
    {
      points->InsertNextPoint(model->GetPoint(p));
    }
  }
  anchors->SetPoints(points);
  return anchors;
}

void addSurface(vtkRenderer* renderer, vtkUnstructuredGrid* model)
{
  vtkNew<vtkExtractCellsByType> tetsOnly;
  tetsOnly->SetInputData(model);
  tetsOnly->AddCellType(VTK_TETRA);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(tetsOnly->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.80, 0.70);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.35, 0.32, 0.28);
  renderer->AddActor(actor);
}

void addAnchors(vtkRenderer* renderer, vtkUnstructuredGrid* model)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.012 * model->GetLength());
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(anchorPoints(model));
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->ScalingOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.1, 0.1);
  renderer->AddActor(actor);
}
} // namespace

void addModel(vtkRenderer* renderer, vtkUnstructuredGrid* model)
{
  addSurface(renderer, model);
  addAnchors(renderer, model);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  renderer->GetActiveCamera()->Zoom(1.4); // ResetCamera frames the bounding sphere: too loose
  renderer->ResetCameraClippingRange();
}

void setUpWindow(vtkRenderWindow* window, vtkUnstructuredGrid* model, int width, int height)
{
  vtkNew<vtkRenderer> renderer;
  addModel(renderer, model);
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  window->SetMultiSamples(0); // deterministic pixels across runs
}

std::string writePng(vtkUnstructuredGrid* model, const std::string& path, int width, int height)
{
  if (!model || model->GetNumberOfCells() == 0)
  {
    return "nothing to render: the model is empty";
  }
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  setUpWindow(window, model, width, height);
  window->Render();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput(window);
  image->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(image->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    return "could not write " + path;
  }
  return {};
}
} // namespace crossvol::scene
