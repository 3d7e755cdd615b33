// SPDX-License-Identifier: AGPL-3.0-or-later
// Peak resident memory of this process, for the benchmarks' and the CLI's reports.
#pragma once

#include <sys/resource.h>

namespace crossvol
{
/// The process's peak resident set size so far, in MiB (Linux reports ru_maxrss in KiB).
inline double peakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}
} // namespace crossvol
