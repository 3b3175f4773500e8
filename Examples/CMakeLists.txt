# PlanetViewer: the program a user runs first (interactive, or batch to PNG).
add_executable(PlanetViewer PlanetViewer.cxx
  Viewer/ViewerData.cxx Viewer/ViewerKeys.cxx Viewer/ViewerOptions.cxx Viewer/ViewerOverlays.cxx Viewer/ViewerScene.cxx Viewer/ViewerTextures.cxx)
target_link_libraries(PlanetViewer PRIVATE
  PlanetShading::Rendering PlanetShading::IO
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersSources VTK::IOImage
  VTK::IONetCDF VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingFreeType VTK::RenderingLabel VTK::RenderingOpenGL2 VTK::CommonSystem VTK::ImagingCore)
# The bundled textures: the source tree when run from the build tree; an
# installed viewer finds <prefix>/share/PlanetShading/textures.
set_source_files_properties(Viewer/ViewerOptions.cxx PROPERTIES COMPILE_DEFINITIONS
  "PLANETSHADING_TEXTURE_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data/Textures\"")
vtk_module_autoinit(TARGETS PlanetViewer
  MODULES PlanetShading::Rendering VTK::InteractionStyle VTK::RenderingAnnotation
          VTK::RenderingFreeType VTK::RenderingOpenGL2)
install(TARGETS PlanetViewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Testing/Data/Textures/"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/PlanetShading/textures")

# TangentFrames: the smallest pipeline, writing a .vtp file.
add_executable(TangentFrames TangentFrames.cxx)
target_link_libraries(TangentFrames PRIVATE
  PlanetShading::Filters VTK::FiltersSources VTK::IOXML)
vtk_module_autoinit(TARGETS TangentFrames MODULES PlanetShading::Filters VTK::IOXML)
