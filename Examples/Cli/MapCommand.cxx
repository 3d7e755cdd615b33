// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol map: source + target (+ template) -> the source warped into the target through their
// common template (decomposition, stretching, the mean-value warp), the thin-plate spline on the
// same anchor pairs as the baseline, a JSON report and a picture.
#include "CliCommon.h"
#include "Commands.h"
#include "CrossVolScene.h"
#include "MapReport.h"
#include "PeakMemory.h"

#include "vtkCrossVolMVCWarp.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolStretcher.h"
#include "vtkCrossVolTemplateBuilder.h"
#include "vtkCrossVolTetGenMesher.h"
#include "vtkCrossVolThinPlateSplineWarp.h"

#include <vtkCallbackCommand.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

namespace crossvol::cli
{
const char* const MapUsage =
  R"(usage: crossvol map --source S --source-anchors SA.csv --target T --target-anchors TA.csv
                    -o MAPPED.vtu [--template TPL.vtu] [--no-coarsen] [--no-stretch]
                    [--global-untangling] [--fixed-surface]
                    [--untangling-regions K] [--shape-sweeps N]
                    [--target-tets N] [--target-density F] [--sequential]
                    [--report REPORT.json] [--png PICTURE.png]

Warps the source solid S into the target solid T (the cross-parameterization of Kwok & Wang):
both are decomposed consistently with one template, their curves and patches stretched, and
every source point mapped through the template by mean value coordinates. MAPPED has the
source's (decomposed) tets with the warped positions. The thin-plate spline through the same
anchor pairs runs too, as the baseline. Stages: mesh, template, boundary, curves, cpolys,
stretch, map, tps (boundary, curves, cpolys and stretch run on both models at once, one thread
each). A stage that fails stops the run with its error (exit 1); the report is still written,
naming the stage.

