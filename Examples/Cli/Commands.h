// SPDX-License-Identifier: AGPL-3.0-or-later
// The subcommands of the `crossvol` app. Each takes the arguments after its name and returns the
// process exit code; user errors are thrown as CliError.
#pragma once

#include <string>
#include <vector>

namespace crossvol::cli
{
int meshCommand(const std::vector<std::string>& args);
int checkCommand(const std::vector<std::string>& args);
int templateCommand(const std::vector<std::string>& args);
int decomposeCommand(const std::vector<std::string>& args);
int mapCommand(const std::vector<std::string>& args);
int bendCommand(const std::vector<std::string>& args);

extern const char* const MeshUsage;
extern const char* const CheckUsage;
extern const char* const TemplateUsage;
extern const char* const DecomposeUsage;
extern const char* const MapUsage;
extern const char* const BendUsage;
} // namespace crossvol::cli
