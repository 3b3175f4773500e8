add_subdirectory(Cxx)

# The Python interpreter that sees Debian's vtkmodules (a pyenv shim on PATH
# does not).
set(PLANETSHADING_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python 3 with VTK's vtkmodules")

# PlanetViewer's batch mode: image size, disc position, errors on bad input.
add_test(NAME PlanetShading::PlanetViewerBatch
  COMMAND "${PLANETSHADING_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPlanetViewerBatch.py"
          "$<TARGET_FILE:PlanetViewer>" "${CMAKE_CURRENT_SOURCE_DIR}/Data/Textures"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/viewer")
set_tests_properties(PlanetShading::PlanetViewerBatch PROPERTIES
  FAIL_REGULAR_EXPRESSION "FAILED: ")
