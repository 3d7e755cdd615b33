# The VTK module CrossVol::Filters: thin vtk* filters over the VTK-free core (Filters/Core).
set(classes
  vtkCrossVolAnchorAttacher
  vtkCrossVolAnchorReader
  vtkCrossVolCurveTracer
  vtkCrossVolDecompositionValidator
  vtkCrossVolMVCWarp
  vtkCrossVolOFFReader
  vtkCrossVolPatchDecomposition
  vtkCrossVolPeeler
  vtkCrossVolStretcher
  vtkCrossVolStructureTransfer
  vtkCrossVolWarpQuality
  vtkCrossVolStageAlgorithm
  vtkCrossVolTemplateBuilder
  vtkCrossVolTetGenMesher
  vtkCrossVolThinPlateSplineWarp
)
# Not wrapped: these expose core types.
set(sources CrossVolGridConversion.cxx CrossVolMapFit.cxx CrossVolMapScores.cxx CrossVolDomainImage.cxx
  CrossVolDomainLocation.cxx)
set(private_headers CrossVolFieldData.h CrossVolGridConversion.h CrossVolMapFit.h CrossVolMapScores.h CrossVolProgress.h
  CrossVolDomainImage.h CrossVolDomainLocation.h)

vtk_module_add_module(CrossVol::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(CrossVol::Filters PRIVATE CrossVol::Core)
# Catch missing symbols when the library is linked, not when Python or ParaView loads it.
vtk_module_link_options(CrossVol::Filters PRIVATE "-Wl,--no-undefined")
