// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol decompose: model + template -> decomposed model (boundary, interior curves, C-polys or
// stretched C-polys), checked by the oracle in the scope of the last stage run.
#include "CliCommon.h"
#include "Commands.h"
#include "Stopwatch.h"

#include "vtkCrossVolCurveTracer.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolStretcher.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace crossvol::cli
{
const char* const DecomposeUsage =
  R"(usage: crossvol decompose MODEL.vtu --template TEMPLATE.vtu -o OUT.vtu
                          [--until boundary|curves|cpolys|stretch] [--anchors A.csv]
                          [--no-coarsen]

Decomposes MODEL consistently with TEMPLATE up to the stage given by --until, writes the result
and runs the decomposition oracle on it (as 'crossvol check' does, in the scope of that stage):
prints every violation and exits with 1 if there is any.

  --template TEMPLATE.vtu  the template (from 'crossvol template', or your own)
  -o OUT.vtu               output model grid with curves (lines) and patches (triangles),
                           DomainId = template edge / face id, and on tets the C-poly
                           (template cell id) once cpolys ran
  --until STAGE            the last stage to run:
                             boundary  boundary curves and patches (paper section 2.1);
                                       oracle: boundary only
                             curves    + the interior curves (section 3.1); oracle: boundary
                                       only (it has no scope for curves)
                             cpolys    + interior patches and C-polys (sections 3.2-3.3);
                                       oracle: full. The default.
                             stretch   + curve and patch stretching (section 4; points move,
                                       cells and labels stay); oracle: full
  --anchors A.csv          attach these anchors (id,x,y,z) first, for a MODEL without anchors
  --no-coarsen             keep the tets the construction made next to the patches
                           (vtkCrossVolPeeler::CoarsenFreeVertices off)
)";

namespace
{
/// The stages of DESIGN.md section 4 after the template, in order.
const std::vector<std::string> Stages = { "boundary", "curves", "cpolys", "stretch" };
const std::string DefaultStage = "cpolys";

/// The stage of --until (default: the full decomposition).
std::string requestedStage(const Arguments& arguments)
{
  const std::string stage = arguments.value("--until", DefaultStage);
  if (std::find(Stages.begin(), Stages.end(), stage) == Stages.end())
  {
    throw CliError("unknown stage '" + stage + "' (stages: boundary, curves, cpolys, stretch)", 2);
  }
  return stage;
}

/// Runs the stages after the boundary decomposition (the curve tracer, or the Peeler and with
/// "stretch" the Stretcher) and appends their figures to `figures`.
vtkSmartPointer<vtkUnstructuredGrid> runInteriorStage(const std::string& stage,
  vtkAlgorithm* boundary,
  vtkUnstructuredGrid* psi,
  bool coarsen,
  std::ostringstream& figures)
{
  if (stage == "curves")
  {
    vtkNew<vtkCrossVolCurveTracer> tracer;
    tracer->SetInputConnection(boundary->GetOutputPort());
    tracer->SetTemplateData(psi);
    updateOrThrow(tracer, "cannot decompose");
    figures << "; " << tracer->GetNumberOfCurves() << " interior curves traced with "
            << tracer->GetNumberOfSplits() << " splits";
    return tracer->GetOutput();
  }
  vtkNew<vtkCrossVolPeeler> peeler;
  peeler->SetInputConnection(boundary->GetOutputPort());
  peeler->SetTemplateData(psi);
  peeler->SetCoarsenFreeVertices(coarsen);
  updateOrThrow(peeler, "cannot decompose");
  figures << "; interior decomposed with " << peeler->GetNumberOfCurves() << " curves traced, "
          << peeler->GetNumberOfPatches() << " patches built, " << peeler->GetNumberOfSplits()
          << " new points (curves " << peeler->GetCurveSeconds() << " s, patches "
          << peeler->GetPatchSeconds() << " s, C-polys " << peeler->GetLabelSeconds() << " s)";
  if (coarsen)
  {
    figures << "; coarsened from " << peeler->GetTetsBeforeCoarsening() << " tets by "
            << peeler->GetNumberOfCollapses() << " collapses in " << peeler->GetCoarsenSeconds()
            << " s (and " << peeler->GetCoarseningsBetweenPatches() << " times between patches)";
  }
  if (peeler->GetCurvesTracedFirst())
  {
    figures << "; the curves traced cell by cell failed after " << peeler->GetFailedOrderSeconds()
            << " s, so all were traced first";
  }
  if (stage != "stretch")
  {
    return peeler->GetOutput();
  }
  vtkNew<vtkCrossVolStretcher> stretcher;
  stretcher->SetInputConnection(peeler->GetOutputPort());
  stretcher->SetTemplateData(psi);
  updateOrThrow(stretcher, "cannot stretch");
  figures << "; stretched in " << stretcher->GetSweeps() << " sweeps (" << stretcher->GetMoves()
          << " moves, " << stretcher->GetRefused() << " refused)";
  return stretcher->GetOutput();
}
} // namespace

int decomposeCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(
    args, { "--template", "-o", "--until", "--anchors" }, { "--no-coarsen" });
  if (arguments.positional().size() != 1 || !arguments.has("--template"))
  {
    throw CliError("expected MODEL.vtu and --template TEMPLATE.vtu", 2);
  }
  if (!arguments.has("-o"))
  {
    throw CliError("missing -o OUT.vtu", 2);
  }
  const std::string stage = requestedStage(arguments);
  const crossvol::Stopwatch stopwatch;
  vtkSmartPointer<vtkUnstructuredGrid> psi = readGridFile(arguments.value("--template"));
  vtkNew<vtkCrossVolPatchDecomposition> boundary;
  boundary->SetInputData(
    readModelFile(arguments.positional()[0], arguments.value("--anchors"), "--anchors"));
  boundary->SetTemplateData(psi);
  updateOrThrow(boundary, "cannot decompose");
  std::ostringstream figures;
  figures << "boundary decomposed with " << boundary->GetNumberOfSplits() << " splits";
  vtkSmartPointer<vtkUnstructuredGrid> model = boundary->GetOutput();
  if (stage != "boundary")
  {
    model = runInteriorStage(stage, boundary, psi, !arguments.has("--no-coarsen"), figures);
  }
  writeGridFile(model, arguments.value("-o"));
  std::cout << "wrote " << arguments.value("-o") << ": " << figures.str() << " in "
            << stopwatch.seconds() << " s\n";

  // The oracle as `crossvol check` runs it, on the file just written, so both print alike.
  const bool full = stage == "cpolys" || stage == "stretch";
  std::cout << "oracle (" << (full ? "full" : "boundary") << "):\n";
  std::vector<std::string> check = { arguments.value("-o"), "--template",
    arguments.value("--template") };
  if (!full)
  {
    check.push_back("--boundary-only");
  }
  return checkCommand(check);
}
} // namespace crossvol::cli
