#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Carry a surface embedded in a source solid into a target solid through the cross-parameterization.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/transfer_structure.py SOURCE.off OUTDIR
        [--target TARGET.off --anchors A.csv --target-anchors B.csv]
        [--inner INNER.off | --shrink 0.6] [--tets 3000] [--target-tets 6000]
        [--png-size 800 400 | --no-png]

Without --target the pair is built: the target is the source bent in its x-y plane (the bend
of crossvol::Bend, Filters/Core/AnchorSampling.h, up to 0.6 rad) and the anchors are the source's
4 farthest-point vertices from vertex 0, moved by the same bend. Both solids are meshed
(TetGenMesher), the template built from the source (TemplateBuilder), both decomposed
(PatchDecomposition, Peeler) and the source warped into the target (MVCWarp). The structure
(--inner, or by default the source surface shrunken by --shrink about its centroid) is then
carried through the warp by vtkCrossVolStructureTransfer. Writes OUTDIR/transferred.vtp (the
structure in the target, with point data SourcePosition and Located), OUTDIR/warp.vtu and
OUTDIR/transfer.png (source | target, translucent, with the structure inside, coloured by its
source x coordinate so that corresponding points match; rendering needs an X display, e.g.
xvfb-run on a headless machine, or --no-png).
"""
import argparse
import math
import os
import sys

import crossvol
from farthest_point_anchors import farthest_points
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the rendering backend)


def read_off(path):
    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetOutput().GetNumberOfPoints() == 0:
        sys.exit(f"cannot read {path}")
    return reader.GetOutput()


def read_anchors(path):
    reader = crossvol.vtkCrossVolAnchorReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def anchors_of(positions):
    points = vtkPoints()
    points.SetDataTypeToDouble()
    ids = vtkIdTypeArray()
    ids.SetName("AnchorId")
    for i, p in enumerate(positions):
        points.InsertNextPoint(p)
        ids.InsertNextValue(i)
    anchors = vtkPolyData()
    anchors.SetPoints(points)
    anchors.GetPointData().AddArray(ids)
    return anchors


def bend_of(surface, max_angle):
    """crossvol::Bend across the surface's x range: x in [x0, x1] turns by max_angle * t^2 about
    the z axis through (x0, 0), t = (x - x0) / (x1 - x0)."""
    x0, x1 = surface.GetBounds()[0:2]

    def bend(p):
        t = (p[0] - x0) / (x1 - x0)
        angle = max_angle * t * t  # in C++'s order, so that both give the same bits
        c, s = math.cos(angle), math.sin(angle)
        q = (p[0] - x0, p[1], p[2])
        return (x0 + c * q[0] - s * q[1], s * q[0] + c * q[1], q[2])
    return bend


def moved(surface, function):
    copy = vtkPolyData()
    copy.DeepCopy(surface)
    points = copy.GetPoints()
    for p in range(points.GetNumberOfPoints()):
        points.SetPoint(p, function(points.GetPoint(p)))
    return copy


def shrunken(surface, factor):
    n = surface.GetNumberOfPoints()
    centroid = [sum(surface.GetPoint(p)[k] for p in range(n)) / n for k in range(3)]
    return moved(surface, lambda x: tuple(centroid[k] + factor * (x[k] - centroid[k]) for k in range(3)))


def decomposed(surface, anchors, tets, template=None):
    """Mesher -> [TemplateBuilder] -> PatchDecomposition -> Peeler; returns (peeler, template)."""
    mesher = crossvol.vtkCrossVolTetGenMesher()
    mesher.SetInputData(surface)
    mesher.SetAnchorsData(anchors)
    mesher.SetTargetNumberOfTets(tets)
    if template is None:
        template = crossvol.vtkCrossVolTemplateBuilder()
        template.SetInputConnection(mesher.GetOutputPort())
    patches = crossvol.vtkCrossVolPatchDecomposition()
    patches.SetInputConnection(mesher.GetOutputPort())
    patches.SetTemplateConnection(template.GetOutputPort())
    peeler = crossvol.vtkCrossVolPeeler()
    peeler.SetInputConnection(patches.GetOutputPort())
    peeler.SetTemplateConnection(template.GetOutputPort())
    return peeler, template


def write(writer, data, path):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        sys.exit(f"cannot write {path}")
    print("wrote", path)


def view(outer, inner, scalar_range, viewport, scale):
    """One half of the picture, along z (the bend is in the x-y plane), in parallel projection
    at a common scale so that both solids are drawn at the same size."""
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetBackground(1, 1, 1)
    outer_mapper = vtkPolyDataMapper()
    outer_mapper.SetInputData(outer)
    outer_mapper.ScalarVisibilityOff()
    outer_actor = vtkActor()
    outer_actor.SetMapper(outer_mapper)
    outer_actor.GetProperty().SetColor(0.55, 0.65, 0.8)
    outer_actor.GetProperty().SetOpacity(0.25)
    inner_mapper = vtkPolyDataMapper()
    inner_mapper.SetInputData(inner)
    inner_mapper.SetScalarModeToUsePointFieldData()
    inner_mapper.SelectColorArray("SourceX")
    inner_mapper.SetScalarRange(*scalar_range)
    inner_actor = vtkActor()
    inner_actor.SetMapper(inner_mapper)
    renderer.AddActor(inner_actor)
    renderer.AddActor(outer_actor)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetPosition(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    camera.SetParallelScale(scale)
    return renderer


def write_png(source, inner, target, transferred, path, size):
    scalar_range = inner.GetPointData().GetArray("SourceX").GetRange()
    # Half the largest extent of either solid, with a margin.
    scale = max(0.6 * (b[1] - b[0]) for surface in (source, target)
                for b in (surface.GetBounds()[0:2], surface.GetBounds()[2:4]))
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(view(source, inner, scalar_range, (0, 0, 0.5, 1), scale))
    window.AddRenderer(view(target, transferred, scalar_range, (0.5, 0, 1, 1), scale))
    window.SetSize(*size)
    window.Render()
    image = vtkWindowToImageFilter()
    image.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()
    print("wrote", path)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source", help="source surface (.off)")
    parser.add_argument("outdir")
    parser.add_argument("--target", help="target surface (.off); default: the source bent")
    parser.add_argument("--anchors", help="source anchors CSV (with --target)")
    parser.add_argument("--target-anchors", help="target anchors CSV (with --target)")
    parser.add_argument("--bend", type=float, default=0.6, help="bend angle of the built target (rad)")
    parser.add_argument("--inner", help="structure surface (.off) inside the source")
    parser.add_argument("--shrink", type=float, default=0.6,
                        help="without --inner: the source surface scaled by this about its centroid")
    parser.add_argument("--tets", type=int, default=3000, help="source target tet count")
    parser.add_argument("--target-tets", type=int, default=6000, help="target's target tet count")
    parser.add_argument("--png-size", type=int, nargs=2, default=(800, 400), metavar=("W", "H"))
    parser.add_argument("--no-png", action="store_true", help="write no picture")
    args = parser.parse_args(argv)
    if args.target and not (args.anchors and args.target_anchors):
        parser.error("--target needs --anchors and --target-anchors")
    os.makedirs(args.outdir, exist_ok=True)

    source = read_off(args.source)
    if args.target:
        target = read_off(args.target)
        source_anchors = read_anchors(args.anchors)
        target_anchors = read_anchors(args.target_anchors)
    else:
        points = [source.GetPoint(p) for p in range(source.GetNumberOfPoints())]
        positions = [points[v] for v in farthest_points(points, 4, 0)]
        bend = bend_of(source, args.bend)
        target = moved(source, bend)
        source_anchors = anchors_of(positions)
        target_anchors = anchors_of([bend(p) for p in positions])

    source_peeler, template = decomposed(source, source_anchors, args.tets)
    target_peeler, _ = decomposed(target, target_anchors, args.target_tets, template)
    warp = crossvol.vtkCrossVolMVCWarp()
    warp.SetSourceConnection(source_peeler.GetOutputPort())
    warp.SetTargetConnection(target_peeler.GetOutputPort())
    warp.SetTemplateConnection(template.GetOutputPort())
    warp.Update()  # errors are printed by VTK
    if warp.GetOutput().GetNumberOfPoints() == 0:
        return 1
    print(f"warp: {warp.GetInvertedTets()} inverted tets, {warp.GetUnlocatedPoints()} unlocated "
          f"source points, anchor error {warp.GetAnchorError():.3g}")

    inner = read_off(args.inner) if args.inner else shrunken(source, args.shrink)
    source_x = vtkDoubleArray()
    source_x.SetName("SourceX")
    for p in range(inner.GetNumberOfPoints()):
        source_x.InsertNextValue(inner.GetPoint(p)[0])
    inner.GetPointData().AddArray(source_x)
    transfer = crossvol.vtkCrossVolStructureTransfer()
    transfer.SetInputData(inner)
    transfer.SetWarpConnection(warp.GetOutputPort())
    transfer.Update()
    transferred = transfer.GetOutput()
    if transferred.GetNumberOfPoints() == 0:
        return 1
    write(vtkXMLPolyDataWriter(), transferred, os.path.join(args.outdir, "transferred.vtp"))
    write(vtkXMLUnstructuredGridWriter(), warp.GetOutput(), os.path.join(args.outdir, "warp.vtu"))
    if not args.no_png:
        write_png(source, inner, target, transferred, os.path.join(args.outdir, "transfer.png"),
                  args.png_size)
    print(f"{transferred.GetNumberOfPoints()} structure points, "
          f"{transfer.GetUnlocatedPoints()} unlocated points")
    return 0 if transfer.GetUnlocatedPoints() == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
