// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchCutSetup.h"

#include "ExactPredicates.h"
#include "FaceSetTopology.h"
#include "LoopSectors.h"
#include "TetRing.h"

#include <algorithm>
#include <map>

namespace crossvol
{
namespace
{
/// One side of a built patch next to a loop edge: a face of it and the tet on that side.
struct PatchSide
{
  Id patch, face, tet;
  CutSide side;
};

/// Marks `side` on the tets on the same side of every face of the patch as reference.tet is of
/// reference.face (consistent orientation across the patch's interior edges). An error when a tet
/// is already marked with the other side.
std::string markPatchSide(const TetMesh& mesh, const std::vector<Id>& patchFaces, const PatchSide& reference,
  std::vector<CutSide>& tets)
{
  std::map<Id, std::vector<Id>> facesOfEdge;
  for (Id f : patchFaces)
  {
    for (Id e : faceEdges(mesh, f))
    {
      facesOfEdge[e].push_back(f);
    }
  }
  std::map<Id, Id> sideTet{ { reference.face, reference.tet } };
  std::vector<Id> queue{ reference.face };
  const auto opposite = [&](Id t, const Triangle& face) {
    for (Id v : mesh.tet(t))
    {
      if (std::find(face.begin(), face.end(), v) == face.end())
      {
        return v;
      }
    }
    return InvalidId;
  };
  for (std::size_t k = 0; k < queue.size(); ++k)
  {
    const Id f = queue[k];
    const Id t = sideTet[f];
    if (tets[t] != CutSide::Free && tets[t] != reference.side)
    {
      return "both sides of the loop meet at patch " + std::to_string(reference.patch);
    }
    tets[t] = reference.side;
    // f oriented (a, b, c) with its side tet on the positive side.
    Triangle abc = mesh.faceVertices(f);
    const Id w = opposite(t, abc);
    if (orientation(mesh.point(abc[0]), mesh.point(abc[1]), mesh.point(abc[2]), mesh.point(w)) < 0)
    {
      std::swap(abc[1], abc[2]);
    }
    for (int i = 0; i < 3; ++i)
    {
      const Id a = abc[i], b = abc[(i + 1) % 3];
      const std::vector<Id>& across = facesOfEdge[mesh.findEdge(a, b)];
      for (Id g : across)
      {
        if (g == f || sideTet.count(g))
        {
          continue;
        }
        // g is oriented (b, a, d) consistently with f; its side tet is on that orientation's positive side.
        const Triangle& gv = mesh.faceVertices(g);
        const Id d = gv[0] != a && gv[0] != b ? gv[0] : gv[1] != a && gv[1] != b ? gv[1] : gv[2];
        for (Id candidate : mesh.faceTets(g))
        {
          if (candidate != InvalidId &&
              orientation(mesh.point(b), mesh.point(a), mesh.point(d), mesh.point(opposite(candidate, gv))) > 0)
          {
            sideTet[g] = candidate;
            queue.push_back(g);
          }
        }
      }
    }
  }
  return {};
}

/// Marks the faces of the sector's ring that lie between two of its inside tets: the faces at the
/// loop edge the patch may leave it by.
void markSectorFaces(const CurveSector& sector, std::vector<char>& sectorFace)
{
  const TetRing& ring = sector.ring;
  const std::size_t n = ring.tets.size();
  const auto inside = [&](Id t) { return std::find(sector.inside.begin(), sector.inside.end(), t) != sector.inside.end(); };
  for (std::size_t k = 0; k < ring.faces.size(); ++k)
  {
    // Face k lies between tets k - 1 and k (an open fan's first and last faces have one tet).
    const bool hasBefore = ring.closed || k > 0, hasAfter = ring.closed || k < n;
    const Id before = hasBefore ? ring.tets[(k + n - 1) % n] : InvalidId;
    const Id after = hasAfter ? ring.tets[k % n] : InvalidId;
    // The far end tet of an open fan is kept out of f's sector for growing only (see
    // sectorAround); a cut may leave the curve between it and the tet before it.
    const bool farEnd = !ring.closed && k + 1 == n;
    sectorFace[ring.faces[k]] = before != InvalidId && after != InvalidId && inside(before) && (inside(after) || farEnd);
  }
}

/// The class of every mesh face given the faces in f's sectors at the loop edges: built patches
/// are seams; faces touching the skeleton off the loop, or with a loop edge outside the sectors,
/// are never cut; the rest may be.
void classifyFaces(const TetMesh& mesh, const Skeleton& skeleton, const std::vector<Id>& loop,
  const std::vector<char>& sectorFace, std::vector<CutFace>& faces)
{
  const std::vector<char> onLoop = loopFlags(mesh, loop);
  faces.assign(mesh.numberOfFaces(), CutFace::Cuttable);
  for (Id face = 0; face < mesh.numberOfFaces(); ++face)
  {
    const Triangle& v = mesh.faceVertices(face);
    const int loopVertices = onLoop[v[0]] + onLoop[v[1]] + onLoop[v[2]];
    const bool offLoopSkeleton = std::any_of(v.begin(), v.end(), [&](Id w) { return skeleton.vertexOnSkeleton[w] && !onLoop[w]; });
    if (skeleton.patchOfFace[face] != InvalidId)
    {
      // Every built patch separates regions the new patch does not cross: its faces are never
      // cut, and the side may change across them (two tets on either side are not glued).
      faces[face] = CutFace::Seam;
    }
    else if (offLoopSkeleton || (loopVertices >= 2 && !sectorFace[face]))
    {
      faces[face] = CutFace::Never;
    }
  }
}
} // namespace

/// The minimum-cut setup of face f (PatchCut.h): faces that may be cut, the patches next to the
/// loop as seams, and their sides towards f as seeds. An error when some loop curve has no built
/// patch around it (no sides to seed) or the sides conflict.
std::string patchCutInput(const ModelComplex& model, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  const std::vector<Id>& loop, PatchCutInput& input)
{
  const TetMesh& mesh = model.mesh;
  input.tets.assign(mesh.numberOfTets(), CutSide::Free);
  std::vector<char> seam(psi.faces.size(), 0);
  std::vector<char> sectorFace(mesh.numberOfFaces(), 0);
  std::vector<PatchSide> references;
  for (const auto& [e, backwards] : loopEdges(psi, f))
  {
    const std::pair<Id, Id> around = builtNeighboursAround(psi, skeleton, e, f);
    if (around.first == InvalidId)
    {
      return describeTemplateEdge(psi, e) + " has no patch yet";
    }
    // The order around a curve follows the curve's direction; a curve the loop runs along
    // backwards sees f's two sides the other way round.
    const CutSide firstSide = backwards ? CutSide::Sink : CutSide::Source;
    const CutSide secondSide = backwards ? CutSide::Source : CutSide::Sink;
    seam[around.first] = seam[around.second] = 1;
    const std::vector<Id>& path = skeleton.curvePaths[e];
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
      CurveSector sector;
      const std::string error = sectorAround(mesh, skeleton, path[i], path[i + 1], around, sector);
      if (!error.empty())
      {
        return describeTemplateEdge(psi, e) + ": " + error;
      }
      markSectorFaces(sector, sectorFace);
      const TetRing& ring = sector.ring;
      const std::size_t n = ring.tets.size();
      for (std::size_t k = 0; k < ring.faces.size(); ++k)
      {
        // Face k lies between tets k - 1 and k (an open fan's first and last faces have one tet).
        const Id before = ring.closed || k > 0 ? ring.tets[(k + n - 1) % n] : InvalidId;
        const Id after = ring.closed || k < n ? ring.tets[k % n] : InvalidId;
        const Id g = skeleton.patchOfFace[ring.faces[k]];
        if (g == around.first && after != InvalidId)
        {
          references.push_back({ g, ring.faces[k], after, firstSide });
        }
        if (g == around.second && before != InvalidId)
        {
          references.push_back({ g, ring.faces[k], before, secondSide });
        }
      }
    }
  }
  classifyFaces(mesh, skeleton, loop, sectorFace, input.faces);
  std::map<Id, std::vector<Id>> facesOfPatch;
  for (Id face = 0; face < mesh.numberOfFaces(); ++face)
  {
    const Id g = skeleton.patchOfFace[face];
    if (g != InvalidId && seam[g])
    {
      facesOfPatch[g].push_back(face);
    }
  }
  for (const PatchSide& reference : references)
  {
    if (input.tets[reference.tet] == reference.side)
    {
      continue; // this side of the patch is marked already
    }
    const std::string error = markPatchSide(mesh, facesOfPatch[reference.patch], reference, input.tets);
    if (!error.empty())
    {
      return error;
    }
  }
  return {};
}

std::string patchFaceClasses(const ModelComplex& model, const TemplateComplex& psi, const Skeleton& skeleton, Id f,
  const std::vector<Id>& loop, std::vector<CutFace>& faces)
{
  const TetMesh& mesh = model.mesh;
  std::vector<char> sectorFace(mesh.numberOfFaces(), 0);
  const std::string error =
    visitLoopSectors(mesh, psi, skeleton, f, [&](const CurveSector& sector) { markSectorFaces(sector, sectorFace); });
  if (!error.empty())
  {
    return error;
  }
  classifyFaces(mesh, skeleton, loop, sectorFace, faces);
  return {};
}
} // namespace crossvol
