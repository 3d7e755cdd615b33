// SPDX-License-Identifier: AGPL-3.0-or-later
// The setup of the minimum-cut construction of a patch (PatchCut.h) on a model under volumetric
// construction: which faces the patch may use, and the seeds on the two sides of its loop taken
// from the built patches next to each loop curve (their sides towards the face).
//
// Decisions:
// - Every built patch is a seam (its faces are never cut and the side may change across them):
//   the new patch does not cross it, and the regions on its two sides are not glued together.
// - A face touching the skeleton off the loop, or containing a loop edge outside the face's sector
//   around it, is never cut: such faces glue their two tets to one side.
// - The seeds are the tets on the sector side of each neighbouring patch, over the whole patch
//   (its faces oriented consistently from the loop edge); a patch seen on both sides is an error.
// - A loop curve with no built patch around it (an interior curve whose first patch this is) has
//   no sides to seed: the setup reports it and the caller grows the patch instead. Seams behind
//   such a curve were tried: near its anchors the layers along the boundary patches join the two
//   sides (every face there touches the skeleton), so the cut found no finite solution.
#pragma once

#include "CellComplex.h"
#include "DecompositionSkeleton.h"
#include "PatchCut.h"

#include <string>
#include <vector>

namespace crossvol
{
/// The minimum-cut setup of face f (PatchCut.h): faces that may be cut, the patches next to the
/// loop as seams, and their sides towards f as seeds. An error when some loop curve has no built
/// patch around it (no sides to seed) or the sides conflict.
std::string patchCutInput(const ModelComplex& model, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  const std::vector<Id>& loop, PatchCutInput& input);

/// The face classes alone (Cuttable, Never, Seam by the same rules), for a construction that
/// needs no sides (PatchSpan.h): a loop curve with no built patch around it leaves its whole ring
/// to f. An error when some curve edge's ring cannot be split.
std::string patchFaceClasses(const ModelComplex& model, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  const std::vector<Id>& loop, std::vector<CutFace>& faces);
} // namespace crossvol
