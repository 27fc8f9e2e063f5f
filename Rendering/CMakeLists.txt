set(classes
  vtkHybridVolumeEXRWriter
  vtkHybridVolumeMapper
  vtkHybridVolumeReferenceRenderer
  vtkHybridVolumeScene)

# Plain C++ (no VTK types): the ray walk and optical model of the reference renderer.
set(private_sources
  hvGPUBrick.cxx
  hvGPUMesh.cxx
  hvRayCaster.cxx
  hvRayMesh.cxx
  hvVTKMesh.cxx)
set(private_headers
  hvGPUBrick.h
  hvGPUMesh.h
  hvOpenGL.h
  hvOptics.h
  hvRayCaster.h
  hvRayMesh.h
  hvVTKMesh.h)

# The OpenGL mapper's shaders, embedded as C strings (hvWalkFS.h declares hvWalkFS, ...).
set(shader_files
  shaders/hvCompositeFS.glsl
  shaders/hvEntryFS.glsl
  shaders/hvEntryVS.glsl
  shaders/hvExitFS.glsl
  shaders/hvPendingFS.glsl
  shaders/hvQuadVS.glsl
  shaders/hvWalkFS.glsl)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_HEADER "HybridVolumeRenderingModule.h"
    EXPORT_SYMBOL "HYBRIDVOLUMERENDERING_NO_EXPORT"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND private_sources "${source}")
  list(APPEND private_headers "${header}")
endforeach ()

vtk_module_add_module(HybridVolume::Rendering
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(HybridVolume::Rendering PRIVATE
  $<BUILD_INTERFACE:HybridVolumeNumerics> OpenEXR::OpenEXR)
vtk_module_compile_options(HybridVolume::Rendering PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
