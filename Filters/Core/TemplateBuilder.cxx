// SPDX-License-Identifier: AGPL-3.0-or-later
// tetrahedralizeLayout(): the straight layout, its checks, TetGen, and the template. The layout's
// topology by anchor id is in TemplateTopology.cxx, the checks of a template against a model in
// TemplateVerification.cxx.
//
// Decisions:
// - TetGen sees one facet per layout triangle, each with its own marker. Unmarked coplanar
//   neighbours would be merged and re-triangulated by TetGen (two triangles of a cube face could
//   swap their diagonal), and then the template's boundary would no longer be the layout.
// - Interior anchors are loose PLC points after the surface anchors: TetGen keeps every input
//   point at its index and exact coordinates, so anything beyond the anchor count is a Steiner
//   point, and its position is the best advice we can give: an interior anchor there is exactly
//   what TetGen needed.
// - With `Y` TetGen never splits a boundary triangle; where the layout cannot be
//   tetrahedralized on its own vertices (Schönhardt's twisted prism) it adds interior points.
// - TetGen is driven through TetGenInterface (shared with TetGenMeshing.cxx).
#include "TemplateBuilder.h"

#include "CyclicOrder.h"
#include "ExactPredicates.h"
#include "SurfaceGeometry.h"
#include "TemplateTopology.h"
#include "TetGenInterface.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace crossvol
{
namespace
{
using templates::analyzeClosedSurface;
using templates::faceList;
using templates::faceText;
using templates::findCrossings;
using templates::genusText;
using templates::idList;
using templates::MaxListed;
using templates::SurfaceCheck;
using templates::sortedTriangle;

/// An interior anchor closer than this (relative to the layout's diagonal) to a layout face lies
/// on it: TetGen would insert it into the face, and the template's boundary would change.
constexpr double OnLayoutTolerance = 1e-9;

// ---------------------------------------------------------------------------------------------
// The straight layout: the triangles on the anchor positions, as TetGen will see them.

struct StraightLayout
{
  std::vector<Id> anchorIds;       ///< per point: the surface anchors, then the interior anchors
  std::vector<Vec3> positions;     ///< per point
  Id surfacePoints = 0;
  std::vector<Triangle> triangles; ///< by point index, in the layout's order
  std::vector<Triangle> anchorTriangles; ///< the layout's triangles (by anchor id)
  ClosedSurfaceTopology topology;

  Triangle anchorsOf(const Triangle& byPoint) const
  {
    return { anchorIds[byPoint[0]], anchorIds[byPoint[1]], anchorIds[byPoint[2]] };
  }
  SurfaceMesh surface() const { return { positions, triangles }; }
  std::vector<Vec3> surfacePositions() const
  {
    return { positions.begin(), positions.begin() + surfacePoints };
  }
  std::vector<Vec3> interiorPositions() const
  {
    return { positions.begin() + surfacePoints, positions.end() };
  }
};

/// Anchor ids valid and distinct over both lists, and no two anchors at one position (TetGen
/// would merge them).
std::string checkAnchors(const StraightLayout& layout)
{
  std::vector<Anchor> all;
  for (std::size_t p = 0; p < layout.anchorIds.size(); ++p)
  {
    all.push_back({ layout.anchorIds[p], layout.positions[p] });
  }
  std::string error = validateAnchors(all);
  if (!error.empty())
  {
    return "invalid layout anchors: " + error;
  }
  std::sort(all.begin(), all.end(),
    [](const Anchor& a, const Anchor& b) { return a.position < b.position; });
  for (std::size_t k = 1; k < all.size(); ++k)
  {
    if (all[k].position == all[k - 1].position)
    {
      return "anchors " + std::to_string(all[k - 1].id) + " and " + std::to_string(all[k].id) +
             " are at the same position " + formatPoint(all[k].position) + "; move one of them";
    }
  }
  return {};
}

/// Layout triangles by point index; every corner a surface anchor, every surface anchor a corner.
std::string mapTriangles(const AnchorLayout& input, StraightLayout& layout)
{
  std::map<Id, Id> surfacePoint;
  for (Id p = 0; p < layout.surfacePoints; ++p)
  {
    surfacePoint[layout.anchorIds[p]] = p;
  }
  std::vector<char> used(layout.surfacePoints, 0);
  for (const Triangle& face : input.triangles)
  {
    Triangle byPoint{};
    for (int k = 0; k < 3; ++k)
    {
      const auto it = surfacePoint.find(face[k]);
      if (it == surfacePoint.end())
      {
        const bool interior = std::any_of(input.interiorAnchors.begin(),
          input.interiorAnchors.end(), [&](const Anchor& a) { return a.id == face[k]; });
        return "layout face " + faceText(face) + " uses anchor " + std::to_string(face[k]) +
               (interior ? ", an interior anchor" : ", which is not a surface anchor") +
               "; layout faces may only join surface anchors";
      }
      byPoint[k] = it->second;
      used[it->second] = 1;
    }
    layout.triangles.push_back(byPoint);
  }
  const auto unused = std::find(used.begin(), used.end(), 0);
  if (unused != used.end())
  {
    return "surface anchor " + std::to_string(layout.anchorIds[unused - used.begin()]) +
           " is a corner of no layout face; every surface anchor must be a layout vertex";
  }
  return {};
}

/// A triangle with collinear corners has no normal: TetGen cannot recover it as a facet.
std::string checkDegenerateTriangles(const StraightLayout& layout)
{
  for (const Triangle& t : layout.triangles)
  {
    const Vec3 ab = layout.positions[t[1]] - layout.positions[t[0]];
    const Vec3 ac = layout.positions[t[2]] - layout.positions[t[0]];
    if (norm(cross(ab, ac)) <= 1e-14 * norm(ab) * norm(ac))
    {
      return "layout face " + faceText(layout.anchorsOf(t)) +
             " is degenerate: its three anchors are collinear; move one of them";
    }
  }
  return {};
}

std::string makeStraightLayout(const AnchorLayout& input, StraightLayout& layout)
{
  for (const auto* anchors : { &input.surfaceAnchors, &input.interiorAnchors })
  {
    for (const Anchor& a : *anchors)
    {
      layout.anchorIds.push_back(a.id);
      layout.positions.push_back(a.position);
    }
  }
  layout.surfacePoints = static_cast<Id>(input.surfaceAnchors.size());
  layout.anchorTriangles = input.triangles;
  std::string error = checkAnchors(layout);
  if (error.empty())
  {
    error = mapTriangles(input, layout);
  }
  if (error.empty())
  {
    const SurfaceCheck check = analyzeClosedSurface(input.triangles, "the layout");
    error = check.problem;
    layout.topology = check.topology;
  }
  if (error.empty() && layout.topology.components != 1)
  {
    error = "the layout has " + std::to_string(layout.topology.components) +
            " separate pieces; a template needs one connected boundary surface";
  }
  return error.empty() ? checkDegenerateTriangles(layout) : error;
}

// ---------------------------------------------------------------------------------------------
// Checks before TetGen meshes the layout.


/// TetGen's own coplanarity test (its `T` tolerance, 1e-8 by default): six times the volume
/// against the cube of the mean edge length. Our margin is ten times larger.
bool nearlyCoplanar(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const double meanEdge = (distance(a, b) + distance(a, c) + distance(a, d) + distance(b, c) +
                            distance(b, d) + distance(c, d)) / 6.0;
  return std::fabs(6.0 * signedVolume(a, b, c, d)) <= 1e-7 * meanEdge * meanEdge * meanEdge;
}

/// Measured with libtet 1.5.0: where (nearly) coplanar neighbouring faces lie in a layout that
/// needs Steiner points, TetGen aborts the whole process (assertion in finddirection()), e.g. on a
/// torus of planar quads; a perturbation by 1e-7 of its size is handled. Convex layouts with
/// flat neighbours (a cube's corners) never needed Steiner points in our runs, so flat neighbours
/// are refused only where some edge is reflex: a refused layout is better than a crashed GUI.
std::string checkFlatNeighbours(const StraightLayout& layout)
{
  std::map<EdgeVertices, std::vector<std::size_t>> trianglesAt; // undirected edge -> triangles
  for (std::size_t t = 0; t < layout.triangles.size(); ++t)
  {
    const Triangle& tri = layout.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      trianglesAt[{ std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]) }]
        .push_back(t);
    }
  }
  const auto& x = layout.positions;
  int bySign[3] = { 0, 0, 0 }; // edges whose far vertex is below / on / above the near face
  std::string flat;
  for (const auto& [edge, two] : trianglesAt)
  {
    const Triangle& near = layout.triangles[two[0]];
    const Triangle& far = layout.triangles[two[1]];
    const Id apex = far[0] + far[1] + far[2] - edge[0] - edge[1];
    const int sign = nearlyCoplanar(x[near[0]], x[near[1]], x[near[2]], x[apex])
                       ? 0
                       : orientation(x[near[0]], x[near[1]], x[near[2]], x[apex]);
    ++bySign[sign + 1];
    if (sign == 0 && flat.empty())
    {
      flat = faceText(layout.anchorsOf(near)) + " and " + faceText(layout.anchorsOf(far));
    }
  }
  if (flat.empty() || bySign[0] == 0 || bySign[2] == 0)
  {
    return {};
  }
  return "layout faces " + flat +
         " are coplanar (up to TetGen's tolerance) in a non-convex layout, which libtet 1.5 cannot "
         "be trusted with (it aborts if such a layout needs Steiner points); move one of their "
         "anchors off that plane";
}

