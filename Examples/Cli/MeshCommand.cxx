// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol mesh: surface (+ anchors) -> model grid (+ picture).
#include "CliCommon.h"
#include "Commands.h"
#include "Stopwatch.h"
#include "CrossVolScene.h"

#include "vtkCrossVolTetGenMesher.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <iostream>

namespace crossvol::cli
{
const char* const MeshUsage = R"(usage: crossvol mesh SURFACE [--anchors A.csv] [--target-tets N | --max-volume V]
                     [--quality Q] [--preserve-surface] [--surface-tolerance T]
                     -o MODEL.vtu [--png PICTURE.png]

Tetrahedralizes the closed surface SURFACE (.off .obj .stl .ply .vtp .vtk) with TetGen. Each
anchor of A.csv (header id,x,y,z) becomes a mesh vertex at exactly its position: on the surface
when it lies within the tolerance of it, else inside the solid.

  --anchors A.csv          anchors (id,x,y,z)
  --target-tets N          aim at about N tets
  --max-volume V           largest tet volume (ignored with --target-tets)
  --quality Q              radius-edge ratio bound (default 1.5; 0 = none)
  --preserve-surface       keep the surface triangles unchanged (no boundary Steiner points)
  --surface-tolerance T    on-surface distance, relative to the bounding-box diagonal (1e-6)
  -o MODEL.vtu             output model grid (tets, AnchorId, DomainId)
  --png PICTURE.png        also render the model with its anchors (needs an X display; use xvfb-run)
)";

int meshCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(args,
    { "--anchors", "--target-tets", "--max-volume", "--quality", "--surface-tolerance", "-o", "--png" },
    { "--preserve-surface" });
  if (arguments.positional().size() != 1)
  {
    throw CliError("expected exactly one SURFACE argument", 2);
  }
  if (!arguments.has("-o"))
  {
    throw CliError("missing -o MODEL.vtu", 2);
  }
  const crossvol::Stopwatch stopwatch;
  vtkSmartPointer<vtkPolyData> surface = readSurfaceFile(arguments.positional()[0]);

  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputData(surface);
  if (arguments.has("--anchors"))
  {
    mesher->SetAnchorsData(readAnchorFile(arguments.value("--anchors")));
  }
  const long long targetTets = arguments.integer("--target-tets", 0);
  const double maxVolume = arguments.number("--max-volume", 0.0);
  const double quality = arguments.number("--quality", 1.5);
  const double tolerance = arguments.number("--surface-tolerance", 1e-6);
  if (targetTets < 0 || maxVolume < 0 || quality < 0 || tolerance < 0)
  {
    throw CliError("--target-tets, --max-volume, --quality and --surface-tolerance must not be negative", 2);
  }
  mesher->SetTargetNumberOfTets(static_cast<vtkIdType>(targetTets));
  mesher->SetMaximumVolume(maxVolume);
  mesher->SetRadiusEdgeRatio(quality);
  mesher->SetSurfaceTolerance(tolerance);
  mesher->SetPreserveSurface(arguments.has("--preserve-surface"));
  updateOrThrow(mesher, "meshing failed");
  vtkUnstructuredGrid* model = mesher->GetOutput();
  writeGridFile(model, arguments.value("-o"));
  const double seconds = stopwatch.seconds();

  vtkIdType anchors = 0;
  vtkDataArray* ids = model->GetPointData()->GetArray("AnchorId");
  for (vtkIdType p = 0; ids && p < model->GetNumberOfPoints(); ++p)
  {
    anchors += ids->GetTuple1(p) >= 0 ? 1 : 0;
  }
  auto figure = [model](const char* name) {
    vtkDataArray* array = model->GetFieldData()->GetArray(name);
    return array ? array->GetTuple1(0) : 0.0;
  };
  std::cout << "wrote " << arguments.value("-o") << ": " << model->GetNumberOfPoints() << " points, "
            << model->GetNumberOfCells() - anchors << " tets, " << anchors << " anchors in " << seconds
            << " s\n"
            << "dihedral angles " << figure("MinimumDihedralAngle") << " to " << figure("MaximumDihedralAngle")
            << " degrees, " << figure("TetGenPasses") << " TetGen pass(es)\n";
  if (arguments.has("--png"))
  {
    const std::string error = scene::writePng(model, arguments.value("--png"));
    if (!error.empty())
    {
      throw CliError(error);
    }
    std::cout << "wrote " << arguments.value("--png") << "\n";
  }
  return 0;
}
} // namespace crossvol::cli
