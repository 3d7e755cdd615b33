// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolScene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkExtractCellsByType.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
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

#include <algorithm>
#include <cmath>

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

/// Range of the cell array over the tets only (other cells carry placeholder zeros).
bool tetRange(vtkUnstructuredGrid* model, vtkDataArray* values, double range[2])
{
  range[0] = VTK_DOUBLE_MAX;
  range[1] = VTK_DOUBLE_MIN;
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
  {
    const double value = values->GetTuple1(c);
    if (model->GetCellType(c) == VTK_TETRA && std::isfinite(value))
    {
      range[0] = std::min(range[0], value);
      range[1] = std::max(range[1], value);
    }
  }
  return range[0] <= range[1];
}

/// Colours the mapper by the cell array `name` of the model, blue (low) to red (high).
void colourByCells(vtkPolyDataMapper* mapper, vtkUnstructuredGrid* model, const char* name)
{
  vtkDataArray* values = model->GetCellData()->GetArray(name);
  double range[2];
  if (!values || !tetRange(model, values, range))
  {
    mapper->ScalarVisibilityOff();
    return;
  }
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.667, 0.0);
  colours->Build();
  mapper->SetLookupTable(colours);
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray(name);
  mapper->SetScalarRange(range[0], std::max(range[1], range[0] + 1e-12));
}

/// The model's boundary surface with its mesh edges: plain, or coloured by a cell array.
void addSurface(vtkRenderer* renderer, vtkUnstructuredGrid* model, const char* colourBy = nullptr)
{
  vtkNew<vtkExtractCellsByType> tetsOnly;
  tetsOnly->SetInputData(model);
  tetsOnly->AddCellType(VTK_TETRA);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(tetsOnly->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  if (colourBy)
  {
    colourByCells(mapper, model, colourBy);
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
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

/// Renders the window offscreen into a PNG file.
std::string renderToPng(vtkRenderWindow* window, const std::string& path)
{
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
  return renderToPng(window, path);
}

std::string writeMapPng(vtkUnstructuredGrid* mapped, vtkUnstructuredGrid* target, const std::string& path,
  int width, int height)
{
  if (!mapped || mapped->GetNumberOfCells() == 0 || !target || target->GetNumberOfCells() == 0)
  {
    return "nothing to render: the mapped or the target model is empty";
  }
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetSize(width, height);
  window->SetMultiSamples(0); // deterministic pixels across runs
  vtkNew<vtkRenderer> left;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  addModel(left, target);
  vtkNew<vtkRenderer> right;
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  right->SetBackground(1.0, 1.0, 1.0);
  addSurface(right, mapped, "L2Stretch");
  addAnchors(right, mapped);
  // One camera: the mapped mesh should cover the target's place exactly.
  right->SetActiveCamera(left->GetActiveCamera());
  window->AddRenderer(left);
  window->AddRenderer(right);
  return renderToPng(window, path);
}
} // namespace crossvol::scene
