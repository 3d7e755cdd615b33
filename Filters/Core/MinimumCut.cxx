// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MinimumCut.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace crossvol
{
MinimumCut::MinimumCut(Id nodes)
  : Nodes(nodes)
  , Source(nodes)
  , Sink(nodes + 1)
{
}

void MinimumCut::addArcPair(Id a, Id b, double forward, double backward)
{
  Tails.push_back(a);
  Arcs.push_back({ b, forward });
  Tails.push_back(b);
  Arcs.push_back({ a, backward });
}

void MinimumCut::addEdge(Id a, Id b, double capacity)
{
  if (a != b && capacity > 0)
  {
    addArcPair(a, b, capacity, capacity);
  }
}

void MinimumCut::addSourceSeed(Id a)
{
  addArcPair(Source, a, Infinity, 0);
}

void MinimumCut::addSinkSeed(Id a)
{
  addArcPair(a, Sink, Infinity, 0);
}

void MinimumCut::addSourceEdge(Id a, double capacity)
{
  if (capacity > 0)
  {
    addArcPair(Source, a, capacity, 0);
  }
}

void MinimumCut::addSinkEdge(Id a, double capacity)
{
  if (capacity > 0)
  {
    addArcPair(a, Sink, capacity, 0);
  }
}

void MinimumCut::buildAdjacency()
{
  const Id total = Nodes + 2;
  FirstArc.assign(total + 1, 0);
  for (Id tail : Tails)
  {
    ++FirstArc[tail + 1];
  }
  for (Id v = 0; v < total; ++v)
  {
    FirstArc[v + 1] += FirstArc[v];
  }
  ArcOrder.resize(Arcs.size());
  std::vector<Id> fill(FirstArc.begin(), FirstArc.end() - 1);
  for (Id arc = 0; arc < static_cast<Id>(Arcs.size()); ++arc)
  {
    ArcOrder[fill[Tails[arc]]++] = arc;
  }
  double largest = 0;
  for (const Arc& arc : Arcs)
  {
    largest = arc.residual < Infinity ? std::max(largest, arc.residual) : largest;
  }
  Epsilon = 1e-12 * std::max(largest, 1e-300);
}

void MinimumCut::residualDistances()
{
  Level.assign(Nodes + 2, -1);
  std::queue<Id> queue;
  Level[Source] = 0;
  queue.push(Source);
  while (!queue.empty())
  {
    const Id v = queue.front();
    queue.pop();
    for (Id k = FirstArc[v]; k < FirstArc[v + 1]; ++k)
    {
      const Arc& arc = Arcs[ArcOrder[k]];
      if (arc.residual > Epsilon && Level[arc.to] < 0)
      {
        Level[arc.to] = Level[v] + 1;
        queue.push(arc.to);
      }
    }
  }
}

bool MinimumCut::buildLevels()
{
  residualDistances();
  return Level[Sink] >= 0;
}

double MinimumCut::push(Id start, double limit)
{
  // Iterative DFS along the level graph: the path can be as long as the graph is deep (100k+
  // nodes), too deep for recursion.
  std::vector<Id> pathArcs;
  double pushed = 0;
  Id v = start;
  while (true)
  {
    if (v == Sink)
    {
      double amount = limit - pushed;
      for (Id a : pathArcs)
      {
        amount = std::min(amount, Arcs[a].residual);
      }
      for (Id a : pathArcs)
      {
        Arcs[a].residual -= amount;
        Arcs[a ^ 1].residual += amount;
      }
      pushed += amount;
      if (pushed >= limit)
      {
        return pushed;
      }
      // Back up to the tail of the first saturated arc and go on from there.
      std::size_t keep = 0;
      while (keep < pathArcs.size() && Arcs[pathArcs[keep]].residual > Epsilon)
      {
        ++keep;
      }
      pathArcs.resize(keep);
      v = keep == 0 ? start : Arcs[pathArcs.back()].to;
      continue;
    }
    bool advanced = false;
    for (; Cursor[v] < FirstArc[v + 1]; ++Cursor[v])
    {
      const Id a = ArcOrder[Cursor[v]];
      const Arc& arc = Arcs[a];
      if (arc.residual > Epsilon && Level[arc.to] == Level[v] + 1)
      {
        pathArcs.push_back(a);
        v = arc.to;
        advanced = true;
        break;
      }
    }
    if (advanced)
    {
      continue;
    }
    // Dead end: v is useless in this phase.
    Level[v] = -1;
    if (pathArcs.empty())
    {
      return pushed;
    }
    pathArcs.pop_back();
    v = pathArcs.empty() ? start : Arcs[pathArcs.back()].to;
    ++Cursor[v];
  }
}

double MinimumCut::solve()
{
  buildAdjacency();
  double flow = 0;
  const int maxPhases = static_cast<int>(std::min<Id>(Nodes + 2, MaxPhases));
  Converged = false;
  for (Phases = 0;; ++Phases)
  {
    if (!buildLevels())
    {
      Converged = true;
      break;
    }
    if (Phases == maxPhases)
    {
      break;
    }
    Cursor.assign(FirstArc.begin(), FirstArc.end() - 1);
    const double pushed = push(Source, Infinity);
    flow += pushed;
    if (flow >= Infinity / 2 || pushed <= 0)
    {
      Converged = true; // infinite (the seeds are joined), or nothing left above round-off
      break;
    }
  }
  // The source side: reachable from the source in the residual graph.
  residualDistances();
  SourceSide.assign(Nodes + 2, 0);
  for (Id v = 0; v < Nodes + 2; ++v)
  {
    SourceSide[v] = Level[v] >= 0 ? 1 : 0;
  }
  return flow;
}
} // namespace crossvol
