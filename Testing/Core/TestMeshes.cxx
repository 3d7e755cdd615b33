// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TestMeshes.h"

#include "AnchorSampling.h"
#include "ExactPredicates.h"
#include "BoundaryDecomposition.h"
#include "PatchRegion.h"
#include "TetGenMeshing.h"
#include "VolumeDecomposition.h"

#include <tetgen.h>

#include <algorithm>
#include <fstream>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

namespace crossvol::test
{
std::string meshPath(const std::string& name)
{
  return std::string(CROSSVOL_TEST_MESH_DIR) + "/" + name;
}
} // namespace crossvol::test

// ---- TetGen and synthetic meshes (TestTetMesh, TestExactPredicates) ----

namespace crossvol::test
{
namespace
{
/// Non-empty lines with '#' comments removed.
std::vector<std::string> contentLines(std::istream& in)
{
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
  {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      lines.push_back(line);
    }
  }
  return lines;
}

/// TetGen lists tets in either orientation; VTK's positive one is what TetMesh::build() wants.
void makePositive(const std::vector<Vec3>& points, std::vector<Tet>& tets)
{
  for (Tet& t : tets)
  {
    const int o = orientation(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    if (o == 0)
    {
      throw std::runtime_error("degenerate tet in a test mesh");
    }
    if (o < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
}

TetMesh buildPositive(std::vector<Vec3> points, std::vector<Tet> tets)
{
  makePositive(points, tets);
  TetMesh mesh;
  const std::string error = mesh.build(std::move(points), std::move(tets));
  if (!error.empty())
  {
    throw std::runtime_error("test mesh does not build: " + error);
  }
  return mesh;
}

void fillTetGenInput(const OffSurface& surface, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.points.size());
  in.pointlist = new REAL[3 * surface.points.size()];
  for (std::size_t v = 0; v < surface.points.size(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      in.pointlist[3 * v + c] = surface.points[v][c];
    }
  }
  in.numberoffacets = static_cast<int>(surface.polygons.size());
  in.facetlist = new tetgenio::facet[surface.polygons.size()];
  for (std::size_t f = 0; f < surface.polygons.size(); ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::polygon& polygon = facet.polygonlist[0];
    tetgenio::init(&polygon);
    polygon.numberofvertices = static_cast<int>(surface.polygons[f].size());
    polygon.vertexlist = new int[surface.polygons[f].size()];
    std::copy(surface.polygons[f].begin(), surface.polygons[f].end(), polygon.vertexlist);
  }
}
} // namespace

OffSurface readOffForTest(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    throw std::runtime_error("cannot open " + path);
  }
  const std::vector<std::string> lines = contentLines(file);
  // The counts may follow "OFF" on the header line or stand on the next one.
  std::istringstream header(lines.empty() ? std::string() : lines[0]);
  std::string magic;
  header >> magic;
  std::size_t next = 1;
  std::size_t nv = 0, nf = 0;
  if (!(header >> nv >> nf))
  {
    std::istringstream counts(lines.size() > 1 ? lines[1] : std::string());
    counts >> nv >> nf;
    next = 2;
  }
  if (magic.find("OFF") == std::string::npos || lines.size() < next + nv + nf)
  {
    throw std::runtime_error(path + ": not an OFF file with the counts it announces");
  }
  OffSurface surface;
  for (std::size_t v = 0; v < nv; ++v)
  {
    std::istringstream in(lines[next + v]);
    Vec3 p{};
    in >> p[0] >> p[1] >> p[2];
    surface.points.push_back(p);
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    std::istringstream in(lines[next + nv + f]);
    std::size_t n = 0;
    in >> n;
    std::vector<Id> polygon(n);
    for (Id& v : polygon)
    {
      in >> v;
      if (!in || v < 0 || static_cast<std::size_t>(v) >= nv)
      {
        throw std::runtime_error(path + ": bad face " + std::to_string(f));
      }
    }
    surface.polygons.push_back(polygon);
  }
  return surface;
}

int eulerCharacteristic(const OffSurface& surface)
{
  std::set<Id> vertices;
  std::set<std::pair<Id, Id>> edges;
  for (const std::vector<Id>& polygon : surface.polygons)
  {
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      const Id a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      vertices.insert(a);
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  return static_cast<int>(vertices.size()) - static_cast<int>(edges.size()) +
    static_cast<int>(surface.polygons.size());
}

TetMesh tetgenMesh(const OffSurface& surface, const std::string& switches)
{
  tetgenio in, out;
  fillTetGenInput(surface, in);
  std::string mutableSwitches = switches; // tetrahedralize() takes a char*
  try
  {
    tetrahedralize(mutableSwitches.data(), &in, &out);
  }
  catch (int code)
  {
    throw std::runtime_error("TetGen failed with code " + std::to_string(code));
  }
  std::vector<Vec3> points(out.numberofpoints);
  for (int v = 0; v < out.numberofpoints; ++v)
  {
    points[v] = { out.pointlist[3 * v], out.pointlist[3 * v + 1], out.pointlist[3 * v + 2] };
  }
  std::vector<Tet> tets(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      tets[t][i] = out.tetrahedronlist[out.numberofcorners * t + i] - out.firstnumber;
    }
  }
  return buildPositive(std::move(points), std::move(tets));
}

TetMesh tetgenMeshFromOff(const std::string& path, const std::string& switches)
{
  return tetgenMesh(readOffForTest(path), switches);
}

std::vector<Id> loopEdges(const TetMesh& mesh, const std::vector<Id>& loop)
{
  std::vector<Id> edges;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    edges.push_back(mesh.findEdge(loop[i], loop[(i + 1) % loop.size()]));
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

double facesArea(const TetMesh& mesh, const std::vector<Id>& faces)
{
  double area = 0;
  for (Id f : faces)
  {
    area += faceArea(mesh, f);
  }
  return area;
}

std::vector<Id> pushThroughStars(const TetMesh& mesh, const std::vector<char>& movable, int count, std::vector<Vec3>& points)
{
  std::vector<Id> pushed;
  std::set<Id> blocked; // pushed vertices and their neighbours
  for (Id v = 0; v < mesh.numberOfPoints() && static_cast<int>(pushed.size()) < count; v += 3)
  {
    if (blocked.count(v) || !movable[v])
    {
      continue;
    }
    Id farthest = InvalidId;
    for (Id e : mesh.vertexEdges(v))
    {
      const Id u = mesh.otherVertex(e, v);
      if (farthest == InvalidId || distance(points[u], points[v]) > distance(points[farthest], points[v]))
      {
        farthest = u;
      }
    }
    points[v] = points[farthest] + 0.5 * (points[farthest] - points[v]);
    pushed.push_back(v);
    blocked.insert(v);
    for (Id e : mesh.vertexEdges(v))
    {
      blocked.insert(mesh.otherVertex(e, v));
    }
  }
  return pushed;
}

TetMesh singleTetMesh()
{
  return buildPositive({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, { { 0, 1, 2, 3 } });
}

TetMesh cubeFiveTetMesh()
{
  std::vector<Vec3> points;
  for (Id v = 0; v < 8; ++v)
  {
    points.push_back({ double(v & 1), double((v >> 1) & 1), double((v >> 2) & 1) });
  }
  // Each corner tet is a corner of odd parity with its three neighbours, which are the central
  // tet's vertices. Listed positively oriented.
  const std::vector<Tet> tets{ { 1, 0, 5, 3 }, { 2, 0, 3, 6 }, { 4, 0, 6, 5 }, { 7, 3, 5, 6 },
    { 0, 3, 6, 5 } };
  return buildPositive(std::move(points), tets);
}
} // namespace crossvol::test

// ---- Templates and decomposed models (TestDecompositionValidator) ----

namespace crossvol::test
{
namespace
{
TemplateComplex templateOf(std::vector<Vec3> points, std::vector<Tet> tets)
{
  makePositive(points, tets);
  std::vector<Id> anchorIds;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    anchorIds.push_back(static_cast<Id>(10 * (points.size() - i)));
  }
  TemplateComplex psi;
  const std::string error = psi.buildFromTets(std::move(anchorIds), std::move(points), tets);
  if (!error.empty())
  {
    throw std::runtime_error("test template does not build: " + error);
  }
  return psi;
}

/// Carries a decomposed model's labels through TetMesh's splits: per-id label arrays updated
/// from each SplitResult (children inherit their parent's label; edges and faces new inside an
/// old face or tet get none), written back to the model's lists at the end.
class LabelCarrier
{
public:
  explicit LabelCarrier(ModelComplex& model)
    : Model(model)
    , EdgeLabel(model.mesh.numberOfEdges(), InvalidId)
    , FaceLabel(model.mesh.numberOfFaces(), InvalidId)
  {
    for (const LabeledEdge& l : model.curveEdges)
    {
      EdgeLabel[model.mesh.findEdge(l.vertices[0], l.vertices[1])] = l.domain;
    }
    for (const LabeledFace& l : model.patchFaces)
    {
      FaceLabel[model.mesh.findFace(l.vertices[0], l.vertices[1], l.vertices[2])] = l.domain;
    }
  }

  void apply(const SplitResult& split)
  {
    if (!split.ok)
    {
      return;
    }
    const TetMesh& mesh = Model.mesh;
    Model.anchorOfPoint.resize(mesh.numberOfPoints(), InvalidId);
    Model.tetDomain.resize(mesh.numberOfTets(), InvalidId);
    EdgeLabel.resize(mesh.numberOfEdges(), InvalidId);
    FaceLabel.resize(mesh.numberOfFaces(), InvalidId);
    for (const auto& [parent, child] : split.edgeChildren)
    {
      EdgeLabel[child] = EdgeLabel[parent];
    }
    for (const auto& [parent, child] : split.faceChildren)
    {
      FaceLabel[child] = FaceLabel[parent];
    }
    for (const auto& [parent, child] : split.tetChildren)
    {
      Model.tetDomain[child] = Model.tetDomain[parent];
    }
  }

  void writeBack()
  {
    Model.curveEdges.clear();
    for (Id e = 0; e < Id(EdgeLabel.size()); ++e)
    {
      if (EdgeLabel[e] != InvalidId)
      {
        Model.curveEdges.push_back({ Model.mesh.edgeVertices(e), EdgeLabel[e] });
      }
    }
    Model.patchFaces.clear();
    for (Id f = 0; f < Id(FaceLabel.size()); ++f)
    {
      if (FaceLabel[f] != InvalidId)
      {
        Model.patchFaces.push_back({ Model.mesh.faceVertices(f), FaceLabel[f] });
      }
    }
  }

private:
  ModelComplex& Model;
  std::vector<Id> EdgeLabel, FaceLabel;
};

Vec3 centroid(const TetMesh& mesh, const Id* vertices, int count)
{
  Vec3 sum{ 0, 0, 0 };
  for (int i = 0; i < count; ++i)
  {
    sum = sum + mesh.point(vertices[i]);
  }
  return (1.0 / count) * sum;
}

double squaredLength(const TetMesh& mesh, Id e)
{
  const Vec3 d = mesh.point(mesh.edgeVertices(e)[1]) - mesh.point(mesh.edgeVertices(e)[0]);
  return dot(d, d);
}
} // namespace

TemplateComplex singleTetTemplate()
{
  const TetMesh mesh = singleTetMesh();
  return templateOf(mesh.points(), mesh.tets());
}

TemplateComplex twoTetTemplate()
{
  return templateOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } },
    { { 0, 1, 2, 3 }, { 0, 1, 2, 4 } });
}

