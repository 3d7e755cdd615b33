# The Python package `crossvol`: VTK's Python wrapping of CrossVol::Filters plus pure-Python helpers.
# It loads with /usr/bin/python3 (ParaView's vtkmodules) given PYTHONPATH=<build>/lib/python3/dist-packages.
set(crossvol_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
vtk_module_wrap_python(
  MODULES             ${crossvol_modules}
  TARGET              CrossVol::Python
  PYTHON_PACKAGE      "crossvol"
  MODULE_DESTINATION  "${crossvol_python_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/crossvol"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# Pure-Python part of the package, copied next to the compiled module in the build tree.
set(crossvol_python_files
  crossvol/__init__.py
)
foreach (file IN LISTS crossvol_python_files)
  configure_file("${file}" "${CMAKE_BINARY_DIR}/${crossvol_python_destination}/${file}" COPYONLY)
endforeach ()
install(FILES ${crossvol_python_files} DESTINATION "${crossvol_python_destination}/crossvol")
set(CROSSVOL_PYTHONPATH "${CMAKE_BINARY_DIR}/${crossvol_python_destination}" CACHE INTERNAL "")
