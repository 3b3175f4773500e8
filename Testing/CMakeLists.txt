# The tests of the programs, the Python package and the installed package;
# each module's own C++ tests are in Module/<module>/Testing. The X display
# fixture (with_display, PlanetShadingDisplay) is Display/PlanetDisplay.cmake.

# The Python interpreter that sees Debian's vtkmodules (a pyenv shim on PATH
# does not).
if (DEFINED Python3_EXECUTABLE)
  set(PLANETSHADING_PYTHON "${Python3_EXECUTABLE}")
else ()
  set(PLANETSHADING_PYTHON "/usr/bin/python3")
endif ()

# PlanetViewer's batch mode: image size, disc position, errors on bad input.
add_test(NAME PlanetShading::PlanetViewerBatch
  COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPlanetViewerBatch.py"
          "$<TARGET_FILE:PlanetViewer>" "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer")
set_tests_properties(PlanetShading::PlanetViewerBatch PROPERTIES
  FAIL_REGULAR_EXPRESSION "FAILED: ")

if (PLANETSHADING_WRAP_PYTHON)
  set(python_path "${CMAKE_BINARY_DIR}/${PLANETSHADING_PYTHON_DESTINATION}")
  # The wrapped filter gives the C++ filter's arrays.
  add_test(NAME PlanetShading::PythonTangentSpace
    COMMAND "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestTangentSpacePython.py"
            "$<TARGET_FILE:TangentFrames>" "${CMAKE_BINARY_DIR}/Testing/Temporary/python")
  # The package: every class by name, the filters without rendering.
  add_test(NAME PlanetShading::PythonPackage
    COMMAND "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonPackage.py")
  # An Earth built in Python matches the C++ test's baseline.
  add_test(NAME PlanetShading::PythonEarth
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPlanetEarthPython.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures"
            "${PROJECT_SOURCE_DIR}/Module/Rendering/Testing/Data/Baseline/TestPlanetEarthDay.png"
            "${CMAKE_BINARY_DIR}/Testing/Temporary")
  # The Python example's batch mode.
  add_test(NAME PlanetShading::PythonViewerExample
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${PROJECT_SOURCE_DIR}/Examples/planet_viewer.py"
            1 --offscreen --size 320x240 --output "${CMAKE_BINARY_DIR}/Testing/Temporary/python-moon.png"
            --textures "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures")
  # NetCDF model grids (made with ncgen) drawn with the data layer.
  add_test(NAME PlanetShading::NetCDFDataLayer
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestNetCDFDataLayer.py"
            "${CMAKE_BINARY_DIR}/Testing/Temporary/netcdf")
  # GSHHG coastlines (gmt coast) on the water mask's land/water edge.
  add_test(NAME PlanetShading::Coastlines
    COMMAND "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestCoastlines.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures" "${CMAKE_BINARY_DIR}/Testing/Temporary/coastlines")
  # The C++ and the Python viewer draw the same pictures, value by value.
  add_test(NAME PlanetShading::ViewersAgree
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestViewersAgree.py"
            "$<TARGET_FILE:PlanetViewer>" "${PROJECT_SOURCE_DIR}/Examples/planet_viewer.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures" "${CMAKE_BINARY_DIR}/Testing/Temporary/agree")
  # A TMS folder (gdal2tiles.py --profile=geodetic) read as a map.
  add_test(NAME PlanetShading::TileMapFolder
    COMMAND "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestTileMapFolder.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures" "${CMAKE_BINARY_DIR}/Testing/Temporary/tms")
  # A tiled layer over HTTP (/vsicurl/) from a server the test starts and stops.
  add_test(NAME PlanetShading::TiledRemote
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestTiledRemote.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures" "${CMAKE_BINARY_DIR}/Testing/Temporary/remote")
  # ... on an icosphere without texture coordinates (spherical ones per fragment).
  add_test(NAME PlanetShading::PythonViewerIcosphere
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${PROJECT_SOURCE_DIR}/Examples/planet_viewer.py"
            1 --offscreen --size 320x240 --mesh ico
            --output "${CMAKE_BINARY_DIR}/Testing/Temporary/python-moon-ico.png"
            --textures "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures")
  set_tests_properties(PlanetShading::PythonViewerIcosphere PROPERTIES
    PASS_REGULAR_EXPRESSION "normalmap\\(sphere\\)[^\n]*spherical uv")
  # ... Mars with its atmosphere, the default.
  add_test(NAME PlanetShading::PythonViewerMarsAtmosphere
    COMMAND ${with_display} "${PLANETSHADING_PYTHON}" "${PROJECT_SOURCE_DIR}/Examples/planet_viewer.py"
            2 --offscreen --size 320x240
            --output "${CMAKE_BINARY_DIR}/Testing/Temporary/python-mars.png"
            --textures "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures")
  set_tests_properties(PlanetShading::PythonViewerMarsAtmosphere PROPERTIES
    PASS_REGULAR_EXPRESSION "layers: day[^\n]*\\|atmosphere")
  set_tests_properties(PlanetShading::PythonTangentSpace PlanetShading::PythonPackage PlanetShading::ViewersAgree PlanetShading::NetCDFDataLayer
    PlanetShading::Coastlines PlanetShading::TiledRemote PlanetShading::TileMapFolder
    PlanetShading::PythonEarth
    PlanetShading::PythonViewerExample PlanetShading::PythonViewerIcosphere
    PlanetShading::PythonViewerMarsAtmosphere PROPERTIES
    ENVIRONMENT "PYTHONPATH=${python_path}"
    FAIL_REGULAR_EXPRESSION "FAILED: ;Traceback;WARN[|];ERR[|]")

  # Install into a fresh prefix; a downstream project finds it with
  # find_package and runs; the installed Python package imports.
  add_test(NAME PlanetShading::InstallDownstream
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Install/run-install-test.sh"
            "${CMAKE_BINARY_DIR}" "${CMAKE_BINARY_DIR}/Testing/Temporary/install"
            "${PLANETSHADING_PYTHON}")
  set_tests_properties(PlanetShading::InstallDownstream PROPERTIES
    FAIL_REGULAR_EXPRESSION "FAILED")
endif ()

# A short soak (the full one is the program's default: docs/robustness.md).
add_test(NAME PlanetShading::SoakShort
  COMMAND ${with_display} "$<TARGET_FILE:SoakPlanetMapper>" --frames 150 --reopen 3 --light-setups 2)
set_tests_properties(PlanetShading::SoakShort PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")

set(display_tests PlanetShading::PlanetViewerBatch PlanetShading::SoakShort)
if (PLANETSHADING_WRAP_PYTHON)
  list(APPEND display_tests PlanetShading::ViewersAgree PlanetShading::NetCDFDataLayer PlanetShading::TiledRemote PlanetShading::PythonEarth PlanetShading::PythonViewerExample
    PlanetShading::PythonViewerIcosphere PlanetShading::PythonViewerMarsAtmosphere)
endif ()
set_tests_properties(${display_tests} PROPERTIES FIXTURES_REQUIRED PlanetShadingDisplay)
