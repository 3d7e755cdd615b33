// SPDX-License-Identifier: AGPL-3.0-or-later
// Room around the skeleton (paper section 3.2: "refine the tetrahedra between the loop and the
// existing curves or patches"), made an invariant instead of a repair.
//
// The skeleton is the subcomplex of the mesh made of the curve edges, the patch faces (with their
// edges) and the anchors. It is *full* when every mesh edge whose two ends are skeleton vertices
// is a skeleton edge and every mesh face whose three vertices are skeleton vertices is a patch
// face. makeSkeletonFull splits the offending edges and then the offending faces (new points are
// free). That is a single pass: a split never joins two old vertices, and it never cuts a
// skeleton edge or face, so the vertex lists of model.curveEdges / model.patchFaces stay valid.
//
// Where to split: of the edge's midpoint (the face's centroid) and the points a quarter and half
// of the way from it towards the centroid of the edge's link (towards each vertex opposite the
// face), the one whose children have the largest smallest shape quality (6 sqrt(2) V / rms edge
// length^3) and are all positive. The midpoint of a chord between two skeleton points lies next
// to the skeleton, so midpoint splits fill the mesh around every patch with slivers. Measured on
// the hand with 21 anchors (125k-tet TetGen mesh, median quality 0.65): after the Peeler, with
// midpoints and centroids, 1,087,115 tets of median quality 0.174 (10th percentile 0.017); with
// this choice 1,030,523 tets of median 0.234 (0.032), both models passing the oracle. The MVC
// domain images then fold 7,940 and 5,399 tets instead of 16,066 and 28,825, and the composed
// warp 120,601 instead of 161,284 (vtkCrossVolMVCWarp, stretched, before untangling).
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
