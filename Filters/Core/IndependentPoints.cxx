// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IndependentPoints.h"

namespace crossvol
{
std::vector<std::vector<Id>> independentClasses(const std::vector<Id>& points,
  const std::vector<Tet>& tets,
  const TetStars& star,
  std::vector<int>& colour)
{
  std::vector<std::vector<Id>> classes;
  std::vector<char> taken;
  for (Id v : points)
  {
    taken.assign(classes.size() + 1, 0);
    for (Id i = star.Offsets[v]; i < star.Offsets[v + 1]; ++i)
    {
      for (Id u : tets[star.Tets[i]])
      {
        if (u != v && colour[u] >= 0)
        {
          taken[static_cast<std::size_t>(colour[u])] = 1;
        }
      }
    }
    const int c = static_cast<int>(std::find(taken.begin(), taken.end(), 0) - taken.begin());
    if (c == static_cast<int>(classes.size()))
    {
      classes.emplace_back();
    }
    colour[v] = c;
    classes[static_cast<std::size_t>(c)].push_back(v);
  }
  for (Id v : points)
  {
    colour[v] = -1;
  }
  return classes;
}
} // namespace crossvol
