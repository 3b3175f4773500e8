# Benchmark programs: they print numbers, they are not tests.
add_executable(TangentBenchmark TangentBenchmark.cxx)
target_link_libraries(TangentBenchmark PRIVATE
  PlanetShading::PlanetShading VTK::FiltersCore VTK::FiltersSources VTK::CommonCore)
vtk_module_autoinit(TARGETS TangentBenchmark
  MODULES PlanetShading::PlanetShading VTK::FiltersCore VTK::FiltersSources)
