// SPDX-License-Identifier: AGPL-3.0-or-later
// Shape figures of a tet mesh, for reports and benchmarks.
#pragma once

#include "TetMesh.h"

namespace crossvol
{
struct MeshQualityReport
{
  Id tets = 0;
  double minDihedralDegrees = 0; ///< smallest dihedral angle over all tets
  double maxDihedralDegrees = 0; ///< largest dihedral angle over all tets
  Id nonPositiveTets = 0;        ///< degenerate or inverted, by exact orientation
  double volume = 0;             ///< total signed volume
};

/// Dihedral angle (degrees) between the two faces of tet (a, b, c, d) that share edge (a, b).
double dihedralAngleDegrees(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

MeshQualityReport measureQuality(const TetMesh& mesh);

/// Scale-free shape of tet (a, b, c, d): 6 sqrt(2) V / l^3 for its signed volume V and the root
/// mean square l of its six edge lengths; 1 for the regular tet, 0 for a flat one, negative when
/// inverted.
double shapeQuality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
} // namespace crossvol