TemplateComplex cubeFiveTetTemplate()
{
  const TetMesh mesh = cubeFiveTetMesh();
  return templateOf(mesh.points(), mesh.tets());
}

TemplateComplex octahedronTemplate()
{
  return templateOf(
    { { 0, 0, -1 }, { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 } },
    { { 0, 1, 2, 3 }, { 0, 1, 3, 4 }, { 0, 1, 4, 5 }, { 0, 1, 5, 2 } });
}

TemplateComplex splitTetTemplate()
{
  return templateOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.25, 0.25, 0.25 } },
    { { 4, 1, 2, 3 }, { 0, 4, 2, 3 }, { 0, 1, 4, 3 }, { 0, 1, 2, 4 } });
}

TemplateComplex kuhnGridTemplate(int k)
{
  auto pointId = [k](const std::array<int, 3>& p) {
    return Id(p[0] + (k + 1) * (p[1] + (k + 1) * p[2]));
  };
  std::vector<Vec3> points;
  for (int z = 0; z <= k; ++z)
  {
    for (int y = 0; y <= k; ++y)
    {
      for (int x = 0; x <= k; ++x)
      {
        points.push_back({ double(x), double(y), double(z) });
      }
    }
  }
  std::vector<Tet> tets;
  for (Id cube = 0; cube < k * k * k; ++cube)
  {
    const std::array<int, 3> corner{ cube % k, (cube / k) % k, cube / (k * k) };
    // One tet per order of the axes: walk from the lowest corner one axis step at a time.
    std::array<int, 3> axes{ 0, 1, 2 };
    do
    {
      std::array<int, 3> p = corner;
      Tet tet{ pointId(p), 0, 0, 0 };
      for (int i = 0; i < 3; ++i)
      {
        ++p[axes[i]];
        tet[i + 1] = pointId(p);
      }
      tets.push_back(tet);
    } while (std::next_permutation(axes.begin(), axes.end()));
  }
  return templateOf(std::move(points), std::move(tets));
}

