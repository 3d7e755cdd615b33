// SPDX-License-Identifier: AGPL-3.0-or-later
// tetrahedralizeSurface(): surface checks, anchor placement, TetGen runs, and the TetMesh.
//
// Decisions, measured with libtet 1.5.0 on Debian 12 (running TetGen, its self-intersection
// detector and the tet orientation are in TetGenInterface.cxx):
// - The detector runs before any meshing because meshing a self-intersecting surface crashes
//   libtet instead of throwing.
// - Interior anchors are given as isolated points of the PLC, after the surface points. TetGen
//   keeps every input point that lies inside the domain, at its input index and exact
//   coordinates (the `i` switch with an `addin` list also keeps them exactly, but puts them after
//   Steiner points, so their indices would have to be searched for).
// - Meshing uses an unmarked PLC (tetgen::FacetMarkers::None): see there why.
// - `a` without `q` makes TetGen refine to its default radius-edge ratio of 2 anyway.
#include "TetGenMeshing.h"

#include "SurfaceGeometry.h"
#include "TetGenInterface.h"
#include "TextParsing.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>

namespace crossvol
{
namespace
{
/// The calibration never needs more runs than this (tet count ~ 1 / volume bound).
constexpr int MaxTetGenPasses = 4;
/// Stop calibrating once the tet count is this close to the target (relative).
constexpr double TargetTetsSlack = 0.05;
/// TetGen's quality tets average about a fifth of the volume bound (hand.off: a = 1e-5 gives
/// 127k tets of mean volume 1.9e-6), so the first guess for the bound is this many mean volumes.
constexpr double BoundPerMeanTetVolume = 5.0;
/// The smallest surface tolerance used (relative to the diagonal), whatever surfaceTolerance
/// says: a point that close to the surface, an edge or a corner is on it up to rounding, and
/// treating it otherwise would leave a sliver that TetGen cannot recover.
constexpr double MinimumFeature = 1e-12;

std::string joined(const std::vector<std::string>& problems)
{
  std::string text;
  for (const std::string& problem : problems)
  {
    text += (text.empty() ? "" : "; ") + problem;
  }
  return text;
}

std::string anchorText(const Anchor& anchor)
{
  return "anchor " + std::to_string(anchor.id) + " at " + formatPoint(anchor.position);
}

// ---------------------------------------------------------------------------------------------
// Input checks that need more than checkClosedManifold().

std::string checkOptions(const MeshingOptions& options)
{
  if (!(options.maxVolume >= 0) || options.targetTets < 0 || !(options.surfaceTolerance >= 0))
  {
    return "invalid meshing options: maxVolume, targetTets and surfaceTolerance must be >= 0";
  }
  // Below 1 TetGen's refinement does not terminate.
  if (options.radiusEdgeRatio != 0 && !(options.radiusEdgeRatio >= 1))
  {
    return "invalid meshing options: radiusEdgeRatio must be 0 (off) or >= 1";
  }
  return {};
}

/// Indices of `points` sorted by coordinates, so that equal positions are neighbours.
std::vector<Id> sortedByPosition(const std::vector<Vec3>& points)
{
  std::vector<Id> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Id a, Id b) { return points[a] < points[b]; });
  return order;
}

/// Every point must be a corner (TetGen would make a loose point a mesh vertex, or drop it and
/// renumber the rest) and no two may coincide (TetGen merges them).
std::string checkSurfacePoints(const SurfaceMesh& surface)
{
  std::vector<bool> used(surface.points.size(), false);
  for (const Triangle& tri : surface.triangles)
  {
    used[tri[0]] = used[tri[1]] = used[tri[2]] = true;
  }
  const auto unused = std::find(used.begin(), used.end(), false);
  if (unused != used.end())
  {
    return "surface point " + std::to_string(unused - used.begin()) +
           " is not a corner of any triangle; remove unreferenced points";
  }
  const std::vector<Id> order = sortedByPosition(surface.points);
  for (size_t k = 1; k < order.size(); ++k)
  {
    if (surface.points[order[k]] == surface.points[order[k - 1]])
    {
      return "surface points " + std::to_string(order[k - 1]) + " and " + std::to_string(order[k]) +
             " coincide at " + formatPoint(surface.points[order[k]]);
    }
  }
  return {};
}

