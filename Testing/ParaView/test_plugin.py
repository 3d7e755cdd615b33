# SPDX-License-Identifier: AGPL-3.0-or-later
"""Loads the CrossVol plugin headlessly and runs its reader, mesher, template builder, patch
decomposition, Peeler, MVC warp, structure transfer and thin-plate spline proxies.

usage: pvpython|pvbatch test_plugin.py PLUGIN.so MESH_DIR EXAMPLE_DATA_DIR
"""
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import LoadPlugin

plugin, mesh_dir, data_dir = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())

reader = CrossVolOFFReader(FileName=os.path.join(mesh_dir, "hand.off"))  # noqa: F821 (from the plugin)
anchors = CrossVolAnchorReader(FileName=os.path.join(data_dir, "hand-21.anchors.csv"))  # noqa: F821
mesher = CrossVolTetGenMesher(Input=reader, Anchors=anchors)  # noqa: F821
mesher.RadiusEdgeRatio = 3.0  # at the default 1.5 the hand needs ~50k tets
mesher.TargetNumberOfTets = 30000
mesher.UpdatePipeline()

model = servermanager.Fetch(mesher)
VTK_TETRA = 10
tets = sum(1 for c in range(model.GetNumberOfCells()) if model.GetCellType(c) == VTK_TETRA)
ids = model.GetPointData().GetArray("AnchorId")
anchor_count = sum(1 for p in range(model.GetNumberOfPoints()) if ids.GetValue(p) >= 0)
print(f"plugin mesher: {tets} tets, {anchor_count} anchors, {model.GetNumberOfCells()} cells")
assert 24000 <= tets <= 36000, tets
assert anchor_count == 21, anchor_count
assert model.GetNumberOfCells() == tets + 21  # one VTK_VERTEX per anchor

# The template builder on a user template: tetrahedron.off meshed without refinement is one tet on
# its four corner anchors, i.e. a template of itself, so the builder verifies it and passes it on.
corners = os.path.join(tempfile.mkdtemp(), "corners.csv")
with open(corners, "w") as stream:
    stream.write("id,x,y,z\n0,0,0,0\n1,1,0,0\n2,0,1,0\n3,0,0,1\n")
tet_reader = CrossVolOFFReader(FileName=os.path.join(mesh_dir, "tetrahedron.off"))  # noqa: F821
tet_mesher = CrossVolTetGenMesher(Input=tet_reader, Anchors=CrossVolAnchorReader(FileName=corners))  # noqa: F821
tet_mesher.RadiusEdgeRatio = 0
builder = CrossVolTemplateBuilder(Input=tet_mesher, Template=tet_mesher)  # noqa: F821
builder.UpdatePipeline()
psi = servermanager.Fetch(builder)
print(f"plugin template builder: {psi.GetNumberOfPoints()} anchors, {psi.GetNumberOfCells()} cells")
assert psi.GetNumberOfPoints() == 4, psi.GetNumberOfPoints()
assert psi.GetNumberOfCells() == 1 + 4 + 6, psi.GetNumberOfCells()  # the tet, its faces and edges

# The whole decomposition of that one-cell model: boundary patches, then the Peeler, whose C-poly
# labels reach every tet.
patches = CrossVolPatchDecomposition(Input=tet_mesher, Template=builder)  # noqa: F821
peeler = CrossVolPeeler(Input=patches, Template=builder)  # noqa: F821
peeler.UpdatePipeline()
decomposed = servermanager.Fetch(peeler)
domain = decomposed.GetCellData().GetArray("DomainId")
tet_domains = {domain.GetValue(c) for c in range(decomposed.GetNumberOfCells())
               if decomposed.GetCellType(c) == VTK_TETRA}
print(f"plugin peeler: {decomposed.GetNumberOfCells()} cells, C-polys of the tets: {sorted(tet_domains)}")
assert tet_domains == {0}, tet_domains
assert decomposed.GetFieldData().GetArray("NumberOfPatches") is not None

# The MVC warp of that model into itself: untangling on by default, its counts in the field data.
warp = CrossVolMVCWarp(Source=peeler, Target=peeler, Template=builder)  # noqa: F821
assert warp.Untangle == 1, warp.Untangle
assert warp.UntangleWarp == 1, warp.UntangleWarp
assert warp.FixSkeleton == 0, warp.FixSkeleton
assert warp.SlideSurface == 1, warp.SlideSurface
warp.UpdatePipeline()
warped = servermanager.Fetch(warp)
fields = warped.GetFieldData()
figures = {name: fields.GetArray(name).GetValue(0) for name in (
    "InvertedTets", "UnlocatedPoints", "TargetDomainInvertedBefore", "TargetDomainInverted")}
print(f"plugin MVC warp: {figures}")
assert figures == {"InvertedTets": 0, "UnlocatedPoints": 0, "TargetDomainInvertedBefore": 0,
                   "TargetDomainInverted": 0}, figures

# The one-cell model warped onto itself (the identity), and a structure carried through it: the
# tetrahedron's surface shrunken about its centroid (0.25, 0.25, 0.25) stays where it is.
from paraview.simple import Transform  # noqa: E402

inner = Transform(Input=tet_reader)
inner.Transform.Translate = [0.125, 0.125, 0.125]
inner.Transform.Scale = [0.5, 0.5, 0.5]
transfer = CrossVolStructureTransfer(Input=inner, Warp=warp)  # noqa: F821
transfer.OutsidePolicy = "Clamp to nearest tet"
transfer.UpdatePipeline()
carried = servermanager.Fetch(transfer)
expected = servermanager.Fetch(inner)
unlocated = carried.GetFieldData().GetArray("UnlocatedPoints").GetValue(0)
gap = max(abs(carried.GetPoint(p)[k] - expected.GetPoint(p)[k])
          for p in range(expected.GetNumberOfPoints()) for k in range(3))
print(f"plugin structure transfer: {carried.GetClassName()}, {carried.GetNumberOfPoints()} points, "
      f"{unlocated} unlocated, largest move {gap}")
assert carried.IsA("vtkPolyData"), carried.GetClassName()
assert carried.GetNumberOfPoints() == 4 and carried.GetNumberOfPolys() == 4
assert unlocated == 0, unlocated
assert gap < 1e-12, gap
# The thin-plate spline baseline of the one-cell model onto itself: the identity, every figure zero.
spline = CrossVolThinPlateSplineWarp(Source=tet_mesher, Target=tet_mesher)  # noqa: F821
spline.UpdatePipeline()
warped = servermanager.Fetch(spline)
figures = {name: warped.GetFieldData().GetArray(name).GetValue(0)
           for name in ("InvertedTets", "BoundaryFit", "OutsideShare", "Landmarks")}
print(f"plugin thin-plate spline: {figures}")
assert figures["InvertedTets"] == 0 and figures["OutsideShare"] == 0, figures
assert figures["BoundaryFit"] <= 1e-12 and figures["Landmarks"] == 4, figures
print("plugin test passed")
