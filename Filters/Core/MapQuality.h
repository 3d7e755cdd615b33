// SPDX-License-Identifier: AGPL-3.0-or-later
// Scores of a tet map (DESIGN.md section 6): which tets it inverts and how much it stretches each.
//
// - Inverted: the mapped tet's exact orientation is <= 0 while the source tet's is > 0
//   (degenerate counts as inverted).
// - L2 stretch of a tet: with J the affine map's Jacobian, sqrt((s1^2 + s2^2 + s3^2) / 3) of J's
//   singular values = |J|_F / sqrt(3) (no SVD needed); 1 = no distortion. Both solids are first
//   scaled to equal volume (so a uniform scaling scores 1), as DESIGN.md asks.
// - Summary: the volume-weighted mean (by source tet volume) and the maximum over non-inverted
//   tets (an inverted tet's stretch is reported per tet but would dominate a maximum).
#pragma once

#include "Types.h"

#include <vector>

namespace crossvol
{
struct MapQuality
{
  std::vector<double> l2Stretch; ///< per tet; +inf for a source tet of zero volume
  std::vector<char> inverted;    ///< per tet
  Id invertedTets = 0;
  double l2StretchMean = 0;      ///< volume-weighted over non-inverted tets
  double l2StretchMax = 0;       ///< over non-inverted tets
};

/// Scores the map taking `source[v]` to `mapped[v]` on `tets` (indices into both point arrays).
MapQuality measureMap(const std::vector<Vec3>& source, const std::vector<Vec3>& mapped, const std::vector<Tet>& tets);
} // namespace crossvol