/// validateAnchors(), and no two anchors at one position (TetGen would merge them).
std::string checkAnchorList(const std::vector<Anchor>& anchors)
{
  const std::string invalid = validateAnchors(anchors);
  if (!invalid.empty())
  {
    return invalid;
  }
  std::vector<Vec3> positions;
  for (const Anchor& anchor : anchors)
  {
    positions.push_back(anchor.position);
  }
  const std::vector<Id> order = sortedByPosition(positions);
  for (size_t k = 1; k < order.size(); ++k)
  {
    if (positions[order[k]] == positions[order[k - 1]])
    {
      return "anchors " + std::to_string(anchors[order[k - 1]].id) + " and " +
             std::to_string(anchors[order[k]].id) + " are at the same position";
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Self-intersections (TetGenInterface runs the detector).

/// TetGen's detector (`d`): empty when no two triangles intersect, else a message naming one.
std::string findSelfIntersections(const SurfaceMesh& surface)
{
  const tetgen::SelfIntersections found =
    tetgen::findSelfIntersections(surface.points, surface.triangles);
  if (!found.error.empty() || found.triangles.empty())
  {
    return found.error;
  }
  const Id first = found.triangles[0];
  std::string example = "triangle " + std::to_string(first);
  if (first >= 0 && first < static_cast<Id>(surface.triangles.size()))
  {
    const Triangle& tri = surface.triangles[first];
    example += " (" + std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
               std::to_string(tri[2]) + ")";
  }
  return "self-intersecting surface: " + std::to_string(found.triangles.size()) +
         " triangles intersect others, e.g. " + example;
}

// ---------------------------------------------------------------------------------------------
// Anchor placement.

/// What TetGen gets: the surface with the surface anchors inserted, the interior anchors as
/// loose points after it, and where each anchor went.
struct PlcInput
{
  SurfaceMesh surface;
  std::vector<Vec3> interiorPoints;
  std::vector<Id> anchorPoint; ///< per anchor (in input order): its PLC point index
};

/// Inserts surface anchors one at a time, exactly at their positions, keeping the surface a
/// closed oriented manifold: a corner within tolerance moves onto the anchor (by at most the
/// tolerance), a side within tolerance is split (its two triangles become four), otherwise the
/// nearest triangle is split into three.
class SurfaceAnchorInserter
{
public:
  SurfaceAnchorInserter(SurfaceMesh& surface, double snapDistance)
    : Surface(surface)
    , SnapDistance(snapDistance)
    , AnchorAt(surface.points.size(), InvalidId)
  {
  }

  /// Returns the anchor's point index, or InvalidId with `error` set.
  Id insert(const Anchor& anchor, std::string& error)
  {
    const Vec3& p = anchor.position;
    const SurfacePoint hit = closestPointOnSurface(Surface, p);
    const Triangle tri = Surface.triangles[hit.triangle];
    const int corner = nearestCorner(tri, p);
    Id point = InvalidId;
    if (distance(p, Surface.points[tri[corner]]) <= SnapDistance)
    {
      point = tri[corner];
      if (AnchorAt[point] != InvalidId)
      {
        error = "anchors " + std::to_string(AnchorAt[point]) + " and " + std::to_string(anchor.id) +
                " are both within the surface tolerance of surface vertex " + std::to_string(point);
        return InvalidId;
      }
      Surface.points[point] = p;
    }
    else
    {
      const int side = nearestSide(tri, p);
      point = distanceToSegment(
                p, Surface.points[tri[side]], Surface.points[tri[(side + 1) % 3]]) <= SnapDistance
                ? splitSide(hit.triangle, side, p)
                : splitTriangle(hit.triangle, p);
    }
    AnchorAt.resize(Surface.points.size(), InvalidId);
    AnchorAt[point] = anchor.id;
    return point;
  }

private:
  int nearestCorner(const Triangle& tri, const Vec3& p) const
  {
    int best = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (distance(p, Surface.points[tri[k]]) < distance(p, Surface.points[tri[best]]))
      {
        best = k;
      }
    }
    return best;
  }

  /// Side k runs from corner k to corner k + 1.
  int nearestSide(const Triangle& tri, const Vec3& p) const
  {
    const auto sideDistance = [&](int k)
    { return distanceToSegment(p, Surface.points[tri[k]], Surface.points[tri[(k + 1) % 3]]); };
    int best = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (sideDistance(k) < sideDistance(best))
      {
        best = k;
      }
    }
    return best;
  }

  Id addPoint(const Vec3& p)
  {
    Surface.points.push_back(p);
    return static_cast<Id>(Surface.points.size() - 1);
  }

  /// (a, b, c) -> (a, b, p), (b, c, p), (c, a, p): same orientation.
  Id splitTriangle(Id t, const Vec3& position)
  {
    const Id p = addPoint(position);
    const Triangle tri = Surface.triangles[t];
    Surface.triangles[t] = { tri[0], tri[1], p };
    Surface.triangles.push_back({ tri[1], tri[2], p });
    Surface.triangles.push_back({ tri[2], tri[0], p });
    return p;
  }

  /// Splits side (a, b) of triangle t and the same side of the triangle across it.
  Id splitSide(Id t, int side, const Vec3& position)
  {
    const Id a = Surface.triangles[t][side], b = Surface.triangles[t][(side + 1) % 3];
    const Id across = triangleWithSide(b, a);
    const Id p = addPoint(position);
    splitTriangleSide(t, a, b, p);
    splitTriangleSide(across, b, a, p);
    return p;
  }

  /// Triangle t has directed side (a, b): (a, b, c) -> (a, p, c), (p, b, c).
  void splitTriangleSide(Id t, Id a, Id b, Id p)
  {
    Triangle& tri = Surface.triangles[t];
    const Id c = tri[0] + tri[1] + tri[2] - a - b;
    tri = { a, p, c };
    Surface.triangles.push_back({ p, b, c });
  }

  /// The triangle traversing side a -> b (one exists: the surface is closed and oriented).
  Id triangleWithSide(Id a, Id b) const
  {
    for (Id t = 0; t < static_cast<Id>(Surface.triangles.size()); ++t)
    {
      const Triangle& tri = Surface.triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        if (tri[k] == a && tri[(k + 1) % 3] == b)
        {
          return t;
        }
      }
    }
    return InvalidId;
  }

  SurfaceMesh& Surface;
  double SnapDistance;
  std::vector<Id> AnchorAt; ///< per surface point: the anchor id placed there, or InvalidId
};

