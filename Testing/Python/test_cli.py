# SPDX-License-Identifier: AGPL-3.0-or-later
"""The `crossvol` command-line app: help, the mesh, check and decompose commands, one-line errors."""
import subprocess

import pytest


def run(cli, *args):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)


def test_help_lists_the_commands(cli):
    result = run(cli, "--help")
    assert result.returncode == 0
    assert "mesh" in result.stdout and "check" in result.stdout
    result = run(cli, "mesh", "--help")
    assert result.returncode == 0 and "--target-tets" in result.stdout


def test_no_arguments_is_a_usage_error(cli):
    assert run(cli).returncode == 2
    assert run(cli, "frobnicate").returncode == 2


def test_mesh_writes_a_model(cli, mesh_dir, example_dir, tmp_path):
    out = tmp_path / "eight.vtu"
    result = run(cli, "mesh", mesh_dir / "eight.off", "--anchors", example_dir / "eight-12.anchors.csv",
                 "--target-tets", 5000, "-o", out)
    assert result.returncode == 0, result.stderr
    assert out.exists() and out.stat().st_size > 0
    assert "12 anchors" in result.stdout


@pytest.mark.parametrize("args, reason", [
    (["mesh", "missing.off", "-o", "x.vtu"], "cannot open missing.off"),
    (["mesh", "{mesh_dir}/cube.off"], "missing -o"),
    (["mesh", "{mesh_dir}/cube.off", "--target-tets", "many", "-o", "x.vtu"], "expects a number"),
    (["mesh", "{mesh_dir}/cube.off", "--anchors", "{bad_csv}", "-o", "x.vtu"], "header"),
    (["mesh", "{mesh_dir}/cube.off", "--anchors", "{far_csv}", "-o", "x.vtu"], "outside"),
    (["mesh", "{open_off}", "-o", "x.vtu"], "open"),
    (["check", "{model}"], "--template"),
])
def test_bad_input_gives_one_line_reason(cli, mesh_dir, tmp_path, args, reason):
    (tmp_path / "bad.csv").write_text("1,0,0,0\n")
    (tmp_path / "far.csv").write_text("id,x,y,z\n0,10,10,10\n")
    (tmp_path / "open.off").write_text("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n")
    values = dict(mesh_dir=mesh_dir, bad_csv=tmp_path / "bad.csv", far_csv=tmp_path / "far.csv",
                  open_off=tmp_path / "open.off", model=tmp_path / "model.vtu")
    result = subprocess.run([cli, *[a.format(**values) for a in args]], capture_output=True, text=True,
                            timeout=300, cwd=tmp_path)
    assert result.returncode != 0
    first_line = result.stderr.splitlines()[0]
    assert reason in first_line.lower() or reason in first_line, result.stderr
    assert "Traceback" not in result.stderr and "Segmentation" not in result.stderr
    assert not (tmp_path / "x.vtu").exists()


def write_one_tet_complex(path, patch_label_of_first_face=0):
    """The one-tet template on anchors 0..3 with its canonical skeleton (a valid model of itself)."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_LINE, VTK_TETRA, VTK_TRIANGLE, vtkUnstructuredGrid
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        points.InsertNextPoint(p)
    grid.SetPoints(points)
    domain = vtkIdTypeArray()
    domain.SetName("DomainId")
    cells = [(VTK_TETRA, (0, 1, 2, 3), 0), (VTK_TRIANGLE, (0, 1, 2), patch_label_of_first_face),
             (VTK_TRIANGLE, (0, 1, 3), 1), (VTK_TRIANGLE, (0, 2, 3), 2), (VTK_TRIANGLE, (1, 2, 3), 3)]
    cells += [(VTK_LINE, edge, e) for e, edge in enumerate([(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)])]
    for cell_type, ids, label in cells:
        grid.InsertNextCell(cell_type, len(ids), ids)
        domain.InsertNextValue(label)
    anchors = vtkIdTypeArray()
    anchors.SetName("AnchorId")
    for p in range(4):
        anchors.InsertNextValue(p)
    grid.GetPointData().AddArray(anchors)
    grid.GetCellData().AddArray(domain)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(grid)
    assert writer.Write() == 1


def test_check_accepts_a_valid_model_and_rejects_a_broken_one(cli, tmp_path):
    write_one_tet_complex(tmp_path / "template.vtu")
    write_one_tet_complex(tmp_path / "model.vtu")
    result = run(cli, "check", tmp_path / "model.vtu", "--template", tmp_path / "template.vtu")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "0 violations" in result.stdout
    write_one_tet_complex(tmp_path / "broken.vtu", patch_label_of_first_face=3)
    result = run(cli, "check", tmp_path / "broken.vtu", "--template", tmp_path / "template.vtu")
    assert result.returncode == 1
    assert "check 3" in result.stdout


@pytest.fixture
def sphere_files(cli, mesh_dir, tmp_path):
    """model.vtu (sphere.off with 4 farthest-point anchors, ~3000 tets) and its template psi.vtu."""
    from test_template import farthest_points
    anchors = tmp_path / "anchors.csv"
    points = farthest_points(mesh_dir / "sphere.off", 4)
    anchors.write_text("id,x,y,z\n" + "".join(f"{i},{x!r},{y!r},{z!r}\n" for i, (x, y, z) in enumerate(points)))
    model, psi = tmp_path / "model.vtu", tmp_path / "psi.vtu"
    result = run(cli, "mesh", mesh_dir / "sphere.off", "--anchors", anchors, "--target-tets", 3000, "-o", model)
    assert result.returncode == 0, result.stderr
    result = run(cli, "template", model, "-o", psi)
    assert result.returncode == 0, result.stderr
    return model, psi


def tet_domains_of_file(path):
    from vtkmodules.vtkCommonDataModel import VTK_TETRA
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    domain = grid.GetCellData().GetArray("DomainId")
    return {domain.GetValue(c) for c in range(grid.GetNumberOfCells()) if grid.GetCellType(c) == VTK_TETRA}


@pytest.mark.parametrize("until, scope, tet_domains, figures", [
    (["--until", "curves"], "boundary", {-1}, "0 interior curves traced"),
    (["--until", "cpolys"], "full", {0}, "interior decomposed with 0 curves traced, 0 patches built"),
    ([], "full", {0}, "interior decomposed with"),  # the default is the full decomposition
])
def test_decompose_runs_the_stages_and_the_oracle_in_their_scope(cli, sphere_files, tmp_path, until, scope,
                                                                  tet_domains, figures):
    model, psi = sphere_files
    out = tmp_path / "out.vtu"
    result = run(cli, "decompose", model, "--template", psi, "-o", out, *until)
    assert result.returncode == 0, result.stdout + result.stderr
    assert figures in result.stdout
    assert f"oracle ({scope}):\n0 violations" in result.stdout
    assert tet_domains_of_file(out) == tet_domains
