// SPDX-License-Identifier: AGPL-3.0-or-later
// TetMesh: adjacency derived by build() on synthetic and TetGen meshes, validation of bad input,
// and local splits checked against a rebuild from scratch, geometry and label inheritance.
#include "ExactPredicates.h"
#include "TestMeshes.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <map>
#include <numeric>
#include <random>

namespace
{
using namespace crossvol;

// ---- Whole-mesh properties ------------------------------------------------------------------

double totalVolume(const TetMesh& mesh)
{
  double volume = 0.0;
  for (const Tet& t : mesh.tets())
  {
    volume += signedVolume(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3]));
  }
  return volume;
}

Id countPositiveTets(const TetMesh& mesh)
{
  Id positive = 0;
  for (const Tet& t : mesh.tets())
  {
    positive +=
      orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])) > 0;
  }
  return positive;
}

/// V - E + F - T over the points used by tets.
int eulerCharacteristic(const TetMesh& mesh)
{
  int used = 0;
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    used += !mesh.vertexTets(v).empty();
  }
  return used - mesh.numberOfEdges() + mesh.numberOfFaces() - mesh.numberOfTets();
}

int boundaryEulerCharacteristic(const TetMesh& mesh)
{
  int boundaryEdges = 0;
  for (Id e = 0; e < mesh.numberOfEdges(); ++e)
  {
    boundaryEdges += mesh.isBoundaryEdge(e);
  }
  return static_cast<int>(mesh.boundaryVertices().size()) - boundaryEdges +
         static_cast<int>(mesh.boundaryFaces().size());
}

/// Neighbour symmetry and the face <-> tet relations, checked directly (not via a rebuild).
void expectSymmetricAdjacency(const TetMesh& mesh)
{
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id f = mesh.tetFace(t, i), n = mesh.neighbor(t, i);
      const auto& tets = mesh.faceTets(f);
      ASSERT_TRUE(tets[0] == t || tets[1] == t) << "tet " << t << " face " << i;
      ASSERT_EQ(mesh.isBoundaryFace(f), n == InvalidId);
      if (n != InvalidId)
      {
        ASSERT_TRUE(tets[0] == n || tets[1] == n);
        bool back = false;
        for (int j = 0; j < 4; ++j)
        {
          back = back || (mesh.neighbor(n, j) == t && mesh.tetFace(n, j) == f);
        }
        ASSERT_TRUE(back) << "tet " << n << " does not point back to " << t;
      }
    }
  }
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    ASSERT_NE(mesh.faceTets(f)[0], InvalidId) << "face " << f << " in no tet";
  }
}

/// Every directed boundary edge is used once and its reverse once (closed, consistently
/// oriented), and the boundary faces around each boundary vertex form one cycle (manifold).
void expectClosedManifoldBoundary(const TetMesh& mesh)
{
  std::map<std::pair<Id, Id>, int> directed;
  std::map<Id, std::map<Id, Id>> link; // vertex -> (a -> b) for oriented faces (v, a, b)
  for (Id f : mesh.boundaryFaces())
  {
    const Triangle t = mesh.orientedBoundaryFace(f);
    for (int i = 0; i < 3; ++i)
    {
      ++directed[{ t[i], t[(i + 1) % 3] }];
      ASSERT_TRUE(link[t[i]].emplace(t[(i + 1) % 3], t[(i + 2) % 3]).second)
        << "vertex " << t[i] << " is not manifold";
    }
  }
  for (const auto& [edge, count] : directed)
  {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    ASSERT_EQ(directed.count({ edge.second, edge.first }), 1u) << "boundary has a hole";
  }
  for (const auto& [v, next] : link)
  {
    std::size_t length = 0;
    Id a = next.begin()->first;
    do
    {
      a = next.at(a);
      ++length;
    } while (a != next.begin()->first && length <= next.size());
    ASSERT_EQ(length, next.size()) << "the boundary around vertex " << v << " is not one disk";
  }
}

/// Outward orientation: by the divergence theorem, the cones from any point to the oriented
/// boundary faces add up to the volume.
double volumeFromBoundary(const TetMesh& mesh)
{
  const Vec3 origin = mesh.point(0);
  double volume = 0.0;
  for (Id f : mesh.boundaryFaces())
  {
    const Triangle t = mesh.orientedBoundaryFace(f);
    volume += signedVolume(origin, mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]));
  }
  return volume;
}

