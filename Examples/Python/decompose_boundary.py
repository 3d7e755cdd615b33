#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""A VTK Python pipeline through CrossVol's stages so far: read a surface and its anchors, mesh
it with TetGen, build the template from it, decompose its boundary consistently with the
template, check the result with the oracle and write the grids.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/decompose_boundary.py SURFACE.off ANCHORS.csv OUTDIR [--tets N]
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
    oracle = crossvol.vtkCrossVolDecompositionValidator()
    oracle.SetInputConnection(patches.GetOutputPort())
    oracle.SetTemplateConnection(template.GetOutputPort())
    oracle.BoundaryOnlyOn()
    oracle.Update()  # runs the whole pipeline; errors are printed by VTK

    if oracle.GetNumberOfViolations() < 0:
        return 1
    write(mesher.GetOutput(), os.path.join(args.outdir, "model.vtu"))
    write(template.GetOutput(), os.path.join(args.outdir, "template.vtu"))
    write(patches.GetOutput(), os.path.join(args.outdir, "boundary.vtu"))
    for i in range(oracle.GetNumberOfViolations()):
        print(oracle.GetViolation(i))
    print(f"{oracle.GetNumberOfViolations()} violations")
    return 0 if oracle.GetNumberOfViolations() == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
