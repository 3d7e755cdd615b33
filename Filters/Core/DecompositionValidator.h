// SPDX-License-Identifier: AGPL-3.0-or-later
// The acceptance oracle of DESIGN.md section 5: is a model's skeleton a faithful copy of the
// template's? Tests, filters (in debug) and benchmarks use it.
#pragma once

#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
/// Which of the seven checks of DESIGN.md section 5 a violation belongs to.
enum class ViolationKind
{
  Anchor = 1,      ///< 1: every template anchor is exactly one model vertex
  Curve = 2,       ///< 2: curves are simple edge paths between their anchors, meeting at anchors
  Patch = 3,       ///< 3: patches are disks bounded by their curves; boundary patches cover ∂M
  CPoly = 4,       ///< 4: C-polys are face-connected, bounded by exactly their patches
  CyclicOrder = 5, ///< 5: patches around each curve in the template's cyclic order
  Blocking = 6,    ///< 6: no C-poly contains a foreign anchor
  Inverted = 7     ///< 7: no degenerate or inverted tet
};

struct Violation
{
  ViolationKind kind;
  std::string entity;  ///< e.g. "curve 3 (anchors 1-7)", "patch 12", "tet 4051"
  std::string message; ///< what is wrong, with enough detail to debug
};

enum class ValidationScope
{
  Full,        ///< all seven checks
  BoundaryOnly ///< checks 1-3 restricted to boundary curves/patches + cyclic order at anchors
};

/// Returns every violation found (empty = the decomposition is accepted).
std::vector<Violation> validateDecomposition(const ModelComplex& model,
  const TemplateComplex& psi, ValidationScope scope = ValidationScope::Full);

/// "check N: entity: message" per line, for logs and the CLI.
std::string formatViolations(const std::vector<Violation>& violations);
} // namespace crossvol
