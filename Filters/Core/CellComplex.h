// SPDX-License-Identifier: AGPL-3.0-or-later
// The data contract of DESIGN.md section 2, VTK-free: a model is a tet mesh plus a labelled
// skeleton (curve edges, patch faces), anchor ids on vertices and C-poly ids on tets. The template
// Psi is a small complex on the anchors with canonical edge and face ids.
#pragma once

#include "TetMesh.h"

#include <map>
#include <string>
#include <vector>

namespace crossvol
{
/// A curve edge (VTK_LINE) or patch face (VTK_TRIANGLE) of a model, by mesh vertex ids, with the
/// template entity (edge id / face id) it belongs to.
struct LabeledEdge
{
  EdgeVertices vertices;
  Id domain = InvalidId;
};
struct LabeledFace
{
  Triangle vertices;
  Id domain = InvalidId;
};

/// A model grid as the filters pass it on (DESIGN.md section 2).
struct ModelComplex
{
  TetMesh mesh;
  std::vector<Id> anchorOfPoint; ///< per mesh point: anchor id or InvalidId
  std::vector<Id> tetDomain;     ///< per tet: C-poly id (template cell id) or InvalidId
  std::vector<LabeledEdge> curveEdges;
  std::vector<LabeledFace> patchFaces;
};

/// The template Psi (base domains). Points are the anchors; cells are tets (merged polyhedra are
/// listed by their faces). Edge and face ids are canonical: sorted lexicographically by their
/// sorted anchor ids, so two runs (and two programs) agree on them.
struct TemplateComplex
{
  std::vector<Id> anchorIds;      ///< per template point
  std::vector<Vec3> positions;    ///< per template point
  std::vector<EdgeVertices> edges; ///< by anchor id, sorted; index = template edge id
  std::vector<Triangle> faces;     ///< by anchor id, sorted; index = template face id
  std::vector<std::vector<Id>> cellFaces;  ///< per cell: its face ids
  std::vector<std::vector<Id>> cellAnchors; ///< per cell: its corner anchor ids, sorted

  /// Builds a canonical template from anchor ids + positions (one per template point) and tets
  /// over template point indices. Returns an error message or an empty string.
  std::string buildFromTets(std::vector<Id> anchorIds, std::vector<Vec3> positions,
    const std::vector<Tet>& tets);

  Id edgeId(Id anchorA, Id anchorB) const;             ///< InvalidId when absent
  Id faceId(Id anchorA, Id anchorB, Id anchorC) const; ///< InvalidId when absent
  /// Faces on the template's boundary (in exactly one cell).
  bool isBoundaryFace(Id f) const;
  bool isBoundaryEdge(Id e) const;
  /// Template point index of an anchor id (InvalidId when the anchor is not in the template).
  Id pointOfAnchor(Id anchorId) const;
  /// Position of an anchor (which must be in the template).
  const Vec3& anchorPosition(Id anchorId) const { return positions[pointOfAnchor(anchorId)]; }
  /// Anchors on a boundary face of the template (surface anchors).
  bool isBoundaryAnchor(Id anchorId) const;
  /// Mean of cell c's corner positions (inside the cell for tets and convex polyhedra).
  Vec3 cellCentroid(Id c) const;

  /// Anchor ids of boundary face f, counter-clockwise seen from outside the template.
  Triangle orientedBoundaryFace(Id f) const;
  /// The boundary edges at a surface anchor in counter-clockwise order seen from outside (the
  /// order the boundary curves must have around that anchor on a model's surface). Empty for an
  /// interior anchor or a non-manifold boundary there.
  std::vector<Id> boundaryEdgesAroundAnchor(Id anchorId) const;

  /// Faces containing edge e in their cyclic order around e, oriented by the right-hand rule
  /// about the direction edges[e][0] -> edges[e][1]. For a boundary edge the order starts at a
  /// boundary face (an open fan). Derived from the template's geometry.
  std::vector<Id> facesAroundEdge(Id e) const;

  // Derived lookups, filled by buildFromTets / finalize().
  std::map<EdgeVertices, Id> EdgeLookup;
  std::map<Triangle, Id> FaceLookup;
  std::vector<std::vector<Id>> FaceCells; ///< per face: the one or two cells containing it
  std::vector<std::vector<Id>> EdgeFaces; ///< per edge: the faces containing it, ascending
  std::map<Id, Id> AnchorLookup;          ///< anchor id -> template point
  /// per cell: its tets as template point indices, flattened (4 consecutive ids per tet, positively
  /// oriented)
  std::vector<std::vector<Id>> cellTets;
  /// Recomputes the lookups from anchorIds/edges/faces/cellFaces (after editing them by hand).
  /// cellTets is kept when it has one entry per cell; otherwise it is derived for cells with four
  /// faces (a tet, oriented positively) and left empty for merged polyhedra.
  void finalize();
};
} // namespace crossvol
