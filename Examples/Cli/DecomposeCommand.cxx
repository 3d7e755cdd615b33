// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol decompose: model + template -> decomposed model, checked by the oracle.
#include "CliCommon.h"
#include "Commands.h"
#include "Stopwatch.h"

#include "vtkCrossVolAnchorAttacher.h"
#include "vtkCrossVolPatchDecomposition.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <iostream>

namespace crossvol::cli
{
const char* const DecomposeUsage = R"(usage: crossvol decompose MODEL.vtu --template TEMPLATE.vtu -o OUT.vtu --until boundary
                          [--anchors A.csv]

Decomposes MODEL consistently with TEMPLATE up to the stage given by --until, writes the result
and runs the decomposition oracle on it (as 'crossvol check' does, in the mode of that stage):
prints every violation and exits with 1 if there is any.

  --template TEMPLATE.vtu  the template (from 'crossvol template', or your own)
  -o OUT.vtu               output model grid with curves (lines) and patches (triangles),
                           DomainId = template edge / face id
  --until STAGE            the last stage to run. Available: boundary (boundary curves and
                           patches, paper section 2.1). Not available yet: curves, cpolys, stretch.
  --anchors A.csv          attach these anchors (id,x,y,z) first, for a MODEL without anchors
)";

namespace
{
/// The stages of DESIGN.md section 4 after the template, in order; only the first exists yet.
const std::vector<std::string> Stages = { "boundary", "curves", "cpolys", "stretch" };
const std::string AvailableStage = "boundary";

void requireAvailableStage(const Arguments& arguments)
{
  if (!arguments.has("--until"))
  {
    throw CliError("the full decomposition is not available yet; use --until boundary", 2);
  }
  const std::string stage = arguments.value("--until");
  if (std::find(Stages.begin(), Stages.end(), stage) == Stages.end())
  {
    throw CliError("unknown stage '" + stage + "' (stages: boundary, curves, cpolys, stretch)", 2);
  }
  if (stage != AvailableStage)
  {
    throw CliError("--until " + stage + " is not available yet; use --until boundary", 2);
  }
}

bool hasAnchors(vtkUnstructuredGrid* model)
{
  vtkDataArray* ids = model->GetPointData()->GetArray("AnchorId");
  return ids && ids->GetNumberOfTuples() > 0 && ids->GetRange(0)[1] >= 0;
}

/// The model, with the anchors of --anchors attached when given.
vtkSmartPointer<vtkUnstructuredGrid> readModel(const Arguments& arguments)
{
  vtkSmartPointer<vtkUnstructuredGrid> model = readGridFile(arguments.positional()[0]);
  if (!arguments.has("--anchors"))
  {
    return model;
  }
  if (hasAnchors(model))
  {
    throw CliError(arguments.positional()[0] +
        " already has anchors; --anchors is only for a model without them", 2);
  }
  vtkNew<vtkCrossVolAnchorAttacher> attacher;
  attacher->SetInputData(model);
  attacher->SetAnchorsData(readAnchorFile(arguments.value("--anchors")));
  updateOrThrow(attacher, "cannot attach the anchors");
  return attacher->GetOutput();
}
} // namespace

int decomposeCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(args, { "--template", "-o", "--until", "--anchors" }, {});
  if (arguments.positional().size() != 1 || !arguments.has("--template"))
  {
    throw CliError("expected MODEL.vtu and --template TEMPLATE.vtu", 2);
  }
  if (!arguments.has("-o"))
  {
    throw CliError("missing -o OUT.vtu", 2);
  }
  requireAvailableStage(arguments);
  const crossvol::Stopwatch stopwatch;
  vtkSmartPointer<vtkUnstructuredGrid> psi = readGridFile(arguments.value("--template"));
  vtkNew<vtkCrossVolPatchDecomposition> decomposition;
  decomposition->SetInputData(readModel(arguments));
  decomposition->SetTemplateData(psi);
  updateOrThrow(decomposition, "cannot decompose");
  vtkUnstructuredGrid* model = decomposition->GetOutput();
  writeGridFile(model, arguments.value("-o"));
  const double seconds = stopwatch.seconds();
  std::cout << "wrote " << arguments.value("-o") << ": boundary decomposed with "
            << decomposition->GetNumberOfSplits() << " splits in " << seconds << " s\n";

  // The oracle as `crossvol check` runs it, on the file just written, so both print alike.
  std::cout << "oracle (boundary):\n";
  return checkCommand({ arguments.value("-o"), "--template", arguments.value("--template"),
    "--boundary-only" });
}
} // namespace crossvol::cli
