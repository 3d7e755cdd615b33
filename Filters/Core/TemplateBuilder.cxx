// SPDX-License-Identifier: AGPL-3.0-or-later
// tetrahedralizeLayout() and the checks of a template against a model.
//
// Decisions:
// - The layout's topology is checked here, by anchor id, rather than with checkClosedManifold():
//   that one names surface point indices, and a user fixing a layout needs anchor ids.
// - TetGen sees one facet per layout triangle, each with its own marker. Unmarked coplanar
//   neighbours would be merged and re-triangulated by TetGen (two triangles of a cube face could
//   swap their diagonal), and then the template's boundary would no longer be the layout.
// - Interior anchors are loose PLC points after the surface anchors: TetGen keeps every input
//   point at its index and exact coordinates, so anything beyond the anchor count is a Steiner
//   point, and its position is the best advice we can give: an interior anchor there is exactly
//   what TetGen needed.
// - With `Y` TetGen never splits a boundary triangle; where the layout cannot be
//   tetrahedralized on its own vertices (Schönhardt's twisted prism) it adds interior points.
// - The helpers that drive TetGen in TetGenMeshing.cxx are file-local there, so this file has its
//   own minimal wrapper (to be merged into one shared TetGen interface).
#include "TemplateBuilder.h"

#include "CyclicOrder.h"
#include "DisjointSets.h"
#include "ExactPredicates.h"
#include "FaceSetTopology.h"
#include "SurfaceGeometry.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

namespace crossvol
{
namespace
{
/// Messages list at most this many entities of one kind (faces, Steiner points).
constexpr std::size_t MaxListed = 4;
/// An interior anchor closer than this (relative to the layout's diagonal) to a layout face lies
/// on it: TetGen would insert it into the face, and the template's boundary would change.
constexpr double OnLayoutTolerance = 1e-9;

// ---------------------------------------------------------------------------------------------
// Message text.

std::string idList(const std::vector<Id>& ids)
{
  std::string text;
  for (const Id id : ids)
  {
    text += (text.empty() ? "" : ", ") + std::to_string(id);
  }
  return text;
}

/// "(3,8,11)"
std::string faceText(const Triangle& anchors)
{
  return "(" + std::to_string(anchors[0]) + "," + std::to_string(anchors[1]) + "," +
         std::to_string(anchors[2]) + ")";
}

/// "(3,8,11), (2,5,9)" for the first MaxListed faces, "and N more" after that.
std::string faceList(const std::vector<Triangle>& faces)
{
  std::string text;
  for (std::size_t k = 0; k < faces.size() && k < MaxListed; ++k)
  {
    text += (k == 0 ? "" : ", ") + faceText(faces[k]);
  }
  if (faces.size() > MaxListed)
  {
    text += " and " + std::to_string(faces.size() - MaxListed) + " more";
  }
  return text;
}

Triangle sortedTriangle(Triangle t)
{
  std::sort(t.begin(), t.end());
  return t;
}

// ---------------------------------------------------------------------------------------------
// Closed-surface topology by anchor id, for the layout and the template's boundary: every edge
// in exactly two faces that traverse it in opposite directions, one fan of faces around every
// vertex.

struct SurfaceCheck
{
  std::string problem; ///< empty for a closed oriented 2-manifold
  ClosedSurfaceTopology topology;
};

/// First problem found with the edges: each directed edge (a, b) must occur exactly once, and so
/// must its reverse (b, a).
std::string checkEdgeUses(const std::vector<Triangle>& faces, const std::string& what)
{
  std::vector<std::tuple<Id, Id, std::size_t>> directed; // (from, to, face)
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace_back(faces[f][k], faces[f][(k + 1) % 3], f);
    }
  }
  std::sort(directed.begin(), directed.end());
  const auto sameEdge = [](const auto& x, const auto& y)
  { return std::get<0>(x) == std::get<0>(y) && std::get<1>(x) == std::get<1>(y); };
  for (std::size_t k = 0; k < directed.size(); ++k)
  {
    const auto& [a, b, f] = directed[k];
    const std::string edge = "edge " + std::to_string(a) + "-" + std::to_string(b);
    if (k + 1 < directed.size() && sameEdge(directed[k], directed[k + 1]))
    {
      return what + " is not a consistently oriented 2-manifold: " + edge +
             " is traversed in the same direction by faces " + faceText(faces[f]) + " and " +
             faceText(faces[std::get<2>(directed[k + 1])]) +
             " (an edge in more than two faces, or faces oriented inconsistently)";
    }
    const auto reverse = std::lower_bound(
      directed.begin(), directed.end(), std::make_tuple(b, a, std::size_t(0)));
    if (reverse == directed.end() || std::get<0>(*reverse) != b || std::get<1>(*reverse) != a)
    {
      return what + " is open: " + edge + " belongs only to face " + faceText(faces[f]) +
             "; every edge must be in exactly two faces (add the missing faces)";
    }
  }
  return {};
}

