# Unit tests of the filter's numbers (no OpenGL).
vtk_add_test_cxx(PlanetShadingCxxTests unit_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestTangentSpacePlane.cxx
  TestTangentSpaceSphere.cxx
  TestTangentSpaceStiff.cxx)

# Image regression tests: each compares against Testing/Data/Baseline/<name>.png.
vtk_add_test_cxx(PlanetShadingCxxTests render_tests
  TestTangentSpaceGlyphs.cxx)

set(all_tests ${unit_tests} ${render_tests})
vtk_test_cxx_executable(PlanetShadingCxxTests all_tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)

