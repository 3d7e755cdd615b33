// SPDX-License-Identifier: AGPL-3.0-or-later
#include "NonBlocking.h"

#include <algorithm>

namespace crossvol
{
namespace
{
/// The flood of one side of a patch face: the tets reached from `seed` without crossing a built
/// patch, or empty as soon as it meets a patch that is not one of `faces` (sorted).
std::vector<char> floodWithin(const TetMesh& mesh,
  const Skeleton& skeleton,
  const std::vector<Id>& faces,
  Id seed)
{
  std::vector<char> reached(static_cast<std::size_t>(mesh.numberOfTets()), 0);
  std::vector<Id> queue{ seed };
  reached[seed] = 1;
  for (std::size_t k = 0; k < queue.size(); ++k)
  {
    const Id t = queue[k];
    for (int i = 0; i < 4; ++i)
    {
      const Id g = skeleton.patchOfFace[mesh.tetFace(t, i)];
      if (g != InvalidId)
      {
        if (!std::binary_search(faces.begin(), faces.end(), g))
        {
          return {};
        }
        continue; // the cell's own patch: its border
      }
      const Id u = mesh.neighbor(t, i);
      if (u != InvalidId && !reached[u])
      {
        reached[u] = 1;
        queue.push_back(u);
      }
    }
  }
  return reached;
}
} // namespace

std::vector<char> closedCellTets(const TetMesh& mesh,
  const TemplateComplex& psi,
  const Skeleton& skeleton,
  Id cell,
  Id patchFace)
{
  std::vector<Id> faces = psi.cellFaces[cell];
  std::sort(faces.begin(), faces.end());
  for (Id t : mesh.faceTets(patchFace))
  {
    if (t == InvalidId)
    {
      continue;
    }
    std::vector<char> reached = floodWithin(mesh, skeleton, faces, t);
    if (!reached.empty())
    {
      return reached;
    }
  }
  return {};
}

std::vector<Id> enclosedForeignAnchors(const ModelComplex& model,
  const TemplateComplex& psi,
  Id cell,
  const std::vector<char>& cellTets)
{
  const std::vector<Id>& corners = psi.cellAnchors[cell];
  std::vector<Id> enclosed;
  const Id points =
    std::min(static_cast<Id>(model.anchorOfPoint.size()), model.mesh.numberOfPoints());
  for (Id v = 0; v < points; ++v)
  {
    const Id anchor = model.anchorOfPoint[v];
    const std::vector<Id>& tets = model.mesh.vertexTets(v);
    if (anchor == InvalidId || tets.empty() ||
        std::binary_search(corners.begin(), corners.end(), anchor))
    {
      continue;
    }
    if (std::all_of(tets.begin(), tets.end(), [&](Id t) { return cellTets[t] != 0; }))
    {
      enclosed.push_back(v);
    }
  }
  return enclosed;
}

std::string growTowardsAnchors(const TetMesh& mesh,
  const Skeleton& skeleton,
  const std::vector<char>& cellTets,
  const std::vector<Id>& start,
  const std::vector<char>& passable,
  const std::vector<Id>& anchors,
  int extraLayers,
  std::vector<char>& grown)
{
  grown.assign(static_cast<std::size_t>(mesh.numberOfTets()), 0);
  std::vector<char> onPatch(grown.size(), 0);
  for (Id t : start)
  {
    onPatch[t] = 1;
  }
  const auto clear = [&](Id t)
  {
    for (Id v : mesh.tet(t))
    {
      if (skeleton.vertexOnSkeleton[v] && !passable[v])
      {
        return false;
      }
    }
    return true;
  };
  if (std::none_of(start.begin(), start.end(), clear))
  {
    return "every tet on the patch touches its loop or another curve or patch";
  }
  std::vector<char> inBall(grown.size(), 0);
  for (Id a : anchors)
  {
    const std::vector<Id>& star = mesh.vertexTets(a);
    if (!std::all_of(star.begin(), star.end(), clear))
    {
      return "anchor point " + std::to_string(a) + " is next to another curve or patch of the cell";
    }
    // What must be in: the anchor's star and its neighbours' stars that are clear of the rest of
    // the skeleton (a neighbour next to the cell's border keeps its star on both sides).
    std::vector<Id> wanted, ball;
    std::vector<Id> ring{ a };
    for (Id e : mesh.vertexEdges(a))
    {
      ring.push_back(mesh.otherVertex(e, a));
    }
    for (Id v : ring)
    {
      for (Id t : mesh.vertexTets(v))
      {
        if (cellTets[t] && (v == a || clear(t)))
        {
          wanted.push_back(t);
        }
      }
    }
    std::vector<Id> layer;
    const auto take = [&](Id t)
    {
      if (t != InvalidId && cellTets[t] && !inBall[t] && clear(t))
      {
        inBall[t] = 1;
        ball.push_back(t);
        layer.push_back(t);
      }
    };
    for (Id t : mesh.vertexTets(a))
    {
      take(t);
    }
    const auto done = [&]()
    {
      return std::all_of(wanted.begin(), wanted.end(), [&](Id t) { return inBall[t] != 0; }) &&
             std::any_of(ball.begin(), ball.end(), [&](Id t) { return onPatch[t] != 0; });
    };
    // Each layer takes new tets of the cell, so the cell's tet count bounds the loop.
    int layersAfter = 0;
    bool reached = done();
    while (!layer.empty() && (!reached || layersAfter < extraLayers))
    {
      layersAfter += reached ? 1 : 0;
      std::vector<Id> current;
      current.swap(layer);
      for (Id t : current)
      {
        for (int i = 0; i < 4; ++i)
        {
          if (skeleton.patchOfFace[mesh.tetFace(t, i)] == InvalidId)
          {
            take(mesh.neighbor(t, i));
          }
        }
      }
      reached = reached || done();
    }
    if (!reached)
    {
      return "growing from anchor point " + std::to_string(a) + " took " +
             std::to_string(ball.size()) +
             " tets without reaching the patch (other curves or patches are in the way)";
    }
    for (Id t : ball)
    {
      grown[t] = 1;
    }
    std::fill(inBall.begin(), inBall.end(), 0);
  }
  return {};
}
} // namespace crossvol