/// Everything observable through the API, for byte-wise comparison.
std::vector<Id> adjacencySnapshot(const TetMesh& mesh)
{
  std::vector<Id> s{
    mesh.numberOfPoints(), mesh.numberOfTets(), mesh.numberOfFaces(), mesh.numberOfEdges()
  };
  const auto append = [&s](const auto& ids) { s.insert(s.end(), ids.begin(), ids.end()); };
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    append(mesh.tet(t));
    for (int i = 0; i < 4; ++i)
    {
      s.push_back(mesh.neighbor(t, i));
      s.push_back(mesh.tetFace(t, i));
    }
    for (int j = 0; j < 6; ++j)
    {
      s.push_back(mesh.tetEdge(t, j));
    }
  }
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    append(mesh.faceVertices(f));
    append(mesh.faceTets(f));
  }
  for (Id e = 0; e < mesh.numberOfEdges(); ++e)
  {
    append(mesh.edgeVertices(e));
  }
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    s.push_back(static_cast<Id>(mesh.vertexTets(v).size()));
    append(mesh.vertexTets(v));
    s.push_back(static_cast<Id>(mesh.vertexEdges(v).size()));
    append(mesh.vertexEdges(v));
  }
  return s;
}

bool sameBytes(const std::vector<Vec3>& a, const std::vector<Vec3>& b, std::size_t count)
{
  return a.size() >= count && b.size() >= count &&
         std::memcmp(a.data(), b.data(), count * sizeof(Vec3)) == 0;
}

void expectConsistent(const TetMesh& mesh)
{
  const std::vector<std::string> problems = mesh.checkConsistency();
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << problems.front();
}

// ---- Building ---------------------------------------------------------------------------------

TEST(TetMesh, SingleTet)
{
  const TetMesh mesh = test::singleTetMesh();
  EXPECT_EQ(mesh.numberOfTets(), 1);
  EXPECT_EQ(mesh.numberOfFaces(), 4);
  EXPECT_EQ(mesh.numberOfEdges(), 6);
  EXPECT_EQ(mesh.boundaryFaces().size(), 4u);
  EXPECT_EQ(mesh.boundaryVertices().size(), 4u);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(mesh.neighbor(0, i), InvalidId);
    // Counter-clockwise from outside: the opposite vertex is on the negative side.
    const Triangle t = mesh.orientedBoundaryFace(mesh.tetFace(0, i));
    EXPECT_EQ(
      orientation(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(mesh.tet(0)[i])),
      -1);
  }
  EXPECT_NEAR(volumeFromBoundary(mesh), 1.0 / 6.0, 1e-15);
  expectConsistent(mesh);
}

TEST(TetMesh, CubeOfFiveTets)
{
  const TetMesh mesh = test::cubeFiveTetMesh();
  EXPECT_EQ(mesh.numberOfPoints(), 8);
  EXPECT_EQ(mesh.numberOfTets(), 5);
  EXPECT_EQ(mesh.numberOfEdges(), 18); // 12 cube edges + 6 face diagonals
  EXPECT_EQ(mesh.numberOfFaces(), 16); // 12 boundary triangles + 4 around the central tet
  EXPECT_EQ(mesh.boundaryFaces().size(), 12u);
  EXPECT_EQ(eulerCharacteristic(mesh), 1);
  EXPECT_EQ(boundaryEulerCharacteristic(mesh), 2);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_NE(mesh.neighbor(4, i), InvalidId);
    EXPECT_EQ(mesh.neighbor(mesh.neighbor(4, i), 0), 4)
      << "corner tets face the centre with face 0";
  }
  EXPECT_NEAR(totalVolume(mesh), 1.0, 1e-15);
  EXPECT_NEAR(volumeFromBoundary(mesh), 1.0, 1e-15);
  expectSymmetricAdjacency(mesh);
  expectClosedManifoldBoundary(mesh);
  expectConsistent(mesh);
}

TEST(TetMesh, Queries)
{
  const TetMesh mesh = test::cubeFiveTetMesh();
  const Id diagonal = mesh.findEdge(3, 0);
  ASSERT_NE(diagonal, InvalidId);
  EXPECT_EQ(mesh.edgeVertices(diagonal), (EdgeVertices{ 0, 3 }));
  EXPECT_EQ(mesh.otherVertex(diagonal, 3), 0);
  std::vector<Id> around = mesh.edgeTets(diagonal);
  std::sort(around.begin(), around.end());
  EXPECT_EQ(around, (std::vector<Id>{ 0, 1, 4 }));
  EXPECT_TRUE(mesh.isBoundaryEdge(diagonal));
  EXPECT_EQ(mesh.findEdge(0, 7), InvalidId); // the cube's long diagonal is no edge
  EXPECT_EQ(mesh.findEdge(0, 0), InvalidId);
  EXPECT_EQ(mesh.findEdge(0, 99), InvalidId);

  const Id inner = mesh.findFace(6, 3, 5);
  ASSERT_NE(inner, InvalidId);
  EXPECT_EQ(mesh.faceVertices(inner), (Triangle{ 3, 5, 6 }));
  EXPECT_FALSE(mesh.isBoundaryFace(inner));
  EXPECT_EQ(mesh.findFace(0, 1, 2), InvalidId);
  EXPECT_EQ(mesh.findFace(0, 1, 1), InvalidId);
  const Id outer = mesh.findFace(0, 1, 3);
  ASSERT_NE(outer, InvalidId);
  EXPECT_TRUE(mesh.isBoundaryFace(outer));
  EXPECT_EQ(mesh.faceTets(outer)[1], InvalidId);

  EXPECT_EQ(mesh.localIndex(4, 5), 3);
  EXPECT_EQ(mesh.localIndex(4, 7), -1);
  for (Id v = 0; v < 8; ++v)
  {
    EXPECT_TRUE(mesh.isBoundaryVertex(v));
    EXPECT_EQ(mesh.vertexTets(v).size(), v == 0 || v == 3 || v == 5 || v == 6 ? 4u : 1u);
    EXPECT_EQ(mesh.vertexEdges(v).size(), v == 0 || v == 3 || v == 5 || v == 6 ? 6u : 3u);
  }
}

