# The tile reader on maps written by the tests with GDAL's API (in memory,
# /vsimem/): levels, texels, borders, georeferencing, bad files, threads.
# No rendering module is linked.
vtk_add_test_cxx(PlanetShadingIOCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPlanetTileSource.cxx)
vtk_test_cxx_executable(PlanetShadingIOCxxTests tests)
target_link_libraries(PlanetShadingIOCxxTests PRIVATE GDAL::GDAL)
target_include_directories(PlanetShadingIOCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