ModelComplex modelOfTemplate(const TemplateComplex& psi)
{
  ModelComplex model;
  std::vector<Tet> tets;
  for (std::size_t c = 0; c < psi.cellTets.size(); ++c)
  {
    for (std::size_t i = 0; i + 3 < psi.cellTets[c].size(); i += 4)
    {
      const Id* t = &psi.cellTets[c][i];
      tets.push_back({ t[0], t[1], t[2], t[3] });
      model.tetDomain.push_back(static_cast<Id>(c));
    }
  }
  const std::string error = model.mesh.build(psi.positions, tets);
  if (!error.empty())
  {
    throw std::runtime_error("template does not build as a mesh: " + error);
  }
  model.anchorOfPoint = psi.anchorIds;
  const auto& a = psi.anchorIds;
  for (Id e = 0; e < model.mesh.numberOfEdges(); ++e)
  {
    const EdgeVertices& v = model.mesh.edgeVertices(e);
    model.curveEdges.push_back({ v, psi.edgeId(a[v[0]], a[v[1]]) });
  }
  for (Id f = 0; f < model.mesh.numberOfFaces(); ++f)
  {
    const Triangle& v = model.mesh.faceVertices(f);
    model.patchFaces.push_back({ v, psi.faceId(a[v[0]], a[v[1]], a[v[2]]) });
  }
  return model;
}