SurfaceCheck analyzeClosedSurface(const std::vector<Triangle>& faces, const std::string& what)
{
  SurfaceCheck check;
  if (faces.empty())
  {
    check.problem = what + " has no faces";
    return check;
  }
  std::map<Id, std::vector<Triangle>> facesAt;
  for (const Triangle& face : faces)
  {
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2])
    {
      check.problem = what + " face " + faceText(face) + " repeats an anchor";
      return check;
    }
    for (const Id v : face)
    {
      facesAt[v].push_back(face);
    }
  }
  check.problem = checkEdgeUses(faces, what);
  if (!check.problem.empty())
  {
    return check;
  }
  std::map<Id, std::size_t> index; // anchor -> dense vertex index
  for (const auto& [v, around] : facesAt)
  {
    if (fanNeighbors(v, around).empty())
    {
      check.problem = what + " is not a 2-manifold at anchor " + std::to_string(v) +
                      ": its faces form more than one fan (two parts touch only there)";
      return check;
    }
    index.emplace(v, index.size());
  }
  DisjointSets pieces(index.size());
  for (const Triangle& face : faces)
  {
    pieces.unite(index[face[0]], index[face[1]]);
    pieces.unite(index[face[0]], index[face[2]]);
  }
  const long vertices = static_cast<long>(index.size());
  const long triangles = static_cast<long>(faces.size());
  check.topology.components = pieces.countSets();
  check.topology.eulerCharacteristic = vertices - 3 * triangles / 2 + triangles;
  return check;
}

std::string genusText(long genus)
{
  return "genus " + std::to_string(genus);
}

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
// A minimal TetGen wrapper (see the note at the top).

/// The PLC: every layout triangle its own facet (marker = triangle index + 1), and optionally
/// the interior anchors as loose points. tetgenio frees what new[] allocated here.
void fillTetGenInput(const StraightLayout& layout, bool withInteriorPoints, tetgenio& in)
{
  const std::size_t points = withInteriorPoints ? layout.positions.size() : layout.surfacePoints;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points);
  in.pointlist = new REAL[3 * points];
  for (std::size_t p = 0; p < points; ++p)
  {
    std::copy(layout.positions[p].begin(), layout.positions[p].end(), in.pointlist + 3 * p);
  }
  const int facets = static_cast<int>(layout.triangles.size());
  in.numberoffacets = facets;
  in.facetlist = new tetgenio::facet[facets];
  in.facetmarkerlist = new int[facets];
  for (int t = 0; t < facets; ++t)
  {
    in.facetmarkerlist[t] = t + 1;
    tetgenio::facet& facet = in.facetlist[t];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(facet.polygonlist);
    facet.polygonlist->numberofvertices = 3;
    facet.polygonlist->vertexlist = new int[3];
    std::copy(layout.triangles[t].begin(), layout.triangles[t].end(),
      facet.polygonlist->vertexlist);
  }
}