  --source S, --target T   tet meshes (.vtu, e.g. from 'crossvol mesh') or closed surfaces
                           (.off .obj .stl .ply .vtp .vtk, tetrahedralized with TetGen)
  --source-anchors SA.csv  anchors (id,x,y,z); needed for surfaces and for grids without
  --target-anchors TA.csv  anchors. Both models must have the same anchor ids.
  -o MAPPED.vtu            the warped source: point data SourcePosition, cell data Inverted
                           and L2Stretch, field data of the warp (InvertedTets, AnchorError, ...)
  --template TPL.vtu       use (and verify) this template instead of building it from the source
  --no-coarsen             keep the tets the construction made next to the patches
                           (vtkCrossVolPeeler::CoarsenFreeVertices off)
  --no-stretch             skip the stretching of curves and patches on both models
  --global-untangling      untangle with Garanzha et al.'s optimization around every fold
                           instead of local sweeps: lower stretch, but minutes on 100k tets
                           (vtkCrossVolMVCWarp::GlobalUntangling)
  --fixed-surface          untangle the warp with the source's boundary points held where the
                           composed warp put them, instead of sliding on the target surface
                           (vtkCrossVolMVCWarp::SlideSurface off)
  --untangling-regions K   at most K of Garanzha's regions (0-8, default 3) on what the sweeps
                           leave of the composed warp's folds; 0: the sweeps only, fast but
                           maybe not valid (with --global-untangling, which has no sweeps: no
                           untangling at all; vtkCrossVolMVCWarp::MaximumUntanglingRegions)
  --shape-sweeps N         at most N sweeps of the shape pass after the warp's folds are gone
                           (0-1000, default 30; 0: none): fewer is faster, with more stretch
                           (vtkCrossVolMVCWarp::ShapeSweeps)
  --target-tets N          TetGen's size for a source surface: about N tets (default 3000)
  --target-density F       a target surface gets about F * N tets (default 2: the target's
                           domain image must resolve the source's tets, see the README)
  --sequential             decompose and stretch the models one after the other instead of
                           at once: less peak memory (the hand: 550-580 instead of 670-700 MB),
                           more time (80 instead of 59 s); the same result
  --report REPORT.json     stage times, counts, peak memory, the figures of both warps, and on
                           failure the stage and the message
  --png PICTURE.png        the target next to the mapped source coloured by L2 stretch (needs
                           an X display; use xvfb-run)
)";

namespace
{
constexpr long long DefaultTargetTets = 3000;
constexpr double DefaultTargetDensity = 2.0;

long long countCells(vtkUnstructuredGrid* grid, int type)
{
  long long count = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    count += grid->GetCellType(c) == type ? 1 : 0;
  }
  return count;
}

std::set<long long> anchorIds(vtkUnstructuredGrid* model)
{
  std::set<long long> ids;
  vtkDataArray* array = model->GetPointData()->GetArray("AnchorId");
  for (vtkIdType p = 0; array && p < model->GetNumberOfPoints(); ++p)
  {
    if (array->GetTuple1(p) >= 0)
    {
      ids.insert(static_cast<long long>(array->GetTuple1(p)));
    }
  }
  return ids;
}

std::string idList(const std::set<long long>& ids)
{
  std::ostringstream text;
  for (long long id : ids)
  {
    text << (id == *ids.begin() ? "" : ", ") << id;
  }
  return text.str();
}

/// A model from a tet mesh or a surface (meshed with TetGen), with its anchors.
vtkSmartPointer<vtkUnstructuredGrid> loadModel(
  const std::string& role, const std::string& path, const std::string& anchorsPath, long long targetTets)
{
  const std::string option = "--" + role + "-anchors";
  if (isGridPath(path))
  {
    vtkSmartPointer<vtkUnstructuredGrid> model = readModelFile(path, anchorsPath, option);
    if (!hasAnchors(model))
    {
      throw CliError(path + " has no anchors; give them with " + option, 2);
    }
    return model;
  }
  if (anchorsPath.empty())
  {
    throw CliError(path + " is a surface: its anchors are needed (" + option + ")", 2);
  }
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputData(readSurfaceFile(path));
  mesher->SetAnchorsData(readAnchorFile(anchorsPath));
  mesher->SetTargetNumberOfTets(static_cast<vtkIdType>(targetTets));
  updateOrThrow(mesher, "cannot mesh the " + role + " " + path);
  return mesher->GetOutput();
}

/// Every anchor id on both sides: the template is built on the source's anchors and the target
/// must have the same ones, which is worth saying before any stage trips over it.
void requireCorrespondingAnchors(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target)
{
  const std::set<long long> sourceIds = anchorIds(source);
  const std::set<long long> targetIds = anchorIds(target);
  if (sourceIds != targetIds)
  {
    throw CliError("the anchors do not correspond: the source has " + std::to_string(sourceIds.size()) +
      " (ids " + idList(sourceIds) + "), the target " + std::to_string(targetIds.size()) + " (ids " +
      idList(targetIds) + ")");
  }
}

/// One model's pipeline against the template: boundary, interior curves and C-polys, stretching.
/// Each model has its own copy of the template, so the two pipelines share no VTK object and
/// can run at once (runOnBothModels).
struct Decomposition
{
  std::string Role;
  vtkNew<vtkUnstructuredGrid> Template;
  vtkNew<vtkCrossVolPatchDecomposition> Boundary;
  vtkNew<vtkCrossVolPeeler> CPolys;
  vtkNew<vtkCrossVolStretcher> Stretch;

  Decomposition(std::string role, vtkUnstructuredGrid* model, vtkUnstructuredGrid* psi)
    : Role(std::move(role))
  {
    this->Template->DeepCopy(psi);
    this->Boundary->SetInputData(model);
    // No CurveTracer before the Peeler: the Peeler traces each cell's curves just before the
    // cell's patches (the paper's order, which decomposes more models: VolumeDecomposition.h)
    // and reports their time, which becomes the "curves" stage.
    this->CPolys->SetInputConnection(this->Boundary->GetOutputPort());
    this->Stretch->SetInputConnection(this->CPolys->GetOutputPort());
    vtkAlgorithm* const stages[] = { this->Boundary, this->CPolys, this->Stretch };
    for (vtkAlgorithm* stage : stages)
    {
      stage->SetInputDataObject(1, this->Template);
    }
  }

