# libFuzzer target (clang only): scripts/sanitize-and-fuzz.sh builds and runs it.
add_executable(FuzzTangentSpace FuzzTangentSpace.cxx)
target_link_libraries(FuzzTangentSpace PRIVATE PlanetShading::Filters)
target_compile_options(FuzzTangentSpace PRIVATE -fsanitize=fuzzer)
target_link_options(FuzzTangentSpace PRIVATE -fsanitize=fuzzer)

# The tile source on any bytes as a GDAL file in memory.
add_executable(FuzzTileSource FuzzTileSource.cxx)
target_link_libraries(FuzzTileSource PRIVATE PlanetShading::IO GDAL::GDAL)
target_compile_options(FuzzTileSource PRIVATE -fsanitize=fuzzer)
target_link_options(FuzzTileSource PRIVATE -fsanitize=fuzzer)