ModelComplex randomlyRefinedModel(const TemplateComplex& psi, int splits, unsigned seed)
{
  ModelComplex model = modelOfTemplate(psi);
  LabelCarrier carrier(model);
  std::mt19937 random(seed);
  TetMesh& mesh = model.mesh;
  for (int i = 0; i < splits; ++i)
  {
    switch (random() % 3)
    {
      case 0:
      {
        const Id e = static_cast<Id>(random() % mesh.numberOfEdges());
        carrier.apply(mesh.splitEdge(e, centroid(mesh, mesh.edgeVertices(e).data(), 2)));
        break;
      }
      case 1:
      {
        const Id f = static_cast<Id>(random() % mesh.numberOfFaces());
        carrier.apply(mesh.splitFace(f, centroid(mesh, mesh.faceVertices(f).data(), 3)));
        break;
      }
      default:
      {
        const Id t = static_cast<Id>(random() % mesh.numberOfTets());
        carrier.apply(mesh.splitTet(t, centroid(mesh, mesh.tet(t).data(), 4)));
        break;
      }
    }
  }
  carrier.writeBack();
  return model;
}

ModelComplex uniformlyRefinedModel(const TemplateComplex& psi, Id minTets)
{
  ModelComplex model = modelOfTemplate(psi);
  LabelCarrier carrier(model);
  TetMesh& mesh = model.mesh;
  // Longest edge first; entries whose edge has been split since are stale and skipped.
  std::priority_queue<std::pair<double, Id>> longest;
  for (Id e = 0; e < mesh.numberOfEdges(); ++e)
  {
    longest.emplace(squaredLength(mesh, e), e);
  }
  while (mesh.numberOfTets() < minTets && !longest.empty())
  {
    const auto [length, e] = longest.top();
    longest.pop();
    if (length != squaredLength(mesh, e))
    {
      continue;
    }
    const Id firstNewEdge = mesh.numberOfEdges();
    carrier.apply(mesh.splitEdge(e, centroid(mesh, mesh.edgeVertices(e).data(), 2)));
    longest.emplace(squaredLength(mesh, e), e);
    for (Id n = firstNewEdge; n < mesh.numberOfEdges(); ++n)
    {
      longest.emplace(squaredLength(mesh, n), n);
    }
  }
  carrier.writeBack();
  return model;
}
} // namespace crossvol::test

