cmake_minimum_required(VERSION 3.12)
project(PlanetShading VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

# Debian's VTK 9.1 is built with MPI; its config needs MPI::MPI_C to exist first.
find_package(MPI COMPONENTS C REQUIRED)
# Always name components: without them Debian's VTK config asks for Qt.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersSources FiltersGeneral ImagingCore IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  CommonSystem
  TestingCore TestingRendering)
find_package(glm REQUIRED)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PLANETSHADING_WRAP_PYTHON "Build the Python module 'planetshading'" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES   PlanetShading::PlanetShading
  PROVIDES_MODULES  planetshading_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

# The module lives in Module/, its tests in the top-level Testing/ folder.
vtk_module_build(
  MODULES             ${planetshading_modules}
  PACKAGE             PlanetShading
  INSTALL_EXPORT      PlanetShading
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PlanetShading"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PlanetShading"
  TEST_DIRECTORY_NAME "../Testing"
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DIRECTORY      "${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")

add_subdirectory(Examples)
add_subdirectory(Testing/Benchmarks)
