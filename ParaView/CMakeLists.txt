# The PlanetShading plugin for ParaView 5.11 (Debian bookworm's). Its own
# project: VTK 9.1's config (the main build) and ParaView's (which bundles
# VTK 9.2) cannot be found in one. scripts/setup-paraview.sh configures it
# against the unpacked ParaView development files.
cmake_minimum_required(VERSION 3.12)
project(PlanetShadingParaView C CXX)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
include(GNUInstallDirs)

# ParaView's config needs these first; without COMPONENTS it asks for Qt.
find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
find_package(MPI COMPONENTS C REQUIRED)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)
# The tiled layers' reader (module PlanetShading::IO).
find_package(GDAL CONFIG REQUIRED)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
# One self-contained plugin .so (the module linked in) instead of a plugin
# plus the module's own library.
option(PLANETSHADING_PLUGIN_STATIC_MODULES "Link the modules into the plugin" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif ()

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  PLUGINS             ${plugins}
  AUTOLOAD            ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS_FILE_NAME   "planetshading.plugins.xml"
  TARGET              PlanetShadingParaView::plugins)
