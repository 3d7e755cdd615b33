// SPDX-License-Identifier: AGPL-3.0-or-later
// The standard picture of a CrossVol model: its boundary surface (with mesh edges) and its anchors
// as spheres. Used by the CLI's --png option and by the image regression tests, so the picture a
// user gets is the one the tests check.
#pragma once

#include <string>

class vtkRenderer;
class vtkRenderWindow;
class vtkUnstructuredGrid;

namespace crossvol::scene
{
/// Adds the model's boundary surface and anchor spheres to the renderer and frames the camera.
void addModel(vtkRenderer* renderer, vtkUnstructuredGrid* model);

/// A window of the given size holding one renderer with the model (offscreen when requested).
void setUpWindow(vtkRenderWindow* window, vtkUnstructuredGrid* model, int width, int height);

/// Renders the model offscreen into a PNG file. Empty string on success, else the reason.
std::string writePng(vtkUnstructuredGrid* model, const std::string& path, int width = 800, int height = 600);
} // namespace crossvol::scene
