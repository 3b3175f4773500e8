# Only the Filters component: links no rendering library, and the program
# checks that none is loaded.
cmake_minimum_required(VERSION 3.12)
project(PlanetShadingFiltersOnly C CXX)
find_package(PlanetShading REQUIRED COMPONENTS Filters)
find_package(VTK REQUIRED COMPONENTS FiltersSources)
add_executable(filters_only filters_only.cxx)
target_include_directories(filters_only PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../Cxx")
target_link_libraries(filters_only PRIVATE PlanetShading::Filters VTK::FiltersSources)
vtk_module_autoinit(TARGETS filters_only MODULES PlanetShading::Filters)