TEST(TetMesh, LookupsWithAGuessCheckIt)
{
  // A right guess is taken, a wrong or out-of-range one falls back to the search; the vertex
  // order does not matter.
  const TetMesh mesh = test::cubeFiveTetMesh();
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const Triangle v = mesh.faceVertices(f);
    const Triangle shuffled{ v[2], v[0], v[1] };
    EXPECT_EQ(mesh.findFace(shuffled, f), f);
    EXPECT_EQ(mesh.findFace(shuffled, (f + 1) % mesh.numberOfFaces()), f);
    EXPECT_EQ(mesh.findFace(shuffled, InvalidId), f);
    EXPECT_EQ(mesh.findFace(shuffled, mesh.numberOfFaces()), f);
  }
  for (Id e = 0; e < mesh.numberOfEdges(); ++e)
  {
    const EdgeVertices v = mesh.edgeVertices(e);
    const EdgeVertices reversed{ v[1], v[0] };
    EXPECT_EQ(mesh.findEdge(reversed, e), e);
    EXPECT_EQ(mesh.findEdge(reversed, (e + 1) % mesh.numberOfEdges()), e);
    EXPECT_EQ(mesh.findEdge(reversed, mesh.numberOfEdges() + 5), e);
  }
  EXPECT_EQ(mesh.findFace(Triangle{ 0, 1, 2 }, 0) == InvalidId, mesh.findFace(0, 1, 2) == InvalidId);
}

TEST(TetMesh, IdsAreCanonical)
{
  const TetMesh mesh = test::cubeFiveTetMesh();
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const Triangle& t = mesh.faceVertices(f);
    EXPECT_TRUE(t[0] < t[1] && t[1] < t[2]);
    if (f > 0)
    {
      EXPECT_LT(mesh.faceVertices(f - 1), t);
    }
  }
  for (Id e = 1; e < mesh.numberOfEdges(); ++e)
  {
    EXPECT_LT(mesh.edgeVertices(e - 1), mesh.edgeVertices(e));
  }
}

void expectBuildError(std::vector<Vec3> points, std::vector<Tet> tets, const std::string& expected)
{
  TetMesh mesh;
  const std::string error = mesh.build(std::move(points), std::move(tets));
  EXPECT_NE(error.find(expected), std::string::npos) << "message: '" << error << "'";
  EXPECT_EQ(mesh.numberOfTets(), 0);
  EXPECT_EQ(mesh.numberOfPoints(), 0);
}

TEST(TetMesh, BuildRejectsBadInput)
{
  const std::vector<Vec3> p{
    { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }, { 1, 1, 1 }, { 0.5, 0.5, 0 }
  };
  expectBuildError(p, { { 0, 1, 2, 7 } }, "out of range");
  expectBuildError(p, { { 0, 1, -1, 3 } }, "out of range");
  expectBuildError(p, { { 0, 1, 1, 3 } }, "repeated vertex");
  expectBuildError(p, { { 0, 2, 1, 3 } }, "inverted");
  expectBuildError(p, { { 0, 1, 2, 6 } }, "degenerate");
  expectBuildError(p, { { 0, 1, 2, 3 }, { 0, 1, 2, 3 } }, "same side");
  // Three tets on face (0, 1, 3): two on one side, one on the other.
  const std::vector<Vec3> fan{
    { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, -1, 0 }
  };
  expectBuildError(fan, { { 0, 1, 3, 2 }, { 0, 1, 4, 2 }, { 0, 2, 5, 1 } }, "more than two tets");

  TetMesh mesh;
  EXPECT_EQ(mesh.build(p, { { 0, 1, 2, 3 }, { 0, 2, 1, 4 } }), "");
  EXPECT_EQ(mesh.numberOfFaces(), 7);
  EXPECT_EQ(mesh.vertexTets(5).size(), 0u); // unused points are allowed
}

