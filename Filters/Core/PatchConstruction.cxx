// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchConstruction.h"
#include "Stopwatch.h"

#include "DisjointSets.h"
#include "FaceSetTopology.h"
#include "PatchGrowth.h"
#include "PatchRegion.h"
#include "PatchTightening.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <functional>
#include <queue>

namespace crossvol
{
namespace
{
using Loop = PatchLoop;

std::string describeEdge(const TetMesh& mesh, Id e)
{
  return "(" + std::to_string(mesh.edgeVertices(e)[0]) + "," +
    std::to_string(mesh.edgeVertices(e)[1]) + ")";
}

/// Checks the inputs and finds the loop's edges; returns an error message or "".
std::string readLoop(const TetMesh& mesh, const std::vector<Id>& vertices,
  const std::vector<char>& forbidden, Loop& loop)
{
  if (!forbidden.empty() && static_cast<Id>(forbidden.size()) != mesh.numberOfTets())
  {
    return "forbidden-tet flags: " + std::to_string(forbidden.size()) + " entries for " +
      std::to_string(mesh.numberOfTets()) + " tets";
  }
  if (vertices.size() < 3)
  {
    return "a loop needs at least 3 vertices, got " + std::to_string(vertices.size());
  }
  std::vector<Id> sorted = vertices;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.front() < 0 || sorted.back() >= mesh.numberOfPoints())
  {
    return "loop vertex id out of range";
  }
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
  {
    return "the loop is not simple: it repeats a vertex";
  }
  loop.vertices = vertices;
  loop.edges.clear();
  loop.position.clear();
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    loop.position[vertices[i]] = i;
    const Id a = vertices[i], b = vertices[(i + 1) % vertices.size()];
    const Id e = mesh.findEdge(a, b);
    if (e == InvalidId)
    {
      return "loop vertices " + std::to_string(a) + " and " + std::to_string(b) +
        " are not joined by a mesh edge";
    }
    loop.edges.push_back(e);
  }
  std::sort(loop.edges.begin(), loop.edges.end());
  return "";
}

/// Eq. 1 on S: L(v) = 0 with edge-length weights, loop vertices fixed. Solved in the symmetric
/// form sum_j |v_j - v_i| (v_j - v_i) = 0 (see the header). Returns the LMF per local vertex.
std::vector<double> laplacianMovementField(const PatchRegion& region, const Loop& loop,
  const PatchOptions& options, PatchStats& stats)
{
  const TetMesh& mesh = region.mesh();
  const Id n = region.vertexCount();
  std::vector<Id> unknown(n, 0); // index among the free vertices, InvalidId for loop vertices
  for (Id v : loop.vertices)
  {
    unknown[region.localVertex(v)] = InvalidId;
  }
  Id freeCount = 0;
  for (Id& u : unknown)
  {
    u = (u == InvalidId) ? InvalidId : freeCount++;
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * std::size_t(region.edgeCount()) + std::size_t(freeCount));
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(freeCount);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(freeCount, 3);
  auto couple = [&](Id from, Id to, double weight)
  {
    const Id i = unknown[from], j = unknown[to];
    if (i == InvalidId)
    {
      return;
    }
    diagonal[i] += weight;
    const Vec3& p = mesh.point(region.globalVertex(to));
    if (j == InvalidId)
    {
      rhs.row(i) += weight * Eigen::RowVector3d(p[0], p[1], p[2]);
    }
    else
    {
      entries.emplace_back(i, j, -weight);
    }
  };
  for (Id le = 0; le < region.edgeCount(); ++le)
  {
    const EdgeVertices& ends = mesh.edgeVertices(region.globalEdge(le));
    const Id a = region.localVertex(ends[0]), b = region.localVertex(ends[1]);
    const double weight = distance(mesh.point(ends[0]), mesh.point(ends[1]));
    couple(a, b, weight);
    couple(b, a, weight);
  }
  for (Id i = 0; i < freeCount; ++i)
  {
    entries.emplace_back(i, i, diagonal[i]);
  }
  Eigen::SparseMatrix<double> system(freeCount, freeCount);
  system.setFromTriplets(entries.begin(), entries.end());

  Eigen::MatrixXd original(freeCount, 3);
  for (Id lv = 0; lv < n; ++lv)
  {
    if (unknown[lv] != InvalidId)
    {
      const Vec3& p = mesh.point(region.globalVertex(lv));
      original.row(unknown[lv]) = Eigen::RowVector3d(p[0], p[1], p[2]);
    }
  }
  Eigen::MatrixXd moved;
  if (options.solver == PatchOptions::Solver::SimplicialLDLT)
  {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(system);
    moved = ldlt.solve(rhs);
  }
  else
  {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(options.solverTolerance);
    cg.setMaxIterations(options.maxSolverIterations);
    cg.compute(system);
    // Starting from the original positions: the displacement itself is what is measured.
    moved = cg.solveWithGuess(rhs, original);
    stats.solverIterations = static_cast<int>(cg.iterations());
    stats.solverError = cg.error();
  }
  std::vector<double> field(n, 0.0);
  for (Id lv = 0; lv < n; ++lv)
  {
    if (unknown[lv] != InvalidId)
    {
      field[lv] = (moved.row(unknown[lv]) - original.row(unknown[lv])).norm();
    }
  }
  return field;
}

