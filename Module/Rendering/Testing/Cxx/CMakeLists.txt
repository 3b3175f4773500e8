# Unit tests (no OpenGL context): the shader composition, and the atmosphere
# model's integrators against the display levels the pixel tests read.
vtk_add_test_cxx(PlanetShadingRenderingCxxTests unit_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPlanetAtmosphereModel.cxx
  TestPlanetDataColors.cxx
  TestPlanetShaderComposer.cxx)

# Rendering tests that measure pixels instead of comparing with a baseline.
vtk_add_test_cxx(PlanetShadingRenderingCxxTests property_tests
  NO_VALID NO_OUTPUT
  TestCompositePlanetMapper.cxx
  TestPlanetAtmosphereProperties.cxx
  TestPlanetAtmosphereRadius.cxx
  TestPlanetAtmosphereReference.cxx
  TestPlanetAtmosphereTables.cxx
  TestPlanetCloudShadows.cxx
  TestPlanetDataLayer.cxx
  TestPlanetGlint.cxx
  TestPlanetLayerPacking.cxx
  TestPlanetLayerProperties.cxx
  TestPlanetMapperInputs.cxx
  TestPlanetMapperRobustness.cxx
  TestPlanetOverlayMapper.cxx
  TestPlanetOverlays.cxx
  TestPlanetPhotometry.cxx
  TestPlanetSharedTexture.cxx
  TestPlanetSphericalUV.cxx
  TestPlanetSunLight.cxx
  TestPlanetTiledLayer.cxx)

# Rendering tests of the tiled layers on maps written with GDAL into the
# test output folder (-T; the largest is written once per build folder).
vtk_add_test_cxx(PlanetShadingRenderingCxxTests tiled_tests
  NO_VALID
  TestPlanetTiledMaps.cxx)

# Image regression tests: each compares against ../Data/Baseline/<name>.png
# and fails when the baseline is missing.
vtk_add_test_cxx(PlanetShadingRenderingCxxTests render_tests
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

set(all_tests ${unit_tests} ${property_tests} ${tiled_tests} ${render_tests})
vtk_test_cxx_executable(PlanetShadingRenderingCxxTests all_tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS
  PlanetTestDisplay.cxx)
# PlanetTestDisplay.cxx holds an X connection for the program's life and takes
# the fixture's display when none is set (Testing/Display/PlanetDisplay.cmake).
find_package(X11 REQUIRED)
target_link_libraries(PlanetShadingRenderingCxxTests PRIVATE X11::X11)
# The tiled tests write their maps with GDAL (Testing/Cxx/PlanetTestMaps.h).
target_link_libraries(PlanetShadingRenderingCxxTests PRIVATE GDAL::GDAL)
target_include_directories(PlanetShadingRenderingCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx"
  "${PROJECT_SOURCE_DIR}/Module/Astronomy")

set(planetshading_display_tests)
foreach (test IN LISTS property_tests tiled_tests render_tests)
  get_filename_component(test "${test}" NAME_WE)
  list(APPEND planetshading_display_tests "PlanetShading::RenderingCxx-${test}")
endforeach ()
# The fixture and its state file: Testing/Display/PlanetDisplay.cmake.
set_tests_properties(${planetshading_display_tests} PROPERTIES
  FIXTURES_REQUIRED PlanetShadingDisplay
  ENVIRONMENT "PLANETSHADING_XVFB_STATE=${xvfb_state}")
