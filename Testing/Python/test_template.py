# SPDX-License-Identifier: AGPL-3.0-or-later
"""The template builder and the patch decomposition in VTK Python pipelines, and the `crossvol
template` / `crossvol decompose` commands."""
import math
import subprocess

import crossvol
from test_pipeline import run_collecting_errors
from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_LINE, VTK_TETRA, VTK_TRIANGLE, vtkPolyData,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

CORNERS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]  # tetrahedron.off's vertices


def point_set(points, ids, grid=None):
    """Points with point data AnchorId, as a vtkPolyData (anchors) or into `grid`."""
    target = grid if grid is not None else vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetDataTypeToDouble()
    anchor_ids = vtkIdTypeArray()
    anchor_ids.SetName("AnchorId")
    for point, anchor in zip(points, ids):
        vtk_points.InsertNextPoint(point)
        anchor_ids.InsertNextValue(anchor)
    target.SetPoints(vtk_points)
    target.GetPointData().AddArray(anchor_ids)
    return target


def one_tet_template(ids):
    """A user template: the tetrahedron's corners with `ids`, one tet and nothing else."""
    grid = point_set(CORNERS, ids, vtkUnstructuredGrid())
    grid.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
    return grid


def mesh(surface_file, points, ids, tets=500):
    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName(str(surface_file))
    mesher = crossvol.vtkCrossVolTetGenMesher()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetAnchorsData(point_set(points, ids))
    mesher.SetTargetNumberOfTets(tets)
    assert run_collecting_errors(mesher) == []
    return mesher.GetOutput()


def run_filter(filter_class, model, psi=None):
    algorithm = filter_class()
    algorithm.SetInputData(model)
    if psi is not None:
        algorithm.SetTemplateData(psi)
    return run_collecting_errors(algorithm), algorithm.GetOutput()


def cells_of_type(grid, cell_type):
    return sum(1 for c in range(grid.GetNumberOfCells()) if grid.GetCellType(c) == cell_type)


def farthest_points(surface_file, count):
    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName(str(surface_file))
    reader.Update()
    surface = reader.GetOutput()
    points = [surface.GetPoint(v) for v in range(surface.GetNumberOfPoints())]
    chosen = [points[0]]
    while len(chosen) < count:
        chosen.append(max(points, key=lambda p: min(math.dist(p, q) for q in chosen)))
    return chosen


def test_package_exposes_the_filters():
    for name in ("vtkCrossVolTemplateBuilder", "vtkCrossVolPatchDecomposition"):
        assert name in crossvol.__all__


def test_user_template_is_verified_and_passed_through(mesh_dir):
    model = mesh(mesh_dir / "tetrahedron.off", CORNERS, [5, 6, 7, 8])
    errors, psi = run_filter(crossvol.vtkCrossVolTemplateBuilder, model, one_tet_template([5, 6, 7, 8]))
    assert errors == []
    assert psi.GetNumberOfPoints() == 4
    assert [cells_of_type(psi, t) for t in (VTK_TETRA, VTK_TRIANGLE, VTK_LINE)] == [1, 4, 6]
    assert psi.GetFieldData().GetArray("ConvexRealization").GetValue(0) == 0


def test_differing_anchor_ids_are_an_error_with_empty_output(mesh_dir):
    model = mesh(mesh_dir / "tetrahedron.off", CORNERS, [5, 6, 7, 8])
    user = one_tet_template([5, 6, 7, 9])
    for filter_class in (crossvol.vtkCrossVolTemplateBuilder, crossvol.vtkCrossVolPatchDecomposition):
        errors, output = run_filter(filter_class, model, user)
        assert len(errors) == 1 and "only in the model: 8; only in the template: 9" in errors[0]
        assert output.GetNumberOfCells() == 0


def test_too_few_surface_anchors_say_how_many_to_add(mesh_dir):
    inside = CORNERS[:3] + [(0.1, 0.1, 0.1)]
    errors, output = run_filter(crossvol.vtkCrossVolTemplateBuilder,
                                mesh(mesh_dir / "tetrahedron.off", inside, [0, 1, 2, 3]))
    assert len(errors) == 1 and "at least 4; add 1 surface anchor" in errors[0]
    assert output.GetNumberOfPoints() == 0


