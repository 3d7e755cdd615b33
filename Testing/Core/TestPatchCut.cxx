// SPDX-License-Identifier: AGPL-3.0-or-later
// cutPatch on the Kuhn grid [0,4]^3: the loop of grid edges around the box at height z = 2 with the
// boundary above it as one side and below it as the other. The least-area cut is the flat square
// z = 2 (area 16, 32 triangles); any other surface spanning the loop is larger, since its area is
// at least its projection onto the square.
#include "FaceSetTopology.h"
#include "PatchCut.h"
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

/// The square loop around the box at height z, counter-clockwise seen from above.
std::vector<Id> loopAtHeight(int z)
{
  std::vector<Id> loop;
  for (int x = 0; x < K; ++x)
    loop.push_back(gridPoint(x, 0, z));
  for (int y = 0; y < K; ++y)
    loop.push_back(gridPoint(K, y, z));
  for (int x = K; x > 0; --x)
    loop.push_back(gridPoint(x, K, z));
  for (int y = K; y > 0; --y)
    loop.push_back(gridPoint(0, y, z));
  return loop;
}

double faceCentroidZ(const TetMesh& mesh, Id f)
{
  double z = 0;
  for (Id v : mesh.faceVertices(f))
    z += mesh.point(v)[2] / 3;
  return z;
}

/// Every face may be cut; the tets on the boundary above z are sources, below it sinks.
PatchCutInput sidesAboveAndBelow(const TetMesh& mesh, double z)
{
  PatchCutInput input;
  input.faces.assign(mesh.numberOfFaces(), CutFace::Cuttable);
  input.tets.assign(mesh.numberOfTets(), CutSide::Free);
  for (Id f : mesh.boundaryFaces())
  {
    const double c = faceCentroidZ(mesh, f);
    if (c != z)
    {
      input.tets[mesh.faceTets(f)[0]] = c > z ? CutSide::Source : CutSide::Sink;
    }
  }
  return input;
}

} // namespace

TEST(PatchCut, TheFlatSquareSpansTheLoopAroundTheBox)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const std::vector<Id> loop = loopAtHeight(2);
  const PatchResult patch = cutPatch(mesh, loop, sidesAboveAndBelow(mesh, 2));
  ASSERT_TRUE(patch.ok()) << patch.error;
  EXPECT_EQ(patch.stats.growthStrategy, CutStrategy);
  EXPECT_EQ(patch.faces.size(), 2u * K * K);
  EXPECT_NEAR(test::facesArea(mesh, patch.faces), K * K, 1e-12);
  for (Id f : patch.faces)
  {
    EXPECT_EQ(faceCentroidZ(mesh, f), 2.0);
  }
  const FaceSetTopology topology = analyzeFaceSet(mesh, patch.faces);
  EXPECT_TRUE(topology.isDisk());
  EXPECT_EQ(topology.boundaryEdges, test::loopEdges(mesh, loop));
}

TEST(PatchCut, FacesThatMayNotBeCutMakeItGoAround)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const std::vector<Id> loop = loopAtHeight(2);
  PatchCutInput input = sidesAboveAndBelow(mesh, 2);
  // The middle of the square, 1 < x, y < 3 at z = 2, is forbidden.
  std::vector<char> forbidden(mesh.numberOfFaces(), 0);
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const Triangle& v = mesh.faceVertices(f);
    const bool inMiddle = std::all_of(v.begin(), v.end(), [&](Id w) {
      const Vec3& p = mesh.point(w);
      return p[2] == 2 && p[0] >= 1 && p[0] <= 3 && p[1] >= 1 && p[1] <= 3;
    });
    if (inMiddle)
    {
      input.faces[f] = CutFace::Never;
      forbidden[f] = 1;
    }
  }
  const PatchResult patch = cutPatch(mesh, loop, input);
  ASSERT_TRUE(patch.ok()) << patch.error;
  EXPECT_GT(test::facesArea(mesh, patch.faces), K * K + 1e-9);
  for (Id f : patch.faces)
  {
    EXPECT_FALSE(forbidden[f]) << "face " << f << " may not be cut";
  }
  const FaceSetTopology topology = analyzeFaceSet(mesh, patch.faces);
  EXPECT_TRUE(topology.isDisk());
  EXPECT_EQ(topology.boundaryEdges, test::loopEdges(mesh, loop));
}

TEST(PatchCut, SidesJoinedOutsideTheAllowedFacesAreAnError)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  PatchCutInput input = sidesAboveAndBelow(mesh, 2);
  input.faces.assign(mesh.numberOfFaces(), CutFace::Never);
  const PatchResult patch = cutPatch(mesh, loopAtHeight(2), input);
  EXPECT_FALSE(patch.ok());
  EXPECT_NE(patch.error.find("joined"), std::string::npos) << patch.error;
  EXPECT_TRUE(patch.faces.empty());
}

TEST(PatchCut, SidesThatDoNotMatchTheLoopGiveNoDisk)
{
  // Seeds split at z = 3 but the loop at z = 2: the cut (at z = 3) is not bounded by the loop.
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  const PatchResult patch = cutPatch(mesh, loopAtHeight(2), sidesAboveAndBelow(mesh, 3));
  EXPECT_FALSE(patch.ok());
  EXPECT_NE(patch.error.find("no disk bounded by the loop"), std::string::npos) << patch.error;
}

TEST(PatchCut, ALoopThatIsNoEdgePathIsAnError)
{
  const TetMesh mesh = test::modelOfTemplate(test::kuhnGridTemplate(K)).mesh;
  std::vector<Id> loop = loopAtHeight(2);
  loop.erase(loop.begin() + 1);
  loop.erase(loop.begin() + 1); // (0,0,2) -> (3,0,2) is no edge
  const PatchResult patch = cutPatch(mesh, loop, sidesAboveAndBelow(mesh, 2));
  EXPECT_NE(patch.error.find("not joined by a mesh edge"), std::string::npos) << patch.error;
}
