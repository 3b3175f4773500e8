# libFuzzer target (clang only): scripts/sanitize-and-fuzz.sh builds and runs it.
add_executable(FuzzTangentSpace FuzzTangentSpace.cxx)
target_link_libraries(FuzzTangentSpace PRIVATE PlanetShading::Filters)
target_compile_options(FuzzTangentSpace PRIVATE -fsanitize=fuzzer)
target_link_options(FuzzTangentSpace PRIVATE -fsanitize=fuzzer)
