paraview_add_plugin(HybridVolume
  VERSION "${PROJECT_VERSION}"
  MODULES HybridVolume::Filters HybridVolume::Rendering HybridVolume::RenderingOpenGL2
    HybridVolume::Representation
  SERVER_MANAGER_XML HybridVolume.xml
  XML_DOCUMENTATION OFF)
