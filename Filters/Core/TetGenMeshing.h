// SPDX-License-Identifier: AGPL-3.0-or-later
// Tetrahedralizing a closed surface with TetGen so that every anchor becomes a mesh vertex.
#pragma once

#include "AnchorSet.h"
#include "CellComplex.h"
#include "SurfaceMesh.h"
#include "TetMesh.h"

#include <string>
#include <vector>

namespace crossvol
{
struct MeshingOptions
{
  double maxVolume = 0.0;      ///< TetGen `a`; 0 = no volume bound (unless targetTets is set)
  Id targetTets = 0;           ///< aim at about this many tets (overrides maxVolume); 0 = off
  double radiusEdgeRatio = 1.5; ///< TetGen `q`; 0 = no quality refinement
  bool preserveSurface = false; ///< TetGen `Y`: no Steiner points on the boundary
  /// An anchor within this distance (relative to the surface's bounding-box diagonal) of the
  /// surface is a surface anchor; farther inside the solid it is an interior anchor; outside, an error.
  /// A surface anchor this close to a surface vertex moves that vertex onto itself (so the
  /// anchor stays exact and the vertex moves by at most this distance); this close to an edge it
  /// splits the edge; otherwise it splits its nearest triangle. Values below 1e-12 act as 1e-12.
  double surfaceTolerance = 1e-6;
};

struct MeshingResult
{
  std::string error;                 ///< empty on success
  TetMesh mesh;
  std::vector<Id> anchorOfPoint;     ///< per mesh point: anchor id or InvalidId
  int tetgenPasses = 0;              ///< TetGen runs needed (target tet count calibration)
};

/// Checks the surface (closed, manifold, finite, no self-intersection via TetGen's detector,
/// because tetrahedralize() crashes on self-intersecting input), places each surface anchor as a
/// surface vertex at exactly its given position and each interior anchor as an interior vertex,
/// then runs TetGen. The input surface's points are the first points of the mesh, in order (a
/// vertex that a surface anchor took is at the anchor's position, see surfaceTolerance).
MeshingResult tetrahedralizeSurface(const SurfaceMesh& surface, const std::vector<Anchor>& anchors,
  const MeshingOptions& options, const ProgressCallback& progress = {});

/// The meshed solid as a model grid's content: mesh and anchors moved over, nothing decomposed
/// (every tet's C-poly unassigned).
ModelComplex toModel(MeshingResult&& meshed);

struct AttachResult
{
  std::string error;
  std::vector<Id> anchorOfPoint;
  Id snapped = 0;  ///< anchors snapped to an existing vertex
  Id inserted = 0; ///< anchors inserted by splitting a tet / face / edge
};

/// Attaches anchors to an existing tet mesh: an anchor within `snapTolerance` (relative to the
/// bounding-box diagonal) of a vertex takes that vertex; otherwise it is inserted at its exact
/// position by splitting the containing tet (or face / edge when it lies on one). Anchors outside
/// the mesh are an error, as are two anchors taking one vertex. On an error, the anchors before
/// the failing one stay inserted (the mesh remains valid).
AttachResult attachAnchors(TetMesh& mesh, const std::vector<Anchor>& anchors, double snapTolerance);
} // namespace crossvol
