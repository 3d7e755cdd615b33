// SPDX-License-Identifier: AGPL-3.0-or-later
// Anchors: user-given points with ids that correspond between models.
#pragma once

#include "Types.h"

#include <string>
#include <vector>

namespace crossvol
{
struct Anchor
{
  Id id = InvalidId;
  Vec3 position{ 0, 0, 0 };
};

/// Reads an anchors CSV: a header line `id,x,y,z` (required, case-insensitive, spaces allowed),
/// then one anchor per line. Rejects missing header, wrong field count, non-numeric or non-finite
/// fields, negative or duplicate ids; the message names the line. Empty string on success.
std::string readAnchorsCsv(const std::string& path, std::vector<Anchor>& anchors);
std::string writeAnchorsCsv(const std::string& path, const std::vector<Anchor>& anchors);

/// Empty when every id is non-negative and unique and every position finite; else a message
/// naming the first offending anchor. Writers and meshers check their anchors with it.
std::string validateAnchors(const std::vector<Anchor>& anchors);
} // namespace crossvol