/// Interior anchors must lie strictly inside the straight layout, which is a coarse polyhedron
/// that can cut off parts of the curved surface it was traced on.
std::string checkInteriorAnchors(const StraightLayout& layout)
{
  const SurfaceMesh surface = layout.surface();
  const double onDistance = OnLayoutTolerance * boundingBox(layout.positions).diagonal();
  for (Id p = layout.surfacePoints; p < static_cast<Id>(layout.positions.size()); ++p)
  {
    const Vec3& x = layout.positions[p];
    const std::string anchor = "interior anchor " + std::to_string(layout.anchorIds[p]) + " at " +
                               formatPoint(x);
    const SurfacePoint nearest = closestPointOnSurface(surface, x);
    if (nearest.distance <= onDistance)
    {
      return anchor + " lies on layout face " +
             faceText(layout.anchorTriangles[nearest.triangle]) +
             "; make it a surface anchor or move it inside";
    }
    if (std::fabs(windingNumber(surface, x)) < 0.5)
    {
      return anchor + " is outside the straight layout (nearest layout face " +
             faceText(layout.anchorTriangles[nearest.triangle]) +
             "); move it deeper inside or add surface anchors near it";
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// From TetGen's output to the template.

/// The anchors of the tets around TetGen's point s, and the layout faces among them: the
/// arrangement TetGen could not tetrahedralize on its own.
std::string describeSurroundings(const tetgenio& out, const StraightLayout& layout, Id s)
{
  const Id anchors = static_cast<Id>(layout.positions.size());
  std::set<Id> around;
  for (const Tet& tet : tetgen::outputTets(out))
  {
    if (std::find(tet.begin(), tet.end(), s) != tet.end())
    {
      for (const Id v : tet)
      {
        if (v < anchors)
        {
          around.insert(layout.anchorIds[v]);
        }
      }
    }
  }
  std::vector<Triangle> faces;
  for (const Triangle& face : layout.anchorTriangles)
  {
    if (around.count(face[0]) && around.count(face[1]) && around.count(face[2]))
    {
      faces.push_back(face);
    }
  }
  return "among anchors " + idList({ around.begin(), around.end() }) +
         (faces.empty() ? "" : " (faces " + faceList(faces) + ")");
}

/// Where TetGen had to add points, and the advice that follows: an interior anchor at each.
std::string describeSteinerPoints(const tetgenio& out, const StraightLayout& layout)
{
  const Id anchors = static_cast<Id>(layout.positions.size());
  const Id steiner = out.numberofpoints - anchors;
  std::string positions;
  for (Id s = anchors; s < out.numberofpoints && s < anchors + Id(MaxListed); ++s)
  {
    positions += (positions.empty() ? "" : ", ") + formatPoint(tetgen::outputPoint(out, s));
  }
  if (steiner > Id(MaxListed))
  {
    positions += " and " + std::to_string(steiner - Id(MaxListed)) + " more places";
  }
  return "TetGen needs " + std::to_string(steiner) + " Steiner point" + (steiner == 1 ? "" : "s") +
         " to tetrahedralize the layout (a Schönhardt-like arrangement that has no "
         "tetrahedralization on its anchors alone); the first is at " +
         formatPoint(tetgen::outputPoint(out, anchors)) + " " + describeSurroundings(out, layout, anchors) +
         "; add an interior anchor near " + positions;
}

/// TetGen's tets over the layout's points, positively oriented; checks that TetGen added no
/// point and moved none.
std::string readTets(const tetgenio& out, const StraightLayout& layout, std::vector<Tet>& tets)
{
  const Id anchors = static_cast<Id>(layout.positions.size());
  if (out.numberofpoints > anchors)
  {
    return describeSteinerPoints(out, layout);
  }
  if (out.numberofpoints < anchors)
  {
    return "TetGen dropped " + std::to_string(anchors - out.numberofpoints) + " anchors";
  }
  for (Id p = 0; p < anchors; ++p)
  {
    if (!std::equal(layout.positions[p].begin(), layout.positions[p].end(), out.pointlist + 3 * p))
    {
      return "TetGen moved anchor " + std::to_string(layout.anchorIds[p]);
    }
  }
  tetgen::OrientedTets oriented = tetgen::readPositiveTets(out, layout.positions);
  if (oriented.degenerate != InvalidId)
  {
    const Tet& tet = oriented.tets[oriented.degenerate];
    return "the tetrahedralization has a flat tet on anchors " +
           idList({ layout.anchorIds[tet[0]], layout.anchorIds[tet[1]],
             layout.anchorIds[tet[2]], layout.anchorIds[tet[3]] }) +
           ": these four anchors are coplanar; move one of them";
  }
  tets = std::move(oriented.tets);
  return {};
}

/// The template's boundary faces must be exactly the layout's triangles, oriented alike.
std::string checkBoundaryIsLayout(const TemplateComplex& psi, const StraightLayout& layout)
{
  std::set<Triangle> layoutFaces;
  for (const Triangle& face : layout.anchorTriangles)
  {
    layoutFaces.insert(sortedTriangle(face));
    const Id f = psi.faceId(face[0], face[1], face[2]);
    if (f == InvalidId || !psi.isBoundaryFace(f))
    {
      return "layout face " + faceText(face) + " is not on the boundary of its tetrahedralization";
    }
    const Triangle outward = psi.orientedBoundaryFace(f);
    if (!sameCyclicOrder({ face.begin(), face.end() }, { outward.begin(), outward.end() }))
    {
      return "the layout's faces are oriented inwards (face " + faceText(face) +
             " is clockwise seen from outside); reverse the orientation of every face";
    }
  }
  for (std::size_t f = 0; f < psi.faces.size(); ++f)
  {
    if (psi.isBoundaryFace(static_cast<Id>(f)) && !layoutFaces.count(psi.faces[f]))
    {
      return "the tetrahedralization has boundary face " + faceText(psi.faces[f]) +
             ", which is not a layout face";
    }
  }
  return {};
}

/// A solid bounded by a closed surface S has Euler characteristic chi(S) / 2 (V - E + F - T).
std::string checkEulerCharacteristic(const TemplateComplex& psi, const StraightLayout& layout)
{
  const long solid = static_cast<long>(psi.anchorIds.size()) -
                     static_cast<long>(psi.edges.size()) + static_cast<long>(psi.faces.size()) -
                     static_cast<long>(psi.cellFaces.size());
  const long expected = layout.topology.eulerCharacteristic / 2;
  if (solid != expected)
  {
    return "the tetrahedralization has Euler characteristic " + std::to_string(solid) +
           " (V - E + F - T), but a solid bounded by the layout (" +
           genusText(layout.topology.genus()) + ") has " + std::to_string(expected);
  }
  return {};
}

/// psi with its points in ascending anchor id order, so that the written template does not
/// depend on the order in which the layout listed its anchors.
std::string buildTemplate(const StraightLayout& layout, const std::vector<Tet>& tets,
  TemplateComplex& psi)
{
  std::vector<Id> order(layout.anchorIds.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](Id a, Id b) { return layout.anchorIds[a] < layout.anchorIds[b]; });
  std::vector<Id> newIndex(order.size());
  std::vector<Id> anchorIds;
  std::vector<Vec3> positions;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    newIndex[order[k]] = static_cast<Id>(k);
    anchorIds.push_back(layout.anchorIds[order[k]]);
    positions.push_back(layout.positions[order[k]]);
  }
  std::vector<Tet> renumbered = tets;
  for (Tet& tet : renumbered)
  {
    for (Id& v : tet)
    {
      v = newIndex[v];
    }
  }
  const std::string error = psi.buildFromTets(anchorIds, positions, renumbered);
  return error.empty() ? error : "the tetrahedralization is not a valid template: " + error;
}

/// The 3-2 flips of tetrahedralizeLayout's fewestCells (TemplateBuilder.h). Each flip removes a
/// tet, so there are fewer flips than tets; the tets stay positive (checked exactly) and fill
/// the same solid: the three tets around edge ab are its whole star, so the line through a and b
/// meets the triangle cde of the other corners inside, and when a and b lie on opposite sides of
/// its plane the segment does, and cdea and cdeb fill the star. Edges of the layout's triangles
/// are never flipped (the boundary stays the layout). Returns the number of flips.
Id flipThreeToTwo(const StraightLayout& layout, std::vector<Tet>& tets)
{
  std::set<EdgeVertices> boundaryEdges;
  for (const Triangle& t : layout.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      boundaryEdges.insert({ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) });
    }
  }
  const auto orient = [&](Id a, Id b, Id c, Id d)
  {
    return orientation(
      layout.positions[a], layout.positions[b], layout.positions[c], layout.positions[d]);
  };
  Id flips = 0;
  for (bool flipped = true; flipped;)
  {
    flipped = false;
    // Interior edge (by its ends' anchor ids, so that the flips visit the edges in the same
    // order whatever the layout's order) -> its ends as points and its tets.
    std::map<EdgeVertices, std::pair<EdgeVertices, std::vector<std::size_t>>> star;
    for (std::size_t i = 0; i < tets.size(); ++i)
    {
      for (int a = 0; a < 4; ++a)
      {
        for (int b = a + 1; b < 4; ++b)
        {
          const EdgeVertices edge{ std::min(tets[i][a], tets[i][b]),
            std::max(tets[i][a], tets[i][b]) };
          if (!boundaryEdges.count(edge))
          {
            const Id idA = layout.anchorIds[edge[0]], idB = layout.anchorIds[edge[1]];
            auto& entry = star[{ std::min(idA, idB), std::max(idA, idB) }];
            entry.first = edge;
            entry.second.push_back(i);
          }
        }
      }
    }
    for (const auto& [ids, entry] : star)
    {
      (void)ids;
      const EdgeVertices& edge = entry.first;
      const std::vector<std::size_t>& around = entry.second;
      if (around.size() != 3)
      {
        continue;
      }
      std::set<Id> others;
      for (std::size_t i : around)
      {
        for (Id v : tets[i])
        {
          if (v != edge[0] && v != edge[1])
          {
            others.insert(v);
          }
        }
      }
      std::vector<Id> r(others.begin(), others.end());
      std::sort(
        r.begin(), r.end(), [&](Id p, Id q) { return layout.anchorIds[p] < layout.anchorIds[q]; });
      if (r.size() != 3 ||
          orient(r[0], r[1], r[2], edge[0]) * orient(r[0], r[1], r[2], edge[1]) >= 0)
      {
        continue;
      }
      // Corners ordered so that each new tet is positive (VTK's orientation, as readTets makes).
      const int side = orient(r[0], r[1], r[2], edge[0]);
      const Tet first =
        side > 0 ? Tet{ r[0], r[1], r[2], edge[0] } : Tet{ r[1], r[0], r[2], edge[0] };
      const Tet second =
        side > 0 ? Tet{ r[1], r[0], r[2], edge[1] } : Tet{ r[0], r[1], r[2], edge[1] };
      std::vector<Tet> kept;
      for (std::size_t i = 0; i < tets.size(); ++i)
      {
        if (std::find(around.begin(), around.end(), i) == around.end())
        {
          kept.push_back(tets[i]);
        }
      }
      kept.push_back(first);
      kept.push_back(second);
      tets = std::move(kept);
      ++flips;
      flipped = true;
      break; // the stars changed
    }
  }
  return flips;
}