/// libtet built with TETLIBRARY throws an int instead of calling exit().
std::string runTetGen(std::string switches, tetgenio& in, tetgenio& out)
{
  tetgenbehavior behavior;
  if (!behavior.parse_commandline(switches.data()))
  {
    return "TetGen rejected the switches " + switches;
  }
  try
  {
    tetrahedralize(&behavior, &in, &out);
  }
  catch (int code)
  {
    return code == 3 ? "TetGen found a self-intersection in the straight layout"
                     : "TetGen failed on the straight layout (error code " +
                         std::to_string(code) + ")";
  }
  catch (const std::bad_alloc&)
  {
    return "out of memory in TetGen";
  }
  return {};
}

/// TetGen's detector (`d`); meshing a self-intersecting PLC crashes libtet, so this runs first.
std::string findCrossings(const StraightLayout& layout, const std::string& what)
{
  tetgenio in, out;
  fillTetGenInput(layout, false, in);
  const std::string error = runTetGen("pdQ", in, out);
  if (!error.empty() || out.numberoftrifaces == 0)
  {
    return error;
  }
  // The detector lists the intersecting input triangles by their (input) point indices.
  std::vector<Triangle> crossing;
  const auto isInput = [&](int v) { return v >= 0 && v < layout.surfacePoints; };
  for (int k = 0; k < out.numberoftrifaces && out.trifacelist; ++k)
  {
    const int* v = out.trifacelist + 3 * k;
    if (isInput(v[0]) && isInput(v[1]) && isInput(v[2]))
    {
      crossing.push_back(layout.anchorsOf({ v[0], v[1], v[2] }));
    }
  }
  return what + " self-intersects: faces " + faceList(crossing) +
         " cross other faces; move these anchors or add surface anchors between the parts that "
         "cross (e.g. on thin or curled parts), or straighten the layout on a smoothed surface";
}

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

std::vector<Tet> tetsOf(const tetgenio& out)
{
  std::vector<Tet> tets(static_cast<std::size_t>(out.numberoftetrahedra));
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    std::copy(out.tetrahedronlist + out.numberofcorners * t,
      out.tetrahedronlist + out.numberofcorners * t + 4, tets[t].begin());
  }
  return tets;
}

Vec3 outputPoint(const tetgenio& out, Id v)
{
  return { out.pointlist[3 * v], out.pointlist[3 * v + 1], out.pointlist[3 * v + 2] };
}

/// The anchors of the tets around TetGen's point s, and the layout faces among them: the
/// arrangement TetGen could not tetrahedralize on its own.
std::string describeSurroundings(const tetgenio& out, const StraightLayout& layout, Id s)
{
  const Id anchors = static_cast<Id>(layout.positions.size());
  std::set<Id> around;
  for (const Tet& tet : tetsOf(out))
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
    positions += (positions.empty() ? "" : ", ") + formatPoint(outputPoint(out, s));
  }
  if (steiner > Id(MaxListed))
  {
    positions += " and " + std::to_string(steiner - Id(MaxListed)) + " more places";
  }
  return "TetGen needs " + std::to_string(steiner) + " Steiner point" + (steiner == 1 ? "" : "s") +
         " to tetrahedralize the layout (a Schönhardt-like arrangement that has no "
         "tetrahedralization on its anchors alone); the first is at " +
         formatPoint(outputPoint(out, anchors)) + " " + describeSurroundings(out, layout, anchors) +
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
  tets = tetsOf(out);
  for (Tet& tet : tets)
  {
    const auto& x = layout.positions;
    const int sign = orientation(x[tet[0]], x[tet[1]], x[tet[2]], x[tet[3]]);
    if (sign == 0)
    {
      return "the tetrahedralization has a flat tet on anchors " +
             idList({ layout.anchorIds[tet[0]], layout.anchorIds[tet[1]],
               layout.anchorIds[tet[2]], layout.anchorIds[tet[3]] }) +
             ": these four anchors are coplanar; move one of them";
    }
    if (sign < 0)
    {
      std::swap(tet[2], tet[3]); // TetGen's orientation convention is the opposite of VTK's
    }
  }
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

