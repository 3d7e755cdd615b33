# SPDX-License-Identifier: AGPL-3.0-or-later
"""Loads the CrossVol plugin headlessly and runs its reader and mesher proxies.

usage: pvpython|pvbatch test_plugin.py PLUGIN.so MESH_DIR EXAMPLE_DATA_DIR
"""
import os
import sys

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
print("plugin test passed")
