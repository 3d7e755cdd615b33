// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TestMeshes.h"

namespace crossvol::test
{
std::string meshPath(const std::string& name)
{
  return std::string(CROSSVOL_TEST_MESH_DIR) + "/" + name;
}
} // namespace crossvol::test
