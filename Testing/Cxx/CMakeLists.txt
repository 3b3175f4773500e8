# Unit tests (no OpenGL): the filter's numbers and the shader composition.
vtk_add_test_cxx(PlanetShadingCxxTests unit_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestHeightMapToNormalMap.cxx
  TestPlanetAtmosphereModel.cxx
  TestPlanetShaderComposer.cxx
  TestSunEphemeris.cxx
  TestTangentFrameBlocks.cxx
  TestTangentOutputInPlace.cxx
  TestTangentSpacePlane.cxx
  TestTangentSpaceSeams.cxx
  TestTangentSpaceSphere.cxx
  TestTangentSpaceStiff.cxx
  TestTangentSpaceMemory.cxx
  TestTangentSpacePieces.cxx
  TestTangentSpaceThreads.cxx)

# These compare the module's frames with the builder's own inline maths,
# compiled here: the same maths as written, as Module/CMakeLists.txt compiles it.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(TestTangentFrameBlocks.cxx TestTangentOutputInPlace.cxx
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif ()

# Rendering tests that measure pixels instead of comparing with a baseline.
vtk_add_test_cxx(PlanetShadingCxxTests property_tests
  NO_VALID NO_OUTPUT
  TestCompositePlanetMapper.cxx
  TestPlanetAtmosphereProperties.cxx
  TestPlanetAtmosphereReference.cxx
  TestPlanetCloudShadows.cxx
  TestPlanetGlint.cxx
  TestPlanetLayerPacking.cxx
  TestPlanetLayerProperties.cxx
  TestPlanetMapperInputs.cxx
  TestPlanetMapperRobustness.cxx
  TestPlanetPhotometry.cxx
  TestPlanetSphericalUV.cxx)

# Image regression tests: each compares against Testing/Data/Baseline/<name>.png
# and fails when the baseline is missing.
vtk_add_test_cxx(PlanetShadingCxxTests render_tests
  TestPlanetAtmosphereLimb.cxx
  TestPlanetAtmosphereMars.cxx
  TestPlanetAtmosphereTerminator.cxx
  TestPlanetEarthClouds.cxx
  TestPlanetEarthDay.cxx
  TestPlanetEarthNight.cxx
  TestPlanetEarthTerminator.cxx
  TestPlanetEarthUTC.cxx
  TestPlanetMars.cxx
  TestPlanetMoon.cxx
  TestTangentSpaceGlyphs.cxx)

set(all_tests ${unit_tests} ${property_tests} ${render_tests})
vtk_test_cxx_executable(PlanetShadingCxxTests all_tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS
  PlanetTestDisplay.cxx)
# PlanetTestDisplay.cxx holds an X connection for the program's life and takes
# the fixture's display when none is set (see ../CMakeLists.txt).
find_package(X11 REQUIRED)
target_link_libraries(PlanetShadingCxxTests PRIVATE X11::X11)

set(planetshading_display_tests)
foreach (test IN LISTS property_tests render_tests)
  get_filename_component(test "${test}" NAME_WE)
  list(APPEND planetshading_display_tests "PlanetShading::PlanetShadingCxx-${test}")
endforeach ()
# The fixture and its state file are defined in ../CMakeLists.txt.
set_tests_properties(${planetshading_display_tests} PROPERTIES
  FIXTURES_REQUIRED PlanetShadingDisplay
  ENVIRONMENT "PLANETSHADING_XVFB_STATE=${xvfb_state}")