// ---- TetGen meshes ------------------------------------------------------------------------------

struct TetGenCase
{
  const char* file;
  const char* switches;
  int genus;
};

void PrintTo(const TetGenCase& c, std::ostream* out)
{
  *out << c.file << " " << c.switches;
}

class TetMeshOfTetGen : public ::testing::TestWithParam<TetGenCase>
{
};

TEST_P(TetMeshOfTetGen, AdjacencyAndTopology)
{
  const TetGenCase c = GetParam();
  const test::OffSurface surface = test::readOffForTest(test::meshPath(c.file));
  const TetMesh mesh = test::tetgenMesh(surface, c.switches);
  ASSERT_GT(mesh.numberOfTets(), 100);
  expectSymmetricAdjacency(mesh);
  expectClosedManifoldBoundary(mesh);
  EXPECT_EQ(boundaryEulerCharacteristic(mesh), test::eulerCharacteristic(surface));
  EXPECT_EQ(boundaryEulerCharacteristic(mesh), 2 - 2 * c.genus);
  EXPECT_EQ(eulerCharacteristic(mesh), 1 - c.genus); // a ball with `genus` handles
  EXPECT_EQ(countPositiveTets(mesh), mesh.numberOfTets());
  const double volume = totalVolume(mesh);
  EXPECT_NEAR(volumeFromBoundary(mesh), volume, 1e-10 * volume);
  expectConsistent(mesh);
}

INSTANTIATE_TEST_SUITE_P(Surfaces,
  TetMeshOfTetGen,
  ::testing::Values(TetGenCase{ "tetrahedron.off", "pq1.414a0.001Q", 0 },
    TetGenCase{ "cube.off", "pq1.414a0.01Q", 0 },
    TetGenCase{ "sphere.off", "pq1.414a0.0005Q", 0 },
    TetGenCase{ "hand.off", "pq1.414Q", 0 },
    TetGenCase{ "eight.off", "pq1.414Q", 2 }),
  [](const auto& info)
  {
    std::string name = info.param.file;
    return name.substr(0, name.find('.'));
  });

// ---- Splits -------------------------------------------------------------------------------------

/// Split result sizes: what a split of each kind must add.
struct Expected
{
  std::size_t tetChildren, faceChildren, edgeChildren, newFaces, newEdges;
};

void expectSplit(TetMesh& mesh, const SplitResult& r, const Expected& e, Id pointsBefore)
{
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.newPoint, pointsBefore);
  EXPECT_EQ(r.tetChildren.size(), e.tetChildren);
  EXPECT_EQ(r.faceChildren.size(), e.faceChildren);
  EXPECT_EQ(r.edgeChildren.size(), e.edgeChildren);
  EXPECT_EQ(r.newFaces.size(), e.newFaces);
  EXPECT_EQ(r.newEdges.size(), e.newEdges);
  EXPECT_EQ(eulerCharacteristic(mesh), 1);
  EXPECT_EQ(boundaryEulerCharacteristic(mesh), 2);
  expectConsistent(mesh);
}

TEST(TetMesh, SplitTetIntoFour)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  const SplitResult r = mesh.splitTet(4, { 0.5, 0.5, 0.5 });
  expectSplit(mesh, r, { 3, 0, 0, 6, 4 }, 8);
  EXPECT_EQ(mesh.numberOfTets(), 8);
  // The child without the lowest vertex (0) keeps the id.
  EXPECT_EQ(mesh.localIndex(4, 0), -1);
  EXPECT_EQ(mesh.vertexTets(8).size(), 4u);
  for (Id e : r.newEdges)
  {
    EXPECT_FALSE(mesh.isBoundaryEdge(e));
  }
  EXPECT_NEAR(totalVolume(mesh), 1.0, 1e-15);
}

TEST(TetMesh, SplitInteriorFace)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  const Id f = mesh.findFace(3, 5, 6);
  const SplitResult r = mesh.splitFace(f, { 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0 });
  // 2 tets -> 6; the face -> 3; 3 new faces in each tet; edges to 3 face and 2 opposite vertices.
  expectSplit(mesh, r, { 4, 2, 0, 6, 5 }, 8);
  EXPECT_EQ(mesh.faceVertices(f), (Triangle{ 5, 6, 8 })); // the piece without vertex 3
  for (const auto& [parent, child] : r.faceChildren)
  {
    EXPECT_EQ(parent, f);
    EXPECT_FALSE(mesh.isBoundaryFace(child));
  }
}

