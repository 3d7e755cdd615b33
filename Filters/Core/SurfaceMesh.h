// SPDX-License-Identifier: AGPL-3.0-or-later
// A triangle surface (the input of meshing) and the checks a solid's boundary must pass.
#pragma once

#include "Types.h"

#include <string>
#include <vector>

namespace crossvol
{
struct SurfaceMesh
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

/// Problems that make a surface unusable as the boundary of a solid: empty, non-finite
/// coordinates, degenerate or repeated triangles, open (boundary edges), non-manifold edges or
/// vertices, inconsistent orientation. Each message names the offending entity and counts the rest.
/// Self-intersection is not checked here (see TetGenMeshing: TetGen's detector does that).
std::vector<std::string> checkClosedManifold(const SurfaceMesh& surface);

/// V - E + F over the triangles' vertices (unreferenced points are not counted).
long eulerCharacteristic(const SurfaceMesh& surface);

/// Parses OFF text (OFF header, optional comments, polygons fan-triangulated). Returns an empty
/// string on success, else a message with the line number.
std::string readOff(const std::string& path, SurfaceMesh& surface);

/// Writes the surface as OFF with coordinates that read back exactly (so anchors placed on its
/// vertices stay on them). Empty string on success, else why not.
std::string writeOff(const std::string& path, const SurfaceMesh& surface);
} // namespace crossvol
