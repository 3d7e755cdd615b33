// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Stretching.h"

#include "MeshQuality.h"

#include <algorithm>
#include <map>
#include <set>

namespace crossvol
{
namespace
{
enum class Role : char
{
  Fixed, ///< on the surface or an anchor
  Curve,
  Patch,
  Free,  ///< within `rings` of the skeleton, on no curve or patch
  Far    ///< farther: not moved
};

double boundingDiagonal(const TetMesh& mesh)
{
  Vec3 low = mesh.point(0), high = mesh.point(0);
  for (const Vec3& p : mesh.points())
  {
    for (int i = 0; i < 3; ++i)
    {
      low[i] = std::min(low[i], p[i]);
      high[i] = std::max(high[i], p[i]);
    }
  }
  return distance(low, high);
}

/// Shape of tet t (MeshQuality.h).
double shapeOf(const TetMesh& mesh, Id t)
{
  const Tet& v = mesh.tet(t);
  return shapeQuality(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
}

/// Moves v to `to` unless a tet around it would become non-positive (TetMesh::tryMovePoint) or
/// would end below min(its shape before the move, floor): a move may flatten no tet into a sliver,
/// nor make a sliver worse. `shapes` holds every tet's current shape (kept up to date: a tet's
/// shape is computed once per move of one of its points, not twice; the shape check was three
/// quarters of the stretching's time in perf); `after` is scratch space.
bool tryShapeKeepingMove(TetMesh& mesh,
  Id v,
  const Vec3& to,
  double floor,
  std::vector<double>& shapes,
  std::vector<double>& after)
{
  const std::vector<Id>& star = mesh.vertexTets(v);
  const Vec3 from = mesh.point(v);
  if (!mesh.tryMovePoint(v, to))
  {
    return false;
  }
  after.clear();
  for (Id t : star)
  {
    after.push_back(shapeOf(mesh, t));
    if (after.back() < std::min(shapes[t], floor))
    {
      mesh.tryMovePoint(v, from); // back to where every tet was positive
      return false;
    }
  }
  for (std::size_t i = 0; i < star.size(); ++i)
  {
    shapes[star[i]] = after[i];
  }
  return true;
}
} // namespace

StretchingResult stretchSkeleton(ModelComplex& model,
  const StretchingOptions& options,
  const ProgressCallback& progress)
{
  TetMesh& mesh = model.mesh;
  const Id n = mesh.numberOfPoints();
  StretchingResult result;
  if (n == 0)
  {
    return result;
  }
  std::vector<Role> role(n, Role::Far);
  // Neighbours along curves (per vertex, its two curve neighbours) and on patches.
  std::vector<std::vector<Id>> curveNeighbours(n), patchNeighbours(n);
  for (const LabeledEdge& c : model.curveEdges)
  {
    curveNeighbours[c.vertices[0]].push_back(c.vertices[1]);
    curveNeighbours[c.vertices[1]].push_back(c.vertices[0]);
    role[c.vertices[0]] = role[c.vertices[1]] = Role::Curve;
  }
  for (const LabeledFace& f : model.patchFaces)
  {
    for (int i = 0; i < 3; ++i)
    {
      const Id v = f.vertices[i];
      role[v] = role[v] == Role::Curve ? Role::Curve : Role::Patch;
      for (int j = 1; j < 3; ++j)
      {
        patchNeighbours[v].push_back(f.vertices[(i + j) % 3]);
      }
    }
  }
  for (Id v = 0; v < n; ++v)
  {
    std::sort(patchNeighbours[v].begin(), patchNeighbours[v].end());
    patchNeighbours[v].erase(std::unique(patchNeighbours[v].begin(), patchNeighbours[v].end()), patchNeighbours[v].end());
    const bool fixed = mesh.vertexTets(v).empty() || mesh.isBoundaryVertex(v) || model.anchorOfPoint[v] != InvalidId ||
                       (role[v] == Role::Curve && curveNeighbours[v].size() != 2);
    role[v] = fixed ? Role::Fixed : role[v];
  }
  // Free vertices within `rings` of a moving skeleton vertex.
  std::vector<Id> front;
  for (Id v = 0; v < n; ++v)
  {
    if (role[v] == Role::Curve || role[v] == Role::Patch)
    {
      front.push_back(v);
    }
  }
  for (int ring = 0; ring < options.rings; ++ring)
  {
    std::vector<Id> next;
    for (Id v : front)
    {
      for (Id e : mesh.vertexEdges(v))
      {
        const Id w = mesh.otherVertex(e, v);
        if (role[w] == Role::Far && !mesh.isBoundaryVertex(w))
        {
          role[w] = Role::Free;
          next.push_back(w);
        }
      }
    }
    front.swap(next);
  }
  const double diagonal = boundingDiagonal(mesh);
  const auto average = [&](const std::vector<Id>& neighbours) {
    Vec3 sum{ 0, 0, 0 };
    for (Id w : neighbours)
    {
      sum = sum + mesh.point(w);
    }
    return (1.0 / double(neighbours.size())) * sum;
  };
  std::vector<Id> edgeNeighbours;
  std::vector<double> shapes(static_cast<std::size_t>(mesh.numberOfTets())), after;
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    shapes[t] = shapeOf(mesh, t);
  }
  // Per point: whether its last visit moved it by less than the tolerance (or not at all), and
  // how far its neighbours have moved since, summed (see the header).
  std::vector<char> quiet(static_cast<std::size_t>(n), 0);
  std::vector<double> drift(static_cast<std::size_t>(n), 0.0); // its neighbours' moves since
  const double trivialMove = options.tolerance * diagonal;
  for (result.sweeps = 0; result.sweeps < options.maxSweeps; ++result.sweeps)
  {
    double largest = 0;
    for (Role pass : { Role::Curve, Role::Patch, Role::Free })
    {
      for (Id v = 0; v < n; ++v)
      {
        if (role[v] != pass || (options.skipQuietPoints && quiet[v] && drift[v] < trivialMove))
        {
          result.skipped += role[v] == pass ? 1 : 0;
          continue;
        }
        Vec3 target;
        if (pass == Role::Curve)
        {
          target = average(curveNeighbours[v]); // eq. 2: the midpoint of its two curve neighbours
        }
        else if (pass == Role::Patch)
        {
          target = average(patchNeighbours[v]); // eq. 3
        }
        else
        {
          edgeNeighbours.clear();
          for (Id e : mesh.vertexEdges(v))
          {
            edgeNeighbours.push_back(mesh.otherVertex(e, v));
          }
          target = average(edgeNeighbours); // the uniform Laplacian
        }
        const Vec3 from = mesh.point(v);
        const Vec3 to = from + options.lambda * (target - from);
        const bool moved = tryShapeKeepingMove(mesh, v, to, options.shapeFloor, shapes, after);
        const double length = moved ? distance(from, to) : 0.0;
        result.moves += moved ? 1 : 0;
        result.refused += moved ? 0 : 1;
        largest = std::max(largest, length);
        quiet[v] = length < trivialMove ? 1 : 0;
        drift[v] = 0;
        if (length > 0)
        {
          for (Id e : mesh.vertexEdges(v))
          {
            drift[mesh.otherVertex(e, v)] += length;
          }
        }
      }
    }
    result.lastMove = diagonal > 0 ? largest / diagonal : 0;
    if (result.lastMove < options.tolerance)
    {
      ++result.sweeps;
      break;
    }
    if (progress && !progress(static_cast<double>(result.sweeps + 1) / options.maxSweeps))
    {
      ++result.sweeps;
      result.aborted = true;
      break;
    }
  }
  return result;
}
} // namespace crossvol
