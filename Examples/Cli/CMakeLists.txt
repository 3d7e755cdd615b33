# Scene set-up shared by the CLI's --png output and the image regression tests.
add_library(CrossVolScene STATIC CrossVolScene.cxx)
target_include_directories(CrossVolScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(CrossVolScene PUBLIC
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  PRIVATE VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources VTK::FiltersExtraction
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage)
set_target_properties(CrossVolScene PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS CrossVolScene MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_executable(crossvol
  main.cxx
  CliCommon.cxx
  MeshCommand.cxx
  TemplateCommand.cxx
  DecomposeCommand.cxx
  CheckCommand.cxx
  MapCommand.cxx
  MapReport.cxx
  JsonWriter.cxx
  BendCommand.cxx)
target_link_libraries(crossvol PRIVATE CrossVol::Filters CrossVol::Core CrossVolScene
  VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::IOLegacy VTK::FiltersCore)
install(TARGETS crossvol RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
