# All tests, run by ctest. Labels: unit (core), filters (C++ VTK pipelines), cli, python, plugin, image.
include("${CMAKE_CURRENT_SOURCE_DIR}/CrossVolTestData.cmake")
# Image regression tests go through VTK's own machinery (vtk_add_test_cxx / vtk_add_test_python):
# they compare against Testing/Data/Baseline/<name>.png through ExternalData. The baselines are
# committed, so ExternalData only stages them from the source tree.
set(_vtk_build_test "CrossVol::Filters")
set(_vtk_build_test_labels "image")
set(_vtk_build_TEST_DATA_TARGET CrossVolTestData)
set(_vtk_build_TEST_OUTPUT_DATA_DIRECTORY "${CROSSVOL_TEST_MESH_DIR}")
set(_vtk_build_TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(ExternalData_BINARY_ROOT "${CMAKE_BINARY_DIR}/ExternalData")
set(ExternalData_SOURCE_ROOT "${PROJECT_SOURCE_DIR}")

add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
if (CROSSVOL_BUILD_PLUGIN)
  add_subdirectory(ParaView)
endif ()
ExternalData_add_target(CrossVolTestData)
