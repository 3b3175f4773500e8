set(classes
  vtkTangentSpaceFilter)

vtk_module_add_module(PlanetShading::PlanetShading
  CLASSES ${classes})

# GLM is header-only and used only inside the .cxx files.
vtk_module_link(PlanetShading::PlanetShading PRIVATE glm::glm)
