# SPDX-License-Identifier: AGPL-3.0-or-later
"""CrossVol: volumetric cross-parameterization filters for VTK pipelines.

Import after (or instead of) ``vtkmodules``; every filter is a VTK algorithm::

    import crossvol
    reader = crossvol.vtkCrossVolOFFReader()
    reader.SetFileName("hand.off")
    mesher = crossvol.vtkCrossVolTetGenMesher()
    mesher.SetTargetNumberOfTets(20000)
    mesher.SetInputConnection(reader.GetOutputPort())
"""
from .CrossVolFilters import *  # noqa: F401,F403  (the wrapped VTK module)

__all__ = [name for name in dir() if name.startswith("vtkCrossVol")]
