// SPDX-License-Identifier: AGPL-3.0-or-later
// The one place that talks to TetGen (libtet 1.5, built with TETLIBRARY so that errors throw an
// int): filling a PLC, running tetrahedralize() with a switch string, the self-intersection
// detector, and reading the output tets. Used by TetGenMeshing.cxx and TemplateBuilder.cxx.
// Keeps tetgen.h out of this header; callers that read tetgenio fields include it themselves.
#pragma once

#include "Types.h"

#include <string>
#include <vector>

class tetgenio;

namespace crossvol
{
namespace tetgen
{
/// How the PLC's facets are marked.
enum class FacetMarkers
{
  /// Marker = triangle index + 1, so that the self-intersection detector can name triangles and
  /// TetGen keeps every triangle as its own facet (coplanar neighbours are not merged).
  TriangleIds,
  /// No markers: TetGen then merges adjacent facets that are coplanar up to its angle tolerance
  /// (dihedral > 179.9 degrees) and triangulates them itself. Measured: libtet 1.5.0 crashes
  /// (assertion in fillcavity() or a segfault) recovering thin coplanar triangles as separate
  /// facets, e.g. after three anchors are inserted along a line in one triangle. Merging keeps
  /// every input point, so anchors stay vertices; only the flat regions are retriangulated.
  None
};

/// A PLC with `points` followed by `isolatedPoints` (TetGen keeps each isolated point inside the
/// domain at its input index and exact coordinates) and one facet per triangle (by index into
/// `points`). Memory is allocated with new[], as tetgenio's destructor expects.
void fillPlc(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles,
  FacetMarkers markers,
  const std::vector<Vec3>& isolatedPoints,
  tetgenio& in);

/// A clear text for the error code that libtet throws.
std::string describeError(int code);

/// Runs tetrahedralize() with `switches` inside try/catch. Empty on success, else e.g.
/// "TetGen found a self-intersection (switches pYQ)".
std::string run(const std::string& switches, tetgenio& in, tetgenio& out);

struct SelfIntersections
{
  std::string error;          ///< TetGen failed (not: the surface intersects itself)
  std::vector<Id> triangles;  ///< per triangle TetGen reports: its index in the input; empty = none
};

/// TetGen's detector (`pdQ`) on the triangles: with `d`, tetrahedralize() only detects and lists
/// the intersecting input triangles (by their facet marker = index + 1). Run it before meshing:
/// meshing a self-intersecting PLC crashes libtet instead of throwing.
SelfIntersections findSelfIntersections(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles);

/// TetGen's output points.
std::vector<Vec3> outputPoints(const tetgenio& out);
Vec3 outputPoint(const tetgenio& out, Id v);

/// TetGen's output tets as listed (first four corners, any orientation).
std::vector<Tet> outputTets(const tetgenio& out);

struct OrientedTets
{
  std::string error;          ///< "TetGen produced a degenerate tet N", or empty
  Id degenerate = InvalidId;  ///< the first flat tet (exact predicate), if any
  std::vector<Tet> tets;      ///< each positive (crossvol::orientation > 0) on success
};

/// TetGen's tets over `points` (TetGen's points, or the same positions), each checked with the
/// exact predicate and made positive by swapping its last two corners where needed, so a
/// different TetGen build or switch set cannot hand on an inverted tet. A flat tet is an error.
OrientedTets readPositiveTets(const tetgenio& out, const std::vector<Vec3>& points);
} // namespace tetgen
} // namespace crossvol
