// SPDX-License-Identifier: AGPL-3.0-or-later
// Bridges the core's ProgressCallback to a VTK algorithm's progress and abort machinery, so that
// ParaView shows a progress bar and its abort button stops long core loops.
#pragma once

#include "Types.h"

#include <vtkAlgorithm.h>

namespace crossvol::vtkbridge
{
/// Maps the core's [0, 1] onto [begin, end] of the filter's progress; returns false once the
/// user asked to abort.
inline ProgressCallback progressOf(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0)
{
  return [algorithm, begin, end](double fraction) {
    algorithm->UpdateProgress(begin + (end - begin) * fraction);
    return !algorithm->CheckAbort();
  };
}
} // namespace crossvol::vtkbridge
