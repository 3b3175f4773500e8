set(classes
  vtkHeightMapToNormalMap
  vtkIcosphereSource
  vtkPlanetFieldToImage
  vtkPlanetGraticuleSource
  vtkPlanetShorelineReader
  vtkPlanetSphereSource
  vtkPlanetTileProvider
  vtkTangentSpaceFilter)

# The tangent filter's private units: one concern each.
set(private_sources
  PlanetCoincidentPoints.cxx PlanetFrameBuilder.cxx PlanetFrameOutput.cxx PlanetMirrorSplit.cxx
  PlanetSeamCutter.cxx PlanetSeamWeld.cxx PlanetTangentRepair.cxx PlanetTriangleList.cxx
  PlanetZeroedMemory.cxx)
set(private_headers
  PlanetCoincidentPoints.h PlanetFrameBuilder.h PlanetSeamCutter.h PlanetTangentMath.h
  PlanetTriangleList.h PlanetZeroedMemory.h)

# The ParaView plugin's build (../../ParaView) links the modules into the plugin.
# The Python package's table of which module holds a class (Module/planetshading_init.py.in).
foreach (class IN LISTS classes)
  set_property(GLOBAL APPEND PROPERTY planetshading_python_classes "PlanetShadingFilters:${class}")
endforeach ()

if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(planetshading_force_static FORCE_STATIC)
endif ()
vtk_module_add_module(PlanetShading::Filters ${planetshading_force_static}
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})

# sqrt() as one instruction in the tangent maths (errno is never read).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(tangent_maths vtkTangentSpaceFilter.cxx PlanetFrameBuilder.cxx PlanetMirrorSplit.cxx
    PlanetSeamWeld.cxx PlanetTangentRepair.cxx)
  set_source_files_properties(${tangent_maths} PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
  # The frame builder's four-lane path is compiled for AVX2 inside a file that
  # is not: GCC notes that passing those vectors would change the ABI, but
  # every function and lambda that takes or returns them is forced inline into
  # that path (PLANET_INLINE, PLANET_INLINE_LAMBDA; scripts/test-debug.sh runs
  # the suite where nothing else is inlined).
  set_property(SOURCE PlanetFrameBuilder.cxx APPEND PROPERTY COMPILE_OPTIONS "-Wno-psabi")
  # The tangent maths as written, whatever -march a build adds: a fused
  # multiply-add rounds once where the code rounds twice, so with FMA the
  # vector and scalar frame paths, which must agree to the bit, would not, and
  # a plane's tangent would no longer be +x exactly (both found with
  # -march=native; CI's sanitizer build uses it).
  set_property(SOURCE ${tangent_maths} PlanetFrameOutput.cxx PlanetCoincidentPoints.cxx
    PlanetSeamCutter.cxx APPEND PROPERTY COMPILE_OPTIONS "-ffp-contract=off")
  # The sums' loop runs markedly slower, in the same machine code, when a
  # change elsewhere in the file moves its function's start within a cache
  # line: functions on cache lines, loops on 32 bytes, so that timings
  # measure the code and not where it landed (TangentBenchmark).
  set_property(SOURCE PlanetFrameBuilder.cxx APPEND PROPERTY COMPILE_OPTIONS
    "-falign-functions=64" "-falign-loops=32")
endif ()

# GLM is header-only and used only inside the .cxx files.
vtk_module_link(PlanetShading::Filters PRIVATE glm::glm)
