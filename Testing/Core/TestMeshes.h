// SPDX-License-Identifier: AGPL-3.0-or-later
// Shared helpers for core tests: real and synthetic tet meshes.
#pragma once

#include "CellComplex.h"
#include "TetMesh.h"

#include <string>
#include <vector>

namespace crossvol::test
{
/// Path of a libcgal-demo mesh extracted at configure time (e.g. "hand.off").
std::string meshPath(const std::string& name);

/// A polygon surface, read by the tests' own minimal OFF parser (independent of the production
/// reader, so that reader bugs cannot hide mesh bugs).
struct OffSurface
{
  std::vector<Vec3> points;
  std::vector<std::vector<Id>> polygons;
};
/// Throws std::runtime_error on a malformed file.
OffSurface readOffForTest(const std::string& path);
/// V - E + F, counting only points used by a polygon.
int eulerCharacteristic(const OffSurface& surface);

/// Tetrahedralizes a closed surface with TetGen directly (switches such as "pq1.414a0.001Q"),
/// turning TetGen's tets to VTK's positive orientation. Throws std::runtime_error on failure.
TetMesh tetgenMesh(const OffSurface& surface, const std::string& switches);
TetMesh tetgenMeshFromOff(const std::string& path, const std::string& switches);

/// The mesh edge ids of a closed vertex loop (consecutive vertices and the last and first joined
/// by edges), ascending: what a patch spanning the loop must have as its boundary edges.
std::vector<Id> loopEdges(const TetMesh& mesh, const std::vector<Id>& loop);
/// The total area of the given mesh faces.
double facesArea(const TetMesh& mesh, const std::vector<Id>& faces);
/// Tangles the map `points` of `mesh`: up to `count` of the `movable` vertices (every third
/// one, none next to another) are pushed through their stars, each half an edge beyond its
/// farthest neighbour. Returns the pushed vertices.
std::vector<Id> pushThroughStars(const TetMesh& mesh, const std::vector<char>& movable, int count, std::vector<Vec3>& points);
/// The unit tet (0,0,0) (1,0,0) (0,1,0) (0,0,1).
TetMesh singleTetMesh();
/// The cube [0,1]^3 split into 5 tets: four corner tets around a central one. Point id
/// x + 2 y + 4 z for corner (x, y, z); tets 0-3 are the corners 1, 2, 4, 7 (local vertex 0) with
/// their neighbours; tet 4 is the central tet (0, 3, 6, 5).
TetMesh cubeFiveTetMesh();

// ---- Templates and decomposed models (TestDecompositionValidator) ----

/// Small templates. Anchor ids are 10 * (pointCount - point index), so that sorting by anchor id
/// differs from sorting by point index and the two cannot be confused unnoticed.
TemplateComplex singleTetTemplate();
/// Two tets sharing the face (0,0,0) (1,0,0) (0,1,0), apexes at z = +1 and z = -1.
TemplateComplex twoTetTemplate();
/// The cube [0,1]^3 as 5 tets (points as in cubeFiveTetMesh).
TemplateComplex cubeFiveTetTemplate();
/// An octahedron as 4 tets around the interior edge from point 0 (0,0,-1) to point 1 (0,0,1);
/// points 2..5 are the ring (1,0,0) (0,1,0) (-1,0,0) (0,-1,0).
TemplateComplex octahedronTemplate();
/// The unit tet split 1->4 at the interior point 4 (0.25, 0.25, 0.25), an interior anchor.
TemplateComplex splitTetTemplate();
/// The cube [0,k]^3 as k^3 unit cubes of 6 Kuhn tets each (every unit cube's tets share its
/// diagonal from its lowest to its highest corner). k = 1: the Kuhn cube, 6 cells around an
/// interior edge; k >= 2 adds interior anchors and interior edges with up to 6 faces around them.
/// Point id x + (k+1) (y + (k+1) z) for the integer point (x, y, z).
TemplateComplex kuhnGridTemplate(int k);

/// The template itself as a decomposed model: its tets as the mesh, every edge a curve, every
/// face a patch, every tet its own C-poly.
ModelComplex modelOfTemplate(const TemplateComplex& psi);
/// modelOfTemplate refined by `splits` random splits (edge midpoints, face and tet centroids,
/// seeded), carrying the labels over with each SplitResult: a decomposed model of psi.
ModelComplex randomlyRefinedModel(const TemplateComplex& psi, int splits, unsigned seed);
/// modelOfTemplate refined by splitting the longest edge at its midpoint until the mesh has at
/// least `minTets` tets (shapes stay bounded, and dyadic coordinates stay exact).
ModelComplex uniformlyRefinedModel(const TemplateComplex& psi, Id minTets);

// ---- Surfaces (TestSurfaceMesh, TestTetGenMeshing) ----
} // namespace crossvol::test

#include "AnchorSet.h"
#include "TetGenMeshing.h"
#include "SurfaceMesh.h"

#include <gtest/gtest.h>

namespace crossvol::test
{
/// readOff() of a libcgal-demo mesh; records a test failure (and returns an empty surface) when
/// it cannot be read.
SurfaceMesh loadSurface(const std::string& name);
/// The axis-aligned cube [corner, corner + size]^3 as 12 outward triangles; point id
/// x + 2 y + 4 z for the corner at offsets (x, y, z) in {0, size}^3.
SurfaceMesh cubeSurface(const Vec3& corner = { 0, 0, 0 }, double size = 1.0);
/// The boundary of the positive tet (a, b, c, d), outward.
SurfaceMesh tetSurface(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
/// Both surfaces in one; points at identical positions are merged (so pieces can share
/// vertices and edges).
SurfaceMesh mergedSurface(const SurfaceMesh& first, const SurfaceMesh& second);
/// The boundary faces of `mesh`, outward, over all of its points.
SurfaceMesh boundarySurface(const TetMesh& mesh);
/// The TetGen model of `surface` with `anchors` under `options`; records a test failure when
/// meshing fails.
ModelComplex meshedModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, const MeshingOptions& options);
/// The same at about `targetTets` tets (0: TetGen's own size).
ModelComplex meshedModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, Id targetTets);
/// The 4 farthest-point anchors of `sphere` (ids 0..3) and anchor 4 at their centroid (inside
/// the straight tet of the four, where the origin may not be): four cells around an interior
/// anchor.
std::vector<Anchor> fourAnchorsAndCentre(const SurfaceMesh& sphere);
/// The sphere with fourAnchorsAndCentre meshed at 20000 target tets, its template in `psi`, and
/// fully decomposed (boundary, then volume); construction errors fail the test.
ModelComplex decomposedCentredSphere(TemplateComplex& psi);
/// Success when `text` contains `part`; the failure message shows both.
::testing::AssertionResult contains(const std::string& text, const std::string& part);
} // namespace crossvol::test