// ---------------------------------------------------------------------------------------------
// Template against model.

/// The template's boundary faces, oriented outwards.
std::vector<Triangle> boundaryFacesOf(const TemplateComplex& psi)
{
  std::vector<Triangle> faces;
  for (std::size_t f = 0; f < psi.faces.size(); ++f)
  {
    if (psi.isBoundaryFace(static_cast<Id>(f)))
    {
      faces.push_back(psi.orientedBoundaryFace(static_cast<Id>(f)));
    }
  }
  return faces;
}

/// The template's boundary as a StraightLayout, for the self-intersection detector.
StraightLayout straightBoundary(const TemplateComplex& psi, const std::vector<Triangle>& faces)
{
  StraightLayout layout;
  layout.anchorIds = psi.anchorIds;
  layout.positions = psi.positions;
  layout.surfacePoints = static_cast<Id>(psi.positions.size());
  layout.anchorTriangles = faces;
  for (const Triangle& face : faces)
  {
    layout.triangles.push_back(
      { psi.pointOfAnchor(face[0]), psi.pointOfAnchor(face[1]), psi.pointOfAnchor(face[2]) });
  }
  return layout;
}

/// anchor id -> model vertex; an id on two vertices is an error.
std::string modelAnchors(const ModelComplex& model, std::map<Id, Id>& vertexOf)
{
  for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()); ++v)
  {
    const Id a = model.anchorOfPoint[v];
    if (a != InvalidId && !vertexOf.emplace(a, v).second)
    {
      return "anchor " + std::to_string(a) + " is on two model vertices (" +
             std::to_string(vertexOf[a]) + " and " + std::to_string(v) + ")";
    }
  }
  return {};
}

std::string compareAnchorIds(const TemplateComplex& psi, const std::map<Id, Id>& vertexOf)
{
  const std::set<Id> inTemplate(psi.anchorIds.begin(), psi.anchorIds.end());
  std::vector<Id> onlyModel, onlyTemplate;
  for (const auto& entry : vertexOf)
  {
    if (!inTemplate.count(entry.first))
    {
      onlyModel.push_back(entry.first);
    }
  }
  for (const Id a : inTemplate)
  {
    if (!vertexOf.count(a))
    {
      onlyTemplate.push_back(a);
    }
  }
  if (onlyModel.empty() && onlyTemplate.empty())
  {
    return {};
  }
  return "the anchor ids of the model and the template differ: only in the model: " +
         (onlyModel.empty() ? "none" : idList(onlyModel)) +
         "; only in the template: " + (onlyTemplate.empty() ? "none" : idList(onlyTemplate));
}

std::string compareSurfaceAnchors(const TemplateComplex& psi, const ModelComplex& model,
  const std::map<Id, Id>& vertexOf)
{
  for (const auto& [a, v] : vertexOf)
  {
    const bool onModelSurface = model.mesh.isBoundaryVertex(v);
    if (onModelSurface != psi.isBoundaryAnchor(a))
    {
      return "anchor " + std::to_string(a) +
             (onModelSurface ? " is on the model's surface but inside the template"
                             : " is inside the model but on the template's boundary") +
             "; a surface anchor must be a boundary vertex of both (move it onto or off the "
             "surface, or fix the template)";
    }
  }
  return {};
}

std::string compareGenus(const ClosedSurfaceTopology& model, const ClosedSurfaceTopology& psi)
{
  if (model.components == psi.components &&
      model.eulerCharacteristic == psi.eulerCharacteristic)
  {
    return {};
  }
  const auto describe = [](const ClosedSurfaceTopology& t)
  {
    return genusText(t.genus()) +
           (t.components == 1 ? "" : " in " + std::to_string(t.components) + " pieces");
  };
  return "genus mismatch: the model's boundary has " + describe(model) +
         ", the template's boundary " + describe(psi) + "; they must be the same surface";
}
} // namespace

