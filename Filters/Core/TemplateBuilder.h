// SPDX-License-Identifier: AGPL-3.0-or-later
// The template Psi (paper section 2.4): from a base model's surface layout (triangular patches
// linking the surface anchors) and its interior anchors, a tetrahedralization that uses only the
// anchors as vertices.
#pragma once

#include "AnchorSet.h"
#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
/// A triangle layout on the anchors: each triangle by anchor ids, counter-clockwise seen from
/// outside the solid (the boundary of the future template).
struct AnchorLayout
{
  std::vector<Anchor> surfaceAnchors;   ///< positions used to straighten the layout
  std::vector<Anchor> interiorAnchors;
  std::vector<Triangle> triangles;      ///< by anchor id, outward orientation
};

struct LayoutTetrahedralization
{
  std::string error; ///< empty on success; else which faces/anchors are at fault and what to do
  TemplateComplex psi;
  Id flips = 0; ///< 3-2 flips made (fewestCells)
};

/// Straightens the layout into a triangle mesh on the anchor positions and builds its
/// constrained Delaunay tetrahedralization with TetGen (`pY`, interior anchors inserted, no other
/// vertex). Verifies the result: the layout is a closed 2-manifold, its straight embedding does
/// not self-intersect (TetGen's detector first), TetGen added no Steiner point (vertex count =
/// anchor count), the template's boundary equals the layout, every tet is positive and the
/// Euler characteristic matches. Failures name the faces or anchors at fault and say what to add.
/// A non-convex layout with (nearly) coplanar neighbouring faces is refused before TetGen runs:
/// libtet 1.5 aborts the process on such input when it needs Steiner points. The template's
/// points are the anchors in ascending id order (TetGen's tetrahedralization of a nearly
/// degenerate input may still depend on the layout's order). Every interior face must have its
/// two cells on opposite sides (exact orientation): with the positive tets, the boundary equal to
/// the layout and its straight embedding free of crossings, that makes the tets an embedding.
/// With `fewestCells`, TetGen's tetrahedralization is then reduced by 3-2 flips while any interior
/// edge has exactly three tets around it and the segment between its ends crosses the triangle
/// of their other corners (two tets for the three: one cell fewer, and three faces fewer at each
/// of the edge's ends). buildTemplate asks for it on a convex realization, whose dome shape TetGen
/// tetrahedralizes with many thin cells (see TemplateFromModel.cxx).
LayoutTetrahedralization tetrahedralizeLayout(const AnchorLayout& layout, bool fewestCells = false);

/// Checks a user-given template against a model: same anchor ids; surface anchors of the model
/// are boundary anchors of the template and interior anchors interior ones; the template's
/// boundary is a closed 2-manifold with the same genus as the model's boundary. Empty string when
/// consistent, else the first problem found (naming the anchor / faces).
/// Also checks that the template's boundary does not self-intersect (TetGen's detector): its
/// geometry must be an embedding, since cyclic orders around its edges are derived from it.
std::string verifyTemplateAgainstModel(const TemplateComplex& psi, const ModelComplex& model);

/// Topology of a closed surface: its connected pieces and V - E + F.
struct ClosedSurfaceTopology
{
  int components = 0;
  long eulerCharacteristic = 0;
  /// Total genus (the sum over the pieces); meaningful for a closed orientable manifold.
  long genus() const { return (2L * components - eulerCharacteristic) / 2; }
};

/// Topology of the model's boundary surface (the boundary faces of its tets).
ClosedSurfaceTopology boundaryTopology(const TetMesh& mesh);

/// The fewest vertices of any triangulation of a closed orientable surface of genus g: Heawood's
/// bound ceil((7 + sqrt(1 + 48 g)) / 2), which Ringel and Jungerman showed to be exact except for
/// g = 2, which needs 10. So: 4 for a sphere, 7 for a torus, 10 for genus 2 and 3.
int minimumLayoutAnchors(long genus);

/// Empty when the model's boundary is one closed surface with at least minimumLayoutAnchors()
/// surface anchors; else a message saying how many surface anchors to add (and which anchors are
/// interior, in case one was meant to be on the surface). The template builder checks this before
/// tracing a layout, so "too few anchors" is reported as such rather than as a failed path.
std::string checkLayoutAnchorCount(const ModelComplex& model);
} // namespace crossvol
