// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CyclicOrder.h"

#include <algorithm>
#include <utility>

namespace crossvol
{
std::vector<Id> fanNeighbors(Id center, const std::vector<Triangle>& triangles)
{
  // Each triangle (center, x, y) in counter-clockwise order says "after x comes y".
  std::vector<std::pair<Id, Id>> next;
  next.reserve(triangles.size());
  for (const Triangle& t : triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (t[i] == center)
      {
        next.emplace_back(t[(i + 1) % 3], t[(i + 2) % 3]);
      }
    }
  }
  if (next.size() != triangles.size() || next.empty())
  {
    return {};
  }
  std::sort(next.begin(), next.end());
  for (std::size_t i = 1; i < next.size(); ++i)
  {
    if (next[i].first == next[i - 1].first)
    {
      return {}; // two triangles leave the same neighbour: not one fan
    }
  }
  auto successor = [&next](Id x)
  {
    auto it = std::lower_bound(next.begin(),
      next.end(),
      x,
      [](const std::pair<Id, Id>& entry, Id key) { return entry.first < key; });
    return (it != next.end() && it->first == x) ? it->second : InvalidId;
  };
  // Walk the fan once; it is one closed fan exactly when the walk returns to its start after
  // visiting every triangle.
  std::vector<Id> order;
  order.reserve(next.size());
  Id x = next.front().first;
  do
  {
    order.push_back(x);
    x = successor(x);
  } while (x != InvalidId && x != order.front() && order.size() <= next.size());
  if (x != order.front() || order.size() != next.size())
  {
    return {};
  }
  return order;
}

bool sameCyclicOrder(const std::vector<Id>& a, const std::vector<Id>& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  if (a.empty())
  {
    return true;
  }
  const std::size_t n = a.size();
  for (std::size_t shift = 0; shift < n; ++shift)
  {
    bool equal = true;
    for (std::size_t i = 0; i < n && equal; ++i)
    {
      equal = a[i] == b[(i + shift) % n];
    }
    if (equal)
    {
      return true;
    }
  }
  return false;
}
} // namespace crossvol
