// SPDX-License-Identifier: AGPL-3.0-or-later
// The curve of each template edge on a model as an ordered vertex path, read from the model's
// labelled curve edges. Shared by the volumetric construction (loops of template faces) and the
// domain mapping (arc length along each curve).
#pragma once

#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
/// Mesh vertex carrying anchor `anchor`, InvalidId when none.
Id vertexOfAnchor(const ModelComplex& model, Id anchor);

/// paths[e] = the vertices of template edge e's curve from the vertex of anchor psi.edges[e][0] to
/// that of psi.edges[e][1]. Returns an error naming the first template edge whose curve edges do
/// not form one simple path between its anchors (or a curve edge with no template edge). With
/// `allowUntraced`, a template edge without any curve edge gets an empty path instead (the
/// volumetric construction traces interior curves with the first patch that needs them).
std::string curvePathsOf(const ModelComplex& model, const TemplateComplex& psi, std::vector<std::vector<Id>>& paths,
  bool allowUntraced = false);
} // namespace crossvol
