// SPDX-License-Identifier: AGPL-3.0-or-later
// Internal to the template builder (TemplateBuilder.cxx, TemplateVerification.cxx): message text
// by anchor id, the closed-surface analysis of a layout or a template's boundary, and TetGen's
// self-intersection test on such a surface.
#pragma once

#include "TemplateBuilder.h"

#include <cstddef>
#include <string>
#include <vector>

namespace crossvol
{
namespace templates
{
/// Messages list at most this many entities of one kind (faces, Steiner points).
constexpr std::size_t MaxListed = 4;

/// "3, 8, 11"
std::string idList(const std::vector<Id>& ids);
/// "(3,8,11)"
std::string faceText(const Triangle& anchors);
/// "(3,8,11), (2,5,9)" for the first MaxListed faces, "and N more" after that.
std::string faceList(const std::vector<Triangle>& faces);
Triangle sortedTriangle(Triangle t);
/// "genus 2"
std::string genusText(long genus);

struct SurfaceCheck
{
  std::string problem; ///< empty for a closed oriented 2-manifold
  ClosedSurfaceTopology topology;
};

/// Closed-surface topology by anchor id, for the layout and the template's boundary: every edge
/// in exactly two faces that traverse it in opposite directions, one fan of faces around every
/// vertex. `what` ("the layout") starts the messages.
SurfaceCheck analyzeClosedSurface(const std::vector<Triangle>& faces, const std::string& what);

/// TetGen's detector (`d`) on the straight surface: `byPoint` are the faces by index into
/// `points`, `byAnchor` the same faces by anchor id (for the message). Empty when no two faces
/// cross. Meshing a self-intersecting PLC crashes libtet, so this runs first.
std::string findCrossings(const std::vector<Vec3>& points,
  const std::vector<Triangle>& byPoint,
  const std::vector<Triangle>& byAnchor,
  const std::string& what);
} // namespace templates
} // namespace crossvol
