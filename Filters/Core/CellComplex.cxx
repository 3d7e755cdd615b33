// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CellComplex.h"

#include "CyclicOrder.h"
#include "ExactPredicates.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace crossvol
{
namespace
{
constexpr double TwoPi = 6.283185307179586;


template<typename Key>
Id lookup(const std::map<Key, Id>& map, const Key& key)
{
  const auto it = map.find(key);
  return it == map.end() ? InvalidId : it->second;
}

template<typename T>
void sortUnique(std::vector<T>& values)
{
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
}

template<typename T>
Id indexIn(const std::vector<T>& sortedValues, const T& value)
{
  const auto it = std::lower_bound(sortedValues.begin(), sortedValues.end(), value);
  return static_cast<Id>(it - sortedValues.begin());
}

std::string anchorList(const std::vector<Id>& anchorIds, const Tet& tet)
{
  std::string text;
  for (Id p : tet)
  {
    text += (text.empty() ? "" : " ") + std::to_string(anchorIds[p]);
  }
  return text;
}

/// Anchor ids must be usable as keys: non-negative and distinct.
std::string checkAnchorIds(const std::vector<Id>& anchorIds, std::size_t positionCount)
{
  if (anchorIds.size() != positionCount)
  {
    return "template has " + std::to_string(anchorIds.size()) + " anchor ids but " +
           std::to_string(positionCount) + " positions";
  }
  std::vector<Id> sorted = anchorIds;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i)
  {
    if (sorted[i] < 0)
    {
      return "template anchor id " + std::to_string(sorted[i]) + " is negative";
    }
    if (i > 0 && sorted[i] == sorted[i - 1])
    {
      return "template anchor id " + std::to_string(sorted[i]) + " is used by two points";
    }
  }
  return {};
}

/// Tets must index existing points, use four distinct ones, be positive (exactly) and leave no
/// point unused (an anchor in no cell could never be matched by a model).
std::string checkTemplateTets(const std::vector<Id>& anchorIds,
  const std::vector<Vec3>& positions,
  const std::vector<Tet>& tets)
{
  if (tets.empty())
  {
    return "template has no tets";
  }
  const Id pointCount = static_cast<Id>(positions.size());
  std::vector<char> used(positions.size(), 0);
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    const Tet& tet = tets[t];
    for (Id p : tet)
    {
      if (p < 0 || p >= pointCount)
      {
        return "template tet " + std::to_string(t) + " has point index " + std::to_string(p) +
               " out of range";
      }
      used[p] = 1;
    }
    const Tet sorted = sortedIds(tet);
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      return "template tet " + std::to_string(t) + " repeats a point";
    }
    if (orientation(positions[tet[0]], positions[tet[1]], positions[tet[2]], positions[tet[3]]) <=
        0)
    {
      return "template tet " + std::to_string(t) + " (anchors " + anchorList(anchorIds, tet) +
             ") is not positively oriented";
    }
  }
  const auto unused = std::find(used.begin(), used.end(), 0);
  if (unused != used.end())
  {
    return "template anchor " + std::to_string(anchorIds[unused - used.begin()]) + " is in no tet";
  }
  return {};
}

/// Angle of `point` about the axis from `origin` along `axis`, measured counter-clockwise by the
/// right-hand rule from the reference direction `reference` (perpendicular to the axis).
double angleAbout(const Vec3& origin, const Vec3& axis, const Vec3& reference, const Vec3& point)
{
  const Vec3 w = point - origin;
  const double y = dot(cross(reference, w), axis) / norm(axis);
  const double angle = std::atan2(y, dot(reference, w));
  return angle < 0 ? angle + TwoPi : angle;
}

/// Counter-clockwise angular distance from angle `from` to angle `to`, in [0, 2 pi).
double sweep(double from, double to)
{
  const double d = to - from;
  return d < 0 ? d + TwoPi : d;
}

/// True when a cell containing both faces (consecutive around an edge at angles angleA, angleB)
/// fills the counter-clockwise sweep from A to B, judged by where its centroid lies.
template<typename AngleOf>
bool cellFillsSweep(const TemplateComplex& psi,
  Id faceA,
  Id faceB,
  double angleA,
  double angleB,
  const AngleOf& angleOf)
{
  const std::vector<Id>& cellsB = psi.FaceCells[faceB];
  for (Id c : psi.FaceCells[faceA])
  {
    const bool sharesB = std::find(cellsB.begin(), cellsB.end(), c) != cellsB.end();
    if (sharesB && sweep(angleA, angleOf(psi.cellCentroid(c))) < sweep(angleA, angleB))
    {
      return true;
    }
  }
  return false;
}

