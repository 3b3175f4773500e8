set(classes
  vtkPlanetAtmosphere
  vtkSunEphemeris)

# The Python package's table of which module holds a class (Module/planetshading_init.py.in).
foreach (class IN LISTS classes)
  set_property(GLOBAL APPEND PROPERTY planetshading_python_classes "PlanetShadingAstronomy:${class}")
endforeach ()

if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(planetshading_force_static FORCE_STATIC)
endif ()
# PlanetAtmosphereModel: the atmosphere's CPU integrators (reference and the
# shader's mirror), private, used by the rendering module's uniforms and the
# benchmarks; PlanetMultipleScattering: the reference of all scattering orders;
# PlanetScatteringTables: precomputed multiple scattering and the march that reads it.
vtk_module_add_module(PlanetShading::Astronomy ${planetshading_force_static}
  CLASSES         ${classes}
  SOURCES         PlanetAtmosphereModel.cxx PlanetMultipleScattering.cxx PlanetScatteringTables.cxx
  PRIVATE_HEADERS PlanetAtmosphereModel.h PlanetMultipleScattering.h PlanetScatteringTables.h)
