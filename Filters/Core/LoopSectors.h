// SPDX-License-Identifier: AGPL-3.0-or-later
// The loop of a template face on a model and the sectors around its curves: which tets around
// each curve edge lie between the built patches that neighbour the face in the template's cyclic
// order (paper section 3.2, Fig. 3). Shared by the growing (VolumeDecomposition) and the cut
// (PatchCutSetup) constructions of a patch.
#pragma once

#include "CellComplex.h"
#include "CurvePaths.h"
#include "InteriorCurveTracer.h" // describeTemplateEdge
#include "DecompositionSkeleton.h"
#include "TetMesh.h"
#include "TetRing.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace crossvol
{
/// The three template edges of face f, oriented along the loop a -> b -> c -> a (f's anchors
/// sorted), each with whether its curve runs backwards along the loop.
std::array<std::pair<Id, bool>, 3> loopEdges(const TemplateComplex& psi, Id f);

/// The closed vertex loop of face f: its three curves joined at the anchors.
std::vector<Id> faceLoop(const TemplateComplex& psi, const Skeleton& skeleton, Id f);

/// The built faces around template edge e just before and just after f in e's cyclic order
/// (open fans of boundary edges end at boundary faces, which are always built). Both InvalidId
/// when no face around e is built yet.
std::pair<Id, Id> builtNeighboursAround(const TemplateComplex& psi, const Skeleton& skeleton, Id e, Id f);

/// The tets around one curve edge of the loop, split by the built patches on that edge.
struct CurveSector
{
  std::vector<Id> inside;  ///< between the two built patches that neighbour f in the template
  std::vector<Id> outside; ///< the wrong sectors
  /// Some face between two inside tets has its third vertex on no curve or patch: the patch can
  /// leave the edge there without touching the skeleton.
  bool hasFreeFace = false;
  /// The walk around the edge the sector was taken from (its tets and faces in order), so that
  /// callers that need the faces between sector tets do not walk the ring again.
  TetRing ring;
};

/// The sector of f around mesh edge u -> v (a curve edge of the template edge whose order gave
/// `around`, in that edge's direction): counter-clockwise from the patch of around.first to the
/// patch of around.second.
std::string sectorAround(const TetMesh& mesh, const Skeleton& skeleton, Id u, Id v, std::pair<Id, Id> around,
  CurveSector& sector);

/// Per mesh vertex: 1 when on the loop.
std::vector<char> loopFlags(const TetMesh& mesh, const std::vector<Id>& loop);

/// Calls visit(sector) for every curve edge of f's loop; an error names the template edge whose ring cannot be split.
template <typename Visit>
std::string visitLoopSectors(const TetMesh& mesh, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  Visit visit)
{
  for (const auto& [e, backwards] : loopEdges(psi, f))
  {
    (void)backwards;
    const std::pair<Id, Id> around = builtNeighboursAround(psi, skeleton, e, f);
    const std::vector<Id>& path = skeleton.curvePaths[e];
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
      CurveSector sector;
      const std::string error = sectorAround(mesh, skeleton, path[i], path[i + 1], around, sector);
      if (!error.empty())
      {
        return describeTemplateEdge(psi, e) + ": " + error;
      }
      visit(sector);
    }
  }
  return {};
}
} // namespace crossvol