  vtkAlgorithm* last(bool stretched) const
  {
    return stretched ? static_cast<vtkAlgorithm*>(this->Stretch) : this->CPolys;
  }
};

/// Updates one stage's filter of both models at once, one thread each, or with `sequential` the
/// source and then the target on this thread (--sequential). Each model's decomposition and
/// stretching is mostly sequential (an advancing front, Gauss-Seidel sweeps), so on two cores
/// the models side by side take about the slower one's time instead of the sum. Measured on the
/// hand with 21 anchors into its bent copy (125k tets each, 2026-12-24): curves and C-polys
/// 30.9 -> 18.8 s, stretching 23.2 -> 13.5 s, the whole run 80.5 -> 58.8 s, the mapped mesh the
/// same bit for bit; peak memory 550-580 -> 670-700 MB (the two models' peaks add up). The
/// pipelines share no VTK object (Decomposition); what the core shares, libtet's globals, is locked
/// (libtetGlobalsLock in ExactPredicates.h). When one model fails, the other is asked to abort
/// through its own progress events, on its own thread (the Peeler and the Stretcher check it
/// between steps and sweeps). The error thrown is the source's, else the target's, leaving out a
/// failure that only followed such an abort, so it does not depend on which thread was faster.
template<typename Filter>
void runOnBothModels(Decomposition& source,
  Decomposition& target,
  vtkNew<Filter> Decomposition::*member,
  const char* what,
  bool sequential)
{
  struct Run
  {
    Decomposition* Model;
    std::exception_ptr Error;
    std::atomic<bool> AbortAsked{ false }; // by the other model's failure
  };
  std::atomic<bool> failed{ false };
  Run runs[2];
  runs[0].Model = &source;
  runs[1].Model = &target;
  const auto run = [&](Run& job) noexcept
  {
    Filter* filter = (job.Model->*member).GetPointer();
    unsigned long tag = 0;
    bool observing = false;
    try
    {
      struct Abort
      {
        std::atomic<bool>* Failed;
        Run* Job;
      } abort{ &failed, &job };
      vtkNew<vtkCallbackCommand> abortWhenOtherFailed;
      abortWhenOtherFailed->SetClientData(&abort);
      abortWhenOtherFailed->SetCallback(
        [](vtkObject* caller, unsigned long, void* data, void*)
        {
          Abort* state = static_cast<Abort*>(data);
          if (state->Failed->load())
          {
            state->Job->AbortAsked = true;
            static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
          }
        });
      tag = filter->AddObserver(vtkCommand::ProgressEvent, abortWhenOtherFailed);
      observing = true;
      updateOrThrow(filter, "cannot decompose the " + job.Model->Role + " (" + what + ")");
    }
    catch (...)
    {
      job.Error = std::current_exception();
      failed = true;
    }
    if (observing)
    {
      filter->RemoveObserver(tag);
    }
  };
  bool together = !sequential;
  if (together)
  {
    try
    {
      std::thread sourceThread(run, std::ref(runs[0]));
      run(runs[1]); // noexcept: the thread is always joined
      sourceThread.join();
    }
    catch (const std::system_error&)
    {
      together = false; // no thread to be had: one after the other
    }
  }
  if (!together)
  {
    run(runs[0]);
    if (!runs[0].Error)
    {
      run(runs[1]);
    }
  }
  for (bool afterAbort : { false, true })
  {
    for (Run& job : runs)
    {
      if (job.Error && job.AbortAsked == afterAbort)
      {
        std::rethrow_exception(job.Error);
      }
    }
  }
}

std::string figures(const char* name, vtkUnstructuredGrid* output, bool withOutside)
{
  vtkFieldData* data = output->GetFieldData();
  auto value = [data](const char* array) {
    vtkDataArray* values = data->GetArray(array);
    return values ? values->GetTuple1(0) : -1.0;
  };
  std::ostringstream text;
  text << name << ": " << value("InvertedTets") << " inverted tets, anchor error " << value("AnchorError")
       << ", boundary fit " << value("BoundaryFit");
  if (withOutside)
  {
    text << ", outside share " << value("OutsideShare");
  }
  text << ", L2 stretch mean " << value("L2StretchMean") << ", max " << value("L2StretchMax");
  return text.str();
}

/// The integer option `name` (or `fallback`), refused with a usage error outside [low, high].
long long integerInRange(const Arguments& arguments,
  const char* name,
  long long fallback,
  long long low,
  long long high)
{
  const long long value = arguments.integer(name, fallback);
  if (value < low || value > high)
  {
    throw CliError(
      std::string(name) + " must be " + std::to_string(low) + " to " + std::to_string(high), 2);
  }
  return value;
}

void runMap(const Arguments& arguments,
  long long sourceTets,
  long long targetTets,
  int untanglingRegions,
  int shapeSweeps,
  MapReport& report)
{
  vtkSmartPointer<vtkUnstructuredGrid> sourceModel;
  vtkSmartPointer<vtkUnstructuredGrid> targetModel;
  {
    StageTimer timer(report, "mesh");
    sourceModel =
      loadModel("source", arguments.value("--source"), arguments.value("--source-anchors"), sourceTets);
    targetModel =
      loadModel("target", arguments.value("--target"), arguments.value("--target-anchors"), targetTets);
    requireCorrespondingAnchors(sourceModel, targetModel);
  }
  report.Counts.add("anchors", static_cast<long long>(anchorIds(sourceModel).size()));
  report.Counts.add("source_points", sourceModel->GetNumberOfPoints());
  report.Counts.add("source_tets", countCells(sourceModel, VTK_TETRA));
  report.Counts.add("target_points", targetModel->GetNumberOfPoints());
  report.Counts.add("target_tets", countCells(targetModel, VTK_TETRA));

  vtkNew<vtkCrossVolTemplateBuilder> builder;
  {
    StageTimer timer(report, "template");
    builder->SetInputData(sourceModel);
    if (arguments.has("--template"))
    {
      builder->SetTemplateData(readGridFile(arguments.value("--template")));
    }
    updateOrThrow(builder, "no template");
  }
  report.Counts.add("template_cells", countCells(builder->GetOutput(), VTK_TETRA));

  Decomposition source("source", sourceModel, builder->GetOutput());
  Decomposition target("target", targetModel, builder->GetOutput());
  for (Decomposition* model : { &source, &target })
  {
    model->CPolys->SetCoarsenFreeVertices(!arguments.has("--no-coarsen"));
  }
  const bool sequential = arguments.has("--sequential");
  {
    StageTimer timer(report, "boundary");
    runOnBothModels(
      source, target, &Decomposition::Boundary, "boundary curves and patches", sequential);
  }
  {
    // The Peeler's run split into its curve tracing ("curves") and the rest ("cpolys"). With
    // the models at once, the wall time is split by the longer curve tracing of the two (the
    // stage times still add up to the run's).
    const crossvol::Stopwatch peeling;
    const auto splitTimes = [&]()
    {
      const double wall = peeling.seconds();
      const double sourceCurves = source.CPolys->GetCurveSeconds();
      const double targetCurves = target.CPolys->GetCurveSeconds();
      const double curves = std::min(
        wall, sequential ? sourceCurves + targetCurves : std::max(sourceCurves, targetCurves));
      report.addStageSeconds("curves", curves);
      report.addStageSeconds("cpolys", wall - curves);
    };
    try
    {
      runOnBothModels(
        source, target, &Decomposition::CPolys, "interior curves, patches and C-polys", sequential);
    }
    catch (...)
    {
      splitTimes();
      report.FailedStage = report.FailedStage.empty() ? "cpolys" : report.FailedStage;
      throw;
    }
    splitTimes();
    printFinishedStage("curves and cpolys", peeling.seconds());
  }
  if (report.Stretch)
  {
    StageTimer timer(report, "stretch");
    runOnBothModels(source, target, &Decomposition::Stretch, "stretching", sequential);
  }

  vtkAlgorithm* sourceLast = source.last(report.Stretch);
  vtkAlgorithm* targetLast = target.last(report.Stretch);
  vtkNew<vtkCrossVolMVCWarp> warp;
  warp->SetSourceConnection(sourceLast->GetOutputPort());
  warp->SetTargetConnection(targetLast->GetOutputPort());
  warp->SetTemplateConnection(builder->GetOutputPort());
  warp->SetGlobalUntangling(arguments.has("--global-untangling"));
  warp->SetSlideSurface(!arguments.has("--fixed-surface"));
  warp->SetMaximumUntanglingRegions(untanglingRegions);
  warp->SetShapeSweeps(shapeSweeps);
  {
    StageTimer timer(report, "map");
    ErrorCatcher errors(warp);
    const ProgressTextLog log(warp, "map");
    warp->Update();
    // The figures of a failed warp (e.g. unlocated points) are what the report is for.
    report.Mvc = fieldDataJson(warp->GetOutput()->GetFieldData());
    errors.throwIfAny("cannot map");
  }
  vtkUnstructuredGrid* mapped = warp->GetOutput();
  writeGridFile(mapped, arguments.value("-o"));
  report.Counts.add("mapped_points", mapped->GetNumberOfPoints());
  report.Counts.add("mapped_tets", countCells(mapped, VTK_TETRA));

  vtkNew<vtkCrossVolThinPlateSplineWarp> spline;
  spline->SetSourceConnection(sourceLast->GetOutputPort()); // the very mesh the MVC warp moved
  spline->SetTargetConnection(targetLast->GetOutputPort());
  {
    StageTimer timer(report, "tps");
    updateOrThrow(spline, "cannot run the thin-plate spline");
    report.Tps = fieldDataJson(spline->GetOutput()->GetFieldData());
  }

  std::cout << "wrote " << arguments.value("-o") << ": " << mapped->GetNumberOfPoints() << " points, "
            << countCells(mapped, VTK_TETRA) << " tets (the source decomposed against "
            << countCells(builder->GetOutput(), VTK_TETRA) << " template cells"
            << (report.Stretch ? ", stretched" : ", not stretched") << ")\n"
            << figures("MVC warp", mapped, false) << "\n"
            << figures("thin-plate spline", spline->GetOutput(), true) << "\n";
  if (arguments.has("--png"))
  {
    const std::string error = scene::writeMapPng(
      mapped, vtkUnstructuredGrid::SafeDownCast(targetLast->GetOutputDataObject(0)), arguments.value("--png"));
    if (!error.empty())
    {
      throw CliError(error);
    }
    std::cout << "wrote " << arguments.value("--png") << "\n";
  }
}

void printStageTimes(const MapReport& report)
{
  std::cout << "stages (s):";
  for (const char* stage : { "mesh", "template", "boundary", "curves", "cpolys", "stretch", "map", "tps" })
  {
    std::cout << " " << stage << " " << report.stageSeconds(stage);
  }
  std::cout << "; peak memory " << crossvol::peakMegabytes() << " MB\n";
}
} // namespace

int mapCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(args,
    { "--source",
      "--source-anchors",
      "--target",
      "--target-anchors",
      "--template",
      "-o",
      "--report",
      "--target-tets",
      "--target-density",
      "--png",
      "--untangling-regions",
      "--shape-sweeps" },
    { "--no-stretch", "--global-untangling", "--no-coarsen", "--fixed-surface", "--sequential" });
  if (!arguments.positional().empty())
  {
    throw CliError("unexpected argument '" + arguments.positional()[0] + "' (inputs go with --source, --target)", 2);
  }
  if (!arguments.has("--source") || !arguments.has("--target"))
  {
    throw CliError("expected --source S and --target T", 2);
  }
  if (!arguments.has("-o"))
  {
    throw CliError("missing -o MAPPED.vtu", 2);
  }
  const long long sourceTets = arguments.integer("--target-tets", DefaultTargetTets);
  const double density = arguments.number("--target-density", DefaultTargetDensity);
  if (sourceTets <= 0 || !(density > 0) || !std::isfinite(density))
  {
    throw CliError("--target-tets and --target-density must be positive", 2);
  }
  const long long targetTets = std::max(1LL, std::llround(density * static_cast<double>(sourceTets)));
  // The filter's default and range (it would clamp; the command refuses instead).
  const vtkNew<vtkCrossVolMVCWarp> defaults;
  const long long regions = integerInRange(arguments,
    "--untangling-regions",
    defaults->GetMaximumUntanglingRegions(),
    defaults->GetMaximumUntanglingRegionsMinValue(),
    defaults->GetMaximumUntanglingRegionsMaxValue());
  const long long shapeSweeps = integerInRange(arguments,
    "--shape-sweeps",
    defaults->GetShapeSweeps(),
    defaults->GetShapeSweepsMinValue(),
    defaults->GetShapeSweepsMaxValue());

  MapReport report;
  report.Stretch = !arguments.has("--no-stretch");
  report.Inputs.add("global_untangling", arguments.has("--global-untangling"));
  report.Inputs.add("slide_surface", !arguments.has("--fixed-surface"));
  report.Inputs.add("coarsen", !arguments.has("--no-coarsen"));
  report.Inputs.add("sequential", arguments.has("--sequential"));
  report.Inputs.add("untangling_regions", regions);
  report.Inputs.add("shape_sweeps", shapeSweeps);
  for (const char* option : { "--source", "--source-anchors", "--target", "--target-anchors", "--template" })
  {
    report.Inputs.add(std::string(option).substr(2), arguments.value(option));
  }
  report.Inputs.add("target_tets", sourceTets);
  report.Inputs.add("target_density", density);
  try
  {
    runMap(arguments,
      sourceTets,
      targetTets,
      static_cast<int>(regions),
      static_cast<int>(shapeSweeps),
      report);
  }
  catch (const std::exception& error)
  {
    if (report.FailedStage.empty())
    {
      report.FailedStage = "output";
    }
    report.Message = error.what();
    if (arguments.has("--report"))
    {
      try
      {
        report.write(arguments.value("--report"));
      }
      catch (const CliError&)
      {
        // The stage's error is the one to tell; a report that cannot be written adds nothing.
      }
    }
    throw;
  }
  printStageTimes(report);
  if (arguments.has("--report"))
  {
    report.write(arguments.value("--report"));
    std::cout << "wrote " << arguments.value("--report") << "\n";
  }
  return 0;
}
} // namespace crossvol::cli