def test_sphere_with_four_anchors_template_is_one_tet_and_boundary_decomposes(mesh_dir):
    sphere = mesh_dir / "sphere.off"
    model = mesh(sphere, farthest_points(sphere, 4), [0, 1, 2, 3], tets=3000)
    errors, psi = run_filter(crossvol.vtkCrossVolTemplateBuilder, model)
    assert errors == []
    assert cells_of_type(psi, VTK_TETRA) == 1
    errors, decomposed = run_filter(crossvol.vtkCrossVolPatchDecomposition, model, psi)
    assert errors == []
    assert decomposed.GetFieldData().GetArray("NumberOfSplits") is not None
    validator = crossvol.vtkCrossVolDecompositionValidator()
    validator.SetInputData(decomposed)
    validator.SetTemplateData(psi)
    validator.BoundaryOnlyOn()
    assert run_collecting_errors(validator) == []
    violations = [validator.GetViolation(i) for i in range(validator.GetNumberOfViolations())]
    assert violations == []


# ---- The commands ----

def run(cli, *args, cwd=None):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300, cwd=cwd)


def write_grid(grid, path):
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(grid)
    assert writer.Write() == 1


def tetrahedron_files(cli, mesh_dir, tmp_path, ids=(0, 1, 2, 3)):
    """model.vtu (tetrahedron.off with its corners as anchors) and user.vtu (the one-tet template)."""
    anchors = tmp_path / "anchors.csv"
    anchors.write_text("id,x,y,z\n" + "".join(f"{i},{x},{y},{z}\n" for i, (x, y, z) in zip(ids, CORNERS)))
    model = tmp_path / "model.vtu"
    result = run(cli, "mesh", mesh_dir / "tetrahedron.off", "--anchors", anchors, "-o", model)
    assert result.returncode == 0, result.stderr
    user = tmp_path / "user.vtu"
    write_grid(one_tet_template(list(ids)), user)
    return model, user


def test_template_command_verifies_a_user_template(cli, mesh_dir, tmp_path):
    model, user = tetrahedron_files(cli, mesh_dir, tmp_path)
    result = run(cli, "template", model, "--template", user, "-o", tmp_path / "psi.vtu")
    assert result.returncode == 0, result.stderr
    assert "4 anchors, 1 cells, 4 faces, 6 edges" in result.stdout
    assert "verified user template" in result.stdout


def test_decompose_command_runs_the_boundary_stage_and_the_oracle(cli, mesh_dir, tmp_path):
    model, user = tetrahedron_files(cli, mesh_dir, tmp_path)
    out = tmp_path / "out.vtu"
    result = run(cli, "decompose", model, "--template", user, "-o", out, "--until", "boundary")
    assert result.returncode == 0, result.stderr
    assert out.exists()
    assert "oracle (boundary):\n0 violations" in result.stdout


def test_commands_refuse_bad_requests_in_one_line(cli, mesh_dir, tmp_path):
    model, user = tetrahedron_files(cli, mesh_dir, tmp_path)
    write_grid(one_tet_template([0, 1, 2, 9]), tmp_path / "other.vtu")
    cases = [
        (["decompose", model, "--template", user, "-o", "x.vtu", "--until", "all"], 2, "unknown stage 'all'"),
        (["decompose", model, "--template", user, "-o", "x.vtu", "--until", "boundary", "--anchors",
          tmp_path / "anchors.csv"], 2, "already has anchors"),
        (["template", model, "--template", tmp_path / "other.vtu", "-o", "x.vtu"], 1,
         "only in the model: 3; only in the template: 9"),
        (["template", model], 2, "missing -o"),
    ]
    for args, code, reason in cases:
        result = run(cli, *args, cwd=tmp_path)
        assert result.returncode == code, (args, result.stderr)
        assert reason in result.stderr.splitlines()[0], result.stderr
        assert not (tmp_path / "x.vtu").exists()


def test_thin_plate_spline_warp_reproduces_a_scaled_copy(mesh_dir):
    """The baseline warp from Python: a uniformly scaled copy is reached exactly."""
    source = mesh(mesh_dir / "tetrahedron.off", CORNERS, [0, 1, 2, 3])
    target = vtkUnstructuredGrid()
    target.DeepCopy(source)
    for p in range(target.GetNumberOfPoints()):
        target.GetPoints().SetPoint(p, [2.5 * x + 1 for x in source.GetPoint(p)])
    warp = crossvol.vtkCrossVolThinPlateSplineWarp()
    warp.SetSourceData(source)
    warp.SetTargetData(target)
    assert run_collecting_errors(warp) == []
    figures = warp.GetOutput().GetFieldData()
    assert figures.GetArray("InvertedTets").GetValue(0) == 0
    assert figures.GetArray("BoundaryFit").GetValue(0) <= 1e-12
    assert figures.GetArray("OutsideShare").GetValue(0) == 0
    assert abs(warp.GetL2StretchMax() - 1) <= 1e-9
    assert warp.GetLandmarks() == 4
