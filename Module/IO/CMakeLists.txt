set(classes
  vtkPlanetTileSource)

# The Python package's table of which module holds a class (Module/planetshading_init.py.in).
foreach (class IN LISTS classes)
  set_property(GLOBAL APPEND PROPERTY planetshading_python_classes "PlanetShadingIO:${class}")
endforeach ()

if (PLANETSHADING_PLUGIN_STATIC_MODULES)
  set(planetshading_force_static FORCE_STATIC)
endif ()
vtk_module_add_module(PlanetShading::IO ${planetshading_force_static}
  CLASSES ${classes})
# GDAL stays out of the installed headers: it is a private dependency.
vtk_module_link(PlanetShading::IO PRIVATE GDAL::GDAL)
