// SPDX-License-Identifier: AGPL-3.0-or-later
// The skeleton of a model under volumetric construction, on mesh ids: what the advancing front
// (VolumeDecomposition), the loop sectors (LoopSectors) and the cut setup (PatchCutSetup) read to
// know which mesh entities are curves and patches of which template edges and faces.
#pragma once

#include "Types.h"

#include <vector>

namespace crossvol
{
/// The model's skeleton on mesh ids. Built once the curves are traced (the mesh no longer changes
/// after that: patch construction only reads it) and kept up to date as patches are added.
struct Skeleton
{
  std::vector<Id> patchOfFace;             ///< per mesh face: template face or InvalidId
  std::vector<char> vertexOnSkeleton;      ///< per mesh vertex: on a curve edge or patch face
  std::vector<Id> curveOfEdge;             ///< per mesh edge: template edge or InvalidId
  std::vector<std::vector<Id>> curvePaths; ///< per template edge: anchor edges[e][0] -> edges[e][1]
  std::vector<char> faceBuilt;             ///< per template face
  /// Per model.patchFaces / model.curveEdges entry: its mesh face / edge when last built. Only a
  /// guess for the next build (checked against the vertices): refinements keep most ids, and
  /// looking every face up again was 9 % of the hand's patch stage (perf).
  std::vector<Id> meshFaceOfPatchFace, meshEdgeOfCurveEdge;
};
} // namespace crossvol
