// SPDX-License-Identifier: AGPL-3.0-or-later
// The template builder's surface topology and message text (see TemplateTopology.h).
//
// Decisions:
// - The layout's topology is checked here, by anchor id, rather than with checkClosedManifold():
//   that one names surface point indices, and a user fixing a layout needs anchor ids.
// - Crossings are named by the faces TetGen's detector reports (by their facet marker), in the
//   layout's own corner order.
#include "TemplateTopology.h"

#include "CyclicOrder.h"
#include "DisjointSets.h"
#include "TetGenInterface.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace crossvol
{
namespace templates
{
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

namespace
{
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
} // namespace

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
// Self-intersections.

std::string findCrossings(const std::vector<Vec3>& points,
  const std::vector<Triangle>& byPoint,
  const std::vector<Triangle>& byAnchor,
  const std::string& what)
{
  const tetgen::SelfIntersections found =
    tetgen::findSelfIntersections(points, byPoint);
  if (!found.error.empty())
  {
    return what + ": " + found.error;
  }
  if (found.triangles.empty())
  {
    return {};
  }
  std::vector<Triangle> crossing;
  for (const Id t : found.triangles)
  {
    if (t >= 0 && t < static_cast<Id>(byAnchor.size()))
    {
      crossing.push_back(byAnchor[t]);
    }
  }
  return what + " self-intersects: faces " + faceList(crossing) +
         " cross other faces; move these anchors or add surface anchors between the parts that "
         "cross (e.g. on thin or curled parts), or straighten the layout on a smoothed surface";
}
} // namespace templates
} // namespace crossvol