TEST(TetMesh, SplitBoundaryFace)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  const Id f = mesh.findFace(0, 1, 3);
  const SplitResult r = mesh.splitFace(f, { 0.6, 0.3, 0.0 });
  expectSplit(mesh, r, { 2, 2, 0, 3, 4 }, 8);
  EXPECT_EQ(mesh.boundaryFaces().size(), 14u);
  EXPECT_TRUE(mesh.isBoundaryVertex(8));
  EXPECT_NEAR(totalVolume(mesh), 1.0, 1e-15);
}

TEST(TetMesh, SplitBoundaryEdge)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  const Id e = mesh.findEdge(0, 3); // face diagonal shared by tets 0, 1 and 4
  const SplitResult r = mesh.splitEdge(e, { 0.5, 0.5, 0.0 });
  // 3 tets -> 6; 4 faces around the edge -> 8; 3 new faces; 4 opposite vertices.
  expectSplit(mesh, r, { 3, 4, 1, 3, 4 }, 8);
  EXPECT_EQ(mesh.edgeVertices(e), (EdgeVertices{ 3, 8 })); // the piece without vertex 0
  EXPECT_EQ(r.edgeChildren.front(), (std::pair<Id, Id>{ e, mesh.findEdge(0, 8) }));
  EXPECT_EQ(mesh.findEdge(0, 3), InvalidId);
}

TEST(TetMesh, SplitInteriorEdge)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  ASSERT_TRUE(mesh.splitTet(4, { 0.5, 0.5, 0.5 }).ok);
  const Id e = mesh.findEdge(0, 8); // inside the cube, in three of the four central children
  ASSERT_FALSE(mesh.isBoundaryEdge(e));
  const std::size_t around = mesh.edgeTets(e).size();
  ASSERT_EQ(around, 3u);
  const SplitResult r = mesh.splitEdge(e, { 0.25, 0.25, 0.25 });
  expectSplit(mesh, r, { 3, 3, 1, 3, 3 }, 9);
}

void expectRefusedUnchanged(TetMesh& mesh, const std::function<SplitResult(TetMesh&)>& split)
{
  const std::vector<Id> before = adjacencySnapshot(mesh);
  const std::vector<Vec3> points = mesh.points();
  const SplitResult r = split(mesh);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.newPoint, InvalidId);
  EXPECT_TRUE(r.tetChildren.empty() && r.newFaces.empty() && r.newEdges.empty());
  EXPECT_EQ(adjacencySnapshot(mesh), before);
  EXPECT_EQ(mesh.numberOfPoints(), static_cast<Id>(points.size()));
  EXPECT_TRUE(sameBytes(mesh.points(), points, points.size()));
}

TEST(TetMesh, RefusedSplitsLeaveTheMeshUnchanged)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  ASSERT_TRUE(mesh.splitTet(4, { 0.5, 0.5, 0.5 }).ok); // something beyond a fresh build
  const Id centre = 4, inner = mesh.findFace(3, 5, 6);
  const Id boundary = mesh.findFace(0, 1, 3), edge = mesh.findEdge(0, 3);
  const auto refuse = [&mesh](std::function<SplitResult(TetMesh&)> split)
  { expectRefusedUnchanged(mesh, split); };
  refuse([&](TetMesh& m) { return m.splitTet(centre, { 2, 2, 2 }); });         // outside
  refuse([&](TetMesh& m) { return m.splitTet(centre, { 0.5, 0.75, 0.75 }); }); // on a face, exactly
  refuse([&](TetMesh& m) { return m.splitTet(centre, m.point(3)); });          // at a vertex
  refuse([&](TetMesh& m) { return m.splitFace(inner, { 0.0, 1.0, 1.0 }); });   // at a vertex
  refuse([&](TetMesh& m) { return m.splitFace(boundary, { 3, -2, 0 }); });     // far off
  refuse([&](TetMesh& m) { return m.splitEdge(edge, { 0.5, 0.5, 3.0 }); });    // far off the line
  refuse([&](TetMesh& m) { return m.splitEdge(edge, { 2.0, 2.0, 0.0 }); });    // beyond an end
  refuse([](TetMesh& m) { return m.splitTet(m.numberOfTets(), { 0.5, 0.5, 0.5 }); });
  refuse([](TetMesh& m) { return m.splitFace(-1, { 0.5, 0.5, 0.5 }); });
  refuse([](TetMesh& m) { return m.splitEdge(m.numberOfEdges(), { 0.5, 0.5, 0.5 }); });
  // One ulp inside that face is fine: the test is exact, not approximate.
  EXPECT_TRUE(mesh.splitTet(centre, { 0.5, 0.75, std::nextafter(0.75, 0.0) }).ok);
  expectConsistent(mesh);
}

// ---- Random split sequences ----------------------------------------------------------------

/// Carries ancestor labels through splits the way callers carry curve / patch / C-poly ids, and
/// checks that the SplitResult lists every new id exactly once.
class LabelTracker
{
public:
  static constexpr Id Unlabelled = -1;
  static constexpr Id InsideOldCell = -2; ///< a new face or edge, part of no old one