/// Every face of two cells has them on opposite sides (their fourth corners strictly on either
/// side of its plane, exact orientation). With positive tets, at most two cells per face and a
/// boundary equal to a crossing-free layout, that makes the tets an embedding: a flip or a
/// TetGen output with overlapping tets would pass every other check (a 3-2 flip keeps the Euler
/// characteristic).
std::string checkCellsOnBothSides(const TemplateComplex& psi)
{
  for (Id f = 0; f < static_cast<Id>(psi.faces.size()); ++f)
  {
    if (psi.FaceCells[f].size() != 2)
    {
      continue;
    }
    const Triangle& t = psi.faces[f];
    int sides[2] = { 0, 0 };
    for (int k = 0; k < 2; ++k)
    {
      for (Id anchor : psi.cellAnchors[psi.FaceCells[f][k]]) // its four corners
      {
        if (anchor != t[0] && anchor != t[1] && anchor != t[2])
        {
          sides[k] = orientation(psi.anchorPosition(t[0]),
            psi.anchorPosition(t[1]),
            psi.anchorPosition(t[2]),
            psi.anchorPosition(anchor));
        }
      }
    }
    if (sides[0] * sides[1] >= 0)
    {
      return "the cells of face (" + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," +
             std::to_string(t[2]) + ") lie on the same side of it: the tetrahedralization overlaps";
    }
  }
  return {};
}
} // namespace