// ---- Surfaces (TestSurfaceMesh, TestTetGenMeshing) ----

#include <gtest/gtest.h>

#include <map>

namespace crossvol::test
{
SurfaceMesh loadSurface(const std::string& name)
{
  SurfaceMesh surface;
  const std::string error = readOff(meshPath(name), surface);
  if (!error.empty())
  {
    ADD_FAILURE() << "cannot read " << name << ": " << error;
    return {};
  }
  return surface;
}

SurfaceMesh cubeSurface(const Vec3& corner, double size)
{
  SurfaceMesh cube;
  for (int id = 0; id < 8; ++id)
  {
    cube.points.push_back(
      corner + Vec3{ size * (id & 1), size * ((id >> 1) & 1), size * ((id >> 2) & 1) });
  }
  // Two triangles per side, counter-clockwise seen from outside: -z, +z, -y, +y, -x, +x.
  cube.triangles = { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 }, { 0, 5, 4 },
    { 2, 6, 7 }, { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } };
  return cube;
}

SurfaceMesh tetSurface(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  SurfaceMesh tet;
  tet.points = { a, b, c, d };
  for (const auto& face : TetFaceVertices)
  {
    tet.triangles.push_back({ face[0], face[1], face[2] });
  }
  return tet;
}

SurfaceMesh mergedSurface(const SurfaceMesh& first, const SurfaceMesh& second)
{
  SurfaceMesh merged;
  std::map<Vec3, Id> idOfPosition;
  for (const SurfaceMesh* piece : { &first, &second })
  {
    std::vector<Id> newId;
    for (const Vec3& p : piece->points)
    {
      const auto [it, isNew] = idOfPosition.emplace(p, static_cast<Id>(merged.points.size()));
      if (isNew)
      {
        merged.points.push_back(p);
      }
      newId.push_back(it->second);
    }
    for (const Triangle& tri : piece->triangles)
    {
      merged.triangles.push_back({ newId[tri[0]], newId[tri[1]], newId[tri[2]] });
    }
  }
  return merged;
}

SurfaceMesh boundarySurface(const TetMesh& mesh)
{
  SurfaceMesh boundary;
  boundary.points = mesh.points();
  for (const Id f : mesh.boundaryFaces())
  {
    boundary.triangles.push_back(mesh.orientedBoundaryFace(f));
  }
  return boundary;
}

::testing::AssertionResult contains(const std::string& text, const std::string& part)
{
  if (text.find(part) != std::string::npos)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}
ModelComplex meshedModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, const MeshingOptions& options)
{
  MeshingResult meshed = tetrahedralizeSurface(surface, anchors, options);
  EXPECT_EQ(meshed.error, "");
  return toModel(std::move(meshed));
}

ModelComplex meshedModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, Id targetTets)
{
  MeshingOptions options;
  options.targetTets = targetTets;
  return meshedModel(surface, anchors, options);
}

std::vector<Anchor> fourAnchorsAndCentre(const SurfaceMesh& sphere)
{
  std::vector<Anchor> anchors = farthestPointAnchors(sphere, 4);
  Vec3 centroid{ 0, 0, 0 };
  for (const Anchor& a : anchors)
  {
    centroid = centroid + 0.25 * a.position;
  }
  anchors.push_back({ 4, centroid });
  return anchors;
}
ModelComplex decomposedCentredSphere(TemplateComplex& psi)
{
  const SurfaceMesh sphere = loadSurface("sphere.off");
  ModelComplex model = meshedModel(sphere, fourAnchorsAndCentre(sphere), 20000);
  const TemplateBuildResult built = buildTemplate(model);
  EXPECT_EQ(built.error, "");
  psi = built.psi;
  EXPECT_EQ(decomposeBoundary(model, psi).error, "");
  EXPECT_EQ(decomposeVolume(model, psi).error, "");
  return model;
}
} // namespace crossvol::test
