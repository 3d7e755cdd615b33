// SPDX-License-Identifier: AGPL-3.0-or-later
// The thread count the core's parallel loops use by default (the untangling energy, the local
// shape sweeps): the machine's, at most 8 (beyond that the loops are memory-bound).
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>

namespace crossvol
{
/// `requested` when positive, else the machine's hardware threads, at most 8 and at least 1.
inline std::size_t threadsToUse(int requested)
{
  if (requested > 0)
  {
    return static_cast<std::size_t>(requested);
  }
  // Asked once: glibc reads /sys for it on every call, which showed in profiles of small groups.
  static const unsigned machine = std::thread::hardware_concurrency();
  return std::max(1u, std::min(8u, machine));
}
} // namespace crossvol
