// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol template: base model -> template Psi (or a user template, verified).
#include "CliCommon.h"
#include "Commands.h"
#include "Stopwatch.h"

#include "vtkCrossVolTemplateBuilder.h"

#include <vtkCellType.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>
#include <map>

namespace crossvol::cli
{
const char* const TemplateUsage = R"(usage: crossvol template MODEL.vtu -o TEMPLATE.vtu [--template USER.vtu]

Builds the template (the base domains every model shares, paper section 2.4) from the base model
MODEL (e.g. from 'crossvol mesh'): its surface anchors are linked by non-crossing surface paths
into triangular patches, the layout is straightened into a triangle mesh on the anchors and
tetrahedralized with TetGen using the anchors (interior ones included) as the only vertices.
If that is impossible, the message says which anchors or faces are at fault and what to add.

  -o TEMPLATE.vtu          output template grid (anchors; cells, faces, edges with DomainId)
  --template USER.vtu      verify this template against MODEL instead of building one, and write
                           it with canonical edge and face ids
)";

int templateCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(args, { "-o", "--template" }, {});
  if (arguments.positional().size() != 1)
  {
    throw CliError("expected exactly one MODEL.vtu argument", 2);
  }
  if (!arguments.has("-o"))
  {
    throw CliError("missing -o TEMPLATE.vtu", 2);
  }
  const crossvol::Stopwatch stopwatch;
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputData(readGridFile(arguments.positional()[0]));
  if (arguments.has("--template"))
  {
    builder->SetTemplateData(readGridFile(arguments.value("--template")));
  }
  updateOrThrow(builder, "no template");
  vtkUnstructuredGrid* psi = builder->GetOutput();
  writeGridFile(psi, arguments.value("-o"));
  const double seconds = stopwatch.seconds();

  std::map<int, vtkIdType> cellsOfType;
  for (vtkIdType c = 0; c < psi->GetNumberOfCells(); ++c)
  {
    ++cellsOfType[psi->GetCellType(c)];
  }
  std::cout << "wrote " << arguments.value("-o") << ": " << psi->GetNumberOfPoints() << " anchors, "
            << cellsOfType[VTK_TETRA] << " cells, " << cellsOfType[VTK_TRIANGLE] << " faces, "
            << cellsOfType[VTK_LINE] << " edges in " << seconds << " s"
            << (arguments.has("--template") ? " (verified user template)" : "") << "\n";
  return 0;
}
} // namespace crossvol::cli
