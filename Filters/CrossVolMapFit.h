// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of the map filters: how well a warped source fits its target solid (anchor
// error, boundary fit, points left outside) and the warped copy of the source grid, so that
// every warp writes the same contract (vtkCrossVolMVCWarp's output, DESIGN.md section 6).
#pragma once

#include "CellComplex.h"
#include "ClosestTriangleGrid.h"

#include <vtkNew.h>

#include <memory>
#include <vector>

class vtkGenericCell;
class vtkPolyData;
class vtkStaticCellLocator;
class vtkUnstructuredGrid;

namespace crossvol::vtkbridge
{
/// The target's solid as its boundary surface, with a closest-point locator, and as its tets, with
/// a cell locator for the inside test (a point is inside when a target tet holds it: one bin
/// walk, where ray casting against the surface, vtkSelectEnclosedPoints, cast several rays per
/// point). Measured in crossvol map on the hand with 21 anchors (2026-12-24): the thin-plate
/// spline stage 9.95 s -> 5.12 s; its outside share 0.134416 -> 0.13425 (17 of 102,339 points
/// that the rays had called outside lie in a target tet, deeper than the tolerance); the run's
/// peak memory 715 -> 775 MB with the tets' grid and locator in the MVC warp too, 724 MB now that
/// only the spline builds them (withInsideTest).
class TargetSolid
{
public:
  /// The cell locator over the tets is built only `withInsideTest` (isOutside needs it; it
  /// costs memory the size of the target's tets, which the MVC warp's untangling does not need).
  explicit TargetSolid(const TetMesh& target, bool withInsideTest = false);
  ~TargetSolid();
  TargetSolid(const TargetSolid&) = delete;
  TargetSolid& operator=(const TargetSolid&) = delete;

  /// The bounding-box diagonal of the target's points: the unit of the figures below.
  double diagonal() const { return Diagonal; }
  /// Distance from p to the boundary surface.
  double distanceToBoundary(const Vec3& p) const;
  /// The boundary surface's point closest to p, and the outward normals of the planes a point
  /// there may slide in (crossvol::SurfaceProjection, for untangling with the surface points
  /// sliding): inside a triangle its normal, so that a step in its plane needs no projection;
  /// on a side or a corner the normal of each triangle there, then their mean (the vertex
  /// normals, area-weighted, interpolated). A point on a ridge stepping in one triangle's plane
  /// towards the other triangle would be projected back onto the ridge (the eight's last
  /// boundary folds were three curve points made collinear on a target edge). Figures in
  /// Filters/Core/WarpUntangling.h.
  Vec3 closestBoundaryPoint(const Vec3& p, std::vector<Vec3>& normals) const;
  /// True when no target tet holds p and p is farther than `tolerance` from the boundary: points
  /// on the surface (a warp that fits the boundary puts them there) count as inside, whatever
  /// the location says about them. Needs the solid built `withInsideTest` (else false).
  bool isOutside(const Vec3& p, double tolerance) const;

private:
  double Diagonal = 0;
  std::vector<Vec3> VertexNormals;   ///< per target point, area-weighted (zero off the boundary)
  std::vector<Vec3> TriangleNormals; ///< per surface triangle (cell of Surface), unit
  vtkNew<vtkPolyData> Surface;
  /// The surface's points and triangles (cell ids of Surface) for the grid's closest-point
  /// queries (ClosestTriangleGrid.h: VTK's cell locator took about 36 us a query there).
  std::vector<Vec3> SurfacePoints;
  std::vector<Triangle> SurfaceTriangles;
  std::unique_ptr<ClosestTriangleGrid> Grid;
  vtkNew<vtkUnstructuredGrid> Tets;
  vtkNew<vtkStaticCellLocator> TetLocator;
  vtkNew<vtkGenericCell> Cell; ///< isOutside's scratch (the class is used from one thread)
};

/// Largest distance of a warped source anchor to the target anchor with the same id (infinite
/// when a source anchor has no target anchor).
double largestAnchorGap(const ModelComplex& source, const ModelComplex& target, const std::vector<Vec3>& warped);

/// Largest distance of a warped source boundary vertex to the target's boundary surface.
double largestBoundaryGap(const TetMesh& source, const TargetSolid& target, const std::vector<Vec3>& warped);

/// Fraction of the warped points outside the target solid (TargetSolid::isOutside).
double outsideShare(const TargetSolid& target, const std::vector<Vec3>& warped, double tolerance);

/// The source grid (same points in the same order, same cells, point and cell data) with the
/// warped positions as points and point data `SourcePosition` holding the source positions.
void writeWarpedGrid(vtkUnstructuredGrid* sourceGrid, const std::vector<Vec3>& sourcePoints,
  const std::vector<Vec3>& warped, vtkUnstructuredGrid* output);
} // namespace crossvol::vtkbridge
