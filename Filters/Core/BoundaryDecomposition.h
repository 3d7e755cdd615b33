// SPDX-License-Identifier: AGPL-3.0-or-later
// Consistent boundary decomposition (paper section 2.1) and the surface layout that defines the
// template (section 2.4): curves of mesh edges on the boundary surface between surface anchors,
// non-crossing, in the right cyclic order around every anchor, refining the mesh where they need
// room; then every boundary triangle labelled with its patch.
#pragma once

#include "CellComplex.h"
#include "TemplateBuilder.h"

#include <string>
#include <vector>

namespace crossvol
{
struct BoundaryDecompositionResult
{
  std::string error; ///< empty on success; else which template edge / face failed and why
  Id splits = 0;     ///< mesh refinements made to give paths room
};

/// The order in which decomposeBoundary traces the template's boundary edges, the same for every
/// model: a spanning tree of the surface anchors first (Kruskal; a tree cannot cut the surface
/// into pieces, so it cannot block), then the other edges; each group shortest first by the
/// template's anchor distances.
std::vector<Id> boundaryTracingOrder(const TemplateComplex& psi);

/// Traces every boundary edge of psi on the model's boundary surface and labels every boundary
/// face with its patch (model.curveEdges / model.patchFaces for boundary entities are replaced).
/// Refinement appends points (anchorOfPoint gets InvalidId for them) and keeps tet labels.
BoundaryDecompositionResult decomposeBoundary(ModelComplex& model, const TemplateComplex& psi,
  const ProgressCallback& progress = {});

struct SurfaceLayoutResult
{
  std::string error;
  AnchorLayout layout; ///< triangles on the surface anchors + the anchors' positions
  Id splits = 0;
};

/// Builds a triangle layout linking the model's surface anchors by non-crossing shortest surface
/// paths (greedy insertion with crossing and blocking checks, for any genus), until every patch is
/// a disk with three anchor corners. The model is refined where paths need room. Interior
/// anchors are passed through to the layout.
SurfaceLayoutResult buildSurfaceLayout(ModelComplex& model, const ProgressCallback& progress = {});
/// Moves the surface anchors of a genus-0 layout onto a convex polyhedron whose faces are the
/// layout's triangles, keeping their orientation (Tutte embedding + Maxwell-Cremona lifting).
/// Returns false when the layout is not a triangulated sphere.
bool realizeConvexly(AnchorLayout& layout);

struct TemplateBuildResult
{
  std::string error;
  TemplateComplex psi;
  bool convexRealization = false; ///< the anchors' positions had to be replaced (see below)
};

/// The template of a base model (paper section 2.4): its surface layout, straightened on the
/// anchors' positions and tetrahedralized with TetGen. When that straight layout self-intersects
/// (long paths curling around the surface) and the model is genus 0 without interior anchors,
/// the layout is realized as a convex polyhedron instead: the template's geometry only has to be a
/// valid embedding (DESIGN.md section 8). Smoothed positions (DESIGN.md's other remedy) were
/// measured and never helped on libcgal-demo's models, so they are not tried.
TemplateBuildResult buildTemplate(const ModelComplex& base, const ProgressCallback& progress = {});
} // namespace crossvol
