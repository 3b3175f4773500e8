# The sun's position and the atmosphere's parameters, without a rendering
# module: TestAstronomyWithoutOpenGL checks that none is loaded; the
# multiple-scattering reference and tables (TestPlanetMultipleScattering).
vtk_add_test_cxx(PlanetShadingAstronomyCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestAstronomyWithoutOpenGL.cxx
  TestPlanetMultipleScattering.cxx
  TestSunEphemeris.cxx)
vtk_test_cxx_executable(PlanetShadingAstronomyCxxTests tests)
target_include_directories(PlanetShadingAstronomyCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx"
  "${PROJECT_SOURCE_DIR}/Module/Astronomy")