/// Classifies anchors against the input surface (near it: surface anchor; else inside: interior
/// anchor; else an error), then places them: surface anchors first, because they add surface
/// points, and the interior anchors' indices follow all surface points.
std::string placeAnchors(const SurfaceMesh& surface,
  const std::vector<Anchor>& anchors,
  double surfaceTolerance,
  PlcInput& plc)
{
  const double nearDistance =
    std::max(surfaceTolerance, MinimumFeature) * boundingBox(surface.points).diagonal();
  std::vector<bool> onSurface(anchors.size());
  for (size_t k = 0; k < anchors.size(); ++k)
  {
    const double d = closestPointOnSurface(surface, anchors[k].position).distance;
    onSurface[k] = d <= nearDistance;
    // |winding number| is 1 inside whichever way the surface is oriented, 0 outside.
    if (!onSurface[k] && std::fabs(windingNumber(surface, anchors[k].position)) < 0.5)
    {
      char away[32];
      std::snprintf(away, sizeof(away), "%g", d);
      return anchorText(anchors[k]) + " is outside the solid, " + away + " from the surface";
    }
  }
  plc.surface = surface;
  plc.anchorPoint.assign(anchors.size(), InvalidId);
  SurfaceAnchorInserter inserter(plc.surface, nearDistance);
  for (size_t k = 0; k < anchors.size(); ++k)
  {
    std::string error;
    if (onSurface[k] && (plc.anchorPoint[k] = inserter.insert(anchors[k], error)) == InvalidId)
    {
      return error;
    }
  }
  for (size_t k = 0; k < anchors.size(); ++k)
  {
    if (!onSurface[k])
    {
      plc.anchorPoint[k] = static_cast<Id>(plc.surface.points.size() + plc.interiorPoints.size());
      plc.interiorPoints.push_back(anchors[k].position);
    }
  }
  return {};
}

