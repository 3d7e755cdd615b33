// SPDX-License-Identifier: AGPL-3.0-or-later
// The last step of the volumetric construction: once every patch exists, the tets fall into
// connected pieces between the patches, and each piece is the C-poly of the template cell whose
// faces bound it (paper section 2.2).
#pragma once

#include "CellComplex.h"

#include <string>

namespace crossvol
{
/// Floods the tets across faces that are not patch faces and labels each piece (tetDomain) with
/// the template cell whose face set equals the template faces of the patches around the piece
/// (the mesh boundary counts through its boundary patches). Empty string on success; else which
/// piece matches no cell, or which cell is matched twice, with the template faces involved.
std::string labelCPolys(ModelComplex& model, const TemplateComplex& psi);
} // namespace crossvol
