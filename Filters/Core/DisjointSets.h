// SPDX-License-Identifier: AGPL-3.0-or-later
// Union-find over 0..n-1, for connectivity questions (pieces of a face set, of a C-poly).
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace crossvol
{
class DisjointSets
{
public:
  explicit DisjointSets(std::size_t n)
    : Parent(n)
  {
    std::iota(Parent.begin(), Parent.end(), std::size_t(0));
  }
  /// Representative of x's set (path halving keeps later finds short).
  std::size_t find(std::size_t x)
  {
    while (Parent[x] != x)
    {
      Parent[x] = Parent[Parent[x]];
      x = Parent[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b) { Parent[find(a)] = find(b); }
  /// True for exactly one member of each set.
  bool isRepresentative(std::size_t x) const { return Parent[x] == x; }
  int countSets() const
  {
    int count = 0;
    for (std::size_t x = 0; x < Parent.size(); ++x)
    {
      count += isRepresentative(x) ? 1 : 0;
    }
    return count;
  }

private:
  std::vector<std::size_t> Parent;
};
} // namespace crossvol
