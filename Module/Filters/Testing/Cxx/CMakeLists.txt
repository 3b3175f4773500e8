# The filters' unit tests: numbers of the tangent frames, the icosphere and the
# normal maps. No rendering module is linked, and TestFiltersWithoutOpenGL
# checks that none is loaded.
vtk_add_test_cxx(PlanetShadingFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestFiltersWithoutOpenGL.cxx
  TestHeightMapToNormalMap.cxx
  TestPlanetFieldToImage.cxx
  TestPlanetOverlaySources.cxx
  TestPlanetSphereSource.cxx
  TestTangentFrameBlocks.cxx
  TestTangentOutputInPlace.cxx
  TestTangentSpaceMemory.cxx
  TestTangentSpacePieces.cxx
  TestTangentSpacePlane.cxx
  TestTangentSpaceSeams.cxx
  TestTangentSpaceSphere.cxx
  TestTangentSpaceStiff.cxx
  TestTangentSpaceThreads.cxx)
vtk_test_cxx_executable(PlanetShadingFiltersCxxTests tests)

# These compare the module's frames with the builder's own inline maths,
# compiled here: the same maths as written, as ../../CMakeLists.txt compiles it.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(TestTangentFrameBlocks.cxx TestTangentOutputInPlace.cxx
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif ()
target_link_libraries(PlanetShadingFiltersCxxTests PRIVATE glm::glm)
target_include_directories(PlanetShadingFiltersCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
