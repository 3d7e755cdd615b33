# SPDX-License-Identifier: AGPL-3.0-or-later
"""The Peeler (interior decomposition) in VTK Python pipelines, on the case it decomposes today:
sphere.off with 4 farthest-point anchors, a one-cell template."""
import pytest

import crossvol
from test_pipeline import run_collecting_errors
from test_template import farthest_points, mesh, run_filter
from vtkmodules.vtkCommonDataModel import VTK_TETRA

FIGURES = ("NumberOfSplits", "NumberOfCurves", "NumberOfPatches", "CurveSeconds", "PatchSeconds",
           "LabelSeconds", "CurvesTracedFirst", "FailedOrderSeconds")


@pytest.fixture
def sphere(mesh_dir):
    """(model, template, boundary-decomposed model) of sphere.off with 4 anchors."""
    surface = mesh_dir / "sphere.off"
    model = mesh(surface, farthest_points(surface, 4), [0, 1, 2, 3], tets=3000)
    errors, psi = run_filter(crossvol.vtkCrossVolTemplateBuilder, model)
    assert errors == []
    errors, decomposed = run_filter(crossvol.vtkCrossVolPatchDecomposition, model, psi)
    assert errors == []
    return model, psi, decomposed


def tet_domains(grid):
    domain = grid.GetCellData().GetArray("DomainId")
    return [domain.GetValue(c) for c in range(grid.GetNumberOfCells()) if grid.GetCellType(c) == VTK_TETRA]


def full_oracle_violations(model, psi):
    validator = crossvol.vtkCrossVolDecompositionValidator()
    validator.SetInputData(model)
    validator.SetTemplateData(psi)
    assert run_collecting_errors(validator) == []
    return [validator.GetViolation(i) for i in range(validator.GetNumberOfViolations())]


def test_package_exposes_the_peeler():
    assert "vtkCrossVolPeeler" in crossvol.__all__


@pytest.mark.parametrize("after_curve_tracer", [False, True])
def test_sphere_with_four_anchors_is_one_cpoly(sphere, after_curve_tracer):
    _, psi, decomposed = sphere
    if after_curve_tracer:
        errors, decomposed = run_filter(crossvol.vtkCrossVolCurveTracer, decomposed, psi)
        assert errors == []
    peeler = crossvol.vtkCrossVolPeeler()
    peeler.SetInputData(decomposed)
    peeler.SetTemplateData(psi)
    assert run_collecting_errors(peeler) == []
    output = peeler.GetOutput()
    domains = tet_domains(output)
    assert domains and set(domains) == {0}
    assert full_oracle_violations(output, psi) == []
    for name in FIGURES:
        assert output.GetFieldData().GetArray(name) is not None, name
    assert peeler.GetNumberOfCurves() == 0 and peeler.GetNumberOfPatches() == 0  # all on the boundary


def test_undecomposed_boundary_is_an_error_with_empty_output(sphere):
    model, psi, _ = sphere
    errors, output = run_filter(crossvol.vtkCrossVolPeeler, model, psi)
    assert len(errors) == 1 and "the boundary is not decomposed" in errors[0]
    assert output.GetNumberOfCells() == 0
