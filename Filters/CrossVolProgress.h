// SPDX-License-Identifier: AGPL-3.0-or-later
// Bridges the core's ProgressCallback to a VTK algorithm's progress and abort machinery, so that
// ParaView shows a progress bar and its abort button stops long core loops.
#pragma once

#include "Types.h"

#include <vtkAlgorithm.h>
#include <vtkSMPTools.h>

#include <algorithm>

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

/// Runs `body` over the ids [0, n) on vtkSMPTools' backend, `batch` ids at a time (body as for
/// vtkSMPTools::For: a callable on (begin, end), or a functor with Initialize and Reduce). After
/// each batch, on the calling thread, between(first, last) is called: that is where progress,
/// abort and per-batch checks go (VTK's progress and abort calls are not thread-safe inside the
/// parallel loop). Returns false as soon as between does (the later batches do not run).
template<typename Body, typename Between>
bool forInBatches(vtkIdType n, vtkIdType batch, Body& body, const Between& between)
{
  for (vtkIdType first = 0; first < n; first += batch)
  {
    const vtkIdType last = std::min(n, first + batch);
    vtkSMPTools::For(first, last, body);
    if (!between(first, last))
    {
      return false;
    }
  }
  return true;
}
} // namespace crossvol::vtkbridge