LayoutTetrahedralization tetrahedralizeLayout(const AnchorLayout& input, bool fewestCells)
{
  LayoutTetrahedralization result;
  StraightLayout layout;
  std::string error = makeStraightLayout(input, layout);
  if (error.empty())
  {
    error = findCrossings(
      layout.surfacePositions(), layout.triangles, layout.anchorTriangles, "the straight layout");
  }
  if (error.empty())
  {
    error = checkFlatNeighbours(layout);
  }
  if (error.empty())
  {
    error = checkInteriorAnchors(layout);
  }
  tetgenio in, out;
  if (error.empty())
  {
    tetgen::fillPlc(layout.surfacePositions(), layout.triangles, tetgen::FacetMarkers::TriangleIds,
      layout.interiorPositions(), in);
    error = tetgen::run("pYQ", in, out);
    if (!error.empty())
    {
      error = "the straight layout: " + error;
    }
  }
  std::vector<Tet> tets;
  if (error.empty())
  {
    error = readTets(out, layout, tets);
  }
  if (error.empty() && fewestCells)
  {
    result.flips = flipThreeToTwo(layout, tets);
  }
  if (error.empty())
  {
    error = buildTemplate(layout, tets, result.psi);
  }
  if (error.empty())
  {
    error = checkBoundaryIsLayout(result.psi, layout);
  }
  if (error.empty())
  {
    error = checkEulerCharacteristic(result.psi, layout);
  }
  if (error.empty())
  {
    error = checkCellsOnBothSides(result.psi);
  }
  if (!error.empty())
  {
    result.psi = TemplateComplex{};
    result.error = error;
  }
  return result;
}
} // namespace crossvol
