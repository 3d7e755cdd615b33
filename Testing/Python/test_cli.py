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
    (["--until", "stretch"], "full", {0}, "; stretched in "),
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


# ---- crossvol bend and crossvol map: the README's main job on the bundled default pair ----

@pytest.fixture
def bent_pair(cli, mesh_dir, example_dir, tmp_path):
    """sphere.off with Examples/Data/sphere-4.anchors.csv and its copy made by `crossvol bend`."""
    bent, bent_anchors = tmp_path / "bent.off", tmp_path / "bent.anchors.csv"
    anchors = example_dir / "sphere-4.anchors.csv"
    result = run(cli, "bend", mesh_dir / "sphere.off", "--anchors", anchors, "--angle", 0.6,
                 "-o", bent, "--out-anchors", bent_anchors)
    assert result.returncode == 0, result.stderr
    assert "4 anchors" in result.stdout
    return mesh_dir / "sphere.off", anchors, bent, bent_anchors


def read_grid(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def count_tets(grid):
    from vtkmodules.vtkCommonDataModel import VTK_TETRA
    return sum(1 for c in range(grid.GetNumberOfCells()) if grid.GetCellType(c) == VTK_TETRA)


def test_bend_moves_the_anchors_with_the_surface(bent_pair):
    import math
    sphere, anchors, bent, bent_anchors = bent_pair
    vertices = read_off_points(bent)
    moved = read_anchor_rows(bent_anchors)
    assert [row[0] for row in moved] == [0, 1, 2, 3]
    for row in moved:
        assert tuple(row[1:]) in vertices  # still exactly a vertex of the bent surface
    # The far end turns by the whole angle about the axis through the smallest x: not a copy.
    assert max(math.dist(a[1:], b[1:]) for a, b in zip(moved, read_anchor_rows(anchors))) > 0.1


def read_off_points(path):
    words = path.read_text().split()
    count = int(words[1])
    return {tuple(float(v) for v in words[4 + 3 * k:7 + 3 * k]) for k in range(count)}


def read_anchor_rows(path):
    rows = [line.split(",") for line in path.read_text().splitlines()[1:] if line.strip()]
    return [(int(r[0]), float(r[1]), float(r[2]), float(r[3])) for r in rows]


@pytest.mark.parametrize("stretch", [True, False])
def test_map_warps_the_sphere_into_its_bent_copy(cli, bent_pair, tmp_path, stretch):
    import json
    sphere, anchors, bent, bent_anchors = bent_pair
    # The source as a model grid (the .vtu path), the target as a surface meshed by map at twice the
    # source's size (--target-density 2, the default): the pair TestMVCWarp checks.
    source = tmp_path / "sphere.vtu"
    result = run(cli, "mesh", sphere, "--anchors", anchors, "--target-tets", 3000, "-o", source)
    assert result.returncode == 0, result.stderr
    mapped, report_path = tmp_path / "mapped.vtu", tmp_path / "report.json"
    result = run(cli, "map", "--source", source, "--target", bent, "--target-anchors", bent_anchors,
                 "--target-tets", 3000, "-o", mapped, "--report", report_path, "--png", tmp_path / "mapped.png",
                 *([] if stretch else ["--no-stretch"]))
    assert result.returncode == 0, result.stdout + result.stderr
    report = json.loads(report_path.read_text())
    assert report["ok"] is True and report["stretch"] is stretch
    assert report["inputs"]["untangling_regions"] == 3  # the default
    assert report["inputs"]["shape_sweeps"] == 30  # the default
    mvc, tps = report["mvc"], report["tps"]
    assert mvc["InvertedTets"] == 0
    assert mvc["InvertedTetsBefore"] >= mvc["InvertedTets"]  # the composed warp's, before untangling it
    assert mvc["AnchorError"] <= 1e-12
    assert mvc["BoundaryFit"] <= 1e-9
    assert mvc["UnlocatedPoints"] == 0
    # The baseline interpolates the anchors too, but misses the bent boundary.
    assert tps["AnchorError"] <= 1e-12
    assert tps["BoundaryFit"] > 100 * mvc["BoundaryFit"] and tps["BoundaryFit"] > 1e-3
    assert 0 < tps["OutsideShare"] < 1
    expected_stages = ["mesh", "template", "boundary", "curves", "cpolys"] + (["stretch"] if stretch else []) + \
        ["map", "tps", "total"]
    assert list(report["stage_seconds"]) == expected_stages
    assert all(seconds >= 0 for seconds in report["stage_seconds"].values())
    assert report["peak_rss_mb"] > 0
    # The mapped mesh is the source's (decomposed) mesh: every source tet is there, in the target.
    grid = read_grid(mapped)
    source_tets = count_tets(read_grid(source))
    assert report["counts"]["source_tets"] == source_tets
    assert count_tets(grid) == report["counts"]["mapped_tets"] >= source_tets
    assert grid.GetPointData().GetArray("SourcePosition") is not None
    assert grid.GetFieldData().GetArray("InvertedTets").GetValue(0) == 0
    assert (tmp_path / "mapped.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "MVC warp: 0 inverted tets" in result.stdout


def test_map_with_anchors_that_do_not_correspond_fails_with_its_stage(cli, bent_pair, tmp_path):
    import json
    sphere, anchors, bent, bent_anchors = bent_pair
    three = tmp_path / "three.csv"
    three.write_text("".join(bent_anchors.read_text().splitlines(keepends=True)[:4]))  # header + ids 0..2
    report_path = tmp_path / "report.json"
    result = run(cli, "map", "--source", sphere, "--source-anchors", anchors, "--target", bent,
                 "--target-anchors", three, "--target-tets", 2000, "-o", tmp_path / "x.vtu",
                 "--report", report_path)
    assert result.returncode == 1
    first_line = result.stderr.splitlines()[0]
    assert "the anchors do not correspond: the source has 4 (ids 0, 1, 2, 3), the target 3 (ids 0, 1, 2)" \
        in first_line, result.stderr
    assert not (tmp_path / "x.vtu").exists()
    report = json.loads(report_path.read_text())
    assert report["ok"] is False and report["failed_stage"] == "mesh"
    assert "do not correspond" in report["error"]


def test_map_gives_the_same_warp_with_the_models_at_once_and_one_after_the_other(cli, mesh_dir, example_dir,
                                                                                 tmp_path):
    """map decomposes and stretches both models at once, one thread each; --sequential runs them
    one after the other. The pipelines share nothing (libtet's globals are locked), so the warped
    points are the same. The sphere with 4 anchors and its centre, bent, 8000 tets: interior curves,
    two template cells, each stage long enough for the threads to overlap."""
    import json
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy
    anchors = example_dir / "sphere-4+centre.anchors.csv"
    bent, bent_anchors = tmp_path / "bent.off", tmp_path / "bent.anchors.csv"
    result = run(cli, "bend", mesh_dir / "sphere.off", "--anchors", anchors, "--angle", 0.6,
                 "-o", bent, "--out-anchors", bent_anchors)
    assert result.returncode == 0, result.stderr
    points = {}
    for mode in ("at-once", "sequential"):
        mapped, report_path = tmp_path / f"{mode}.vtu", tmp_path / f"{mode}.json"
        result = run(cli, "map", "--source", mesh_dir / "sphere.off", "--source-anchors", anchors,
                     "--target", bent, "--target-anchors", bent_anchors, "--target-tets", 8000, "-o", mapped,
                     "--report", report_path, *(["--sequential"] if mode == "sequential" else []))
        assert result.returncode == 0, result.stdout + result.stderr
        report = json.loads(report_path.read_text())
        assert report["inputs"]["sequential"] is (mode == "sequential")
        assert report["counts"]["template_cells"] > 1
        assert report["mvc"]["InvertedTets"] == 0
        points[mode] = vtk_to_numpy(read_grid(mapped).GetPoints().GetData())
    assert points["at-once"].shape == points["sequential"].shape and len(points["at-once"]) > 1000
    assert numpy.array_equal(points["at-once"], points["sequential"])


@pytest.mark.parametrize("sequential", [False, True])
def test_map_of_a_target_of_another_genus_fails_in_the_boundary_stage(cli, mesh_dir, example_dir, tmp_path,
                                                                       sequential):
    """The template comes from the sphere (genus 0), the target is the genus-2 eight: the target's
    boundary decomposition says so, whether the models run at once or one after the other, and
    the run stops there (no warp written)."""
    import json
    eight_anchors = tmp_path / "eight-4.csv"
    eight_anchors.write_text("".join((example_dir / "eight-12.anchors.csv").read_text()
                                     .splitlines(keepends=True)[:5]))  # header + ids 0..3
    report_path = tmp_path / "report.json"
    result = run(cli, "map", "--source", mesh_dir / "sphere.off", "--source-anchors",
                 example_dir / "sphere-4.anchors.csv", "--target", mesh_dir / "eight.off",
                 "--target-anchors", eight_anchors, "--target-tets", 2000, "-o", tmp_path / "x.vtu",
                 "--report", report_path, *(["--sequential"] if sequential else []))
    assert result.returncode == 1
    assert "cannot decompose the target (boundary curves and patches)" in result.stderr
    assert "genus mismatch: the model's boundary has genus 2, the template's boundary genus 0" in result.stderr
    assert not (tmp_path / "x.vtu").exists()
    report = json.loads(report_path.read_text())
    assert report["ok"] is False and report["failed_stage"] == "boundary"


@pytest.mark.parametrize("args, reason", [
    (["map", "--target", "t.off", "-o", "x.vtu"], "expected --source S and --target T"),
    (["map", "--source", "{sphere}", "--target", "{sphere}", "-o", "x.vtu"], "its anchors are needed"),
    (["bend", "{sphere}", "-o", "x.off", "--anchors", "a.csv"], "go together"),
    (["map", "--source", "{sphere}", "--target", "{sphere}", "-o", "x.vtu", "--untangling-regions", "9"],
     "--untangling-regions must be 0 to 8"),
    (["map", "--source", "{sphere}", "--target", "{sphere}", "-o", "x.vtu", "--untangling-regions", "-1"],
     "--untangling-regions must be 0 to 8"),
    (["map", "--source", "{sphere}", "--target", "{sphere}", "-o", "x.vtu", "--shape-sweeps", "-1"],
     "--shape-sweeps must be 0 to 1000"),
])
def test_map_and_bend_usage_errors(cli, mesh_dir, tmp_path, args, reason):
    values = dict(sphere=mesh_dir / "sphere.off")
    result = subprocess.run([cli, *[a.format(**values) for a in args]], capture_output=True, text=True,
                            timeout=300, cwd=tmp_path)
    assert result.returncode == 2
    assert reason in result.stderr.splitlines()[0], result.stderr
