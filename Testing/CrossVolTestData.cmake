# Real meshes for tests come from Debian's libcgal-demo package; nothing large is committed.
# They are extracted once, at configure time, into <build>/Testing/Data/meshes.
set(CROSSVOL_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
  "libcgal-demo's data archive (meshes for tests and examples)")
set(CROSSVOL_TEST_MESH_DIR "${CMAKE_BINARY_DIR}/Testing/Data/meshes")
set(crossvol_test_meshes hand.off cube.off larger_sphere.off eight.off sphere.off tetrahedron.off
  elephant.off double-torus-example.off homer.off femur.off)
set(_crossvol_missing)
foreach (_mesh IN LISTS crossvol_test_meshes)
  if (NOT EXISTS "${CROSSVOL_TEST_MESH_DIR}/${_mesh}")
    list(APPEND _crossvol_missing "data/meshes/${_mesh}")
  endif ()
endforeach ()
if (_crossvol_missing)
  if (NOT EXISTS "${CROSSVOL_CGAL_DATA_ARCHIVE}")
    message(FATAL_ERROR "Test meshes need ${CROSSVOL_CGAL_DATA_ARCHIVE} (apt-get install libcgal-demo).")
  endif ()
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Data")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Data/extract")
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -E tar xzf "${CROSSVOL_CGAL_DATA_ARCHIVE}" ${_crossvol_missing}
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Data/extract"
    RESULT_VARIABLE _crossvol_tar_result)
  if (NOT _crossvol_tar_result EQUAL 0)
    message(FATAL_ERROR "Could not extract ${_crossvol_missing} from ${CROSSVOL_CGAL_DATA_ARCHIVE}")
  endif ()
  file(MAKE_DIRECTORY "${CROSSVOL_TEST_MESH_DIR}")
  foreach (_path IN LISTS _crossvol_missing)
    get_filename_component(_name "${_path}" NAME)
    file(RENAME "${CMAKE_BINARY_DIR}/Testing/Data/extract/${_path}" "${CROSSVOL_TEST_MESH_DIR}/${_name}")
  endforeach ()
endif ()
