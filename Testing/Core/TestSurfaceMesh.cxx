// SPDX-License-Identifier: AGPL-3.0-or-later
// SurfaceMesh: OFF reading, Euler characteristic, and the closed-manifold checks (one test per
// class of bad surface, each checking that the message names the problem and an offender).
#include "SurfaceMesh.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace crossvol
{
namespace
{
using test::cubeSurface;
using test::loadSurface;
using test::mergedSurface;
using test::tetSurface;

std::string writeTemporary(const std::string& name, const std::string& content)
{
  const std::string path = ::testing::TempDir() + "/crossvol_surface_" + name;
  std::ofstream(path) << content;
  return path;
}

/// The problems found, one string for easy matching.
std::string problemsOf(const SurfaceMesh& surface)
{
  std::string all;
  for (const std::string& problem : checkClosedManifold(surface))
  {
    all += problem + "\n";
  }
  return all;
}

// ---- OFF ----

struct MeshCounts
{
  const char* name;
  size_t points;
  size_t triangles;
  long euler;
};

class SurfaceMeshOffFiles : public ::testing::TestWithParam<MeshCounts>
{
};

TEST_P(SurfaceMeshOffFiles, ParseWithExpectedCountsAndEuler)
{
  const MeshCounts& expected = GetParam();
  SurfaceMesh surface;
  ASSERT_EQ(readOff(test::meshPath(expected.name), surface), "");
  EXPECT_EQ(surface.points.size(), expected.points);
  EXPECT_EQ(surface.triangles.size(), expected.triangles);
  EXPECT_EQ(eulerCharacteristic(surface), expected.euler);
  EXPECT_EQ(problemsOf(surface), "");

  // The tests' own independent OFF parser must see the same points and polygons.
  const test::OffSurface reference = test::readOffForTest(test::meshPath(expected.name));
  EXPECT_EQ(surface.points, reference.points);
  size_t fanTriangles = 0;
  for (const auto& polygon : reference.polygons)
  {
    fanTriangles += polygon.size() - 2;
  }
  EXPECT_EQ(surface.triangles.size(), fanTriangles);
}

// Counts from the files' headers, triangles after fan triangulation (double-torus has quads and
// larger polygons); Euler characteristics: genus 0 -> 2, genus 2 -> -2, elephant genus 3.
INSTANTIATE_TEST_SUITE_P(AllTestMeshes,
  SurfaceMeshOffFiles,
  ::testing::Values(MeshCounts{ "hand.off", 1197, 2390, 2 },
    MeshCounts{ "cube.off", 8, 12, 2 },
    MeshCounts{ "larger_sphere.off", 812, 1620, 2 },
    MeshCounts{ "eight.off", 315, 634, -2 },
    MeshCounts{ "sphere.off", 162, 320, 2 },
    MeshCounts{ "tetrahedron.off", 4, 4, 2 },
    MeshCounts{ "elephant.off", 2775, 5558, -4 },
    MeshCounts{ "double-torus-example.off", 231, 466, -2 }),
  [](const auto& info)
  {
    std::string name = info.param.name;
    name = name.substr(0, name.find('.'));
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
  });

TEST(SurfaceMeshOff, CommentsBlankLinesCountsOnHeaderAndPolygons)
{
  const std::string path = writeTemporary("quad.off",
    "# a unit square pyramid\n\nOFF 5 5 0 # counts on the header line\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n\n0.5 0.5 1 # apex\n"
    "4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n");
  SurfaceMesh surface;
  ASSERT_EQ(readOff(path, surface), "");
  ASSERT_EQ(surface.points.size(), 5u);
  EXPECT_EQ(surface.points[4], (Vec3{ 0.5, 0.5, 1 }));
  // The quad becomes two triangles fanned from its first corner, keeping its orientation.
  ASSERT_EQ(surface.triangles.size(), 6u);
  EXPECT_EQ(surface.triangles[0], (Triangle{ 0, 3, 2 }));
  EXPECT_EQ(surface.triangles[1], (Triangle{ 0, 2, 1 }));
  EXPECT_EQ(problemsOf(surface), "");
  EXPECT_EQ(eulerCharacteristic(surface), 2);
}

TEST(SurfaceMeshOff, ColouredVariantSkipsExtraFields)
{
  const std::string path = writeTemporary("coff.off",
    "COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n0 0 1 9 9 9 255\n"
    "3 1 2 3 0.5 0.5 0.5\n3 0 3 2\n3 0 1 3\n3 0 2 1\n");
  SurfaceMesh surface;
  ASSERT_EQ(readOff(path, surface), "");
  EXPECT_EQ(surface.points[3], (Vec3{ 0, 0, 1 }));
  EXPECT_EQ(surface.triangles.size(), 4u);
  EXPECT_EQ(problemsOf(surface), "");
}

struct BadOff
{
  const char* name;
  const char* content;
  const char* expected; ///< substring of the message, including the line number
};

class SurfaceMeshBadOffFiles : public ::testing::TestWithParam<BadOff>
{
};

TEST_P(SurfaceMeshBadOffFiles, AreRejectedWithLineNumber)
{
  const BadOff& bad = GetParam();
  SurfaceMesh surface = cubeSurface();
  const std::string error = readOff(writeTemporary(bad.name, bad.content), surface);
  EXPECT_TRUE(test::contains(error, bad.expected));
  EXPECT_EQ(surface.points.size(), 8u) << "a failed read must leave the surface untouched";
}

INSTANTIATE_TEST_SUITE_P(Rejected,
  SurfaceMeshBadOffFiles,
  ::testing::Values(BadOff{ "empty", "", "empty file" },
    BadOff{ "header", "OFX\n3 1 0\n", ":1: expected an OFF header, found 'OFX'" },
    BadOff{ "fourD", "4OFF\n1 0 0\n1 2 3 4\n", ":1: expected an OFF header" },
    BadOff{ "binary", "OFF BINARY\n", ":1: binary OFF" },
    BadOff{ "noCounts", "OFF\n", "expected the counts line" },
    BadOff{ "badCounts", "OFF\nthree 1 0\n", ":2: expected the counts line" },
    BadOff{ "truncatedVertices",
      "OFF\n4 1 0\n0 0 0\n1 0 0\n",
      ":4: unexpected end of file after 2 of 4 vertices" },
    BadOff{ "truncatedFaces",
      "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      ":6: unexpected end of file after 1 of 2 faces" },
    BadOff{ "nonNumeric",
      "OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n",
      ":4: vertex 1: 'abc' is not a finite number" },
    BadOff{ "trailingGarbage",
      "OFF\n3 1 0\n0 0 0\n1 0x 0\n0 1 0\n3 0 1 2\n",
      ":4: vertex 1: '0x' is not a finite number" },
    BadOff{ "nan", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", ":4: vertex 1: 'nan'" },
    BadOff{ "fieldCount",
      "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
      ":4: expected 3 coordinates for vertex 1, found 2 fields" },
    BadOff{ "indexOutOfRange",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
      ":6: face 0: vertex index '3' is not in [0, 3)" },
    BadOff{ "negativeIndex",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
      ":6: face 0: vertex index '-1'" },
    BadOff{ "twoCorners",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
      ":6: face 0: expected a corner count >= 3, found '2'" },
    BadOff{ "shortFace",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n",
      ":6: face 0: expected 4 vertex indices, found 3" }),
  [](const auto& info) { return std::string(info.param.name); });

TEST(SurfaceMeshOff, WrittenSurfacesReadBackExactly)
{
  SurfaceMesh sphere;
  ASSERT_EQ(readOff(test::meshPath("sphere.off"), sphere), "");
  // Coordinates that 6 or 15 digits would not keep.
  sphere.points[0] = { 0.1 + 1e-17 * 3, 1.0 / 3.0, -2.0 / 7.0 };
  const std::string path = ::testing::TempDir() + "/crossvol_written.off";
  ASSERT_EQ(writeOff(path, sphere), "");
  SurfaceMesh back;
  ASSERT_EQ(readOff(path, back), "");
  EXPECT_EQ(back.points, sphere.points);
  EXPECT_EQ(back.triangles, sphere.triangles);
  EXPECT_TRUE(test::contains(writeOff("/nonexistent/dir/x.off", sphere), "cannot write"));
}

TEST(SurfaceMeshOff, MissingFile)
{
  SurfaceMesh surface;
  EXPECT_TRUE(test::contains(readOff("/nonexistent/crossvol.off", surface), "cannot open"));
}

// ---- Checks: one per class of bad surface ----

TEST(SurfaceMeshCheck, ValidSurfacesPass)
{
  EXPECT_EQ(problemsOf(cubeSurface()), "");
  EXPECT_EQ(problemsOf(tetSurface({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 })), "");
  // Two disjoint closed pieces are still a closed manifold (Euler 4).
  const SurfaceMesh two = mergedSurface(cubeSurface(), cubeSurface({ 3, 0, 0 }));
  EXPECT_EQ(problemsOf(two), "");
  EXPECT_EQ(eulerCharacteristic(two), 4);
  // A reversed (inward) orientation is consistent too.
  SurfaceMesh inward = cubeSurface();
  for (Triangle& tri : inward.triangles)
  {
    std::swap(tri[1], tri[2]);
  }
  EXPECT_EQ(problemsOf(inward), "");
}

TEST(SurfaceMeshCheck, Empty)
{
  EXPECT_EQ(problemsOf(SurfaceMesh{}), "empty surface: no triangles\n");
}

TEST(SurfaceMeshCheck, NonFiniteCoordinates)
{
  SurfaceMesh cube = cubeSurface();
  cube.points[5][1] = std::numeric_limits<double>::quiet_NaN();
  cube.points[6][2] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(
    test::contains(problemsOf(cube), "non-finite coordinates: 2 points, e.g. point 5 (1, nan, 1)"));
}

TEST(SurfaceMeshCheck, IndexOutOfRange)
{
  SurfaceMesh cube = cubeSurface();
  cube.triangles[3] = { 4, 99, 6 };
  cube.triangles[7] = { -1, 7, 3 };
  const std::string problems = problemsOf(cube);
  EXPECT_TRUE(test::contains(
    problems, "point index out of range: 2 triangles, e.g. triangle 3 (4, 99, 6) with 8 points"));
  // The other checks skip those triangles instead of reading out of bounds.
  EXPECT_TRUE(test::contains(problems, "open surface"));
}

TEST(SurfaceMeshCheck, RepeatedIndexAndZeroArea)
{
  SurfaceMesh cube = cubeSurface();
  cube.triangles.push_back({ 0, 0, 1 });
  EXPECT_TRUE(test::contains(problemsOf(cube),
    "degenerate triangles: 1 triangle, e.g. triangle 12 (0, 0, 1) "
    "repeats a vertex"));

  // Point 8 on the line through 0 and 1: triangle (0, 1, 8) has zero area.
  SurfaceMesh flat = cubeSurface();
  flat.points.push_back({ 2, 0, 0 });
  flat.triangles.push_back({ 0, 1, 8 });
  EXPECT_TRUE(test::contains(problemsOf(flat),
    "degenerate triangles: 1 triangle, e.g. triangle 12 (0, 1, 8) "
    "has zero area"));
}

TEST(SurfaceMeshCheck, DuplicateTriangles)
{
  SurfaceMesh cube = cubeSurface();
  cube.triangles.push_back({ 3, 1, 0 }); // triangle 1 reversed
  EXPECT_TRUE(test::contains(problemsOf(cube),
    "duplicate triangles: 1 repeated triangle, e.g. triangles 1 and 12 on vertices (0, 1, 3)"));
}

TEST(SurfaceMeshCheck, OpenSurface)
{
  SurfaceMesh cube = cubeSurface();
  cube.triangles.erase(cube.triangles.begin()); // triangle (0, 2, 3)
  EXPECT_EQ(problemsOf(cube), "open surface: 3 boundary edges, e.g. edge (0, 2)\n");
}

TEST(SurfaceMeshCheck, NonManifoldEdgeOfTwoCubes)
{
  // The second cube touches the first along the edge x = y = 1 (points 3 and 7).
  const SurfaceMesh cubes = mergedSurface(cubeSurface(), cubeSurface({ 1, 1, 0 }));
  ASSERT_EQ(cubes.points.size(), 14u);
  EXPECT_TRUE(test::contains(problemsOf(cubes),
    "non-manifold edges: 1 edge in more than 2 triangles, e.g. edge (3, 7) in 4 triangles"));
}

TEST(SurfaceMeshCheck, NonManifoldEdgeOfFin)
{
  SurfaceMesh cube = cubeSurface();
  cube.points.push_back({ 2, 2, 0.5 });
  cube.triangles.push_back({ 3, 7, 8 });
  const std::string problems = problemsOf(cube);
  EXPECT_TRUE(test::contains(problems,
    "non-manifold edges: 1 edge in more than 2 triangles, e.g. edge (3, 7) "
    "in 3 triangles"));
  EXPECT_TRUE(test::contains(problems, "open surface: 2 boundary edges"));
}

TEST(SurfaceMeshCheck, NonManifoldVertexOfTwoTets)
{
  // Two tets touching only at the origin: every edge is fine, the origin has two fans.
  const SurfaceMesh tets =
    mergedSurface(tetSurface({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }),
      tetSurface({ 0, 0, 0 }, { 0, -1, 0 }, { -1, 0, 0 }, { 0, 0, -1 }));
  EXPECT_EQ(problemsOf(tets), "non-manifold vertices: 1 vertex, e.g. vertex 0 (2 triangle fans)\n");
}

TEST(SurfaceMeshCheck, InconsistentOrientation)
{
  SurfaceMesh cube = cubeSurface();
  std::swap(cube.triangles[4][1], cube.triangles[4][2]); // (0, 1, 5) -> (0, 5, 1)
  EXPECT_EQ(problemsOf(cube),
    "inconsistent orientation: 3 edges, e.g. edge (0, 1) traversed in the same direction by "
    "triangles 1 and 4\n");
}

TEST(SurfaceMeshEuler, CountsOnlyReferencedPoints)
{
  SurfaceMesh cube = cubeSurface();
  cube.points.push_back({ 5, 5, 5 });
  EXPECT_EQ(eulerCharacteristic(cube), 2);
  cube.triangles.erase(cube.triangles.begin());
  EXPECT_EQ(eulerCharacteristic(cube), 1); // a disk
}
} // namespace
} // namespace crossvol
