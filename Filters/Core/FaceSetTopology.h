// SPDX-License-Identifier: AGPL-3.0-or-later
// The topology of a set of mesh faces seen as a surface: is it a disk (a patch) or a sphere (the
// boundary of a C-poly)? Used by the validator; reusable wherever a face set must be checked.
#pragma once

#include "TetMesh.h"

#include <array>
#include <vector>

namespace crossvol
{
struct FaceSetTopology
{
  Id vertexCount = 0;
  Id edgeCount = 0;
  Id faceCount = 0;
  int components = 0;                  ///< pieces connected through shared edges
  int boundaryLoops = 0;               ///< connected pieces of the boundary edges
  std::vector<Id> vertices;            ///< all vertices, ascending
  std::vector<Id> interiorVertices;    ///< vertices on no boundary edge, ascending
  std::vector<Id> boundaryEdges;       ///< edges in exactly one face, ascending
  std::vector<Id> interiorEdges;       ///< edges in exactly two faces, ascending
  std::vector<Id> nonManifoldEdges;    ///< edges in three or more faces
  std::vector<Id> nonManifoldVertices; ///< vertices whose faces form more than one fan

  long eulerCharacteristic() const { return long(vertexCount) - long(edgeCount) + long(faceCount); }
  bool isManifold() const { return nonManifoldEdges.empty() && nonManifoldVertices.empty(); }
  /// A connected manifold with one boundary loop and Euler characteristic 1 is a disk.
  bool isDisk() const
  {
    return isManifold() && components == 1 && boundaryLoops == 1 && eulerCharacteristic() == 1;
  }
  /// A connected closed manifold with Euler characteristic 2 is a sphere.
  bool isSphere() const
  {
    return isManifold() && components == 1 && boundaryEdges.empty() && eulerCharacteristic() == 2;
  }
};

/// The three edges of mesh face f, found through one of its tets in O(1).
std::array<Id, 3> faceEdges(const TetMesh& mesh, Id f);

/// Analyses distinct mesh faces. Cost O(k log k) for k faces, independent of the mesh size.
FaceSetTopology analyzeFaceSet(const TetMesh& mesh, const std::vector<Id>& faces);
} // namespace crossvol
