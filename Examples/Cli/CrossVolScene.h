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

/// The picture of a map: on the left the target model, on the right the mapped source (the
/// warp's output) seen by the same camera, its boundary coloured by the cell data `L2Stretch`
/// (blue = least stretched tet, red = most), both with their anchors. Offscreen into a PNG file;
/// empty string on success, else the reason.
std::string writeMapPng(vtkUnstructuredGrid* mapped, vtkUnstructuredGrid* target, const std::string& path,
  int width = 1200, int height = 600);
} // namespace crossvol::scene
