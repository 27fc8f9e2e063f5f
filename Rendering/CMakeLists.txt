# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkHybridVolumeEXRWriter
  vtkHybridVolumeMapper
  vtkHybridVolumeReferenceRenderer
  vtkHybridVolumeScene)

# Plain C++ (no VTK types): the ray walk and optical model of the reference renderer
# (hvRayMesh also builds the OpenGL implementation's brick meshes), and the image both
# renderers produce (hvRGBAImage).
set(private_sources
  hvRayCaster.cxx
  hvRayMesh.cxx
  hvVTKMesh.cxx)
set(private_headers
  hvOptics.h
  hvRayCaster.h
  hvRayMesh.h
  hvRGBAImage.h
  hvVTKMesh.h)

vtk_module_add_module(HybridVolume::Rendering
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(HybridVolume::Rendering PRIVATE
  $<BUILD_INTERFACE:HybridVolumeNumerics> OpenEXR::OpenEXR)
vtk_module_compile_options(HybridVolume::Rendering PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
