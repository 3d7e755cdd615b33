// SPDX-License-Identifier: AGPL-3.0-or-later
// spanPatch on the Kuhn grid [0,4]^3. No sides are given: the span must find the least-area
// surface from the loop alone. The flat square inside a planar loop is the least-area surface
// spanning it (any other has at least its projection's area).
#include "FaceSetTopology.h"
#include "PatchSpan.h"
#include "PatchRegion.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace crossvol;

namespace
{
constexpr int K = 4;

Id gridPoint(int x, int y, int z)
{
  return x + (K + 1) * (y + (K + 1) * z);
}

/// The square loop [low, high]^2 at height z, counter-clockwise seen from above.
std::vector<Id> squareLoop(int low, int high, int z)
{
  std::vector<Id> loop;
  for (int x = low; x < high; ++x)
    loop.push_back(gridPoint(x, low, z));
  for (int y = low; y < high; ++y)
    loop.push_back(gridPoint(high, y, z));
  for (int x = high; x > low; --x)
    loop.push_back(gridPoint(x, high, z));
  for (int y = high; y > low; --y)
    loop.push_back(gridPoint(low, y, z));
  return loop;
}

bool onPlane(const TetMesh& mesh, Id f, double z)
{
  const Triangle& v = mesh.faceVertices(f);
  return std::all_of(v.begin(), v.end(), [&](Id w) { return mesh.point(w)[2] == z; });
}

void expectDiskBoundedBy(const TetMesh& mesh, const PatchResult& patch, const std::vector<Id>& loop)
{
  const FaceSetTopology topology = analyzeFaceSet(mesh, patch.faces);
  EXPECT_TRUE(topology.isDisk());
  EXPECT_EQ(topology.boundaryEdges, test::loopEdges(mesh, loop));
}
} // namespace

TEST(PatchSpan, TheFlatSquareSpansTheLoopAroundTheBox)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const std::vector<Id> loop = squareLoop(0, K, 2);
  const PatchResult patch = spanPatch(mesh, loop, std::vector<CutFace>(mesh.numberOfFaces(), CutFace::Cuttable));
  ASSERT_TRUE(patch.ok()) << patch.error;
  EXPECT_EQ(patch.stats.growthStrategy, SpanStrategy);
  EXPECT_EQ(patch.faces.size(), 2u * K * K);
  EXPECT_NEAR(test::facesArea(mesh, patch.faces), K * K, 1e-12);
  for (Id f : patch.faces)
  {
    EXPECT_TRUE(onPlane(mesh, f, 2)) << "face " << f;
  }
  expectDiskBoundedBy(mesh, patch, loop);
}

TEST(PatchSpan, ALoopInsideTheSolidIsSpannedByItsFlatSquare)
{
  // The interior case the span exists for: no face at the loop is on the mesh boundary, and the
  // loop's two sides are nowhere marked.
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  for (int z : { 1, 2, 3 })
  {
    const std::vector<Id> loop = squareLoop(1, 3, z);
    const PatchResult patch = spanPatch(mesh, loop, std::vector<CutFace>(mesh.numberOfFaces(), CutFace::Cuttable));
    ASSERT_TRUE(patch.ok()) << "z = " << z << ": " << patch.error;
    EXPECT_EQ(patch.faces.size(), 8u);
    EXPECT_NEAR(test::facesArea(mesh, patch.faces), 4.0, 1e-12);
    for (Id f : patch.faces)
    {
      EXPECT_TRUE(onPlane(mesh, f, z)) << "face " << f;
    }
    expectDiskBoundedBy(mesh, patch, loop);
  }
}

TEST(PatchSpan, TheLoopsDirectionDoesNotMatter)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  std::vector<Id> loop = squareLoop(1, 3, 2);
  const std::vector<CutFace> classes(mesh.numberOfFaces(), CutFace::Cuttable);
  const PatchResult forwards = spanPatch(mesh, loop, classes);
  std::reverse(loop.begin(), loop.end());
  const PatchResult backwards = spanPatch(mesh, loop, classes);
  ASSERT_TRUE(forwards.ok() && backwards.ok()) << forwards.error << " / " << backwards.error;
  EXPECT_EQ(forwards.faces, backwards.faces);
}

TEST(PatchSpan, FacesThatMayNotBeUsedMakeItGoAround)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const std::vector<Id> loop = squareLoop(0, K, 2);
  // The middle of the square, 1 <= x, y <= 3 at z = 2, may not be used; Seam and Never alike.
  for (CutFace kind : { CutFace::Never, CutFace::Seam })
  {
    std::vector<CutFace> classes(mesh.numberOfFaces(), CutFace::Cuttable);
    for (Id f = 0; f < mesh.numberOfFaces(); ++f)
    {
      const Triangle& v = mesh.faceVertices(f);
      const bool inMiddle = std::all_of(v.begin(), v.end(), [&](Id w) {
        const Vec3& p = mesh.point(w);
        return p[2] == 2 && p[0] >= 1 && p[0] <= 3 && p[1] >= 1 && p[1] <= 3;
      });
      classes[f] = inMiddle ? kind : CutFace::Cuttable;
    }
    const PatchResult patch = spanPatch(mesh, loop, classes);
    ASSERT_TRUE(patch.ok()) << patch.error;
    EXPECT_GT(test::facesArea(mesh, patch.faces), K * K + 1e-9);
    for (Id f : patch.faces)
    {
      EXPECT_EQ(classes[f], CutFace::Cuttable) << "face " << f << " may not be used";
    }
    expectDiskBoundedBy(mesh, patch, loop);
  }
}

TEST(PatchSpan, ThinLayersStillGiveTheFlatSquare)
{
  // Squash the grid in z to layers 0.01 thick (tets with dihedral angles near 0 and 180 degrees):
  // the span through the layers below costs only a little more (walls 8 * 0.01) than the square.
  TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const std::vector<Id> loop = squareLoop(1, 3, 2);
  const std::vector<CutFace> classes(mesh.numberOfFaces(), CutFace::Cuttable);
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    Vec3 p = mesh.point(v);
    p[2] = 2 + (p[2] - 2) * 0.01; // every layer is now 0.01 thick
    mesh.setPoint(v, p);
  }
  const PatchResult patch = spanPatch(mesh, loop, classes);
  ASSERT_TRUE(patch.ok()) << patch.error;
  EXPECT_NEAR(test::facesArea(mesh, patch.faces), 4.0, 1e-9);
  expectDiskBoundedBy(mesh, patch, loop);
}

TEST(PatchSpan, NoUsableFaceIsAnError)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const PatchResult patch = spanPatch(mesh, squareLoop(1, 3, 2), std::vector<CutFace>(mesh.numberOfFaces(), CutFace::Never));
  EXPECT_FALSE(patch.ok());
  EXPECT_NE(patch.error.find("avoids the faces it may not use"), std::string::npos) << patch.error;
  EXPECT_TRUE(patch.faces.empty());
}

TEST(PatchSpan, ALoopThatIsNoEdgePathIsAnError)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  std::vector<Id> loop = squareLoop(0, K, 2);
  loop.erase(loop.begin() + 1);
  loop.erase(loop.begin() + 1); // (0,0,2) -> (3,0,2) is no edge
  const PatchResult patch = spanPatch(mesh, loop, std::vector<CutFace>(mesh.numberOfFaces(), CutFace::Cuttable));
  EXPECT_NE(patch.error.find("not joined by a mesh edge"), std::string::npos) << patch.error;
}
