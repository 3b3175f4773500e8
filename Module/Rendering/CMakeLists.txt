set(classes
  vtkCompositePlanetMapper
  vtkPlanetAtmosphereMapper
  vtkPlanetMapper
  vtkPlanetOverlayMapper
  vtkPlanetShaderComposer)

# GLSL snippets (the top-level shaders/ folder), embedded as C strings:
# nothing is read from disk at run time.
set(shader_files
  planet_aerial_perspective
  planet_atmosphere
  planet_atmosphere_tables
  planet_cloud_shadows
  planet_clouds
  planet_data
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
  planet_overlay
  planet_photometry
  planet_shading_geometric
  planet_sky
  planet_texcoords
  planet_tiles)
set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/../../shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

# The Python package's table of which module holds a class (Module/planetshading_init.py.in).
foreach (class IN LISTS classes)
  set_property(GLOBAL APPEND PROPERTY planetshading_python_classes "PlanetShadingRendering:${class}")
endforeach ()

if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(planetshading_force_static FORCE_STATIC)
endif ()
vtk_module_add_module(PlanetShading::Rendering ${planetshading_force_static}
  CLASSES         ${classes}
  SOURCES         ${shader_sources} PlanetAtmosphereTextures.cxx PlanetAtmosphereUniforms.cxx PlanetDataColors.cxx PlanetDensityMap.cxx
                  PlanetLayerArray.cxx PlanetLayerPack.cxx PlanetLayerShading.cxx PlanetTileCache.cxx
  PRIVATE_HEADERS ${shader_headers} PlanetAtmosphereTextures.h PlanetAtmosphereUniforms.h PlanetShaderTags.h PlanetDataColors.h PlanetDensityMap.h
                  PlanetLayerArray.h PlanetLayerPack.h PlanetLayerShading.h PlanetTileCache.h
                  PlanetVertexModel.h)
