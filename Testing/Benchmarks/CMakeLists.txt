# Benchmark programs: they print numbers, they are not tests.
# The coincident-point search is compared on its own with VTK's point locator:
# its private unit is compiled in (the module does not export it).
add_executable(TangentBenchmark TangentBenchmark.cxx
  ../../Module/Filters/PlanetCoincidentPoints.cxx ../../Module/Filters/PlanetZeroedMemory.cxx)
target_include_directories(TangentBenchmark PRIVATE ../../Module/Filters ../../Module/Filters/Testing/Cxx)
target_link_libraries(TangentBenchmark PRIVATE
  PlanetShading::Filters VTK::FiltersCore VTK::FiltersSources VTK::FiltersTexture
  VTK::CommonCore VTK::CommonDataModel glm::glm)
vtk_module_autoinit(TARGETS TangentBenchmark
  MODULES PlanetShading::Filters VTK::FiltersCore VTK::FiltersSources VTK::FiltersTexture)

add_executable(RenderBenchmark RenderBenchmark.cxx)
target_link_libraries(RenderBenchmark PRIVATE
  PlanetShading::Rendering VTK::FiltersSources VTK::IOImage VTK::ImagingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS RenderBenchmark
  MODULES PlanetShading::Rendering VTK::RenderingOpenGL2 VTK::IOImage)

# glGetError after each frame: the GL library itself.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
# PlanetTestDisplay.cxx: one X connection for the program's life (a default
# Xvfb resets when its last client leaves, and VTK's windows come and go).
find_package(X11 REQUIRED)
add_executable(SoakPlanetMapper SoakPlanetMapper.cxx ../../Module/Rendering/Testing/Cxx/PlanetTestDisplay.cxx)
target_link_libraries(SoakPlanetMapper PRIVATE
  PlanetShading::Rendering VTK::FiltersSources VTK::RenderingOpenGL2 VTK::glew OpenGL::GL
  X11::X11)
vtk_module_autoinit(TARGETS SoakPlanetMapper
  MODULES PlanetShading::Rendering VTK::RenderingOpenGL2)

# The atmosphere's error against run time (uses the tests' scene helpers).
add_executable(AtmosphereBenchmark AtmosphereBenchmark.cxx)
target_include_directories(AtmosphereBenchmark PRIVATE ../../Module/Rendering/Testing/Cxx
  ../../Module/Astronomy)
target_link_libraries(AtmosphereBenchmark PRIVATE
  PlanetShading::Rendering VTK::FiltersSources VTK::IOImage VTK::RenderingOpenGL2
  VTK::TestingCore VTK::InteractionStyle)
vtk_module_autoinit(TARGETS AtmosphereBenchmark
  MODULES PlanetShading::Rendering VTK::RenderingOpenGL2 VTK::IOImage VTK::InteractionStyle)

# Tiled layers against map size, a jump, and the tile reader against GDAL.
add_executable(TileBenchmark TileBenchmark.cxx)
target_include_directories(TileBenchmark PRIVATE ../Cxx)
target_link_libraries(TileBenchmark PRIVATE
  PlanetShading::Rendering PlanetShading::IO VTK::FiltersSources VTK::IOImage VTK::RenderingOpenGL2
  GDAL::GDAL)
vtk_module_autoinit(TARGETS TileBenchmark
  MODULES PlanetShading::Rendering VTK::RenderingOpenGL2 VTK::IOImage)