  explicit LabelTracker(const TetMesh& mesh)
    : Tets(identity(mesh.numberOfTets()))
    , Faces(identity(mesh.numberOfFaces()))
    , Edges(identity(mesh.numberOfEdges()))
  {
  }

  void carry(const TetMesh& mesh, const SplitResult& r)
  {
    carry("tet", Tets, mesh.numberOfTets(), r.tetChildren, {});
    carry("face", Faces, mesh.numberOfFaces(), r.faceChildren, r.newFaces);
    carry("edge", Edges, mesh.numberOfEdges(), r.edgeChildren, r.newEdges);
  }

  std::vector<Id> Tets, Faces, Edges;

private:
  static std::vector<Id> identity(Id n)
  {
    std::vector<Id> ids(n);
    std::iota(ids.begin(), ids.end(), 0);
    return ids;
  }

  static void carry(const char* kind,
    std::vector<Id>& labels,
    Id count,
    const std::vector<std::pair<Id, Id>>& children,
    const std::vector<Id>& fresh)
  {
    const Id before = static_cast<Id>(labels.size());
    labels.resize(count, Unlabelled);
    const auto label = [&](Id id, Id value)
    {
      ASSERT_TRUE(id >= before && id < count) << kind << " " << id << " is not a new id";
      ASSERT_EQ(labels[id], Unlabelled) << kind << " " << id << " listed twice";
      labels[id] = value;
    };
    for (const auto& [parent, child] : children)
    {
      ASSERT_TRUE(parent >= 0 && parent < before) << kind << " parent " << parent << " is not old";
      label(child, labels[parent]);
    }
    for (Id id : fresh)
    {
      label(id, InsideOldCell);
    }
    for (Id id = before; id < count; ++id)
    {
      ASSERT_NE(labels[id], Unlabelled) << "new " << kind << " " << id << " missing in SplitResult";
    }
  }
};

constexpr double GeometryTolerance = 1e-9;

/// Barycentric coordinates of x in triangle abc and x's distance to its plane.
std::pair<Vec3, double> triangleCoordinates(const Vec3& x,
  const Vec3& a,
  const Vec3& b,
  const Vec3& c)
{
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  const Vec3 lambda{ dot(cross(c - b, x - b), n) / nn,
    dot(cross(a - c, x - c), n) / nn,
    dot(cross(b - a, x - a), n) / nn };
  return { lambda, std::abs(dot(x - a, n)) / std::sqrt(nn) };
}

/// Every piece lies inside its ancestor, and boundary status is inherited.
void expectLabelsMatchGeometry(const TetMesh& mesh,
  const TetMesh& original,
  const LabelTracker& labels)
{
  const auto at = [&mesh](Id v) { return mesh.point(v); };
  const auto was = [&original](Id v) { return original.point(v); };
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    const Tet& c = mesh.tet(t);
    const Vec3 centroid = 0.25 * (at(c[0]) + at(c[1]) + at(c[2]) + at(c[3]));
    const Tet& a = original.tet(labels.Tets[t]);
    const double volume = signedVolume(was(a[0]), was(a[1]), was(a[2]), was(a[3]));
    for (int i = 0; i < 4; ++i)
    {
      std::array<Vec3, 4> x{ was(a[0]), was(a[1]), was(a[2]), was(a[3]) };
      x[i] = centroid;
      ASSERT_GT(signedVolume(x[0], x[1], x[2], x[3]) / volume, -GeometryTolerance)
        << "tet " << t << " is outside its ancestor " << labels.Tets[t];
    }
  }
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    const Id ancestor = labels.Faces[f];
    if (ancestor == LabelTracker::InsideOldCell)
    {
      ASSERT_FALSE(mesh.isBoundaryFace(f)) << "a face inside an old tet is on the boundary";
      continue;
    }
    ASSERT_EQ(mesh.isBoundaryFace(f), original.isBoundaryFace(ancestor));
    const Triangle& o = original.faceVertices(ancestor);
    for (Id v : mesh.faceVertices(f))
    {
      const auto [lambda, distance] = triangleCoordinates(at(v), was(o[0]), was(o[1]), was(o[2]));
      ASSERT_LT(distance, GeometryTolerance) << "face " << f << " leaves the plane of " << ancestor;
      ASSERT_GT(*std::min_element(lambda.begin(), lambda.end()), -GeometryTolerance);
    }
  }
  for (Id e = 0; e < mesh.numberOfEdges(); ++e)
  {
    const Id ancestor = labels.Edges[e];
    if (ancestor == LabelTracker::InsideOldCell)
    {
      continue;
    }
    ASSERT_EQ(mesh.isBoundaryEdge(e), original.isBoundaryEdge(ancestor));
    const EdgeVertices& o = original.edgeVertices(ancestor);
    const Vec3 direction = was(o[1]) - was(o[0]);
    for (Id v : mesh.edgeVertices(e))
    {
      const double s = dot(at(v) - was(o[0]), direction) / dot(direction, direction);
      ASSERT_TRUE(s > -GeometryTolerance && s < 1 + GeometryTolerance);
      ASSERT_LT(distance(at(v), was(o[0]) + s * direction), GeometryTolerance)
        << "edge " << e << " leaves its ancestor " << ancestor;
    }
  }
}

