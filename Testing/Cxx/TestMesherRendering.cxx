// SPDX-License-Identifier: AGPL-3.0-or-later
// Image regression test: the hand meshed with its 21 anchors, rendered as the CLI renders it
// (boundary surface with mesh edges, anchors as red spheres), against
// Testing/Data/Baseline/TestMesherRendering.png.
#include "CrossVolScene.h"
#include "ImageTestSupport.h"

#include "vtkCrossVolAnchorReader.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolTetGenMesher.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkUnstructuredGrid.h>

#include <string>

int TestMesherRendering(int argc, char* argv[])
{
  vtkNew<vtkCrossVolOFFReader> reader;
  const std::string surface = std::string(CROSSVOL_TEST_MESH_DIR) + "/hand.off";
  reader->SetFileName(surface.c_str());
  vtkNew<vtkCrossVolAnchorReader> anchors;
  const std::string anchorFile = std::string(CROSSVOL_EXAMPLE_DATA_DIR) + "/hand-21.anchors.csv";
  anchors->SetFileName(anchorFile.c_str());
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetAnchorsConnection(anchors->GetOutputPort());
  // Surface preserved and no refinement: the picture shows hand.off's own triangles, independent
  // of TetGen's interior refinement, and the test stays fast.
  mesher->PreserveSurfaceOn();
  mesher->SetRadiusEdgeRatio(0.0);
  mesher->Update();
  vtkUnstructuredGrid* model = mesher->GetOutput();
  if (model->GetNumberOfCells() == 0)
  {
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderWindow> window;
  crossvol::scene::setUpWindow(window, model, 400, 400);
  return crossvol::test::compareWithBaseline(window, argc, argv);
}