/// Interpolation rule: t may not go when it is the last tet of S on a loop edge.
bool holdsLoopEdge(const PatchRegion& region, Id lt, const std::vector<char>& isLoopEdge)
{
  for (Id le : region.tetEdges(lt))
  {
    if (isLoopEdge[le] && region.edgeUse(le) == 1)
    {
      return true;
    }
  }
  return false;
}

/// Peels S down to a membrane: largest tet LMF first, under the ball and interpolation rules.
/// A refused tet is queued again when a face neighbour leaves S, the only event that can lift
/// the refusal (k grows; boundary vertices, boundary edges and loop-edge counts only get
/// stricter as S shrinks); so each tet is queued at most five times.
void peelRegion(PatchRegion& region, const std::vector<double>& vertexField,
  const std::vector<char>& isLoopEdge)
{
  const TetMesh& mesh = region.mesh();
  std::vector<double> tetField(region.tetCount());
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry> largestFirst;
  for (Id lt = 0; lt < region.tetCount(); ++lt)
  {
    double sum = 0;
    for (Id lv : region.tetVertices(lt))
    {
      sum += vertexField[lv];
    }
    tetField[lt] = 0.25 * sum;
    largestFirst.emplace(tetField[lt], lt);
  }
  while (!largestFirst.empty())
  {
    const Id lt = largestFirst.top().second;
    largestFirst.pop();
    if (!region.inS(lt) || holdsLoopEdge(region, lt, isLoopEdge) || !region.canRemove(lt))
    {
      continue;
    }
    region.remove(lt);
    for (int i = 0; i < 4; ++i)
    {
      const Id other = mesh.neighbor(region.globalTet(lt), i);
      if (other != InvalidId && region.contains(other))
      {
        largestFirst.emplace(tetField[region.localTet(other)], region.localTet(other));
      }
    }
  }
}

/// A face of the membrane's boundary, with its three local edges.
struct MembraneFace
{
  Id face;
  std::array<Id, 3> edges;
};

std::vector<MembraneFace> membraneBoundary(const PatchRegion& region)
{
  std::vector<MembraneFace> faces;
  for (Id lt = 0; lt < region.tetCount(); ++lt)
  {
    for (int i = 0; region.inS(lt) && i < 4; ++i)
    {
      if (!region.faceOnBoundary(lt, i))
      {
        continue;
      }
      MembraneFace face{ region.mesh().tetFace(region.globalTet(lt), i), {} };
      int n = 0;
      for (int j = 0; j < 6; ++j)
      {
        // The face's edges are the tet's edges that avoid the vertex opposite it.
        if (TetEdgeVertices[j][0] != i && TetEdgeVertices[j][1] != i)
        {
          face.edges[n++] = region.tetEdges(lt)[j];
        }
      }
      faces.push_back(face);
    }
  }
  return faces;
}

