// SPDX-License-Identifier: AGPL-3.0-or-later
// Private helper of vtkCrossVolMVCWarp: one model mapped onto the template's geometry, its
// "domain image" (same tets, template positions). The skeleton (anchors, curves, patches) by
// crossvol::parameterizeSkeleton, every other point of C-poly c by the 3D mean value coordinates
// of c's boundary mesh - the patch faces of c's template faces, in the model's own coordinates,
// outward from c - applied to those boundary points' template positions
// (crossvol::MeanValueInterpolator: Ju et al.'s closed form for the triangles near a point, a
// tree's moments for the far ones; Filters/Core/MeanValueInterpolation.h). MVC maps are not
// injective on curved C-polys, so the image may then be untangled (crossvol::untangle,
// Filters/Core/Untangling.h). Its local sweeps (LocalUntangling.h) come first and move the free
// points and slide the curve and patch points along their template edge or in their template face's
// plane; the anchors never move, so the skeleton image stays on the template's edges and faces and
// each C-poly's image in its cell. The global stage then holds the skeleton and takes the model's
// own tets as reference shapes; a group of free points that stays tangled is retried with the curve
// and patch points next to it sliding. It stops after three regions (2, 4 and 8 rings around the
// folds): on the eight the later regions grow towards the whole image and each costs more than the
// one before (Untangling.h), so an image may keep a few inverted tets; vtkCrossVolMVCWarp reports
// them (a warning for the target's), and the warp's own untangling repairs the folds they cause.
// The regions run only with ImageUntangling::Global; by default (Local) the local sweeps alone
// untangle the images, because the regions cost minutes for the last few folds and the warp's
// untangling takes what the folds left do to it anyway. Measured (hand, 21 anchors, 1.1M tets):
// the target image's sweeps leave 120 of 28,825 inverted in 3.8 s, its regions took 622 s to
// reach 24; on the eight's bent copy the regions took 3,990 s for 8,540 -> 4,962. Sliding changes
// each model's skeleton map but not what the composition needs: a point on a template face is still
// mapped onto the other model's patch of that face. Measured on the eight with 48 anchors (source
// image, 703,475 tets, 26,397 inverted): without the local sweeps the untangling had not finished
// after 45 minutes; the sweeps leave 151 in 6 s. On the sphere with 4 anchors into its bent copy
// (before the sweeps): the target image's 3 inverted tets go to 0 (173 points moved, 0.2 s), and
// the warp's L2 stretch mean goes from 1.008 to 1.024 - the untangled region no longer matches the
// source's MVC image exactly. The sweeps kick (ImageLocalKicks, LocalUntangling.h) when they stall:
// measured with crossvol map (2026-12-24) on the eight with 48 anchors into its copy bent by 0.6
// rad, the source image's sweeps leave 0 of 3,357 inverted tets instead of 40 and the target's 0 of
// 2,746 instead of 13 (3 kicks each, 0.3 s), so no source point is located near an ambiguous fold;
// the warp stays valid and its L2 stretch max falls from 1,218 to 734. The default (local) image
// untangling is one run of the sweeps with kick seed 1; with ImageUntangling::Global the runs
// before the second and third region use seeds 2 and 3 (UntanglingOptions::localKickSeed).
#pragma once

#include "CellComplex.h"
#include "Untangling.h"

#include <vtkType.h>

#include <string>
#include <vector>

class vtkAlgorithm;

namespace crossvol::vtkbridge
{
/// Kicks of the images' local sweeps when they stall (see above).
constexpr int ImageLocalKicks = 30;

struct DomainImage
{
  std::vector<Vec3> domain;   ///< per point: its template position
  std::vector<char> mapped;   ///< per point: `domain` is set (false only for points of no tet)
  std::vector<char> skeleton; ///< per point: on the skeleton (held or sliding while untangling, see above)
  vtkIdType invertedBefore = 0; ///< tets whose MVC image is not positive (exact orientation)
  vtkIdType inverted = 0;       ///< the same after untangling (= invertedBefore without it)
  UntanglingReport untangling;  ///< empty when not untangled
};

/// Every tet must carry a C-poly (template cell) id; the message names the first that does not.
std::string checkDecomposed(const ModelComplex& model, const TemplateComplex& psi);

/// How a domain image with inverted tets is untangled (vtkCrossVolMVCWarp's Untangle and
/// GlobalUntangling): not at all, by the local sweeps alone, or by the sweeps and then up to
/// three of Garanzha's regions (see above).
enum class ImageUntangling
{
  None,
  Local,
  Global
};

/// Maps `model` onto the template into `image`, then untangles it as `untangling` says (when it
/// has inverted tets); progress over [begin, end] of the algorithm's, and its progress text says
/// which step runs (prefixed with `role`, e.g. "source"), then how the untangling went. Returns an
/// error message, empty on success ("aborted" when the user aborted).
std::string mapOntoTemplate(const ModelComplex& model,
  const TemplateComplex& psi,
  ImageUntangling untangling,
  DomainImage& image,
  vtkAlgorithm* algorithm,
  double begin,
  double end,
  const std::string& role = "");

/// One line on an untangling (counts before, after the local sweeps and at the end; seconds),
/// for progress texts and logs.
std::string describeUntangling(const UntanglingReport& report);
} // namespace crossvol::vtkbridge
