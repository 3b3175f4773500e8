# A downstream project that uses an installed PlanetShading with find_package:
# the whole package, and (filters-only/) the Filters component alone.
cmake_minimum_required(VERSION 3.12)
project(PlanetShadingDownstream C CXX)
find_package(PlanetShading REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingOpenGL2)
add_executable(downstream downstream.cxx)
target_link_libraries(downstream PRIVATE PlanetShading::Rendering VTK::FiltersSources)
vtk_module_autoinit(TARGETS downstream MODULES PlanetShading::Rendering VTK::RenderingOpenGL2)
