// SPDX-License-Identifier: AGPL-3.0-or-later
// Basic types shared by the VTK-free CrossVol core.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>

namespace crossvol
{
/// Index of a point, edge, face or tet. 32 bits: meshes of interest stay far below 2^31 entities
/// and the adjacency arrays are half the size of 64-bit ones.
using Id = std::int32_t;
inline constexpr Id InvalidId = -1;

using Vec3 = std::array<double, 3>;
using Tet = std::array<Id, 4>;
using Triangle = std::array<Id, 3>;
using EdgeVertices = std::array<Id, 2>;

/// Progress callback: receives a fraction in [0, 1]; returning false asks the algorithm to stop
/// early (the VTK filters wire it to UpdateProgress + CheckAbort).
using ProgressCallback = std::function<bool(double)>;

/// The ids sorted ascending (canonical keys of edges and faces).
template <std::size_t N>
std::array<Id, N> sortedIds(std::array<Id, N> ids)
{
  std::sort(ids.begin(), ids.end());
  return ids;
}

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return { a[0] + b[0], a[1] + b[1], a[2] + b[2] }; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
inline Vec3 operator*(double s, const Vec3& a) { return { s * a[0], s * a[1], s * a[2] }; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }
} // namespace crossvol
