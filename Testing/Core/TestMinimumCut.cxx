// SPDX-License-Identifier: AGPL-3.0-or-later
// MinimumCut: known cut values, the side it returns, deep paths, and conflicting seeds.
#include "MinimumCut.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

using namespace crossvol;

TEST(MinimumCut, SmallGraphHasItsKnownCut)
{
  // Source seed 0, sink seed 3. The cuts {0}, {0,1} and {0,1,2} all cost 5; {0,2} costs 7.
  MinimumCut cut(4);
  cut.addEdge(0, 1, 3);
  cut.addEdge(0, 2, 2);
  cut.addEdge(1, 2, 1);
  cut.addEdge(1, 3, 2);
  cut.addEdge(2, 3, 3);
  cut.addSourceSeed(0);
  cut.addSinkSeed(3);
  EXPECT_DOUBLE_EQ(cut.solve(), 5);
  // The source side is the smallest one: what the source reaches in the residual graph.
  EXPECT_TRUE(cut.onSourceSide(0));
  EXPECT_FALSE(cut.onSourceSide(1));
  EXPECT_FALSE(cut.onSourceSide(2));
  EXPECT_FALSE(cut.onSourceSide(3));
}

TEST(MinimumCut, TheCheapestEdgeOfALongPathIsCut)
{
  // 200,000 nodes in a row: far too deep for a recursive search.
  const Id n = 200000;
  MinimumCut cut(n);
  for (Id i = 0; i + 1 < n; ++i)
  {
    cut.addEdge(i, i + 1, i == 123456 ? 0.25 : 1.0);
  }
  cut.addSourceSeed(0);
  cut.addSinkSeed(n - 1);
  EXPECT_DOUBLE_EQ(cut.solve(), 0.25);
  EXPECT_TRUE(cut.onSourceSide(123456));
  EXPECT_FALSE(cut.onSourceSide(123457));
}

TEST(MinimumCut, ParallelPathsAddUp)
{
  // Three disjoint paths from node 0 to node 1 with bottlenecks 1, 2 and 4.
  MinimumCut cut(8);
  const double bottleneck[3] = { 1, 2, 4 };
  for (int k = 0; k < 3; ++k)
  {
    const Id a = 2 + 2 * k, b = 3 + 2 * k;
    cut.addEdge(0, a, 10);
    cut.addEdge(a, b, bottleneck[k]);
    cut.addEdge(b, 1, 10);
  }
  cut.addSourceSeed(0);
  cut.addSinkSeed(1);
  EXPECT_DOUBLE_EQ(cut.solve(), 7);
}

TEST(MinimumCut, SeedsJoinedByInfiniteEdgesAreReported)
{
  MinimumCut cut(3);
  cut.addEdge(0, 1, MinimumCut::Infinity);
  cut.addEdge(1, 2, MinimumCut::Infinity);
  cut.addSourceSeed(0);
  cut.addSinkSeed(2);
  EXPECT_GE(cut.solve(), MinimumCut::Infinity / 2);
}

TEST(MinimumCut, UnconnectedSeedsCostNothing)
{
  MinimumCut cut(4);
  cut.addEdge(0, 1, 1);
  cut.addEdge(2, 3, 1);
  cut.addSourceSeed(0);
  cut.addSinkSeed(3);
  EXPECT_DOUBLE_EQ(cut.solve(), 0);
  EXPECT_TRUE(cut.onSourceSide(1));
  EXPECT_FALSE(cut.onSourceSide(2));
}

namespace
{
/// What the cut that solve() reports costs: edges from the source side to the other, source
/// capacities of nodes off it and sink capacities of nodes on it.
struct RandomGraph
{
  struct Edge
  {
    Id a, b;
    double capacity;
  };
  std::vector<Edge> edges;
  std::vector<double> source, sink;
};

double cutValue(const RandomGraph& g, const MinimumCut& cut)
{
  double value = 0;
  for (const RandomGraph::Edge& e : g.edges)
  {
    value += cut.onSourceSide(e.a) != cut.onSourceSide(e.b) ? e.capacity : 0.0;
  }
  for (Id v = 0; v < static_cast<Id>(g.source.size()); ++v)
  {
    value += cut.onSourceSide(v) ? g.sink[v] : g.source[v];
  }
  return value;
}
} // namespace

TEST(MinimumCut, FlowEqualsTheCutItReportsOnRandomGrids)
{
  // Max-flow = min-cut: a flow that is not maximal leaves a sink-tied node reachable from the
  // source, and the reported cut then costs more than the flow. 3D grids with random capacities
  // and random finite terminal edges (the span's descent steps) as well as infinite seeds.
  std::uint32_t state = 12345;
  const auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
  };
  for (int trial = 0; trial < 20; ++trial)
  {
    const Id n = 6 + trial % 5;
    const auto node = [&](Id x, Id y, Id z) { return (z * n + y) * n + x; };
    RandomGraph g;
    g.source.assign(n * n * n, 0.0);
    g.sink.assign(n * n * n, 0.0);
    MinimumCut cut(n * n * n);
    for (Id z = 0; z < n; ++z)
      for (Id y = 0; y < n; ++y)
        for (Id x = 0; x < n; ++x)
        {
          const Id v = node(x, y, z);
          const Id neighbours[3] = { x + 1 < n ? node(x + 1, y, z) : InvalidId, y + 1 < n ? node(x, y + 1, z) : InvalidId,
            z + 1 < n ? node(x, y, z + 1) : InvalidId };
          for (Id u : neighbours)
          {
            if (u != InvalidId)
            {
              g.edges.push_back({ v, u, 0.1 + next() });
              cut.addEdge(v, u, g.edges.back().capacity);
            }
          }
          const double r = next();
          if (r < 0.1)
          {
            g.source[v] = 2 * next();
            cut.addSourceEdge(v, g.source[v]);
          }
          else if (r < 0.2)
          {
            g.sink[v] = 2 * next();
            cut.addSinkEdge(v, g.sink[v]);
          }
        }
    cut.addSourceSeed(node(0, 0, 0));
    cut.addSinkSeed(node(n - 1, n - 1, n - 1));
    g.source[node(0, 0, 0)] = g.sink[node(n - 1, n - 1, n - 1)] = 1e9; // never cut: both are seeds
    const double flow = cut.solve();
    ASSERT_TRUE(cut.converged());
    EXPECT_TRUE(cut.onSourceSide(node(0, 0, 0)));
    EXPECT_FALSE(cut.onSourceSide(node(n - 1, n - 1, n - 1)));
    EXPECT_NEAR(cutValue(g, cut), flow, 1e-9 * flow) << "trial " << trial;
  }
}
