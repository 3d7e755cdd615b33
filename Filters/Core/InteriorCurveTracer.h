// SPDX-License-Identifier: AGPL-3.0-or-later
// Interior curves of the volumetric decomposition (paper section 3.1): for a template edge that
// is not on the template's boundary, the shortest path (Euclidean edge lengths) through the solid
// between its two anchors, written into model.curveEdges with domain = the template edge id.
//
// Rules (DESIGN.md section 4, CurveTracer):
// - A path's interior vertices are *free*: not on the boundary surface, not anchors, not vertices
//   of any existing curve edge or patch face. Since an edge is "next to" a curve or patch exactly
//   when one of its ends is on it, this vertex rule also keeps every path edge away from the
//   existing skeleton, except at the path's own two anchors (which lie on curves and patches).
// - A direct mesh edge between the two anchors is allowed when it is neither on the boundary
//   surface nor an edge of an existing curve or patch.
// - Virtual edges overcome topological obstacles (e.g. a corner anchor whose neighbours all lie
//   on the surface, or a corridor whose vertices are all taken): the centroid of an interior,
//   non-patch face joins the face's three vertices, the vertex opposite it in each of its tets
//   (the paper's virtual edge) and the centroids of the other faces of those tets. The last kind
//   lets a path cross a chain of tets none of whose vertices is free. They all become mesh edges
//   when the path's faces are split at their centroids in path order (TetMesh::splitFace): the
//   new points are interior vertices on no curve or patch, so they are free. Decision: faces
//   rather than tets are split (the paper subdivides "the tetrahedron holding this virtual edge";
//   a face split does that to both tets of the face), and no tet-centroid nodes are used: a
//   face-centroid chain reaches everything a tet centroid would, with one kind of split.
// - Decision: virtual edges are used only when no path over real edges exists. The paper adds
//   them to every search, but a Euclidean shortest path then cuts through face centroids on almost
//   every step and refines the whole corridor; tried second they refine only where needed. After
//   the splits, the search runs again over real edges (bounded rounds), so the recorded curve is
//   always a path of mesh edges.
// - Patch faces and boundary faces are never split (their centroids are not free), so
//   model.patchFaces and the boundary decomposition stay valid; splitting a face never splits an
//   edge, so model.curveEdges stay valid too. Tet labels are carried to the children.
#pragma once

#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
struct TraceResult
{
  std::string error;         ///< empty on success; else names the template edge and the reason
  std::vector<Id> path;      ///< mesh vertices from the anchor of edges[e][0] to that of edges[e][1]
  std::vector<Id> newPoints; ///< points created by virtual-edge splits for this curve
};

/// Traces template edge `templateEdge` (an interior edge of psi without a curve yet) and appends
/// its curve edges to model.curveEdges. On failure the model's skeleton is unchanged (splits made
/// for a failed attempt stay: they only refine the mesh).
TraceResult traceInteriorCurve(ModelComplex& model, const TemplateComplex& psi, Id templateEdge);

struct CurveTracingResult
{
  std::string error;         ///< first failure ("aborted" when the progress callback said stop)
  Id curvesTraced = 0;
  std::vector<Id> newPoints; ///< all points created by virtual-edge splits
};

/// Traces those of `templateEdges` that are not boundary edges and have no curve in the model
/// yet, shortest (anchor to anchor distance) first, so long curves route around short ones rather
/// than blocking them. Stops at the first edge that cannot be traced.
CurveTracingResult traceInteriorCurves(ModelComplex& model, const TemplateComplex& psi,
  const std::vector<Id>& templateEdges, const ProgressCallback& progress = {});

/// traceInteriorCurves over every template edge.
CurveTracingResult traceMissingInteriorCurves(
  ModelComplex& model, const TemplateComplex& psi, const ProgressCallback& progress = {});

/// "template edge 17 (anchors 3-8)": how errors name a template edge.
std::string describeTemplateEdge(const TemplateComplex& psi, Id templateEdge);
} // namespace crossvol
