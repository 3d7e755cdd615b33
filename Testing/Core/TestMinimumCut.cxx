// SPDX-License-Identifier: AGPL-3.0-or-later
// MinimumCut: known cut values, the side it returns, deep paths, and conflicting seeds.
#include "MinimumCut.h"

#include <gtest/gtest.h>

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
