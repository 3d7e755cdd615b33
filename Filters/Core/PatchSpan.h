// SPDX-License-Identifier: AGPL-3.0-or-later
// A patch as the least-area surface spanning its loop, found without knowing the loop's sides:
// the first patch at an interior curve, where the cut (PatchCut.h) has no seeds and growing
// (PatchConstruction.h) pinches at loop edges it reaches from two parts of their rings.
//
// Method (optimal bounding chains; Sullivan 1990, Dey, Hirani and Krishnamoorthy 2011):
// 1. Any integer 2-chain x0 of mesh faces whose boundary is the loop L, from collapsing the
//    region: tets are removed through free faces, then faces through free edges; going through
//    the face-edge collapses in order, each removes L's coefficient on its edge by adding its
//    face to x0. What is left of L must be zero (else L bounds nothing in the region).
// 2. Every chain with boundary L is x = x0 + d(y) for integer tet values y (the region is
//    simply connected wherever L bounds a patch at all), and the boundary matrix of a tet mesh is
//    totally unimodular. So min sum_f area_f |x_f| over y is a convex problem on integer
//    potentials (L-natural convex), solved exactly by steepest descent: each step moves y by +1
//    or -1 on the set that lowers the area most, a minimum cut (MinimumCut.h) whose edges are the
//    faces with x_f = 0 and whose terminal edges are the faces with x_f != 0.
// 3. Faces that may not be used (Never and Seam classes of PatchCut.h, the mesh boundary, the
//    region's border) must keep x_f = 0: they tie the potentials of their tets, which then move
//    together (the tets joined to the region's outside do not move).
// The support of the optimal x must be a disk with coefficients +-1 bounded exactly by the loop;
// anything else is an error. Where the span touches itself off the loop (two sheets, +1 and -1,
// meeting along an edge or at a vertex), it passes twice through a gap between obstacles that is
// one vertex wide; the result names those vertices (pinchVertices) and the caller makes room
// there (VolumeDecomposition: edges from the skeleton next to them are split) and tries again.
// Banning the pinch vertices instead leaves no span at all (the gap is the only way between the
// obstacles), and splitting their stars at the centroids gave the same neck (both measured on the
// hand).
//
// Decisions:
// - It is tried where the cut cannot be (a loop curve without patches) and before growing; a
//   minimal surface is what LMF peeling approximates (paper section 3.2), and it needs neither a
//   growing order nor room around the loop edges.
// - Which of several surfaces around an obstacle it takes is decided by area, not by the
//   template; a wrong choice shows up later as a blocked anchor or a failing face.
// - Bounded: at most MaxDescentSteps steps (each strictly lowers the area), and the regions of
//   PatchCut.h (the loop's box grown by 1/4, then 1 diagonal, then the whole mesh).
#pragma once

#include "PatchCut.h"
#include "TetMesh.h"

#include <vector>

namespace crossvol
{
/// PatchStats::growthStrategy of a patch found by spanPatch.
inline constexpr const char* SpanStrategy = "least-area span";

/// The steepest-descent step bound of spanPatch (each step moves the potentials by one; the
/// optimum is a few steps from the collapse chain on the meshes measured).
inline constexpr int MaxDescentSteps = 64;

/// The least-area patch spanning the closed loop `loopVertices`, using only Cuttable faces
/// (`faces`: per mesh face, as for cutPatch). On success `faces` of the result is a disk bounded
/// exactly by the loop's edges; stats.growthStrategy is SpanStrategy.
PatchResult spanPatch(const TetMesh& mesh, const std::vector<Id>& loopVertices, const std::vector<CutFace>& faces);
} // namespace crossvol
