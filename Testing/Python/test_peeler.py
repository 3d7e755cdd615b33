# SPDX-License-Identifier: AGPL-3.0-or-later
"""The Peeler (interior decomposition) in VTK Python pipelines, on the case it decomposes today:
sphere.off with 4 farthest-point anchors, a one-cell template."""
import pytest

import crossvol
from test_pipeline import run_collecting_errors
from test_template import farthest_points, mesh, run_filter
from vtkmodules.vtkCommonDataModel import VTK_TETRA

FIGURES = ("NumberOfSplits", "NumberOfCurves", "NumberOfPatches", "CurveSeconds", "PatchSeconds",
           "LabelSeconds", "CurvesTracedFirst", "FailedOrderSeconds", "TetsBeforeCoarsening",
           "NumberOfCollapses", "CoarsenSeconds", "CoarseningsBetweenPatches",
           "CoarseningGrowthUsed", "PatchesRebuiltForAnchors", "CurvesMoved",
           "PatchesTakenOut")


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


def count_tets(grid):
    return sum(1 for i in range(grid.GetNumberOfCells()) if grid.GetCellType(i) == VTK_TETRA)


def test_coarsening_is_on_by_default_and_can_be_switched_off(sphere):
    """The switch and its figures from Python (the collapses themselves are tested in C++,
    Testing/Core/TestFreeVertexCoarsening.cxx): without the coarsening the output has exactly the
    tets the construction made, with it at most those, fewer by what the collapses removed."""
    _, psi, decomposed = sphere
    counts = {}
    for coarsen in (True, False):
        peeler = crossvol.vtkCrossVolPeeler()
        assert peeler.GetCoarsenFreeVertices()  # the default
        assert peeler.GetCoarseningGrowth() == 1.25  # the default
        peeler.SetCoarsenFreeVertices(coarsen)
        peeler.SetInputData(decomposed)
        peeler.SetTemplateData(psi)
        assert run_collecting_errors(peeler) == []
        output = peeler.GetOutput()
        assert full_oracle_violations(output, psi) == []
        counts[coarsen] = (count_tets(output), peeler.GetTetsBeforeCoarsening(), peeler.GetNumberOfCollapses())
    tets_on, before_on, collapses_on = counts[True]
    tets_off, before_off, collapses_off = counts[False]
    assert before_on == before_off == tets_off
    assert collapses_off == 0
    assert tets_on <= tets_off and (tets_on < tets_off) == (collapses_on > 0)


def test_coarsening_growth_is_clamped_at_zero():
    peeler = crossvol.vtkCrossVolPeeler()
    peeler.SetCoarseningGrowth(-1.0)
    assert peeler.GetCoarseningGrowth() == 0.0


def test_undecomposed_boundary_is_an_error_with_empty_output(sphere):
    model, psi, _ = sphere
    errors, output = run_filter(crossvol.vtkCrossVolPeeler, model, psi)
    assert len(errors) == 1 and "the boundary is not decomposed" in errors[0]
    assert output.GetNumberOfCells() == 0
