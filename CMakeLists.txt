# CrossVol: volumetric cross-parameterization filters for VTK and ParaView.
# One build serves the C++ library, the Python package `crossvol` and the ParaView plugin `CrossVol`.
# It builds against ParaView 5.11's bundled VTK (9.2), see DESIGN.md section 7 for why.
cmake_minimum_required(VERSION 3.16)
project(CrossVol VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(CROSSVOL_BUILD_TESTING "Build CrossVol's tests" ON)
option(CROSSVOL_BUILD_PLUGIN "Build the ParaView plugin" ON)
# Core-only builds (no ParaView/VTK) are for fast iteration on the algorithm core and its unit tests.
option(CROSSVOL_CORE_ONLY "Build only the VTK-free core and its tests" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# TetGen ships no CMake config on Debian: find the header and the library by hand.
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
add_library(CrossVolTetGen INTERFACE)
target_include_directories(CrossVolTetGen INTERFACE "${TETGEN_INCLUDE_DIR}")
target_link_libraries(CrossVolTetGen INTERFACE "${TETGEN_LIBRARY}")
# Without TETLIBRARY, TetGen calls exit() on errors instead of throwing.
target_compile_definitions(CrossVolTetGen INTERFACE TETLIBRARY)

if (CROSSVOL_BUILD_TESTING)
  include(CTest)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif ()

# VTK-free algorithm core.
add_subdirectory(Filters/Core)
if (CROSSVOL_CORE_ONLY)
  if (CROSSVOL_BUILD_TESTING)
    include(Testing/CrossVolTestData.cmake)
    add_subdirectory(Testing/Core)
  endif ()
  add_subdirectory(Examples/Benchmark)
  return ()
endif ()

# ParaView's vtkmodules live in Debian's /usr/bin/python3; another python3 first on PATH has no VTK.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with ParaView's vtkmodules")
endif ()
# No components: asking for the Qt client would pull in Qt5 development files.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
# ParaView only loads the VTK modules it needs itself; ask for ours so that their own
# dependencies (X11, GLEW, ...) are found as well. This resolves to ParaView's bundled VTK.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersGeometry FiltersModeling FiltersSources
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML
  InteractionStyle RenderingCore RenderingOpenGL2 TestingCore TestingRendering
  WrappingPythonCore)

# The VTK module CrossVol::Filters.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES   CrossVol::Filters
  PROVIDES_MODULES  crossvol_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES           ${crossvol_modules}
  INSTALL_EXPORT    CrossVol
  INSTALL_HEADERS   ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/crossvol"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/crossvol"
  VERSION           "${PROJECT_VERSION}")

add_subdirectory(Wrapping/Python)

if (CROSSVOL_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS  crossvol_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS           ${crossvol_plugins}
    AUTOLOAD          ${crossvol_plugins}
    TARGET            CrossVolPlugins
    LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")
endif ()

add_subdirectory(Examples)

if (CROSSVOL_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
