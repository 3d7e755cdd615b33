// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CurvePaths.h"

#include "InteriorCurveTracer.h"

#include <algorithm>
#include <map>

namespace crossvol
{
namespace
{
/// Walks the curve edges of template edge e from its first anchor; empty when they do not form one
/// simple path between its two anchors.
std::vector<Id> walkCurve(const ModelComplex& model, const TemplateComplex& psi, Id e,
  const std::multimap<Id, Id>& neighbours, std::size_t edgeCount)
{
  const Id start = vertexOfAnchor(model, psi.edges[e][0]);
  const Id end = vertexOfAnchor(model, psi.edges[e][1]);
  std::vector<Id> path{ start };
  // A simple path has edgeCount + 1 vertices; the bound also stops a walk around a cycle.
  while (path.back() != end && path.size() <= edgeCount)
  {
    Id next = InvalidId;
    const auto [first, last] = neighbours.equal_range(path.back());
    for (auto it = first; it != last; ++it)
    {
      next = (path.size() >= 2 && it->second == path[path.size() - 2]) ? next : it->second;
    }
    if (next == InvalidId)
    {
      break;
    }
    path.push_back(next);
  }
  const bool simple = start != InvalidId && path.back() == end && path.size() == edgeCount + 1;
  return simple ? path : std::vector<Id>{};
}
} // namespace

Id vertexOfAnchor(const ModelComplex& model, Id anchor)
{
  const auto it = std::find(model.anchorOfPoint.begin(), model.anchorOfPoint.end(), anchor);
  return it == model.anchorOfPoint.end() ? InvalidId : static_cast<Id>(it - model.anchorOfPoint.begin());
}

std::string curvePathsOf(
  const ModelComplex& model, const TemplateComplex& psi, std::vector<std::vector<Id>>& paths, bool allowUntraced)
{
  const Id edgeCount = static_cast<Id>(psi.edges.size());
  std::vector<std::multimap<Id, Id>> neighbours(edgeCount);
  std::vector<std::size_t> counts(edgeCount, 0);
  for (const LabeledEdge& c : model.curveEdges)
  {
    if (c.domain < 0 || c.domain >= edgeCount)
    {
      return "a curve edge has DomainId " + std::to_string(c.domain) + ", which is no template edge";
    }
    neighbours[c.domain].insert({ c.vertices[0], c.vertices[1] });
    neighbours[c.domain].insert({ c.vertices[1], c.vertices[0] });
    ++counts[c.domain];
  }
  paths.assign(edgeCount, {});
  for (Id e = 0; e < edgeCount; ++e)
  {
    if (allowUntraced && counts[e] == 0)
    {
      continue;
    }
    paths[e] = walkCurve(model, psi, e, neighbours[e], counts[e]);
    if (paths[e].empty())
    {
      return describeTemplateEdge(psi, e) + ": its curve is not a simple path between its anchors (" +
             std::to_string(counts[e]) + " edges)";
    }
  }
  return {};
}
} // namespace crossvol
