// SPDX-License-Identifier: AGPL-3.0-or-later
// Room around the skeleton (paper section 3.2: "refine the tetrahedra between the loop and the
// existing curves or patches"), made an invariant instead of a repair.
//
// The skeleton is the subcomplex of the mesh made of the curve edges, the patch faces (with their
// edges) and the anchors. It is *full* when every mesh edge whose two ends are skeleton vertices
// is a skeleton edge and every mesh face whose three vertices are skeleton vertices is a patch
// face. makeSkeletonFull splits the offending edges at their midpoints and then the offending
// faces at their centroids (new points are free). That is a single pass: a split never joins two
// old vertices, and it never cuts a skeleton edge or face, so the vertex lists of
// model.curveEdges / model.patchFaces stay valid.
//
// Why: on a full skeleton the tets that touch the skeleton only in one loop simplex leave a
// layer of free vertices around every curve and patch, so a new curve or patch can pass next to
// the existing ones without touching them (the oracle's disjoint-interior checks), and the
// sector between two patches around a curve always has a face to a free vertex. Without it,
// TetGen meshes often join two boundary vertices by an interior edge (thin parts of the solid),
// and the interior curves' and patches' neighbourhoods are cut into unreachable islands.
// Cost: a scan of the mesh's edges and faces plus O(star) per split. The volume decomposition makes
// it full only near the next patch's loop (the `near` points), see VolumeDecomposition.h.
#pragma once

#include "CellComplex.h"

namespace crossvol
{
struct SkeletonRefinementResult
{
  Id edgeSplits = 0;
  Id faceSplits = 0;
  Id refused = 0; ///< splits the mesh refused (a child would not be positive); 0 in practice
};

/// Makes the skeleton of `model` full (see above). anchorOfPoint and tetDomain follow the mesh
/// (new points are no anchors, new tets take their parent's domain). With `near` (per point), only
/// the edges and faces with a flagged vertex are split: the skeleton is full there. `faceGuesses`
/// (per model.patchFaces entry, optional) are mesh face ids to try before searching
/// (TetMesh::findFace with a guess).
SkeletonRefinementResult makeSkeletonFull(
  ModelComplex& model, const std::vector<char>& near = {}, const std::vector<Id>& faceGuesses = {});

} // namespace crossvol
