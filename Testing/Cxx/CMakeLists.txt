# C++ tests of the VTK filters: GoogleTest pipelines (label "filters") and VTK regression image
# tests (label "image", run under xvfb-run because these VTK builds are X/GLX only).

add_executable(TestCrossVolFilters
  TestCrossVolFilters.cxx
  TestBadInput.cxx
  TestTemplateAndPatches.cxx
  TestCurveTracer.cxx
  TestPeeler.cxx
  TestStretcher.cxx
  TestWarpQuality.cxx
  TestMVCWarp.cxx
  TestStructureTransfer.cxx
  TestThinPlateSplineWarp.cxx
  TestMeanValueAgainstVTK.cxx
  TestDomainLocation.cxx
  TestMapFit.cxx
  # Private helpers of vtkCrossVolMVCWarp, tested on their own.
  ${PROJECT_SOURCE_DIR}/Filters/CrossVolDomainLocation.cxx
  ${PROJECT_SOURCE_DIR}/Filters/CrossVolMapFit.cxx
  FilterTestSupport.cxx)
target_link_libraries(TestCrossVolFilters PRIVATE CrossVol::Filters CrossVol::Core VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersModeling
  VTK::IOXML VTK::TestingCore GTest::GTest GTest::Main)
target_compile_definitions(TestCrossVolFilters PRIVATE
  CROSSVOL_TEST_MESH_DIR="${CROSSVOL_TEST_MESH_DIR}"
  CROSSVOL_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/Examples/Data")
gtest_discover_tests(TestCrossVolFilters TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "filters")

# Image regression tests, the VTK way (settings in Testing/CMakeLists.txt).
vtk_add_test_cxx(CrossVolImageTests image_tests
  TestMesherRendering.cxx
  TestBoundaryPatchesRendering.cxx
  TestCPolysRendering.cxx
  TestStructureTransferRendering.cxx)
vtk_test_cxx_executable(CrossVolImageTests image_tests RENDERING_FACTORY)
# CrossVol::Core for the bend of BentSphereWarp.h.
target_link_libraries(CrossVolImageTests PRIVATE CrossVolScene CrossVol::Core VTK::IOXML VTK::TestingRendering
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::FiltersCore VTK::FiltersExtraction
  VTK::FiltersGeometry VTK::RenderingCore)
target_compile_definitions(CrossVolImageTests PRIVATE
  CROSSVOL_TEST_MESH_DIR="${CROSSVOL_TEST_MESH_DIR}"
  CROSSVOL_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/Examples/Data")
