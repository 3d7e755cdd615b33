// SPDX-License-Identifier: AGPL-3.0-or-later
// A minimum s-t cut on an undirected graph with non-negative capacities (Dinic's max-flow).
//
// Used by the patch cut (PatchCut.h) and the spanning surface (PatchSpan.h): the tets are the nodes, the faces between them the edges with
// their areas as capacities, so a minimum cut is a least-area surface separating the seeds
// (Sullivan's discrete minimal surfaces).
//
// Decisions:
// - Dinic (BFS levels, blocking flows by DFS with per-node edge cursors) and not Boykov-Kolmogorov:
//   the graphs are a few 100k nodes of degree <= 4 plus terminal edges, on which Dinic needs a few
//   hundred phases at most (measured in the benchmark), and it is short enough to read.
// - Capacities are doubles; a residual capacity below Epsilon times the largest finite capacity
//   counts as saturated, so round-off cannot create endless tiny augmentations.
// - Terminal seeds are edges of capacity Infinity; a finite cut value >= Infinity / 2 means a
//   source seed and a sink seed are joined by a path of infinite edges (the seeds conflict).
// - Bounded: each phase saturates at least one edge of the level graph and the levels grow; an
//   explicit phase bound (MaxPhases) stops it, reported by converged().
#pragma once

#include "Types.h"

#include <vector>

namespace crossvol
{
class MinimumCut
{
public:
  static constexpr double Infinity = 1e300;

  /// A graph of `nodes` ordinary nodes (0 .. nodes - 1) plus the source and the sink.
  explicit MinimumCut(Id nodes);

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
  int phases() const { return Phases; }
  /// False when solve() stopped at MaxPhases before the flow was maximal: the cut is then not
  /// minimal and must not be used.
  bool converged() const { return Converged; }
  /// The phase bound. Dinic needs at most as many phases as the longest shortest augmenting path;
  /// the cuts that succeed on the hand and the spheres need 40-55 (measured), while on the genus-2
  /// model's long thin arms 2000 phases still ran for minutes per cut. A cut that needs more is
  /// given up and the caller grows the patch instead.
  static constexpr Id MaxPhases = 300;

private:
  struct Arc
  {
    Id to;
    double residual;
  };
  void addArcPair(Id a, Id b, double forward, double backward);
  void buildAdjacency();
  void residualDistances(); ///< BFS levels from the source over arcs with residual capacity
  bool buildLevels();
  double push(Id v, double limit);

  Id Nodes, Source, Sink;
  std::vector<Id> Tails;      // tail of each arc, before buildAdjacency
  std::vector<Arc> Arcs;      // arcs 2k and 2k + 1 are reverses of each other
  std::vector<Id> FirstArc;   // CSR over arcs by tail
  std::vector<Id> ArcOrder;   // arc ids sorted by tail
  std::vector<Id> Cursor, Level;
  std::vector<char> SourceSide;
  double Epsilon = 0;
  int Phases = 0;
  bool Converged = false;
};
} // namespace crossvol
