// SPDX-License-Identifier: AGPL-3.0-or-later
// The tets around a mesh edge in their cyclic order. The oracle's cyclic-order check and the
// Peeler's sectors around curves (paper section 3.2, Fig. 3) must agree on that order, so both
// use this one walk.
#pragma once

#include "TetMesh.h"

#include <vector>

namespace crossvol
{
/// The tets around mesh edge (u, v), counter-clockwise by the right-hand rule about u -> v (the
/// convention of TemplateComplex::facesAroundEdge). faces[i] is the face (through u and v) that
/// tets[i] turns from; so in a closed ring tets[i - 1] and tets[i] share faces[i]. An open fan (a
/// boundary edge) starts at the boundary face that has the solid on its counter-clockwise side and
/// lists one more face: the last tet's far face.
struct TetRing
{
  bool valid = false; ///< false when the tets around the edge form no single ring or fan
  bool closed = false;
  std::vector<Id> tets;
  std::vector<Id> faces;
};

TetRing tetRingAroundEdge(const TetMesh& mesh, Id u, Id v);
} // namespace crossvol
