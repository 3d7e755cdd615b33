// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol: command-line front end of the CrossVol filters.
#include "CliCommon.h"
#include "Commands.h"

#include <vtkSMPTools.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const Usage = R"(crossvol - volumetric cross-parameterization of solid models (Kwok & Wang)

usage: crossvol <command> [options]

commands:
  mesh       tetrahedralize a closed surface; anchors become mesh vertices
  template   build the template (base domains) from a base model, or verify a user template
  decompose  decompose a model consistently with a template (boundary, curves, C-polys)
  check      run the decomposition oracle on a model against a template
  map        warp a source solid into a target (the cross-parameterization), with a report
  bend       bend a surface and its anchors: the deformed partner of a model pair

Run 'crossvol <command> --help' for the options of a command.
)";

struct Command
{
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const char* usage;
};
} // namespace

int main(int argc, char* argv[])
{
  using namespace crossvol::cli;
  const Command commands[] = { { "mesh", meshCommand, MeshUsage },
    { "template", templateCommand, TemplateUsage }, { "decompose", decomposeCommand, DecomposeUsage },
    { "check", checkCommand, CheckUsage }, { "map", mapCommand, MapUsage }, { "bend", bendCommand, BendUsage } };
  // VTK's default SMP backend here is Sequential; the CLI runs its parallel loops (the mean value
  // coordinates of the domain images) on threads unless the user chose a backend.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help")
  {
    std::cout << Usage;
    return args.empty() ? 2 : 0;
  }
  for (const Command& command : commands)
  {
    if (args[0] != command.name)
    {
      continue;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h"))
    {
      std::cout << command.usage;
      return 0;
    }
    try
    {
      return command.run(rest);
    }
    catch (const CliError& error)
    {
      std::cerr << "crossvol " << command.name << ": " << error.what() << "\n";
      if (error.ExitCode == 2)
      {
        std::cerr << "Run 'crossvol " << command.name << " --help' for usage.\n";
      }
      return error.ExitCode;
    }
    catch (const std::exception& error)
    {
      std::cerr << "crossvol " << command.name << ": internal error: " << error.what() << "\n";
      return 1;
    }
  }
  std::cerr << "crossvol: unknown command '" << args[0] << "'\n" << Usage;
  return 2;
}