/// cellTets for hand-edited templates: each four-faced cell is a tet, oriented positively.
void deriveCellTets(TemplateComplex& psi)
{
  psi.cellTets.assign(psi.cellFaces.size(), {});
  for (std::size_t c = 0; c < psi.cellFaces.size(); ++c)
  {
    if (psi.cellFaces[c].size() != 4 || psi.cellAnchors[c].size() != 4)
    {
      continue; // a merged polyhedron: its tets are not needed here
    }
    Tet tet{};
    for (int i = 0; i < 4; ++i)
    {
      tet[i] = psi.pointOfAnchor(psi.cellAnchors[c][i]);
    }
    const auto& x = psi.positions;
    if (orientation(x[tet[0]], x[tet[1]], x[tet[2]], x[tet[3]]) < 0)
    {
      std::swap(tet[2], tet[3]);
    }
    psi.cellTets[c].assign(tet.begin(), tet.end());
  }
}

/// The template's boundary faces that have `anchorId` as a corner (templates are small: a scan).
std::vector<Id> boundaryFacesAt(const TemplateComplex& psi, Id anchorId)
{
  std::vector<Id> result;
  for (std::size_t f = 0; f < psi.faces.size(); ++f)
  {
    const Triangle& a = psi.faces[f];
    if (psi.isBoundaryFace(static_cast<Id>(f)) &&
        std::find(a.begin(), a.end(), anchorId) != a.end())
    {
      result.push_back(static_cast<Id>(f));
    }
  }
  return result;
}
} // namespace

std::string TemplateComplex::buildFromTets(std::vector<Id> newAnchorIds,
  std::vector<Vec3> newPositions,
  const std::vector<Tet>& tets)
{
  *this = TemplateComplex{};
  std::string error = checkAnchorIds(newAnchorIds, newPositions.size());
  if (error.empty())
  {
    error = checkTemplateTets(newAnchorIds, newPositions, tets);
  }
  if (!error.empty())
  {
    return error;
  }
  anchorIds = std::move(newAnchorIds);
  positions = std::move(newPositions);

  // Cells in canonical order: by their sorted anchor quadruple.
  std::vector<std::pair<Tet, Tet>> cells; // (sorted anchor ids, tet as point indices)
  for (const Tet& tet : tets)
  {
    cells.push_back(
      { sortedIds(
          Tet{ anchorIds[tet[0]], anchorIds[tet[1]], anchorIds[tet[2]], anchorIds[tet[3]] }),
        tet });
  }
  std::sort(cells.begin(), cells.end());
  for (std::size_t c = 1; c < cells.size(); ++c)
  {
    if (cells[c].first == cells[c - 1].first)
    {
      return "two template tets have the same corners (anchors " +
             anchorList(anchorIds, cells[c].second) + ")";
    }
  }
  for (const auto& cell : cells)
  {
    const Tet& a = cell.first;
    for (const auto& pair : TetEdgeVertices)
    {
      edges.push_back({ a[pair[0]], a[pair[1]] });
    }
    for (const auto& triple : TetFaceVertices)
    {
      faces.push_back(sortedIds(Triangle{ a[triple[0]], a[triple[1]], a[triple[2]] }));
    }
  }
  sortUnique(edges);
  sortUnique(faces);
  for (const auto& cell : cells)
  {
    const Tet& a = cell.first;
    cellAnchors.push_back({ a.begin(), a.end() });
    cellTets.push_back({ cell.second.begin(), cell.second.end() });
    std::vector<Id> ids;
    for (const auto& triple : TetFaceVertices)
    {
      ids.push_back(
        indexIn(faces, sortedIds(Triangle{ a[triple[0]], a[triple[1]], a[triple[2]] })));
    }
    std::sort(ids.begin(), ids.end());
    cellFaces.push_back(ids);
  }
  finalize();
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (FaceCells[f].size() > 2)
    {
      const Triangle& a = faces[f];
      error = "template face (anchors " + std::to_string(a[0]) + " " + std::to_string(a[1]) + " " +
              std::to_string(a[2]) + ") is in " + std::to_string(FaceCells[f].size()) + " cells";
      *this = TemplateComplex{};
      return error;
    }
  }
  return {};
}

void TemplateComplex::finalize()
{
  AnchorLookup.clear();
  for (std::size_t p = 0; p < anchorIds.size(); ++p)
  {
    AnchorLookup[anchorIds[p]] = static_cast<Id>(p);
  }
  EdgeLookup.clear();
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    EdgeLookup[sortedIds(edges[e])] = static_cast<Id>(e);
  }
  FaceLookup.clear();
  EdgeFaces.assign(edges.size(), {});
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const Triangle& a = faces[f];
    FaceLookup[sortedIds(a)] = static_cast<Id>(f);
    for (int i = 0; i < 3; ++i)
    {
      const Id e = edgeId(a[i], a[(i + 1) % 3]);
      if (e != InvalidId)
      {
        EdgeFaces[e].push_back(static_cast<Id>(f)); // f ascends, so each list stays sorted
      }
    }
  }
  FaceCells.assign(faces.size(), {});
  for (std::size_t c = 0; c < cellFaces.size(); ++c)
  {
    for (Id f : cellFaces[c])
    {
      FaceCells[f].push_back(static_cast<Id>(c));
    }
  }
  if (cellTets.size() != cellFaces.size())
  {
    deriveCellTets(*this);
  }
}

