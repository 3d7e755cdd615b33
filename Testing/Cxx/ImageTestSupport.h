// SPDX-License-Identifier: AGPL-3.0-or-later
// The end of every image regression test: render, compare with the baseline named after the test
// (vtk_add_test_cxx passes it with -V), optionally go interactive (-I), and turn the verdict into
// the exit code.
#pragma once

#include <vtkNew.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <cstdlib>

namespace crossvol::test
{
inline int compareWithBaseline(vtkRenderWindow* window, int argc, char* argv[])
{
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
} // namespace crossvol::test
