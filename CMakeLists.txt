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
  FiltersCore FiltersSources FiltersGeneral FiltersGeometry FiltersModeling FiltersParallel FiltersTexture
  ImagingCore IOImage IONetCDF IOXML
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingLabel InteractionStyle
  CommonSystem
  TestingCore TestingRendering)
find_package(glm REQUIRED)
# Rasters of any size for the tiled layers (module PlanetShading::IO).
find_package(GDAL CONFIG REQUIRED)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PLANETSHADING_WRAP_PYTHON "Build the Python package 'planetshading'" ON)
option(PLANETSHADING_FUZZ "Build the libFuzzer target (needs clang)" OFF)
if (PLANETSHADING_FUZZ)
  # Coverage feedback for the fuzzer from the module's own code.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif ()

# Installed programs, the library and the Python module find the library
# next to them (bin/../lib, lib, lib/python3/dist-packages/planetshading/../../..).
set(CMAKE_INSTALL_RPATH
  "$ORIGIN" "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" "$ORIGIN/../../..")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

if (PLANETSHADING_WRAP_PYTHON)
  # Debian's interpreter, which has vtkmodules (a pyenv shim on PATH does not).
  if (NOT DEFINED Python3_EXECUTABLE AND EXISTS "/usr/bin/python3")
    set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python 3 with VTK's vtkmodules")
  endif ()
  find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
  # lib/python3/dist-packages on Debian, like python3-vtk9 (the tests need it
  # before the module is built).
  vtk_module_python_default_destination(PLANETSHADING_PYTHON_DESTINATION)
endif ()

# Four modules, one folder each under Module/: Filters (data processing),
# Astronomy (the sun and the atmosphere's physics, no OpenGL), IO (maps read
# as tiles with GDAL) and Rendering (the mappers). Their C++ tests are in each module's Testing/ folder.
set(planetshading_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Module/Filters/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Module/Astronomy/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Module/IO/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Module/Rendering/vtk.module")
vtk_module_scan(
  MODULE_FILES      ${planetshading_module_files}
  REQUEST_MODULES   PlanetShading::Filters PlanetShading::Astronomy PlanetShading::IO
                    PlanetShading::Rendering
  PROVIDES_MODULES  planetshading_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

if (BUILD_TESTING)
  # The X display fixture that the modules' rendering tests use.
  include(Testing/Display/PlanetDisplay.cmake)
endif ()

vtk_module_build(
  MODULES             ${planetshading_modules}
  PACKAGE             PlanetShading
  INSTALL_EXPORT      PlanetShading
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PlanetShading"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PlanetShading"
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DIRECTORY      "${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")

if (PLANETSHADING_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${planetshading_modules}
    PYTHON_PACKAGE      "planetshading"
    MODULE_DESTINATION  "${PLANETSHADING_PYTHON_DESTINATION}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PlanetShading"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT      PlanetShadingPython
    INSTALL_HEADERS     OFF
    TARGET              PlanetShading::PythonModules)
  # VTK 9.1 writes no __init__.py. Ours exposes every class under the package
  # (`from planetshading import vtkPlanetMapper`), importing a module only
  # when one of its classes is first asked for, so that a script that uses
  # the filters alone loads no rendering module.
  set(python_init "${CMAKE_BINARY_DIR}/${PLANETSHADING_PYTHON_DESTINATION}/planetshading/__init__.py")
  get_property(planetshading_python_classes GLOBAL PROPERTY planetshading_python_classes)
  configure_file(Module/planetshading_init.py.in "${python_init}" @ONLY)
  install(FILES "${python_init}"
    DESTINATION "${PLANETSHADING_PYTHON_DESTINATION}/planetshading")
endif ()

# The CMake package config for find_package(PlanetShading).
include(CMakePackageConfigHelpers)
set(config_dir "${CMAKE_INSTALL_LIBDIR}/cmake/PlanetShading")
if (PLANETSHADING_WRAP_PYTHON)
  # Relative, so that the package works wherever `cmake --install --prefix` puts it.
  file(RELATIVE_PATH PLANETSHADING_CONFIG_TO_PYTHON "/prefix/${config_dir}"
    "/prefix/${PLANETSHADING_PYTHON_DESTINATION}")
endif ()
configure_file(Module/PlanetShadingConfig.cmake.in
  "${CMAKE_BINARY_DIR}/PlanetShadingConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/PlanetShadingConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/PlanetShadingConfig.cmake"
  "${CMAKE_BINARY_DIR}/PlanetShadingConfigVersion.cmake"
  DESTINATION "${config_dir}")

add_subdirectory(Examples)
add_subdirectory(Testing/Benchmarks)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
if (PLANETSHADING_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()
