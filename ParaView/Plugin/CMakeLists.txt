paraview_add_plugin(PlanetShadingPlugin
  VERSION           "0.1"
  MODULES           PlanetShading::Filters PlanetShading::Astronomy PlanetShading::IO
                    PlanetShading::Rendering PlanetShading::PlanetParaView
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/../../Module/Filters/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/../../Module/Astronomy/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/../../Module/IO/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/../../Module/Rendering/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/../Representation/vtk.module"
  # The modules' own tests belong to the main build.
  MODULE_ARGS       TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML PlanetShading.xml
  # The Qt help build needs Qt5 development files (the XML documents everything).
  XML_DOCUMENTATION OFF)