Id TemplateComplex::edgeId(Id anchorA, Id anchorB) const
{
  return lookup(EdgeLookup, sortedIds(EdgeVertices{ anchorA, anchorB }));
}

Id TemplateComplex::faceId(Id anchorA, Id anchorB, Id anchorC) const
{
  return lookup(FaceLookup, sortedIds(Triangle{ anchorA, anchorB, anchorC }));
}

bool TemplateComplex::isBoundaryFace(Id f) const
{
  return FaceCells[f].size() == 1;
}

bool TemplateComplex::isBoundaryEdge(Id e) const
{
  return std::any_of(
    EdgeFaces[e].begin(), EdgeFaces[e].end(), [this](Id f) { return isBoundaryFace(f); });
}

Id TemplateComplex::pointOfAnchor(Id anchorId) const
{
  return lookup(AnchorLookup, anchorId);
}

bool TemplateComplex::isBoundaryAnchor(Id anchorId) const
{
  return !boundaryFacesAt(*this, anchorId).empty();
}

Vec3 TemplateComplex::cellCentroid(Id c) const
{
  Vec3 sum{ 0, 0, 0 };
  for (Id a : cellAnchors[c])
  {
    sum = sum + anchorPosition(a);
  }
  return (1.0 / static_cast<double>(cellAnchors[c].size())) * sum;
}

Triangle TemplateComplex::orientedBoundaryFace(Id f) const
{
  Triangle a = faces[f];
  // Counter-clockwise from outside means the cell lies on the negative side of the face's plane
  // (VTK's positive tets have each face counter-clockwise seen from outside).
  const Vec3 inside = cellCentroid(FaceCells[f][0]);
  if (orientation(anchorPosition(a[0]), anchorPosition(a[1]), anchorPosition(a[2]), inside) > 0)
  {
    std::swap(a[1], a[2]);
  }
  return a;
}

std::vector<Id> TemplateComplex::boundaryEdgesAroundAnchor(Id anchorId) const
{
  std::vector<Triangle> fan;
  for (Id f : boundaryFacesAt(*this, anchorId))
  {
    fan.push_back(orientedBoundaryFace(f));
  }
  std::vector<Id> order;
  for (Id neighbor : fanNeighbors(anchorId, fan))
  {
    order.push_back(edgeId(anchorId, neighbor));
  }
  return order;
}

std::vector<Id> TemplateComplex::facesAroundEdge(Id e) const
{
  std::vector<Id> around = EdgeFaces[e];
  if (around.size() < 2)
  {
    return around;
  }
  const Vec3& origin = anchorPosition(edges[e][0]);
  const Vec3 axis = anchorPosition(edges[e][1]) - origin;
  auto third = [this, e](Id f)
  {
    const Triangle& a = faces[f];
    return *std::find_if(
      a.begin(), a.end(), [&](Id x) { return x != edges[e][0] && x != edges[e][1]; });
  };
  const Vec3 w0 = anchorPosition(third(around[0])) - origin;
  const Vec3 reference = w0 - (dot(w0, axis) / dot(axis, axis)) * axis;
  auto angle = [&](const Vec3& p) { return angleAbout(origin, axis, reference, p); };

  std::vector<std::pair<double, Id>> byAngle;
  for (Id f : around)
  {
    byAngle.emplace_back(angle(anchorPosition(third(f))), f);
  }
  std::sort(byAngle.begin(), byAngle.end());
  const std::size_t n = byAngle.size();
  // Start an interior edge's cycle at its smallest face id (any start is equally right), and a
  // boundary edge's fan just after the one gap between consecutive faces that no cell fills:
  // the fan then sweeps through the solid from one boundary face to the other.
  std::size_t start = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t j = (i + 1) % n;
    if (isBoundaryEdge(e))
    {
      if (!cellFillsSweep(
            *this, byAngle[i].second, byAngle[j].second, byAngle[i].first, byAngle[j].first, angle))
      {
        start = j;
        break;
      }
    }
    else if (byAngle[i].second < byAngle[start].second)
    {
      start = i;
    }
  }
  std::vector<Id> order;
  for (std::size_t k = 0; k < n; ++k)
  {
    order.push_back(byAngle[(start + k) % n].second);
  }
  return order;
}

} // namespace crossvol