LayoutTetrahedralization tetrahedralizeLayout(const AnchorLayout& input)
{
  LayoutTetrahedralization result;
  StraightLayout layout;
  std::string error = makeStraightLayout(input, layout);
  if (error.empty())
  {
    error = findCrossings(layout, "the straight layout");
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
    fillTetGenInput(layout, true, in);
    error = runTetGen("pYQ", in, out);
  }
  std::vector<Tet> tets;
  if (error.empty())
  {
    error = readTets(out, layout, tets);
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
  if (!error.empty())
  {
    result.psi = TemplateComplex{};
    result.error = error;
  }
  return result;
}

std::string verifyTemplateAgainstModel(const TemplateComplex& psi, const ModelComplex& model)
{
  std::map<Id, Id> vertexOf;
  std::string error = modelAnchors(model, vertexOf);
  if (error.empty())
  {
    error = compareAnchorIds(psi, vertexOf);
  }
  if (!error.empty())
  {
    return error;
  }
  const std::vector<Triangle> boundary = boundaryFacesOf(psi);
  const SurfaceCheck check = analyzeClosedSurface(boundary, "the template's boundary");
  error = check.problem;
  if (error.empty())
  {
    error = compareGenus(boundaryTopology(model.mesh), check.topology);
  }
  if (error.empty())
  {
    error = compareSurfaceAnchors(psi, model, vertexOf);
  }
  return error.empty() ? findCrossings(straightBoundary(psi, boundary), "the template's boundary")
                       : error;
}

ClosedSurfaceTopology boundaryTopology(const TetMesh& mesh)
{
  const FaceSetTopology shape = analyzeFaceSet(mesh, mesh.boundaryFaces());
  ClosedSurfaceTopology topology;
  topology.components = shape.components;
  topology.eulerCharacteristic = shape.eulerCharacteristic();
  return topology;
}

int minimumLayoutAnchors(long genus)
{
  if (genus == 2)
  {
    return 10;
  }
  const double heawood = (7.0 + std::sqrt(1.0 + 48.0 * static_cast<double>(genus))) / 2.0;
  // The bound is an integer for g = 0 and 1; the epsilon keeps rounding from lifting it by one.
  return static_cast<int>(std::ceil(heawood - 1e-9));
}

std::string checkLayoutAnchorCount(const ModelComplex& model)
{
  const ClosedSurfaceTopology topology = boundaryTopology(model.mesh);
  if (topology.components != 1)
  {
    return "the model's boundary has " + std::to_string(topology.components) +
           " separate surfaces; the template builder needs one closed boundary surface";
  }
  std::vector<Id> interior;
  int surfaceAnchors = 0;
  for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()); ++v)
  {
    if (model.anchorOfPoint[v] == InvalidId)
    {
      continue;
    }
    if (model.mesh.isBoundaryVertex(v))
    {
      ++surfaceAnchors;
    }
    else
    {
      interior.push_back(model.anchorOfPoint[v]);
    }
  }
  const int needed = minimumLayoutAnchors(topology.genus());
  if (surfaceAnchors >= needed)
  {
    return {};
  }
  const int missing = needed - surfaceAnchors;
  std::string message = "too few surface anchors for a " + genusText(topology.genus()) +
                        " boundary: the model has " + std::to_string(surfaceAnchors) +
                        ", a triangle layout needs at least " + std::to_string(needed) + "; add " +
                        std::to_string(missing) + " surface anchor" + (missing == 1 ? "" : "s") +
                        (topology.genus() > 0 ? " (spread around and along every handle)" : "");
  if (!interior.empty())
  {
    message += interior.size() == 1 ? "; anchor " + idList(interior) + " is inside the solid"
                                    : "; anchors " + idList(interior) + " are inside the solid";
    message += ", not on its surface";
  }
  return message;
}
} // namespace crossvol