/// The two sides of the loop on the membrane's boundary sphere: faces joined across non-loop
/// edges. Returns the side of each face (0 or 1), or an empty vector when there are not exactly
/// two sides.
std::vector<int> sidesOfLoop(const PatchRegion& region, const std::vector<MembraneFace>& faces,
  const std::vector<char>& isLoopEdge)
{
  std::vector<Id> firstFace(region.edgeCount(), InvalidId);
  DisjointSets pieces(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    for (Id le : faces[k].edges)
    {
      if (isLoopEdge[le])
      {
        continue;
      }
      if (firstFace[le] == InvalidId)
      {
        firstFace[le] = static_cast<Id>(k);
      }
      else
      {
        pieces.unite(std::size_t(firstFace[le]), k);
      }
    }
  }
  std::vector<int> side(faces.size(), -1);
  std::size_t roots[2] = { 0, 0 };
  int count = 0;
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    const std::size_t root = pieces.find(k);
    for (int s = 0; s < count && side[k] < 0; ++s)
    {
      side[k] = (roots[s] == root) ? s : -1;
    }
    if (side[k] < 0)
    {
      if (count == 2)
      {
        return {};
      }
      roots[count] = root;
      side[k] = count++;
    }
  }
  return count == 2 ? side : std::vector<int>{};
}

/// Step 4: the smaller disk (allowed by the options) of the membrane boundary cut by the loop.
/// Returns an error message or "".
std::string extractPatch(const PatchRegion& region, const Loop& loop,
  const std::vector<char>& isLoopEdge, const PatchOptions& options, std::vector<Id>& patch)
{
  const TetMesh& mesh = region.mesh();
  for (Id e : loop.edges)
  {
    if (!region.edgeOnBoundary(region.localEdge(e)))
    {
      return "loop edge " + describeEdge(mesh, e) + " stayed inside the peeled membrane";
    }
  }
  const std::vector<MembraneFace> faces = membraneBoundary(region);
  const std::vector<int> side = sidesOfLoop(region, faces, isLoopEdge);
  if (side.empty())
  {
    return "the loop does not cut the membrane boundary into two pieces";
  }
  double area[2] = { 0, 0 };
  double surfaceArea[2] = { 0, 0 };
  bool onSurface[2] = { false, false };
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    area[side[k]] += faceArea(mesh, faces[k].face);
    onSurface[side[k]] = onSurface[side[k]] || mesh.isBoundaryFace(faces[k].face);
    surfaceArea[side[k]] += mesh.isBoundaryFace(faces[k].face) ? faceArea(mesh, faces[k].face) : 0;
  }
  bool allowed[2] = { options.allowMeshBoundaryFaces || !onSurface[0],
    options.allowMeshBoundaryFaces || !onSurface[1] };
  if (!allowed[0] && !allowed[1] && options.leastSurfaceWhenBothSides)
  {
    allowed[surfaceArea[0] <= surfaceArea[1] ? 0 : 1] = true;
  }
  if (!allowed[0] && !allowed[1])
  {
    return "both sides of the loop on the membrane run along the mesh boundary";
  }
  const int chosen = (!allowed[1] || (allowed[0] && area[0] <= area[1])) ? 0 : 1;
  patch.clear();
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    if (side[k] == chosen)
    {
      patch.push_back(faces[k].face);
    }
  }
  std::sort(patch.begin(), patch.end());
  return "";
}

