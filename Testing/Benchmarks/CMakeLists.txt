# Benchmark programs: they print numbers, they are not tests.
add_executable(TangentBenchmark TangentBenchmark.cxx)
target_link_libraries(TangentBenchmark PRIVATE
  PlanetShading::PlanetShading VTK::FiltersCore VTK::FiltersSources VTK::CommonCore)
vtk_module_autoinit(TARGETS TangentBenchmark
  MODULES PlanetShading::PlanetShading VTK::FiltersCore VTK::FiltersSources)

add_executable(RenderBenchmark RenderBenchmark.cxx)
target_link_libraries(RenderBenchmark PRIVATE
  PlanetShading::PlanetShading VTK::FiltersSources VTK::IOImage VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS RenderBenchmark
  MODULES PlanetShading::PlanetShading VTK::RenderingOpenGL2 VTK::IOImage)
