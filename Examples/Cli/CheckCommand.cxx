// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol check: the decomposition oracle from the command line.
#include "CliCommon.h"
#include "Commands.h"

#include "vtkCrossVolDecompositionValidator.h"

#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>

namespace crossvol::cli
{
const char* const CheckUsage = R"(usage: crossvol check MODEL.vtu --template TEMPLATE.vtu [--boundary-only]

Runs the decomposition oracle (DESIGN.md section 5) on MODEL against TEMPLATE, prints every
violation ("check N: entity: message") and exits with 1 if there is any, 0 if there is none.

  --template TEMPLATE.vtu  the template (base domains)
  --boundary-only          check only the boundary curves and patches
)";

int checkCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(args, { "--template" }, { "--boundary-only" });
  if (arguments.positional().size() != 1 || !arguments.has("--template"))
  {
    throw CliError("expected MODEL.vtu and --template TEMPLATE.vtu", 2);
  }
  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputData(readGridFile(arguments.positional()[0]));
  validator->SetTemplateData(readGridFile(arguments.value("--template")));
  validator->SetBoundaryOnly(arguments.has("--boundary-only"));
  updateOrThrow(validator, "cannot check");
  const vtkIdType count = validator->GetNumberOfViolations();
  for (vtkIdType i = 0; i < count; ++i)
  {
    std::cout << validator->GetViolation(i) << "\n";
  }
  std::cout << count << (count == 1 ? " violation" : " violations") << "\n";
  return count == 0 ? 0 : 1;
}
} // namespace crossvol::cli
