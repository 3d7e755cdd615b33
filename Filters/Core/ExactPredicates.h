// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact geometric predicates, backed by Shewchuk's adaptive predicates compiled into libtet.
#pragma once

#include "Types.h"

#include <shared_mutex>

namespace crossvol
{
/// Sign of the signed volume of tet (a, b, c, d), computed exactly:
/// +1 when (b - a) x (c - a) . (d - a) > 0 (VTK's positive VTK_TETRA orientation), -1 when < 0,
/// 0 when the four points are coplanar.
///
/// TetGen's orient3d() has the opposite sign convention (positive when d lies below the plane of
/// a, b, c seen counter-clockwise); this wrapper hides that. It also does not depend on the static
/// filter that tetrahedralize() sets up for its own bounding box, so it stays exact whatever TetGen
/// ran before. Cost: a floating-point determinant with Shewchuk's error bound; only near-degenerate
/// inputs take the adaptive exact stage. Thread-safe, also while TetGen runs on another thread
/// (see libtetGlobalsLock).
int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// libtet's adaptive predicates read global constants (splitter, error bounds) that every
/// tetrahedralize() call writes again (exactinit; splitter is 1.0 for a moment, and with it
/// orient3dadapt gets wrong signs). TetGen runs (tetgen::run) hold this lock exclusively and
/// orientation()'s adaptive stage holds it shared, so that two models can be decomposed on two
/// threads at once (crossvol map; each stage verifies the template with TetGen). Found by
/// helgrind on that command (2026-12-24).
std::shared_mutex& libtetGlobalsLock();

/// Signed volume (floating point, not exact) of tet (a, b, c, d): positive for VTK orientation.
double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
} // namespace crossvol
