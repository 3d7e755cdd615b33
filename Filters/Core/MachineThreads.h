// SPDX-License-Identifier: AGPL-3.0-or-later
// The thread count the core's parallel loops use by default (the untangling energy, the local
// shape sweeps): the machine's, at most 8 (beyond that the loops are memory-bound).
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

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

/// Runs part(i, threads) for i = 0 .. threads - 1, part 0 on the calling thread and the others
/// on threads of their own, and returns when all have: each part takes its share of the work
/// (e.g. every threads-th item from i on).
template<typename Part>
void runInParts(std::size_t threads, const Part& part)
{
  threads = std::max<std::size_t>(threads, 1);
  std::vector<std::thread> workers;
  for (std::size_t i = 1; i < threads; ++i)
  {
    workers.emplace_back(part, i, threads);
  }
  part(0, threads);
  for (std::thread& worker : workers)
  {
    worker.join();
  }
}
} // namespace crossvol
