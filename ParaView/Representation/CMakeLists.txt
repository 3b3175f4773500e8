set(classes
  vtkPlanetRepresentation)

if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(force_static FORCE_STATIC)
endif ()
vtk_module_add_module(PlanetShading::PlanetParaView ${force_static}
  CLASSES ${classes})
