// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CPolyLabelling.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace crossvol
{
namespace
{
/// Template face of every mesh face that is a patch face (InvalidId elsewhere).
std::string patchOfFaces(const ModelComplex& model, std::vector<Id>& patchOfFace)
{
  patchOfFace.assign(static_cast<size_t>(model.mesh.numberOfFaces()), InvalidId);
  for (const LabeledFace& face : model.patchFaces)
  {
    const Id f = model.mesh.findFace(face.vertices[0], face.vertices[1], face.vertices[2]);
    if (f == InvalidId)
    {
      return "patch " + std::to_string(face.domain) + " has a triangle that is not a face of the mesh";
    }
    patchOfFace[f] = face.domain;
  }
  return {};
}

/// Connected pieces of tets, neighbours across non-patch faces. Returns the piece of each tet.
Id floodPieces(const TetMesh& mesh, const std::vector<Id>& patchOfFace, std::vector<Id>& pieceOfTet)
{
  pieceOfTet.assign(static_cast<size_t>(mesh.numberOfTets()), InvalidId);
  Id pieces = 0;
  std::vector<Id> stack;
  for (Id seed = 0; seed < mesh.numberOfTets(); ++seed)
  {
    if (pieceOfTet[seed] != InvalidId)
    {
      continue;
    }
    pieceOfTet[seed] = pieces;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const Id t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i)
      {
        const Id n = mesh.neighbor(t, i);
        if (n != InvalidId && pieceOfTet[n] == InvalidId && patchOfFace[mesh.tetFace(t, i)] == InvalidId)
        {
          pieceOfTet[n] = pieces;
          stack.push_back(n);
        }
      }
    }
    ++pieces;
  }
  return pieces;
}

std::string faceSetText(const std::set<Id>& faces)
{
  std::ostringstream out;
  out << "{";
  const char* separator = "";
  for (Id f : faces)
  {
    out << separator << f;
    separator = ", ";
  }
  out << "}";
  return out.str();
}
} // namespace

std::string labelCPolys(ModelComplex& model, const TemplateComplex& psi)
{
  std::vector<Id> patchOfFace;
  std::string error = patchOfFaces(model, patchOfFace);
  if (!error.empty())
  {
    return error;
  }
  const TetMesh& mesh = model.mesh;
  std::vector<Id> pieceOfTet;
  const Id pieces = floodPieces(mesh, patchOfFace, pieceOfTet);

  // The template faces around each piece: the patches of its faces that separate it from other
  // pieces or from the outside.
  std::vector<std::set<Id>> facesOfPiece(static_cast<size_t>(pieces));
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id patch = patchOfFace[mesh.tetFace(t, i)];
      if (patch != InvalidId)
      {
        facesOfPiece[pieceOfTet[t]].insert(patch);
      }
      else if (mesh.neighbor(t, i) == InvalidId)
      {
        return "tet " + std::to_string(t) + " touches the boundary surface through a face in no patch: "
          + "decompose the boundary first";
      }
    }
  }
  std::vector<Id> cellOfPiece(static_cast<size_t>(pieces), InvalidId);
  std::vector<Id> pieceOfCell(psi.cellFaces.size(), InvalidId);
  for (Id piece = 0; piece < pieces; ++piece)
  {
    const std::set<Id>& faces = facesOfPiece[piece];
    for (Id c = 0; c < static_cast<Id>(psi.cellFaces.size()); ++c)
    {
      const std::set<Id> cellFaces(psi.cellFaces[c].begin(), psi.cellFaces[c].end());
      if (cellFaces == faces)
      {
        cellOfPiece[piece] = c;
      }
    }
    const Id c = cellOfPiece[piece];
    if (c == InvalidId)
    {
      return "a piece of the solid bounded by the patches of template faces " + faceSetText(faces) +
        " is no template cell (a patch is missing, or a piece is enclosed by the wrong patches)";
    }
    if (pieceOfCell[c] != InvalidId)
    {
      return "template cell " + std::to_string(c) + " is bounded by two separate pieces of the solid";
    }
    pieceOfCell[c] = piece;
  }
  const auto missing = std::find(pieceOfCell.begin(), pieceOfCell.end(), InvalidId);
  if (missing != pieceOfCell.end())
  {
    return "template cell " + std::to_string(missing - pieceOfCell.begin()) + " has no piece of the solid";
  }
  model.tetDomain.resize(static_cast<size_t>(mesh.numberOfTets()));
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    model.tetDomain[t] = cellOfPiece[pieceOfTet[t]];
  }
  return {};
}
} // namespace crossvol
