#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Image regression test from Python: the mesher's output on the hand with its 21 anchors,
rendered with anchors as spheres, compared by vtkmodules.test.Testing.assertImageMatch against
Testing/Data/Baseline/TestMesherRenderingPython.png."""
import os

import crossvol
from vtkmodules.test import Testing
from vtkmodules.vtkCommonDataModel import VTK_TETRA
from vtkmodules.vtkFiltersCore import vtkGlyph3D
from vtkmodules.vtkFiltersExtraction import vtkExtractCellsByType
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL backend)


def make_actor(source, color):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    return actor


class TestMesherRendering(Testing.vtkTest):
    def test_hand_with_anchor_spheres(self):
        mesh_dir = os.environ["CROSSVOL_TEST_MESH_DIR"]
        data_dir = os.environ["CROSSVOL_EXAMPLE_DATA_DIR"]
        reader = crossvol.vtkCrossVolOFFReader()
        reader.SetFileName(os.path.join(mesh_dir, "hand.off"))
        anchors = crossvol.vtkCrossVolAnchorReader()
        anchors.SetFileName(os.path.join(data_dir, "hand-21.anchors.csv"))
        mesher = crossvol.vtkCrossVolTetGenMesher()
        mesher.PreserveSurfaceOn()
        mesher.SetRadiusEdgeRatio(0.0)
        mesher.SetInputConnection(reader.GetOutputPort())
        mesher.SetAnchorsConnection(anchors.GetOutputPort())
        mesher.Update()
        model = mesher.GetOutput()
        self.assertGreater(model.GetNumberOfCells(), 0)

        tets = vtkExtractCellsByType()
        tets.SetInputData(model)
        tets.AddCellType(VTK_TETRA)
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputConnection(tets.GetOutputPort())
        surface_actor = make_actor(surface, (0.85, 0.80, 0.70))
        surface_actor.GetProperty().EdgeVisibilityOn()
        surface_actor.GetProperty().SetEdgeColor(0.35, 0.32, 0.28)

        sphere = vtkSphereSource()
        sphere.SetRadius(0.012 * model.GetLength())
        sphere.SetThetaResolution(16)
        sphere.SetPhiResolution(12)
        glyphs = vtkGlyph3D()
        glyphs.SetInputConnection(anchors.GetOutputPort())
        glyphs.SetSourceConnection(sphere.GetOutputPort())
        glyphs.ScalingOff()
        anchor_actor = make_actor(glyphs, (0.85, 0.1, 0.1))

        renderer = vtkRenderer()
        renderer.SetBackground(1, 1, 1)
        renderer.AddActor(surface_actor)
        renderer.AddActor(anchor_actor)
        renderer.ResetCamera()
        renderer.GetActiveCamera().Azimuth(30)
        renderer.GetActiveCamera().Elevation(20)
        renderer.GetActiveCamera().Zoom(1.4)
        renderer.ResetCameraClippingRange()
        window = vtkRenderWindow()
        window.SetSize(400, 400)
        window.SetMultiSamples(0)
        window.AddRenderer(renderer)
        window.Render()
        self.assertImageMatch(window, "TestMesherRenderingPython.png")


if __name__ == "__main__":
    Testing.main([(TestMesherRendering, "test")])
