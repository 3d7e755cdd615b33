#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""A VTK Python pipeline through CrossVol's decomposition: read a surface and its anchors, mesh
it with TetGen, build the template from it, decompose its boundary consistently with the
template, then (unless --until boundary) its interior into C-polys, check the result with the
oracle (boundary or full scope) and write the grids.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/decompose.py SURFACE.off ANCHORS.csv OUTDIR [--tets N]
        [--until boundary|cpolys]
"""
import argparse
import os
import sys

import crossvol
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter


def write(grid, path):
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    if not writer.Write():
        sys.exit(f"cannot write {path}")
    print("wrote", path)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("surface")
    parser.add_argument("anchors")
    parser.add_argument("outdir")
    parser.add_argument("--tets", type=int, default=0, help="target tet count (default: TetGen's)")
    parser.add_argument("--until", choices=["boundary", "cpolys"], default="boundary",
                        help="last stage (default: boundary)")
    args = parser.parse_args(argv)
    os.makedirs(args.outdir, exist_ok=True)

    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName(args.surface)
    anchors = crossvol.vtkCrossVolAnchorReader()
    anchors.SetFileName(args.anchors)
    mesher = crossvol.vtkCrossVolTetGenMesher()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetAnchorsConnection(anchors.GetOutputPort())
    mesher.SetTargetNumberOfTets(args.tets)
    template = crossvol.vtkCrossVolTemplateBuilder()
    template.SetInputConnection(mesher.GetOutputPort())
    patches = crossvol.vtkCrossVolPatchDecomposition()
    patches.SetInputConnection(mesher.GetOutputPort())
    patches.SetTemplateConnection(template.GetOutputPort())
    last = patches
    if args.until == "cpolys":
        last = crossvol.vtkCrossVolPeeler()
        last.SetInputConnection(patches.GetOutputPort())
        last.SetTemplateConnection(template.GetOutputPort())
    oracle = crossvol.vtkCrossVolDecompositionValidator()
    oracle.SetInputConnection(last.GetOutputPort())
    oracle.SetTemplateConnection(template.GetOutputPort())
    oracle.SetBoundaryOnly(args.until == "boundary")
    oracle.Update()  # runs the whole pipeline; errors are printed by VTK

    if oracle.GetNumberOfViolations() < 0:
        return 1
    write(mesher.GetOutput(), os.path.join(args.outdir, "model.vtu"))
    write(template.GetOutput(), os.path.join(args.outdir, "template.vtu"))
    write(last.GetOutput(), os.path.join(args.outdir, args.until + ".vtu"))
    for i in range(oracle.GetNumberOfViolations()):
        print(oracle.GetViolation(i))
    print(f"{oracle.GetNumberOfViolations()} violations ({'boundary' if args.until == 'boundary' else 'full'} oracle)")
    return 0 if oracle.GetNumberOfViolations() == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
