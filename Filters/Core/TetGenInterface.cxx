// SPDX-License-Identifier: AGPL-3.0-or-later
// The shared TetGen wrapper (see TetGenInterface.h).
//
// Decisions, measured with libtet 1.5.0 on Debian 12:
// - Self-intersections: with `d`, tetrahedralize() only detects; `out` then holds the intersecting
//   input triangles (trifacelist, trifacemarkerlist = the facet marker we give: triangle index
//   + 1) and is empty for a clean surface.
// - TetGen's tets come out positive in VTK's sense (its own orient3d is negative for them); we
//   still check each with the exact predicate and swap two corners where needed.
#include "TetGenInterface.h"

#include "ExactPredicates.h"

#include <tetgen.h>

#include <algorithm>
#include <mutex>
#include <new>
#include <numeric>

namespace crossvol
{
namespace tetgen
{
void fillPlc(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles,
  FacetMarkers markers,
  const std::vector<Vec3>& isolatedPoints,
  tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size() + isolatedPoints.size());
  in.pointlist = new REAL[3 * in.numberofpoints];
  REAL* coordinate = in.pointlist;
  for (const auto* list : { &points, &isolatedPoints })
  {
    for (const Vec3& p : *list)
    {
      coordinate = std::copy(p.begin(), p.end(), coordinate);
    }
  }
  in.numberoffacets = static_cast<int>(triangles.size());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  if (markers == FacetMarkers::TriangleIds)
  {
    in.facetmarkerlist = new int[in.numberoffacets];
    std::iota(in.facetmarkerlist, in.facetmarkerlist + in.numberoffacets, 1);
  }
  for (int t = 0; t < in.numberoffacets; ++t)
  {
    tetgenio::facet& facet = in.facetlist[t];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    std::copy(triangles[t].begin(), triangles[t].end(), facet.polygonlist[0].vertexlist);
  }
}

std::string describeError(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory";
    case 3:
      return "TetGen found a self-intersection";
    case 4:
      return "TetGen found a very small input feature (points or facets nearly touching)";
    case 5:
      return "TetGen found two very close input facets";
    case 10:
      return "TetGen rejected the input";
    default:
      return "TetGen failed with internal error code " + std::to_string(code);
  }
}

std::string run(const std::string& switches, tetgenio& in, tetgenio& out)
{
  tetgenbehavior behavior;
  std::string writable = switches; // parse_commandline() takes a char*
  if (!behavior.parse_commandline(writable.data()))
  {
    return "TetGen rejected the switches '" + switches + "'";
  }
  try
  {
    // One TetGen at a time, and no adaptive orientation meanwhile: both use libtet's globals
    // (libtetGlobalsLock in ExactPredicates.h).
    const std::unique_lock<std::shared_mutex> onlyTetGen(libtetGlobalsLock());
    tetrahedralize(&behavior, &in, &out);
  }
  catch (int code)
  {
    return describeError(code) + " (switches " + switches + ")";
  }
  catch (const std::bad_alloc&)
  {
    return "out of memory in TetGen (switches " + switches + ")";
  }
  return {};
}

SelfIntersections findSelfIntersections(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles)
{
  SelfIntersections found;
  tetgenio in, out;
  fillPlc(points, triangles, FacetMarkers::TriangleIds, {}, in);
  found.error = run("pdQ", in, out);
  if (!found.error.empty())
  {
    return found;
  }
  for (int k = 0; k < out.numberoftrifaces; ++k)
  {
    found.triangles.push_back(out.trifacemarkerlist ? out.trifacemarkerlist[k] - 1 : InvalidId);
  }
  return found;
}

Vec3 outputPoint(const tetgenio& out, Id v)
{
  return { out.pointlist[3 * v], out.pointlist[3 * v + 1], out.pointlist[3 * v + 2] };
}

std::vector<Vec3> outputPoints(const tetgenio& out)
{
  std::vector<Vec3> points(static_cast<std::size_t>(out.numberofpoints));
  for (Id v = 0; v < out.numberofpoints; ++v)
  {
    points[v] = outputPoint(out, v);
  }
  return points;
}

std::vector<Tet> outputTets(const tetgenio& out)
{
  std::vector<Tet> tets(static_cast<std::size_t>(out.numberoftetrahedra));
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    std::copy(out.tetrahedronlist + out.numberofcorners * t,
      out.tetrahedronlist + out.numberofcorners * t + 4,
      tets[t].begin());
  }
  return tets;
}

OrientedTets readPositiveTets(const tetgenio& out, const std::vector<Vec3>& points)
{
  OrientedTets result;
  result.tets = outputTets(out);
  for (std::size_t t = 0; t < result.tets.size(); ++t)
  {
    Tet& tet = result.tets[t];
    const int sign = orientation(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]]);
    if (sign == 0)
    {
      result.degenerate = static_cast<Id>(t);
      result.error = "TetGen produced a degenerate tet " + std::to_string(t);
      return result;
    }
    if (sign < 0)
    {
      std::swap(tet[2], tet[3]); // TetGen's orientation convention is the opposite of VTK's
    }
  }
  return result;
}
} // namespace tetgen
} // namespace crossvol
