# SPDX-License-Identifier: AGPL-3.0-or-later
"""CrossVol filters in VTK Python pipelines (/usr/bin/python3 with ParaView's vtkmodules)."""
import pytest

import crossvol
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkPolyData


def run_collecting_errors(algorithm):
    # Python observers receive the error text only when they declare the call data type.
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        messages.append(message)

    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    algorithm.Update()
    return messages


def anchors_of(path):
    lines = path.read_text().splitlines()[1:]
    return [tuple(float(v) for v in line.split(",")) for line in lines if line.strip()]


def count_tets(grid):
    return sum(1 for c in range(grid.GetNumberOfCells()) if grid.GetCellType(c) == VTK_TETRA)


def test_package_exposes_the_filters():
    for name in ("vtkCrossVolOFFReader", "vtkCrossVolAnchorReader", "vtkCrossVolTetGenMesher",
                 "vtkCrossVolAnchorAttacher", "vtkCrossVolDecompositionValidator",
                 "vtkCrossVolMVCWarp", "vtkCrossVolStructureTransfer"):
        assert name in crossvol.__all__


def test_reader_to_mesher_pipeline(mesh_dir, example_dir):
    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName(str(mesh_dir / "hand.off"))
    anchor_file = example_dir / "hand-21.anchors.csv"
    anchors = crossvol.vtkCrossVolAnchorReader()
    anchors.SetFileName(str(anchor_file))
    mesher = crossvol.vtkCrossVolTetGenMesher()
    mesher.SetRadiusEdgeRatio(3.0)  # at the default 1.5 the hand needs ~50k tets
    mesher.SetTargetNumberOfTets(30000)
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetAnchorsConnection(anchors.GetOutputPort())
    assert run_collecting_errors(mesher) == []
    model = mesher.GetOutput()
    assert 24000 < count_tets(model) < 36000
    ids = model.GetPointData().GetArray("AnchorId")
    assert ids is not None and ids.GetNumberOfTuples() == model.GetNumberOfPoints()
    by_id = {int(ids.GetValue(p)): model.GetPoint(p)
             for p in range(model.GetNumberOfPoints()) if ids.GetValue(p) >= 0}
    expected = anchors_of(anchor_file)
    assert sorted(by_id) == [int(a[0]) for a in expected]
    for anchor in expected:
        assert by_id[int(anchor[0])] == anchor[1:]  # exact, not approximate
    assert model.GetCellData().GetArray("DomainId") is not None


def test_bad_surface_gives_error_and_empty_output():
    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        points.InsertNextPoint(p)
    polys = vtkCellArray()
    for tri in [(0, 2, 1), (0, 1, 3), (1, 2, 3)]:  # one face missing: open
        polys.InsertNextCell(3, tri)
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polys)
    mesher = crossvol.vtkCrossVolTetGenMesher()
    mesher.SetInputData(surface)
    errors = run_collecting_errors(mesher)
    assert len(errors) == 1 and "open" in errors[0].lower()
    assert mesher.GetOutput().GetNumberOfCells() == 0


def test_missing_file_is_an_error(tmp_path):
    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName(str(tmp_path / "nothing.off"))
    errors = run_collecting_errors(reader)
    assert errors and "nothing.off" in errors[0]
    assert reader.GetOutput().GetNumberOfPoints() == 0


@pytest.mark.parametrize("text, word", [
    ("0,0,0,0\n", "header"),
    ("id,x,y,z\n1,0,0,0\n1,1,1,1\n", "duplicate"),
    ("id,x,y,z\n1,a,0,0\n", "number"),
])
def test_bad_anchor_csv(tmp_path, text, word):
    path = tmp_path / "anchors.csv"
    path.write_text(text)
    reader = crossvol.vtkCrossVolAnchorReader()
    reader.SetFileName(str(path))
    errors = run_collecting_errors(reader)
    assert errors and word in errors[0].lower()
    assert reader.GetOutput().GetNumberOfPoints() == 0
