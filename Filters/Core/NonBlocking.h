// SPDX-License-Identifier: AGPL-3.0-or-later
// Non-blocking (paper section 3.3, Fig. 10): the pieces the advancing front (VolumeDecomposition)
// uses to check that a C-poly it has just closed encloses no anchor but its corners, and to
// prepare the rebuilding of its last patch where one does.
//
// Why it can happen: in the paper's order a cell's interior curves are traced just before its
// first patch, so an interior anchor whose cells come later is no curve's end yet, only a mesh
// vertex. A cell whose least-area last patch passes beyond it closes around it, and the anchor's
// curves can never leave it (the tracer does not cross patches). Measured on the unit cube's
// five-tet template with the central tet split at an interior anchor placed inside a corner
// tet: the corner cell's flat inner face enclosed the anchor, and the construction failed three
// cells later ("no interior path avoids the existing curves and patches") and passed only with
// every curve traced first.
//
// Decisions:
// - The check runs when a patch closes a cell (all its faces built): the cell's tets are those
//   reached from one side of a face of that patch without crossing a built patch; the side is
//   the cell's when every patch the flood meets is one of the cell's faces (the other side meets
//   a neighbour's patch at the loop at once). An anchor is enclosed when all its tets are in it.
// - The grown solid (the paper's green region): a ball of the cell's tets grown in layers from
//   each enclosed anchor until it holds the stars of the anchor and of its neighbours (so the
//   anchor keeps a ring of free vertices for its curves) and a tet on the last patch, then
//   `extraLayers` more. The paper grows from the patch instead; grown from the patch as a whole,
//   the solid was a slab over the whole patch, within a tet of the cell's boundary patches, and
//   the cut squeezed between them (not a manifold). Only tets whose skeleton vertices are the last
//   patch's own (off its loop) or the anchor are taken: the solid stays clear of the cell's other
//   patches and curves, which seed the other side of the new patch. Bounded by the cell's tets.
#pragma once

#include "CellComplex.h"
#include "DecompositionSkeleton.h"
#include "TetMesh.h"

#include <string>
#include <vector>

namespace crossvol
{
/// Per tet: 1 for the tets of `cell`, flooded from a tet of mesh face `patchFace` (a face of one of
/// the cell's built patches) without crossing a built patch. Empty when neither side of the face
/// is bounded by the cell's patches alone (the cell is not closed there).
std::vector<char> closedCellTets(const TetMesh& mesh,
  const TemplateComplex& psi,
  const Skeleton& skeleton,
  Id cell,
  Id patchFace);

/// The mesh vertices of anchors that are not corners of `cell` and whose tets all lie in
/// `cellTets` (closedCellTets), ascending.
std::vector<Id> enclosedForeignAnchors(const ModelComplex& model,
  const TemplateComplex& psi,
  Id cell,
  const std::vector<char>& cellTets);

/// The grown solid of paper Fig. 10 (see above): per tet, 1 in it. `start` are the cell's tets on
/// its last patch; `passable` (per vertex) the skeleton vertices the solid may touch. An error
/// when an anchor's layers run out before they reach the patch.
std::string growTowardsAnchors(const TetMesh& mesh,
  const Skeleton& skeleton,
  const std::vector<char>& cellTets,
  const std::vector<Id>& start,
  const std::vector<char>& passable,
  const std::vector<Id>& anchors,
  int extraLayers,
  std::vector<char>& grown);
} // namespace crossvol
