// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MinimumCut.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace crossvol
{
MinimumCut::MinimumCut(Id nodes)
  : Nodes(nodes)
  , SourceCapacity(nodes, 0.0)
  , SinkCapacity(nodes, 0.0)
{
}

void MinimumCut::addArcPair(Id a, Id b, double forward, double backward)
{
  Tails.push_back(a);
  Arcs.push_back({ b, forward });
  Tails.push_back(b);
  Arcs.push_back({ a, backward });
}

void MinimumCut::reserveEdges(std::size_t edges)
{
  this->Tails.reserve(2 * edges);
  this->Arcs.reserve(2 * edges);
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
  SourceCapacity[a] = Infinity;
}

void MinimumCut::addSinkSeed(Id a)
{
  SinkCapacity[a] = Infinity;
}

void MinimumCut::addSourceEdge(Id a, double capacity)
{
  SourceCapacity[a] = std::min(Infinity, SourceCapacity[a] + std::max(capacity, 0.0));
}

void MinimumCut::addSinkEdge(Id a, double capacity)
{
  SinkCapacity[a] = std::min(Infinity, SinkCapacity[a] + std::max(capacity, 0.0));
}

void MinimumCut::buildAdjacency()
{
  FirstArc.assign(Nodes + 1, 0);
  for (Id tail : Tails)
  {
    ++FirstArc[tail + 1];
  }
  for (Id v = 0; v < Nodes; ++v)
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
  for (Id v = 0; v < Nodes; ++v)
  {
    largest = SourceCapacity[v] < Infinity ? std::max(largest, SourceCapacity[v]) : largest;
    largest = SinkCapacity[v] < Infinity ? std::max(largest, SinkCapacity[v]) : largest;
  }
  Epsilon = 1e-12 * std::max(largest, 1e-300);
}

double MinimumCut::treeResidual(Id v, Id arcToParent) const
{
  return InTree[v] == SourceTree ? Arcs[arcToParent ^ 1].residual : Arcs[arcToParent].residual;
}

void MinimumCut::markActive(Id v)
{
  if (!Active[v])
  {
    Active[v] = 1;
    ActiveQueue.push_back(v);
  }
}

bool MinimumCut::growTrees(Id& meetingArc)
{
  while (ActiveHead < ActiveQueue.size())
  {
    if (ActiveHead >= 4096 && 2 * ActiveHead >= ActiveQueue.size())
    {
      // Drop the processed front of the queue: nodes are activated again after every adoption,
      // so without this the queue grows with the number of augmentations, not with the graph.
      ActiveQueue.erase(ActiveQueue.begin(), ActiveQueue.begin() + static_cast<std::ptrdiff_t>(ActiveHead));
      ActiveHead = 0;
    }
    const Id p = ActiveQueue[ActiveHead];
    if (InTree[p] == Free)
    {
      Active[p] = 0;
      ++ActiveHead;
      continue;
    }
    const bool source = InTree[p] == SourceTree;
    for (Id k = FirstArc[p]; k < FirstArc[p + 1]; ++k)
    {
      const Id a = ArcOrder[k]; // p -> q
      const double capacity = source ? Arcs[a].residual : Arcs[a ^ 1].residual;
      if (capacity <= Epsilon)
      {
        continue;
      }
      const Id q = Arcs[a].to;
      if (InTree[q] == Free)
      {
        InTree[q] = InTree[p];
        ParentArc[q] = a ^ 1; // q -> p
        Stamp[q] = Stamp[p];
        Distance[q] = Distance[p] + 1;
        markActive(q);
      }
      else if (InTree[q] != InTree[p])
      {
        meetingArc = source ? a : a ^ 1; // oriented from the source tree to the sink tree
        return true; // p stays active: it may have more paths
      }
      else if (Stamp[q] <= Stamp[p] && Distance[q] > Distance[p])
      {
        // A shorter way to the terminal (the paper's distance heuristic).
        ParentArc[q] = a ^ 1;
        Stamp[q] = Stamp[p];
        Distance[q] = Distance[p] + 1;
      }
    }
    Active[p] = 0;
    ++ActiveHead;
  }
  return false;
}

double MinimumCut::augment(Id meetingArc)
{
  // Bottleneck: the meeting arc, the source tree's path up to its root, the sink tree's down.
  double amount = Arcs[meetingArc].residual;
  const Id sourceEnd = Tails[meetingArc], sinkEnd = Arcs[meetingArc].to;
  Id v = sourceEnd;
  for (; ParentArc[v] != TerminalArc; v = Arcs[ParentArc[v]].to)
  {
    amount = std::min(amount, Arcs[ParentArc[v] ^ 1].residual);
  }
  amount = std::min(amount, Terminal[v]);
  for (v = sinkEnd; ParentArc[v] != TerminalArc; v = Arcs[ParentArc[v]].to)
  {
    amount = std::min(amount, Arcs[ParentArc[v]].residual);
  }
  amount = std::min(amount, -Terminal[v]);

  Arcs[meetingArc].residual -= amount;
  Arcs[meetingArc ^ 1].residual += amount;
  for (v = sourceEnd; ParentArc[v] != TerminalArc;)
  {
    const Id up = ParentArc[v];
    const Id parent = Arcs[up].to;
    Arcs[up ^ 1].residual -= amount; // parent -> v
    Arcs[up].residual += amount;
    if (Arcs[up ^ 1].residual <= Epsilon)
    {
      ParentArc[v] = OrphanArc;
      Orphans.push_back(v);
    }
    v = parent;
  }
  Terminal[v] -= amount;
  if (Terminal[v] <= Epsilon)
  {
    ParentArc[v] = OrphanArc;
    Orphans.push_back(v);
  }
  for (v = sinkEnd; ParentArc[v] != TerminalArc;)
  {
    const Id up = ParentArc[v];
    const Id parent = Arcs[up].to;
    Arcs[up].residual -= amount; // v -> parent
    Arcs[up ^ 1].residual += amount;
    if (Arcs[up].residual <= Epsilon)
    {
      ParentArc[v] = OrphanArc;
      Orphans.push_back(v);
    }
    v = parent;
  }
  Terminal[v] += amount;
  if (-Terminal[v] <= Epsilon)
  {
    ParentArc[v] = OrphanArc;
    Orphans.push_back(v);
  }
  return amount;
}

void MinimumCut::adoptOrphans()
{
  ++Time;
  constexpr Id Unreachable = std::numeric_limits<Id>::max();
  while (!Orphans.empty())
  {
    const Id v = Orphans.back();
    Orphans.pop_back();
    // A new parent in the same tree whose own path reaches the terminal, the closest first.
    Id bestArc = InvalidId, bestDistance = Unreachable;
    for (Id k = FirstArc[v]; k < FirstArc[v + 1]; ++k)
    {
      const Id a = ArcOrder[k]; // v -> q
      const Id q = Arcs[a].to;
      if (InTree[q] != InTree[v] || treeResidual(v, a) <= Epsilon)
      {
        continue;
      }
      Id d = 0;
      Id j = q;
      while (true)
      {
        if (Stamp[j] == Time)
        {
          d += Distance[j];
          break;
        }
        const Id up = ParentArc[j];
        ++d;
        if (up == TerminalArc)
        {
          Stamp[j] = Time;
          Distance[j] = 1;
          break;
        }
        if (up == OrphanArc)
        {
          d = Unreachable;
          break;
        }
        j = Arcs[up].to;
      }
      if (d == Unreachable)
      {
        continue;
      }
      if (d < bestDistance)
      {
        bestArc = a;
        bestDistance = d;
      }
      for (j = q; Stamp[j] != Time; j = Arcs[ParentArc[j]].to)
      {
        Stamp[j] = Time;
        Distance[j] = d--;
      }
    }
    if (bestArc != InvalidId)
    {
      ParentArc[v] = bestArc;
      Stamp[v] = Time;
      Distance[v] = bestDistance + 1;
      continue;
    }
    // No parent: v leaves its tree; its children become orphans and its neighbours that could
    // reach it again are searched from.
    for (Id k = FirstArc[v]; k < FirstArc[v + 1]; ++k)
    {
      const Id a = ArcOrder[k]; // v -> q
      const Id q = Arcs[a].to;
      if (InTree[q] != InTree[v])
      {
        continue;
      }
      if (treeResidual(v, a) > Epsilon)
      {
        markActive(q);
      }
      if (ParentArc[q] == (a ^ 1))
      {
        ParentArc[q] = OrphanArc;
        Orphans.push_back(q);
      }
    }
    InTree[v] = Free;
  }
}

void MinimumCut::sourceReachable()
{
  SourceSide.assign(Nodes, 0);
  std::vector<Id> queue;
  for (Id v = 0; v < Nodes; ++v)
  {
    if (Terminal[v] > Epsilon)
    {
      SourceSide[v] = 1;
      queue.push_back(v);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head)
  {
    const Id v = queue[head];
    for (Id k = FirstArc[v]; k < FirstArc[v + 1]; ++k)
    {
      const Arc& arc = Arcs[ArcOrder[k]];
      if (arc.residual > Epsilon && !SourceSide[arc.to])
      {
        SourceSide[arc.to] = 1;
        queue.push_back(arc.to);
      }
    }
  }
}

double MinimumCut::solve()
{
  buildAdjacency();
  double flow = 0;
  Terminal.assign(Nodes, 0.0);
  InTree.assign(Nodes, Free);
  Active.assign(Nodes, 0);
  ParentArc.assign(Nodes, InvalidId);
  Stamp.assign(Nodes, 0);
  Distance.assign(Nodes, 0);
  ActiveQueue.clear();
  Orphans.clear();
  ActiveHead = 0;
  Time = 0;
  Augmentations = 0;
  Converged = false;
  for (Id v = 0; v < Nodes; ++v)
  {
    // Both terminals at one node: their common part flows at once.
    const double both = std::min(SourceCapacity[v], SinkCapacity[v]);
    flow += both;
    Terminal[v] = SourceCapacity[v] >= Infinity && SinkCapacity[v] >= Infinity ? 0.0 : SourceCapacity[v] - SinkCapacity[v];
    if (std::fabs(Terminal[v]) > Epsilon)
    {
      InTree[v] = Terminal[v] > 0 ? SourceTree : SinkTree;
      ParentArc[v] = TerminalArc;
      Distance[v] = 1;
      markActive(v);
    }
  }
  const std::int64_t maxAugmentations = MaxAugmentationsPerArc * static_cast<std::int64_t>(Arcs.size()) + 1000;
  if (flow < Infinity / 2)
  {
    Id meetingArc = InvalidId;
    while (true)
    {
      if (!growTrees(meetingArc))
      {
        Converged = true;
        break;
      }
      if (Augmentations == maxAugmentations)
      {
        break;
      }
      ++Augmentations;
      flow += augment(meetingArc);
      if (flow >= Infinity / 2)
      {
        Converged = true; // the seeds are joined by infinite edges
        break;
      }
      adoptOrphans();
    }
  }
  else
  {
    Converged = true;
  }
  sourceReachable();
  return flow;
}
} // namespace crossvol
