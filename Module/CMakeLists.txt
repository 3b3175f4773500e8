set(classes
  vtkCompositePlanetMapper
  vtkHeightMapToNormalMap
  vtkIcosphereSource
  vtkPlanetAtmosphere
  vtkPlanetAtmosphereMapper
  vtkPlanetMapper
  vtkPlanetShaderComposer
  vtkSunEphemeris
  vtkTangentSpaceFilter)

# GLSL snippets, embedded as C strings: nothing is read from disk at run time.
set(shader_files
  planet_aerial_perspective
  planet_atmosphere
  planet_cloud_shadows
  planet_clouds
  planet_day
  planet_glint
  planet_light_directional
  planet_light_headlight
  planet_light_positional
  planet_lighting
  planet_model_position
  planet_night
  planet_normal_map
  planet_normal_map_spherical
  planet_photometry
  planet_shading_geometric
  planet_sky
  planet_texcoords)
set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/../shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

# The ParaView plugin's build (../ParaView) links the module into the plugin.
if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(planetshading_force_static FORCE_STATIC)
endif ()
vtk_module_add_module(PlanetShading::PlanetShading ${planetshading_force_static}
  CLASSES         ${classes}
  SOURCES         ${shader_sources} PlanetAtmosphereModel.cxx PlanetAtmosphereUniforms.cxx
                  PlanetCoincidentPoints.cxx PlanetDensityMap.cxx PlanetFrameBuilder.cxx
                  PlanetFrameOutput.cxx PlanetLayerArray.cxx PlanetLayerPack.cxx PlanetLayerShading.cxx
                  PlanetMirrorSplit.cxx PlanetSeamCutter.cxx PlanetSeamWeld.cxx
                  PlanetTangentRepair.cxx PlanetTriangleList.cxx PlanetZeroedMemory.cxx
  PRIVATE_HEADERS ${shader_headers} PlanetAtmosphereModel.h PlanetAtmosphereUniforms.h
                  PlanetCoincidentPoints.h PlanetDensityMap.h PlanetFrameBuilder.h
                  PlanetLayerArray.h PlanetLayerPack.h PlanetLayerShading.h PlanetSeamCutter.h
                  PlanetTangentMath.h
                  PlanetTriangleList.h PlanetVertexModel.h PlanetZeroedMemory.h)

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
  # The sums' loop ran markedly slower, in the same machine code, when a
  # change elsewhere in the file moved its function's start within a cache
  # line: functions on cache lines, loops on 32 bytes, so that timings
  # measure the code and not where it landed.
  set_property(SOURCE PlanetFrameBuilder.cxx APPEND PROPERTY COMPILE_OPTIONS
    "-falign-functions=64" "-falign-loops=32")
endif ()

# GLM is header-only and used only inside the .cxx files.
vtk_module_link(PlanetShading::PlanetShading PRIVATE glm::glm)
