// SPDX-License-Identifier: AGPL-3.0-or-later
// Resident memory of this process, for the benchmarks' and the CLI's reports.
#pragma once

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace crossvol
{
/// The process's peak resident set size so far, in MiB (Linux reports ru_maxrss in KiB).
inline double peakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// A field of /proc/self/status in MiB ("VmRSS:", "VmHWM:"); -1 where it cannot be read.
inline double statusMegabytes(const char* field)
{
  std::FILE* status = std::fopen("/proc/self/status", "r");
  if (!status)
  {
    return -1;
  }
  char line[256];
  double kib = -1;
  const std::size_t length = std::strlen(field);
  while (std::fgets(line, sizeof line, status))
  {
    if (std::strncmp(line, field, length) == 0)
    {
      kib = std::atof(line + length);
      break;
    }
  }
  std::fclose(status);
  return kib < 0 ? -1 : kib / 1024.0;
}

/// Starts a new peak: the kernel's high-water mark (VmHWM) is set to the current resident size
/// (Linux 4.0+, writing 5 to /proc/self/clear_refs). False where that is not possible.
inline bool resetPeakMemory()
{
  std::FILE* refs = std::fopen("/proc/self/clear_refs", "w");
  if (!refs)
  {
    return false;
  }
  const bool written = std::fputs("5", refs) >= 0;
  return std::fclose(refs) == 0 && written;
}
} // namespace crossvol
