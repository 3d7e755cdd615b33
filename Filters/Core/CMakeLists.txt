# CrossVolCore: the VTK-free algorithm core (namespace crossvol). Depends on Eigen and TetGen only.
set(crossvol_core_sources
  ExactPredicates.cxx
  TetMesh.cxx
  CellComplex.cxx
  DecompositionValidator.cxx
  CyclicOrder.cxx
  FaceSetTopology.cxx
  SurfaceMesh.cxx
  AnchorSet.cxx
  TetGenInterface.cxx
  TetGenMeshing.cxx
  AnchorAttachment.cxx
  SurfaceGeometry.cxx
  ClosestTriangleGrid.cxx
  Lbfgs.cxx
  MapQuality.cxx
  MeshQuality.cxx
  TemplateTopology.cxx
  TemplateBuilder.cxx
  TemplateVerification.cxx
  BoundaryDecomposition.cxx
  SurfaceLayout.cxx
  SurfacePathNetwork.cxx
  InteriorCurveTracer.cxx
  AnchorSampling.cxx
  TemplateFromModel.cxx
  CPolyLabelling.cxx
  CurvePaths.cxx
  PatchRegion.cxx
  PatchConstruction.cxx
  PatchGrowth.cxx
  PatchTightening.cxx
  TetRing.cxx
  SkeletonParameterization.cxx
  SkeletonRefinement.cxx
  Stretching.cxx
  MaxMinProgram.cxx
  MeanValueInterpolation.cxx
  IndependentPoints.cxx
  LocalShapeImprovement.cxx
  LocalUntangling.cxx
  Untangling.cxx
  UntanglingEnergy.cxx
  WarpUntangling.cxx
  VolumeDecomposition.cxx
  FreeVertexCoarsening.cxx
  BoundarySkeletonLocation.cxx
  MinimumCut.cxx
  PatchCut.cxx
  NonBlocking.cxx
  PatchCutSetup.cxx
  PatchSpan.cxx
  LoopSectors.cxx
)
add_library(CrossVolCore ${crossvol_core_sources})
add_library(CrossVol::Core ALIAS CrossVolCore)
target_include_directories(CrossVolCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/crossvol>")
find_package(Threads REQUIRED) # the untangling energy's blocks (UntanglingEnergy.cxx)
target_link_libraries(CrossVolCore PUBLIC Eigen3::Eigen PRIVATE CrossVolTetGen Threads::Threads)
target_compile_options(CrossVolCore PRIVATE -Wall -Wextra)
set_target_properties(CrossVolCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS CrossVolCore EXPORT CrossVol
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
