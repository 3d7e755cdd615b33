# GoogleTest unit tests of the VTK-free core. One executable per source file.
# (CrossVolTestData.cmake is included by the caller: Testing/ or the core-only build.)

add_library(CrossVolCoreTestSupport STATIC TestMeshes.cxx)
target_link_libraries(CrossVolCoreTestSupport PUBLIC CrossVol::Core CrossVolTetGen GTest::GTest)
target_compile_definitions(CrossVolCoreTestSupport PUBLIC
  CROSSVOL_TEST_MESH_DIR="${CROSSVOL_TEST_MESH_DIR}")

set(crossvol_core_tests
  TestExactPredicates
  TestTetMesh
  TestSurfaceMesh
  TestClosestTriangleGrid
  TestAnchorSet
  TestTetGenMeshing
  TestDecompositionValidator
  TestTemplateBuilder
  TestBoundaryDecomposition
  TestCPolyLabelling
  TestInteriorCurveTracer
  TestPatchConstruction
  TestSkeletonRefinement
  TestSkeletonParameterization
  TestStretching
  TestUntangling
  TestLocalUntangling
  TestLocalShapeImprovement
  TestWarpUntangling
  TestMapQuality
  TestMeanValueInterpolation
  TestVolumeDecomposition
  TestFreeVertexCoarsening
  TestBoundarySkeletonLocation
  TestMinimumCut
  TestPatchCut
  TestPatchSpan
)
foreach (test_name IN LISTS crossvol_core_tests)
  add_executable(${test_name} ${test_name}.cxx)
  target_link_libraries(${test_name} PRIVATE CrossVolCoreTestSupport GTest::Main)
  gtest_discover_tests(${test_name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "unit")
endforeach ()