/// The surface checks, before and after anchor insertion (which moves corners and adds
/// triangles, so it could in principle fold the surface).
std::string checkSurface(const SurfaceMesh& surface, const char* context)
{
  std::string error = joined(checkClosedManifold(surface));
  if (error.empty())
  {
    error = checkSurfacePoints(surface);
  }
  if (error.empty())
  {
    error = findSelfIntersections(surface);
  }
  return error.empty() ? error : context + error;
}

// ---------------------------------------------------------------------------------------------
// Meshing and tet-count calibration.

/// Reports progress; false when the caller asked to stop.
bool report(const ProgressCallback& progress, double fraction)
{
  return !progress || progress(fraction);
}

std::string meshingSwitches(const MeshingOptions& options, double maxVolume)
{
  std::string switches = "p";
  if (options.radiusEdgeRatio > 0)
  {
    switches += "q" + text::formatExact(options.radiusEdgeRatio);
  }
  if (maxVolume > 0)
  {
    switches += "a" + text::formatExact(maxVolume);
  }
  return switches + (options.preserveSurface ? "Y" : "") + "Q";
}

struct TetGenMesh
{
  std::string error;
  std::unique_ptr<tetgenio> out;
  Id tets() const { return out ? out->numberoftetrahedra : 0; }
};

TetGenMesh meshOnce(const PlcInput& plc, const MeshingOptions& options, double maxVolume)
{
  tetgenio in;
  tetgen::fillPlc(
    plc.surface.points, plc.surface.triangles, tetgen::FacetMarkers::None, plc.interiorPoints, in);
  TetGenMesh mesh{ {}, std::make_unique<tetgenio>() };
  mesh.error = tetgen::run(meshingSwitches(options, maxVolume), in, *mesh.out);
  return mesh;
}