/// The final guard, independent of how the patch was obtained.
std::string verifyPatch(const TetMesh& mesh, const Loop& loop, std::vector<Id>& patch)
{
  const FaceSetTopology topology = analyzeFaceSet(mesh, patch);
  if (!topology.isDisk() || topology.boundaryEdges != loop.edges)
  {
    patch.clear();
    return "the patch is not a disk bounded by the loop";
  }
  return "";
}

std::string loopSummary(const Loop& loop)
{
  return "loop of " + std::to_string(loop.vertices.size()) + " vertices from vertex " +
    std::to_string(loop.vertices.front());
}
} // namespace

PatchResult constructPatch(const ModelComplex& model, const std::vector<Id>& loopVertices,
  const std::vector<char>& forbiddenTet, const PatchOptions& options)
{
  PatchRegion region(model.mesh);
  return constructPatch(model, loopVertices, forbiddenTet, options, region);
}

PatchResult constructPatch(const ModelComplex& model, const std::vector<Id>& loopVertices,
  const std::vector<char>& forbiddenTet, const PatchOptions& options, PatchRegion& region)
{
  const TetMesh& mesh = model.mesh;
  PatchResult result;
  Loop loop;
  result.error = readLoop(mesh, loopVertices, forbiddenTet, loop);
  if (!result.ok())
  {
    return result;
  }
  const Id maxTets = options.maxRegionTets > 0 ? options.maxRegionTets : mesh.numberOfTets();

  // 1. The genus-0 solid S (PatchGrowth.h).
  Stopwatch stopwatch;
  const GrowthResult growth = growAroundLoop(region, loop, forbiddenTet, maxTets);
  const std::size_t covered = growth.covered;
  result.stats.restarted = growth.strategy != "growth from the centric tet" && covered == loop.edges.size();
  result.stats.growthStrategy = growth.strategy;
  result.stats.growSeconds = stopwatch.seconds();
  result.stats.regionTets = region.sizeOfS();
  result.stats.regionVertices = region.vertexCount();
  if (covered < loop.edges.size())
  {
    for (Id e : loop.edges)
    {
      const Id le = region.localEdge(e);
      if (le == InvalidId || region.edgeUse(le) == 0)
      {
        result.uncoveredLoopEdges.push_back(e);
      }
    }
    result.error = "no genus-0 region of allowed tets encloses the " + loopSummary(loop) +
      " (reached " + std::to_string(covered) + " of " + std::to_string(loop.edges.size()) +
      " loop edges with " + std::to_string(region.sizeOfS()) + " tets); add room or refine";
    region.clear();
    return result;
  }
  std::vector<char> isLoopEdge(region.edgeCount(), 0);
  for (Id e : loop.edges)
  {
    isLoopEdge[region.localEdge(e)] = 1;
  }

  // 2. LMF, 3. peeling.
  stopwatch.restart();
  const std::vector<double> field = laplacianMovementField(region, loop, options, result.stats);
  result.stats.solveSeconds = stopwatch.seconds();
  stopwatch.restart();
  peelRegion(region, field, isLoopEdge);
  result.stats.peelSeconds = stopwatch.seconds();
  result.stats.membraneTets = region.sizeOfS();

  // 4. The smaller disk.
  stopwatch.restart();
  result.error = extractPatch(region, loop, isLoopEdge, options, result.faces);
  if (result.ok() && options.tighten)
  {
    const Id maxMoves = options.maxTightenMoves > 0 ? options.maxTightenMoves : region.tetCount();
    result.stats.tightenMoves =
      tightenPatch(region, result.faces, !options.allowMeshBoundaryFaces, maxMoves);
  }
  if (result.ok())
  {
    result.error = verifyPatch(mesh, loop, result.faces);
  }
  if (!result.ok())
  {
    result.error += " (" + loopSummary(loop) + ")";
  }
  result.stats.extractSeconds = stopwatch.seconds();
  region.clear();
  return result;
}
} // namespace crossvol
