// SPDX-License-Identifier: AGPL-3.0-or-later
// Shared helpers for core tests: real and synthetic tet meshes.
#pragma once

#include "TetMesh.h"

#include <string>

namespace crossvol::test
{
/// Path of a libcgal-demo mesh extracted at configure time (e.g. "hand.off").
std::string meshPath(const std::string& name);
} // namespace crossvol::test
