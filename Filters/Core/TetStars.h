// SPDX-License-Identifier: AGPL-3.0-or-later
// The tets around each point of a tet list, in compressed rows: what the untanglings
// (Untangling.h, LocalUntangling.h) walk, since they work on plain tet lists, not on a TetMesh.
#pragma once

#include "Types.h"

#include <vector>

namespace crossvol
{
struct TetStars
{
  TetStars(const std::vector<Tet>& tets, std::size_t points)
    : Offsets(points + 1, 0)
  {
    for (const Tet& t : tets)
    {
      for (Id v : t)
      {
        ++this->Offsets[v + 1];
      }
    }
    for (std::size_t v = 0; v < points; ++v)
    {
      this->Offsets[v + 1] += this->Offsets[v];
    }
    this->Tets.resize(this->Offsets.back());
    std::vector<Id> next(this->Offsets.begin(), this->Offsets.end() - 1);
    for (std::size_t k = 0; k < tets.size(); ++k)
    {
      for (Id v : tets[k])
      {
        this->Tets[next[v]++] = static_cast<Id>(k);
      }
    }
  }
  /// The tets of point v are Tets[Offsets[v]] .. Tets[Offsets[v + 1] - 1].
  std::vector<Id> Offsets;
  std::vector<Id> Tets;
};
} // namespace crossvol
