// SPDX-License-Identifier: AGPL-3.0-or-later
// Wall-clock timing for stage statistics, benchmarks and the CLI's reports (never for asserting
// speed in tests).
#pragma once

#include <chrono>

namespace crossvol
{
class Stopwatch
{
public:
  /// Seconds since construction or the last restart().
  double seconds() const { return std::chrono::duration<double>(Clock::now() - Start).count(); }
  void restart() { Start = Clock::now(); }

private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point Start = Clock::now();
};
} // namespace crossvol