/// Meshes with a volume bound calibrated towards options.targetTets: the tet count goes roughly
/// like bound^-beta; beta starts at 1 and is re-estimated from the last two runs (a secant in
/// log-log space). Keeps the run closest to the target.
TetGenMesh meshToTarget(const PlcInput& plc,
  const MeshingOptions& options,
  double solidVolume,
  int& passes,
  const ProgressCallback& progress)
{
  const double target = static_cast<double>(options.targetTets);
  double bound = BoundPerMeanTetVolume * solidVolume / target;
  double previousBound = 0, previousTets = 0, beta = 1;
  TetGenMesh best;
  for (passes = 1; passes <= MaxTetGenPasses; ++passes)
  {
    TetGenMesh mesh = meshOnce(plc, options, bound);
    if (!mesh.error.empty())
    {
      return mesh;
    }
    const double tets = mesh.tets();
    if (!best.out || std::fabs(tets - target) < std::fabs(best.tets() - target))
    {
      best = std::move(mesh);
    }
    if (!report(progress, 0.2 + 0.7 * passes / MaxTetGenPasses))
    {
      return { "cancelled", nullptr };
    }
    if (std::fabs(tets - target) <= TargetTetsSlack * target || passes == MaxTetGenPasses)
    {
      break;
    }
    if (previousTets > 0 && tets != previousTets)
    {
      beta = std::clamp(-std::log(tets / previousTets) / std::log(bound / previousBound), 0.3, 2.0);
    }
    else if (previousTets > 0)
    {
      break; // the bound no longer changes the mesh: the surface or the ratio decides its size
    }
    previousBound = bound;
    previousTets = tets;
    bound *= std::pow(tets / target, 1.0 / beta);
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// From TetGen's output to the result.

/// TetGen's points must start with the PLC's points, unchanged and in order: that is what makes
/// the surface points the first mesh points and the anchors exact.
std::string checkPointPrefix(const tetgenio& out, const PlcInput& plc)
{
  const size_t surfacePoints = plc.surface.points.size();
  const size_t count = surfacePoints + plc.interiorPoints.size();
  if (static_cast<size_t>(out.numberofpoints) < count)
  {
    return "TetGen dropped input points (" + std::to_string(out.numberofpoints) + " points for " +
           std::to_string(count) + " input points)";
  }
  for (size_t v = 0; v < count; ++v)
  {
    const Vec3& expected =
      v < surfacePoints ? plc.surface.points[v] : plc.interiorPoints[v - surfacePoints];
    if (!std::equal(expected.begin(), expected.end(), out.pointlist + 3 * v))
    {
      return "TetGen moved or renumbered input point " + std::to_string(v);
    }
  }
  return {};
}

/// Builds the TetMesh, orienting every tet positively (exact predicate).
std::string buildTetMesh(const tetgenio& out, TetMesh& mesh)
{
  std::vector<Vec3> points = tetgen::outputPoints(out);
  tetgen::OrientedTets tets = tetgen::readPositiveTets(out, points);
  if (!tets.error.empty())
  {
    return tets.error;
  }
  const std::string error = mesh.build(std::move(points), std::move(tets.tets));
  return error.empty() ? error : "TetGen's mesh: " + error;
}

/// anchorOfPoint from the PLC indices, checking that each anchor is exactly at its position.
std::string mapAnchors(const std::vector<Anchor>& anchors,
  const PlcInput& plc,
  MeshingResult& result)
{
  result.anchorOfPoint.assign(result.mesh.numberOfPoints(), InvalidId);
  for (size_t k = 0; k < anchors.size(); ++k)
  {
    const Id v = plc.anchorPoint[k];
    if (result.mesh.point(v) != anchors[k].position)
    {
      return anchorText(anchors[k]) + " is not exactly at mesh vertex " + std::to_string(v);
    }
    result.anchorOfPoint[v] = anchors[k].id;
  }
  return {};
}

std::string checkInput(const SurfaceMesh& surface,
  const std::vector<Anchor>& anchors,
  const MeshingOptions& options)
{
  std::string error = checkOptions(options);
  if (error.empty())
  {
    error = checkAnchorList(anchors);
  }
  return error.empty() ? checkSurface(surface, "") : error;
}

std::string preparePlc(const SurfaceMesh& surface,
  const std::vector<Anchor>& anchors,
  const MeshingOptions& options,
  PlcInput& plc)
{
  const std::string error = placeAnchors(surface, anchors, options.surfaceTolerance, plc);
  const bool surfaceChanged = plc.surface.triangles.size() != surface.triangles.size() ||
                              plc.surface.points != surface.points;
  return error.empty() && surfaceChanged
           ? checkSurface(plc.surface, "after inserting the surface anchors: ")
           : error;
}

std::string fillResult(const tetgenio& out,
  const PlcInput& plc,
  const std::vector<Anchor>& anchors,
  MeshingResult& result)
{
  std::string error = checkPointPrefix(out, plc);
  if (error.empty())
  {
    error = buildTetMesh(out, result.mesh);
  }
  return error.empty() ? mapAnchors(anchors, plc, result) : error;
}
} // namespace

MeshingResult tetrahedralizeSurface(const SurfaceMesh& surface,
  const std::vector<Anchor>& anchors,
  const MeshingOptions& options,
  const ProgressCallback& progress)
{
  MeshingResult result;
  const auto fail = [&result](std::string error)
  {
    MeshingResult failed;
    failed.error = std::move(error);
    failed.tetgenPasses = result.tetgenPasses;
    return failed;
  };
  std::string error = checkInput(surface, anchors, options);
  if (!error.empty() || !report(progress, 0.05))
  {
    return fail(error.empty() ? "cancelled" : error);
  }
  PlcInput plc;
  error = preparePlc(surface, anchors, options, plc);
  if (!error.empty() || !report(progress, 0.2))
  {
    return fail(error.empty() ? "cancelled" : error);
  }
  TetGenMesh tetgen =
    options.targetTets > 0
      ? meshToTarget(plc, options, enclosedVolume(plc.surface), result.tetgenPasses, progress)
      : meshOnce(plc, options, options.maxVolume);
  result.tetgenPasses = std::max(result.tetgenPasses, 1);
  if (!tetgen.error.empty() || !report(progress, 0.9))
  {
    return fail(tetgen.error.empty() ? "cancelled" : tetgen.error);
  }
  error = fillResult(*tetgen.out, plc, anchors, result);
  if (!error.empty())
  {
    return fail(error);
  }
  report(progress, 1.0);
  return result;
}
ModelComplex toModel(MeshingResult&& meshed)
{
  ModelComplex model;
  model.mesh = std::move(meshed.mesh);
  model.anchorOfPoint = std::move(meshed.anchorOfPoint);
  model.tetDomain.assign(static_cast<size_t>(model.mesh.numberOfTets()), InvalidId);
  return model;
}
} // namespace crossvol
