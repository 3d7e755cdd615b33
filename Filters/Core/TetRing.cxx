// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TetRing.h"

#include <algorithm>
#include <array>

namespace crossvol
{
namespace
{
bool isEvenPermutation(const std::array<int, 4>& order)
{
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      inversions += order[i] > order[j] ? 1 : 0;
    }
  }
  return inversions % 2 == 0;
}

/// One tet of the ring: it turns from its face through (u, v, from) to its face through (u, v, to).
struct Step
{
  Id tet, from, to, fromFace, toFace;
};

Step stepOf(const TetMesh& mesh, Id t, Id u, Id v)
{
  // The tet (u, v, w1, w2), ordered so that it is positive, turns counter-clockwise about u -> v
  // from its face (u, v, w1) to its face (u, v, w2): (v - u) x (w1 - u) . (w2 - u) > 0.
  std::array<int, 4> order{ mesh.localIndex(t, u), mesh.localIndex(t, v), 0, 0 };
  for (int i = 0, k = 2; i < 4; ++i)
  {
    if (i != order[0] && i != order[1])
    {
      order[k++] = i;
    }
  }
  if (!isEvenPermutation(order))
  {
    std::swap(order[2], order[3]);
  }
  const Tet& tet = mesh.tet(t);
  // The face through (u, v, w1) is the one opposite w2, and vice versa.
  return { t, tet[order[2]], tet[order[3]], mesh.tetFace(t, order[3]), mesh.tetFace(t, order[2]) };
}
} // namespace

TetRing tetRingAroundEdge(const TetMesh& mesh, Id u, Id v)
{
  std::vector<Step> steps;
  for (Id t : mesh.edgeTets(mesh.findEdge(u, v)))
  {
    steps.push_back(stepOf(mesh, t, u, v));
  }
  auto stepFrom = [&steps](Id w)
  { return std::find_if(steps.begin(), steps.end(), [w](const Step& s) { return s.from == w; }); };
  auto stepTo = [&steps](Id w)
  { return std::find_if(steps.begin(), steps.end(), [w](const Step& s) { return s.to == w; }); };
  TetRing ring;
  if (steps.empty())
  {
    return ring;
  }
  // An open fan starts at the step whose first face no other step ends at.
  auto start = std::find_if(
    steps.begin(), steps.end(), [&](const Step& s) { return stepTo(s.from) == steps.end(); });
  ring.closed = start == steps.end();
  start = ring.closed ? steps.begin() : start;
  for (auto s = start; ring.tets.size() < steps.size();)
  {
    ring.tets.push_back(s->tet);
    ring.faces.push_back(s->fromFace);
    const auto next = stepFrom(s->to);
    if (next == steps.end() || next == start)
    {
      if (!ring.closed)
      {
        ring.faces.push_back(s->toFace);
      }
      break;
    }
    s = next;
  }
  ring.valid = ring.tets.size() == steps.size();
  return ring;
}
} // namespace crossvol