enum class SplitKind
{
  Edge,
  Face,
  Tet
};

struct SplitCounts
{
  int boundaryEdges = 0, interiorEdges = 0, boundaryFaces = 0, interiorFaces = 0, tets = 0;
  int refused = 0;        ///< of points inside the split simplex
  int outsideRefused = 0; ///< of points outside the tet, on purpose
};

/// A random point well inside the simplex spanned by the given vertices.
template<class Vertices>
Vec3 randomPointIn(const TetMesh& mesh, const Vertices& vertices, std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> weight(0.2, 1.0);
  Vec3 p{ 0, 0, 0 };
  double total = 0.0;
  for (Id v : vertices)
  {
    const double w = weight(rng);
    p = p + w * mesh.point(v);
    total += w;
  }
  return (1.0 / total) * p;
}

Id randomId(Id count, std::mt19937_64& rng)
{
  return std::uniform_int_distribution<Id>(0, count - 1)(rng);
}

Id randomBoundaryFace(const TetMesh& mesh, std::mt19937_64& rng)
{
  const std::vector<Id> faces = mesh.boundaryFaces();
  return faces[randomId(static_cast<Id>(faces.size()), rng)];
}

Id randomBoundaryEdge(const TetMesh& mesh, std::mt19937_64& rng)
{
  const Triangle& f = mesh.faceVertices(randomBoundaryFace(mesh, rng));
  const int i = std::uniform_int_distribution<int>(0, 2)(rng);
  return mesh.findEdge(f[i], f[(i + 1) % 3]);
}

SplitResult randomSplit(TetMesh& mesh, SplitKind kind, std::mt19937_64& rng, SplitCounts& counts)
{
  // Half of the edge and face splits go to the boundary: interior entities soon outnumber the
  // boundary ones.
  const bool onBoundary = std::bernoulli_distribution(0.5)(rng);
  SplitResult r;
  if (kind == SplitKind::Edge)
  {
    const Id e = onBoundary ? randomBoundaryEdge(mesh, rng) : randomId(mesh.numberOfEdges(), rng);
    const bool boundary = mesh.isBoundaryEdge(e);
    r = mesh.splitEdge(e, randomPointIn(mesh, mesh.edgeVertices(e), rng));
    (boundary ? counts.boundaryEdges : counts.interiorEdges) += r.ok;
  }
  else if (kind == SplitKind::Face)
  {
    const Id f = onBoundary ? randomBoundaryFace(mesh, rng) : randomId(mesh.numberOfFaces(), rng);
    const bool boundary = mesh.isBoundaryFace(f);
    r = mesh.splitFace(f, randomPointIn(mesh, mesh.faceVertices(f), rng));
    (boundary ? counts.boundaryFaces : counts.interiorFaces) += r.ok;
  }
  else if (std::bernoulli_distribution(0.1)(rng))
  {
    // A point beyond a vertex, outside the tet: must be refused.
    const Id t = randomId(mesh.numberOfTets(), rng);
    const Vec3 outside = 2.0 * mesh.point(mesh.tet(t)[0]) - randomPointIn(mesh, mesh.tet(t), rng);
    r = mesh.splitTet(t, outside);
    EXPECT_FALSE(r.ok) << "a point outside tet " << t << " was accepted";
    counts.outsideRefused += !r.ok;
    return r;
  }
  else
  {
    const Id t = randomId(mesh.numberOfTets(), rng);
    r = mesh.splitTet(t, randomPointIn(mesh, mesh.tet(t), rng));
    counts.tets += r.ok;
  }
  counts.refused += !r.ok;
  return r;
}

/// Each requested kind of split happened often enough, on the boundary and inside.
void expectCoverage(const std::vector<SplitKind>& kinds, const SplitCounts& c)
{
  const auto requested = [&kinds](SplitKind kind)
  { return std::find(kinds.begin(), kinds.end(), kind) != kinds.end(); };
  constexpr int Minimum = 10;
  if (requested(SplitKind::Edge))
  {
    EXPECT_GE(c.boundaryEdges, Minimum);
    EXPECT_GE(c.interiorEdges, Minimum);
  }
  if (requested(SplitKind::Face))
  {
    EXPECT_GE(c.boundaryFaces, Minimum);
    EXPECT_GE(c.interiorFaces, Minimum);
  }
  if (requested(SplitKind::Tet))
  {
    EXPECT_GE(c.tets, Minimum);
    EXPECT_GE(c.outsideRefused, 1);
  }
}

