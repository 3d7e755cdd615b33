// SPDX-License-Identifier: AGPL-3.0-or-later
// The Peeler (paper sections 2.2, 3.2, 3.3; DESIGN.md section 4): from a model whose boundary is
// decomposed, the interior curves, the interior patches in advancing-front order and the C-polys.
//
//   1. trace every missing interior curve (traceMissingInteriorCurves);
//   2. repeatedly take the template cell adjacent to the front (a cell with a built face) that has
//      the most faces built, and build its missing patches with constructPatch, forbidding the
//      tets that touch other curves or patches and the tets in wrong sectors around the loop's
//      curves;
//   3. label the pieces between the patches with their cells (labelCPolys);
//   4. check non-blocking: no anchor strictly inside a C-poly it is not a corner of.
//
// Decisions:
// - All curves are traced before any interior patch. A curve traced later could not cross an
//   existing patch (the tracer's free-vertex rule), but tracing first keeps the tracer's mesh
//   refinements away from the patches and leaves the mesh fixed while patches are built, so one
//   set of face lookups serves all patches.
// - Forbidden tets for face f, strict rule (paper Fig. 9): a tet with a vertex off the loop that is
//   on a curve or patch, except the tets around a loop edge inside f's sector (the tet next to a
//   neighbouring patch has its third vertex on that patch; without the exception a thin sector
//   would forbid every tet on the loop edge). Tets around a loop edge outside the sector (between
//   other patches, Fig. 3) are always forbidden. Sectors come from TetRing, the same walk as the
//   oracle's cyclic-order check.
// - The strict rule leaves no room along boundary curves (every tet off a boundary edge's fan
//   touches a boundary patch), so a relaxed rule is tried second: forbid tets with a face on an
//   interior patch or an edge on another curve (edges at f's corners excepted, since curves meet
//   there); mesh-boundary faces are kept out by constructPatch itself. A relaxed patch that
//   touches another curve or patch off its loop is refused (the oracle would reject it).
// - Where no patch yet splits a loop curve's ring, only the half facing the loop's centroid is
//   allowed (and the far side of its vertex stars), so the grown region cannot close around the
//   curve; where f's sector has no face to a free vertex (a one-tet fan on a crease), a sector tet
//   is split at its centroid (the paper's "refine the tetrahedra between the loop and the existing
//   curves"), in bounded rounds.
// - Blocking is only detected (an error naming the cell and the anchor); the paper's remedy,
//   rebuilding the last patch in the restricted region, is still to come.
#pragma once

#include "CellComplex.h"

#include <string>

namespace crossvol
{
struct VolumeDecompositionResult
{
  std::string error; ///< empty on success; else the template face / cell that failed and why
  Id curvesTraced = 0;
  Id patchesBuilt = 0;
  Id newPoints = 0; ///< points created by the curve tracer's refinements
  double curveSeconds = 0, patchSeconds = 0, labelSeconds = 0;
};

/// Decomposes the interior of `model` after decomposeBoundary: interior curves and patches are
/// appended to model.curveEdges / model.patchFaces, and model.tetDomain gets the C-poly ids.
VolumeDecompositionResult decomposeVolume(
  ModelComplex& model, const TemplateComplex& psi, const ProgressCallback& progress = {});

/// "face 17 (anchors 3,8,11)": how errors name a template face.
std::string describeTemplateFace(const TemplateComplex& psi, Id templateFace);
} // namespace crossvol
