# The rendering tests need an X server (VTK 9.1 on Debian has no EGL or
# OSMesa). With DISPLAY set they use it; without, the fixture starts a private
# Xvfb for them and stops it after, so plain `ctest` works too. Included before
# the modules' tests are added: they take the fixture and `with_display`.
set(xvfb_state "${CMAKE_BINARY_DIR}/Testing/Temporary/xvfb-fixture.state")
set(xvfb_fixture "${CMAKE_CURRENT_LIST_DIR}/xvfb-fixture.sh")
set(with_display bash "${CMAKE_CURRENT_LIST_DIR}/with-display.sh" "${xvfb_state}")
add_test(NAME PlanetShading::XvfbStart COMMAND bash "${xvfb_fixture}" start "${xvfb_state}")
add_test(NAME PlanetShading::XvfbStop COMMAND bash "${xvfb_fixture}" stop "${xvfb_state}")
set_tests_properties(PlanetShading::XvfbStart PROPERTIES FIXTURES_SETUP PlanetShadingDisplay)
set_tests_properties(PlanetShading::XvfbStop PROPERTIES FIXTURES_CLEANUP PlanetShadingDisplay)
