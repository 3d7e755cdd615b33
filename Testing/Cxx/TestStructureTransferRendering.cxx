// SPDX-License-Identifier: AGPL-3.0-or-later
// Image regression test: a structure carried through the warp. The sphere with 4 anchors is
// warped into its bent copy (BentSphereWarp.h); a copy of its boundary shrunken to 0.6 about
// its centroid is transferred by vtkCrossVolStructureTransfer. Left: the source, translucent,
// with the inner surface; right: the target, translucent, with the transferred inner surface.
// The inner surfaces are coloured by their source x coordinate (the bend's axis), so that
// corresponding points have the same colour. Against
// Testing/Data/Baseline/TestStructureTransferRendering.png.
#include "BentSphereWarp.h"
#include "ImageTestSupport.h"

#include "vtkCrossVolStructureTransfer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

using namespace crossvol::test;

namespace
{
vtkSmartPointer<vtkActor> translucentActor(vtkPolyData* surface)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.55, 0.65, 0.8);
  actor->GetProperty()->SetOpacity(0.25);
  return actor;
}

/// The surface coloured by its point data "SourceX" over [low, high].
vtkSmartPointer<vtkActor> innerActor(vtkPolyData* surface, double low, double high)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("SourceX");
  mapper->SetScalarRange(low, high);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// One half of the window, looking along z (the bend is in the x-y plane), in parallel
/// projection at a common scale so that both solids are drawn at the same size.
vtkSmartPointer<vtkRenderer> view(
  vtkActor* outer, vtkActor* inner, double xMin, double xMax, double scale)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(inner);
  renderer->AddActor(outer);
  renderer->SetBackground(1, 1, 1);
  renderer->SetViewport(xMin, 0, xMax, 1);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  camera->SetParallelScale(scale);
  return renderer;
}
} // namespace

int TestStructureTransferRendering(int argc, char* argv[])
{
  BentSphereWarp pair(CROSSVOL_TEST_MESH_DIR);
  vtkSmartPointer<vtkPolyData> inner = scaledAboutCentroid(pair.sphere, 0.6);
  vtkNew<vtkDoubleArray> sourceX;
  sourceX->SetName("SourceX");
  for (vtkIdType p = 0; p < inner->GetNumberOfPoints(); ++p)
  {
    sourceX->InsertNextValue(inner->GetPoint(p)[0]);
  }
  inner->GetPointData()->AddArray(sourceX);
  vtkNew<vtkCrossVolStructureTransfer> transfer;
  transfer->SetInputData(inner);
  transfer->SetWarpConnection(pair.warp->GetOutputPort());
  transfer->Update();
  vtkPolyData* transferred = vtkPolyData::SafeDownCast(transfer->GetOutput());
  if (!transferred || transferred->GetNumberOfPoints() != inner->GetNumberOfPoints() ||
    transfer->GetUnlocatedPoints() != 0)
  {
    std::cerr << "the transfer failed or left points unlocated\n";
    return EXIT_FAILURE;
  }
  const double* range = sourceX->GetRange();
  // Half the largest extent of either solid, with a margin.
  double scale = 0;
  for (vtkPolyData* surface : { pair.sphere.GetPointer(), pair.bent.GetPointer() })
  {
    const double* b = surface->GetBounds();
    scale = std::max({ scale, 0.6 * (b[1] - b[0]), 0.6 * (b[3] - b[2]) });
  }

  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(
    view(translucentActor(pair.sphere), innerActor(inner, range[0], range[1]), 0, 0.5, scale));
  window->AddRenderer(
    view(translucentActor(pair.bent), innerActor(transferred, range[0], range[1]), 0.5, 1, scale));
  window->SetSize(500, 250);
  return compareWithBaseline(window, argc, argv);
}