/// Applies `operations` random splits of the given kinds, checking the adjacency against a
/// rebuild every `checkEvery` operations and everything else at the end.
void runSplitSequence(TetMesh mesh,
  const std::vector<SplitKind>& kinds,
  int operations,
  std::uint64_t seed,
  int checkEvery)
{
  const TetMesh original = mesh;
  const double volume = totalVolume(mesh);
  LabelTracker labels(mesh);
  SplitCounts counts;
  std::mt19937_64 rng(seed);
  for (int op = 1; op <= operations && !::testing::Test::HasFailure(); ++op)
  {
    const SplitKind kind = kinds[randomId(static_cast<Id>(kinds.size()), rng)];
    const std::vector<Id> before = adjacencySnapshot(mesh);
    const Id pointsBefore = mesh.numberOfPoints();
    const SplitResult r = randomSplit(mesh, kind, rng, counts);
    if (!r.ok)
    {
      EXPECT_EQ(adjacencySnapshot(mesh), before) << "a refused split changed the mesh";
      continue;
    }
    EXPECT_EQ(r.newPoint, pointsBefore);
    labels.carry(mesh, r);
    if (op % checkEvery == 0)
    {
      expectConsistent(mesh);
    }
  }
  expectConsistent(mesh);
  EXPECT_NEAR(totalVolume(mesh), volume, 1e-12 * volume);
  EXPECT_EQ(countPositiveTets(mesh), mesh.numberOfTets());
  EXPECT_TRUE(sameBytes(mesh.points(), original.points(), original.points().size()))
    << "original points moved";
  EXPECT_EQ(eulerCharacteristic(mesh), eulerCharacteristic(original));
  EXPECT_EQ(boundaryEulerCharacteristic(mesh), boundaryEulerCharacteristic(original));
  expectClosedManifoldBoundary(mesh);
  expectLabelsMatchGeometry(mesh, original, labels);
  EXPECT_LT(counts.refused, operations / 20) << "too many refusals for points inside simplices";
  expectCoverage(kinds, counts);
}

TEST(TetMesh, RandomEdgeSplits)
{
  runSplitSequence(test::cubeFiveTetMesh(), { SplitKind::Edge }, 300, 1, 1);
}

TEST(TetMesh, RandomFaceSplits)
{
  runSplitSequence(test::cubeFiveTetMesh(), { SplitKind::Face }, 300, 2, 1);
}

TEST(TetMesh, RandomTetSplits)
{
  runSplitSequence(test::cubeFiveTetMesh(), { SplitKind::Tet }, 300, 3, 1);
}

const std::vector<SplitKind> AllKinds{ SplitKind::Edge, SplitKind::Face, SplitKind::Tet };

TEST(TetMesh, RandomMixedSplits)
{
  runSplitSequence(test::cubeFiveTetMesh(), AllKinds, 500, 4, 1);
}

TEST(TetMesh, RandomMixedSplitsOnATetGenMesh)
{
  const TetMesh sphere = test::tetgenMeshFromOff(test::meshPath("sphere.off"), "pq1.414a0.002Q");
  runSplitSequence(sphere, AllKinds, 500, 5, 50);
}
} // namespace

TEST(TetMesh, TryMovePointRefusesInversionAndKeepsValidMoves)
{
  TetMesh mesh = test::cubeFiveTetMesh();
  // Split the central tet so that an interior vertex exists, then move it around.
  const Id centralTet = 0;
  Vec3 centroid{ 0, 0, 0 };
  for (Id v : mesh.tet(centralTet))
  {
    centroid = centroid + 0.25 * mesh.point(v);
  }
  SplitResult split = mesh.splitTet(centralTet, centroid);
  ASSERT_TRUE(split.ok);
  const Id v = split.newPoint;
  const Vec3 nudged = centroid + Vec3{ 0.01, -0.02, 0.015 };
  EXPECT_TRUE(mesh.tryMovePoint(v, nudged));
  EXPECT_EQ(mesh.point(v), nudged);
  // Far outside its star: some incident tet would invert, so the point must stay.
  EXPECT_FALSE(mesh.tryMovePoint(v, Vec3{ 5, 5, 5 }));
  EXPECT_EQ(mesh.point(v), nudged);
  // Onto a corner of the star: degenerate tets are refused as well.
  EXPECT_FALSE(mesh.tryMovePoint(v, mesh.point(mesh.tet(centralTet)[0])));
  EXPECT_TRUE(mesh.checkConsistency().empty());
}
