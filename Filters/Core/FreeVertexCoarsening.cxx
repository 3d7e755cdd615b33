// SPDX-License-Identifier: AGPL-3.0-or-later
#include "FreeVertexCoarsening.h"

#include "ExactPredicates.h"
#include "MeshQuality.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_set>

namespace crossvol
{
namespace
{
std::uint64_t edgeKey(Id a, Id b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

struct TriangleHash
{
  std::size_t operator()(const Triangle& t) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (Id v : t)
    {
      h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

enum class Refusal
{
  None,
  Inverted,
  Shape
};

/// The mesh as flat arrays that collapses edit in place; rebuilt into a TetMesh at the end.
class CollapsibleMesh
{
public:
  CollapsibleMesh(const ModelComplex& model, Id firstRemovablePoint)
    : Points(model.mesh.points())
    , Tets(model.mesh.tets())
    , Alive(Tets.size(), 1)
    , VertexTets(Points.size())
    , OnSkeleton(Points.size(), 0)
    , Removed(Points.size(), 0)
    , StampB(Points.size(), 0)
    , StampShared(Points.size(), 0)
    , FirstRemovable(firstRemovablePoint)
  {
    for (Id t = 0; t < static_cast<Id>(Tets.size()); ++t)
    {
      for (Id v : Tets[t])
      {
        VertexTets[v].push_back(t);
      }
    }
    for (const LabeledEdge& e : model.curveEdges)
    {
      SkeletonEdges.insert(edgeKey(e.vertices[0], e.vertices[1]));
      OnSkeleton[e.vertices[0]] = OnSkeleton[e.vertices[1]] = 1;
    }
    for (const LabeledFace& f : model.patchFaces)
    {
      PatchFaces.insert(sortedIds(f.vertices));
      for (int i = 0; i < 3; ++i)
      {
        OnSkeleton[f.vertices[i]] = 1;
        SkeletonEdges.insert(edgeKey(f.vertices[i], f.vertices[(i + 1) % 3]));
      }
    }
    for (Id v = 0;
         v < static_cast<Id>(Points.size()) && v < static_cast<Id>(model.anchorOfPoint.size());
         ++v)
    {
      OnSkeleton[v] = OnSkeleton[v] || model.anchorOfPoint[v] != InvalidId;
    }
  }

  struct RefusalCounts
  {
    Id inverted = 0, shape = 0, skeleton = 0, link = 0;
  } Refused;

  bool removable(Id v) const { return v >= FirstRemovable && !OnSkeleton[v] && !Removed[v]; }
  bool removed(Id v) const { return Removed[v] != 0; }
  const Vec3& point(Id v) const { return Points[v]; }

  /// The edges of the live tets shorter than maxLength with a removable end, shortest first.
  std::vector<std::pair<double, EdgeVertices>> candidates(double maxLength) const
  {
    std::vector<std::pair<double, EdgeVertices>> edges;
    for (Id v = FirstRemovable; v < static_cast<Id>(Points.size()); ++v)
    {
      if (!removable(v))
      {
        continue;
      }
      for (Id t : VertexTets[v])
      {
        for (Id w : Tets[t])
        {
          // Each edge once: from its smaller removable end, or from its only removable end.
          if (w == v || (removable(w) && w < v))
          {
            continue;
          }
          const double length = distance(Points[v], Points[w]);
          if (length < maxLength)
          {
            edges.push_back({ length, { v, w } });
          }
        }
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
  }

  /// Collapses a onto b when every rule of the header holds; returns whether it did.
  bool tryCollapse(Id a, Id b)
  {
    if (!removable(a) || Removed[b])
    {
      return false;
    }
    std::vector<Id> shared, changed;
    for (Id t : VertexTets[a])
    {
      (contains(Tets[t], b) ? shared : changed).push_back(t);
    }
    // Cheapest first: the geometry refuses most candidates. With every changed tet positive, b
    // sees all of a's link faces from inside, so the new tets tile a's star and the link
    // condition cannot fail; it stays as the combinatorial guarantee (measured: it refuses
    // nothing the geometry passes on the cube and the refined grid of the tests).
    if (shared.empty())
    {
      return false;
    }
    const Refusal geometry = geometryAllows(a, b, changed);
    Id* const refusal = geometry == Refusal::Inverted                ? &Refused.inverted
                        : geometry == Refusal::Shape                 ? &Refused.shape
                        : !skeletonStaysFull(a, b, changed)          ? &Refused.skeleton
                        : !linkConditionHolds(a, b, shared, changed) ? &Refused.link
                                                                     : nullptr;
    if (refusal)
    {
      ++*refusal;
      return false;
    }
    for (Id t : shared)
    {
      Alive[t] = 0;
      for (Id v : Tets[t])
      {
        if (v != a)
        {
          std::vector<Id>& star = VertexTets[v];
          star.erase(std::remove(star.begin(), star.end(), t), star.end());
        }
      }
    }
    for (Id t : changed)
    {
      std::replace(Tets[t].begin(), Tets[t].end(), a, b);
      VertexTets[b].push_back(t);
    }
    VertexTets[a].clear();
    Removed[a] = 1;
    return true;
  }

  /// The coarsened model: the first FirstRemovable points keep their ids, the others that remain
  /// are renumbered in order.
  std::string write(const ModelComplex& model, ModelComplex& out) const
  {
    std::vector<Id> newId(Points.size(), InvalidId);
    std::vector<Vec3> points;
    for (Id v = 0; v < static_cast<Id>(Points.size()); ++v)
    {
      if (!Removed[v])
      {
        newId[v] = static_cast<Id>(points.size());
        points.push_back(Points[v]);
      }
    }
    std::vector<Tet> tets;
    out.tetDomain.clear();
    for (Id t = 0; t < static_cast<Id>(Tets.size()); ++t)
    {
      if (Alive[t])
      {
        tets.push_back(
          { newId[Tets[t][0]], newId[Tets[t][1]], newId[Tets[t][2]], newId[Tets[t][3]] });
        out.tetDomain.push_back(
          t < static_cast<Id>(model.tetDomain.size()) ? model.tetDomain[t] : InvalidId);
      }
    }
    out.anchorOfPoint.assign(points.size(), InvalidId);
    for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()); ++v)
    {
      if (model.anchorOfPoint[v] != InvalidId)
      {
        out.anchorOfPoint[newId[v]] = model.anchorOfPoint[v];
      }
    }
    out.curveEdges = model.curveEdges;
    for (LabeledEdge& e : out.curveEdges)
    {
      e.vertices = { newId[e.vertices[0]], newId[e.vertices[1]] };
    }
    out.patchFaces = model.patchFaces;
    for (LabeledFace& f : out.patchFaces)
    {
      f.vertices = { newId[f.vertices[0]], newId[f.vertices[1]], newId[f.vertices[2]] };
    }
    return out.mesh.build(std::move(points), std::move(tets));
  }

private:
  static bool contains(const Tet& t, Id v)
  {
    return t[0] == v || t[1] == v || t[2] == v || t[3] == v;
  }

  /// Lk(a) n Lk(b) = Lk(ab). a is interior (free vertices are), so the cone over the boundary
  /// that the condition needs at boundary vertices never meets Lk(a) and can be left out.
  bool linkConditionHolds(Id a, Id b, const std::vector<Id>& shared, const std::vector<Id>& changed)
  {
    ++Stamp;
    for (Id t : VertexTets[b])
    {
      for (Id v : Tets[t])
      {
        StampB[v] = Stamp;
      }
    }
    for (Id t : shared)
    {
      for (Id v : Tets[t])
      {
        StampShared[v] = Stamp;
      }
    }
    // Vertices: a neighbour of both ends must lie in the ring around ab.
    for (Id t : changed)
    {
      for (Id v : Tets[t])
      {
        if (v != a && StampB[v] == Stamp && StampShared[v] != Stamp)
        {
          return false;
        }
      }
    }
    // Edges: an edge xy in both links must be in Lk(ab) (a tet abxy). Triangles: a triangle in
    // both links (tets axyz and bxyz) would make two copies of one tet.
    std::vector<std::uint64_t> linkEdgesA, linkEdgesB, ringEdges;
    std::vector<Triangle> linkFacesA, linkFacesB;
    collectLink(a, b, linkEdgesA, linkFacesA);
    collectLink(b, a, linkEdgesB, linkFacesB);
    for (Id t : shared)
    {
      Id x = InvalidId, y = InvalidId;
      for (Id v : Tets[t])
      {
        if (v != a && v != b)
        {
          (x == InvalidId ? x : y) = v;
        }
      }
      ringEdges.push_back(edgeKey(x, y));
    }
    std::sort(ringEdges.begin(), ringEdges.end());
    std::vector<std::uint64_t> common;
    std::set_intersection(linkEdgesA.begin(),
      linkEdgesA.end(),
      linkEdgesB.begin(),
      linkEdgesB.end(),
      std::back_inserter(common));
    for (std::uint64_t e : common)
    {
      if (!std::binary_search(ringEdges.begin(), ringEdges.end(), e))
      {
        return false;
      }
    }
    std::vector<Triangle> commonFaces;
    std::set_intersection(linkFacesA.begin(),
      linkFacesA.end(),
      linkFacesB.begin(),
      linkFacesB.end(),
      std::back_inserter(commonFaces));
    return commonFaces.empty();
  }

  /// The edges and triangles of Lk(v) that avoid `other`, sorted.
  void collectLink(Id v,
    Id other,
    std::vector<std::uint64_t>& edges,
    std::vector<Triangle>& faces) const
  {
    for (Id t : VertexTets[v])
    {
      Triangle opposite{};
      int n = 0;
      for (Id w : Tets[t])
      {
        if (w != v)
        {
          opposite[n++] = w;
        }
      }
      for (int i = 0; i < 3; ++i)
      {
        const Id x = opposite[i], y = opposite[(i + 1) % 3];
        if (x != other && y != other)
        {
          edges.push_back(edgeKey(x, y));
        }
      }
      if (!contains(Tets[t], other))
      {
        faces.push_back(sortedIds(opposite));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::sort(faces.begin(), faces.end());
  }

  /// Every changed tet positive, and their worst shape no worse than the worst of a's star.
  Refusal geometryAllows(Id a, Id b, const std::vector<Id>& changed) const
  {
    double worstBefore = std::numeric_limits<double>::max();
    for (Id t : VertexTets[a])
    {
      const Tet& k = Tets[t];
      worstBefore =
        std::min(worstBefore, shapeQuality(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]));
    }
    for (Id t : changed)
    {
      Tet k = Tets[t];
      std::replace(k.begin(), k.end(), a, b);
      if (orientation(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]) <= 0)
      {
        return Refusal::Inverted;
      }
      if (shapeQuality(Points[k[0]], Points[k[1]], Points[k[2]], Points[k[3]]) < worstBefore)
      {
        return Refusal::Shape;
      }
    }
    return Refusal::None;
  }

  /// No new edge or face of skeleton vertices that the skeleton does not hold. Only edges and
  /// faces at b are new, and only when b is on the skeleton can they join skeleton vertices.
  bool skeletonStaysFull(Id a, Id b, const std::vector<Id>& changed) const
  {
    if (!OnSkeleton[b])
    {
      return true;
    }
    for (Id t : changed)
    {
      std::array<Id, 3> others{};
      int n = 0;
      for (Id v : Tets[t])
      {
        if (v != a)
        {
          others[n++] = v;
        }
      }
      for (int i = 0; i < 3; ++i)
      {
        const Id x = others[i], y = others[(i + 1) % 3];
        if (OnSkeleton[x] && SkeletonEdges.count(edgeKey(b, x)) == 0)
        {
          return false;
        }
        if (OnSkeleton[x] && OnSkeleton[y] && PatchFaces.count(sortedIds(Triangle{ b, x, y })) == 0)
        {
          return false;
        }
      }
    }
    return true;
  }

  std::vector<Vec3> Points;
  std::vector<Tet> Tets;
  std::vector<char> Alive;
  std::vector<std::vector<Id>> VertexTets;
  std::vector<char> OnSkeleton;
  std::vector<char> Removed;
  std::vector<int> StampB, StampShared;
  int Stamp = 0;
  Id FirstRemovable;
  std::unordered_set<std::uint64_t> SkeletonEdges;
  std::unordered_set<Triangle, TriangleHash> PatchFaces;
};

/// Median length of the edges between points below firstRemovable (all edges when there are none).
double medianInputEdgeLength(const TetMesh& mesh, Id firstRemovable)
{
  std::vector<double> lengths;
  for (int pass = 0; pass < 2 && lengths.empty(); ++pass)
  {
    for (Id e = 0; e < mesh.numberOfEdges(); ++e)
    {
      const EdgeVertices& ab = mesh.edgeVertices(e);
      if (pass == 1 || (ab[0] < firstRemovable && ab[1] < firstRemovable))
      {
        lengths.push_back(distance(mesh.point(ab[0]), mesh.point(ab[1])));
      }
    }
  }
  if (lengths.empty())
  {
    return 0;
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}
} // namespace

FreeVertexCoarseningResult coarsenFreeVertices(ModelComplex& model,
  const FreeVertexCoarseningOptions& options,
  const ProgressCallback& progress)
{
  FreeVertexCoarseningResult result;
  result.tetsBefore = result.tetsAfter = model.mesh.numberOfTets();
  if (static_cast<Id>(model.tetDomain.size()) != model.mesh.numberOfTets())
  {
    result.error = "coarsening needs a decomposed model (one C-poly id per tet)";
    return result;
  }
  result.maximumEdgeLength =
    options.edgeLengthFactor * medianInputEdgeLength(model.mesh, options.firstRemovablePoint);
  CollapsibleMesh mesh(model, std::max<Id>(0, options.firstRemovablePoint));
  for (int pass = 0; pass < options.maxPasses; ++pass)
  {
    if (progress && !progress(static_cast<double>(pass) / options.maxPasses))
    {
      result.error = "aborted";
      return result;
    }
    Id collapsed = 0;
    for (const auto& [length, ends] : mesh.candidates(result.maximumEdgeLength))
    {
      (void)length;
      // A collapse elsewhere may have removed either end or joined them through another edge.
      if (mesh.tryCollapse(ends[0], ends[1]) || mesh.tryCollapse(ends[1], ends[0]))
      {
        ++collapsed;
      }
    }
    result.passes = pass + 1;
    result.collapses += collapsed;
    if (collapsed == 0)
    {
      break;
    }
  }
  result.refusedInverted = mesh.Refused.inverted;
  result.refusedShape = mesh.Refused.shape;
  result.refusedSkeleton = mesh.Refused.skeleton;
  result.refusedLink = mesh.Refused.link;
  if (result.collapses == 0)
  {
    return result;
  }
  ModelComplex coarse;
  const std::string error = mesh.write(model, coarse);
  if (!error.empty())
  {
    result.error = "coarsening broke the mesh (a bug): " + error;
    return result;
  }
  model = std::move(coarse);
  result.tetsAfter = model.mesh.numberOfTets();
  return result;
}
} // namespace crossvol
