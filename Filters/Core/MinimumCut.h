// SPDX-License-Identifier: AGPL-3.0-or-later
// A minimum s-t cut on an undirected graph with non-negative capacities (Boykov-Kolmogorov
// max-flow: "An experimental comparison of min-cut/max-flow algorithms for energy minimization in
// vision", PAMI 2004).
//
// Used by the patch cut (PatchCut.h) and the spanning surface (PatchSpan.h): the tets are the
// nodes, the faces between them the edges with their areas as capacities, so a minimum cut is a
// least-area surface separating the seeds (Sullivan's discrete minimal surfaces).
//
// Decisions:
// - Boykov-Kolmogorov (two search trees grown from the terminals and reused between
//   augmentations) and not Dinic, which this class was first: Dinic rebuilt its BFS levels over the
//   whole graph in every phase and took 40 % of the hand's decomposition (perf, 21 anchors); the
//   trees only touch the nodes near the cut. Measured in the benchmark (Filters/Core/README.md).
// - Terminal edges are capacities per node (source minus sink), as in the paper's code.
// - Capacities are doubles; a residual capacity below Epsilon times the largest finite capacity
//   counts as saturated, so round-off cannot create endless tiny augmentations.
// - Terminal seeds have capacity Infinity; a finite cut value >= Infinity / 2 means a source seed
//   and a sink seed are joined by a path of infinite edges (the seeds conflict).
// - Bounded: every augmentation saturates an edge; at most MaxAugmentationsPerArc times the number
//   of arcs augmentations are made, then solve() stops, reported by converged().
#pragma once

#include "Types.h"

#include <cstdint>
#include <vector>

namespace crossvol
{
class MinimumCut
{
public:
  static constexpr double Infinity = 1e300;

  /// A graph of `nodes` ordinary nodes (0 .. nodes - 1) plus the source and the sink.
  explicit MinimumCut(Id nodes);

  /// Room for `edges` calls of addEdge (saves the arrays' regrowth on large graphs).
  void reserveEdges(std::size_t edges);
  /// An undirected edge a - b of the given capacity (>= 0).
  void addEdge(Id a, Id b, double capacity);
  /// Ties node a to the source / the sink with infinite capacity.
  void addSourceSeed(Id a);
  void addSinkSeed(Id a);
  /// Ties node a to the source / the sink with a finite capacity (a unary term: the cut pays it
  /// when a ends on the other side). Used by the spanning-surface descent (PatchSpan.h).
  void addSourceEdge(Id a, double capacity);
  void addSinkEdge(Id a, double capacity);

  /// Computes a maximum flow; returns its value, the capacity of the minimum cut.
  double solve();
  /// After solve(): node a lies on the source side of the minimum cut (reachable from the source
  /// in the residual graph). The source side is the smallest minimum cut's side.
  bool onSourceSide(Id a) const { return SourceSide[a] != 0; }
  /// Augmenting paths solve() used.
  std::int64_t augmentations() const { return Augmentations; }
  /// False when solve() stopped at the augmentation bound before the flow was maximal: the cut is
  /// then not minimal and must not be used.
  bool converged() const { return Converged; }
  /// The augmentation bound per arc (see the header).
  static constexpr std::int64_t MaxAugmentationsPerArc = 64;

private:
  struct Arc
  {
    Id to;
    double residual;
  };
  enum Tree : char
  {
    Free = 0,
    SourceTree = 1,
    SinkTree = 2
  };
  static constexpr Id TerminalArc = -2; ///< parent arc of a node attached to its tree's terminal
  static constexpr Id OrphanArc = -3;   ///< parent arc of a node that lost its parent
  void addArcPair(Id a, Id b, double forward, double backward);
  void buildAdjacency();
  /// Residual capacity from v's parent to v (source tree) or from v to its parent (sink tree).
  double treeResidual(Id v, Id arcToParent) const;
  bool growTrees(Id& meetingArc);
  double augment(Id meetingArc);
  void adoptOrphans();
  void markActive(Id v);
  void sourceReachable();

  Id Nodes;
  std::vector<Id> Tails;    // tail of each arc
  std::vector<Arc> Arcs;    // arcs 2k and 2k + 1 are reverses of each other
  std::vector<Id> FirstArc; // CSR over arcs by tail
  std::vector<Id> ArcOrder; // arc ids sorted by tail
  std::vector<double> SourceCapacity, SinkCapacity, Terminal; // Terminal: residual, > 0 source, < 0 sink
  std::vector<char> InTree, Active;
  std::vector<Id> ParentArc, Stamp, Distance;
  std::vector<Id> ActiveQueue, Orphans;
  std::size_t ActiveHead = 0;
  Id Time = 0;
  std::int64_t Augmentations = 0;
  std::vector<char> SourceSide;
  double Epsilon = 0;
  bool Converged = false;
};
} // namespace crossvol
