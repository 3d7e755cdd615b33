# Python tests: pytest suites run by /usr/bin/python3 against the build's `crossvol` package
# (label "python"), and a VTK image regression test using vtkmodules.test.Testing (label "image").
set(crossvol_python_env
  "PYTHONPATH=${CROSSVOL_PYTHONPATH}"
  "CROSSVOL_TEST_MESH_DIR=${CROSSVOL_TEST_MESH_DIR}"
  "CROSSVOL_EXAMPLE_DATA_DIR=${PROJECT_SOURCE_DIR}/Examples/Data"
  "CROSSVOL_CLI=$<TARGET_FILE:crossvol>")

foreach (suite IN ITEMS test_pipeline test_cli test_template test_peeler)
  add_test(NAME "Python.${suite}"
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/${suite}.py")
  set_tests_properties("Python.${suite}" PROPERTIES LABELS "python" ENVIRONMENT "${crossvol_python_env}")
endforeach ()

# The image test goes through VTK's own test machinery (settings in Testing/CMakeLists.txt).
# Debian's /usr/bin/python3 has ParaView's vtkmodules but rejects vtkpython's --enable-bt.
set(_vtk_testing_python_exe "${Python3_EXECUTABLE}")
set(_vtk_testing_python_exe_supports_bt 0)
vtk_add_test_python(TestMesherRenderingPython.py NO_RT)
set_tests_properties("CrossVol::FiltersPython-TestMesherRenderingPython"
  PROPERTIES ENVIRONMENT "${crossvol_python_env}")

# The Python example runs as a test too, so the README's pipeline stays true: up to the boundary
# on the hand, and the full decomposition on the sphere with four anchors and its centre.
add_test(NAME "Python.example_decompose_boundary"
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/decompose.py"
          "${CROSSVOL_TEST_MESH_DIR}/hand.off" "${PROJECT_SOURCE_DIR}/Examples/Data/hand-21.anchors.csv"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/example_decompose_boundary" --until boundary)
set_tests_properties("Python.example_decompose_boundary" PROPERTIES LABELS "python"
  ENVIRONMENT "${crossvol_python_env}" PASS_REGULAR_EXPRESSION "\n0 violations \\(boundary oracle\\)")
add_test(NAME "Python.example_decompose_cpolys"
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/decompose.py"
          "${CROSSVOL_TEST_MESH_DIR}/sphere.off" "${PROJECT_SOURCE_DIR}/Examples/Data/sphere-4+centre.anchors.csv"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/example_decompose_cpolys" --tets 20000 --until cpolys)
set_tests_properties("Python.example_decompose_cpolys" PROPERTIES LABELS "python"
  ENVIRONMENT "${crossvol_python_env}" PASS_REGULAR_EXPRESSION "\n0 violations \\(full oracle\\)")
# The structure-transfer example on the pair that warps today (the sphere with 4 anchors into its
# bent copy): every point of the shrunken boundary must be carried into the target.
add_test(NAME "Python.example_transfer_structure"
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/transfer_structure.py"
          "${CROSSVOL_TEST_MESH_DIR}/sphere.off" "${CMAKE_BINARY_DIR}/Testing/Temporary/example_transfer_structure")
set_tests_properties("Python.example_transfer_structure" PROPERTIES LABELS "python"
  ENVIRONMENT "${crossvol_python_env}" PASS_REGULAR_EXPRESSION "\n[0-9]+ structure points, 0 unlocated points")
