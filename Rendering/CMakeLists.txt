# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkHybridVolumeEXRWriter
  vtkHybridVolumeMapper
  vtkHybridVolumeReferenceRenderer
  vtkHybridVolumeRenderStatistics
  vtkHybridVolumeScene)

# The adaptors of the core's ray walk (Filters/Core/hvRayMesh.h) to VTK grids
# (hvVTKMesh), and the image both renderers produce (hvRGBAImage).
set(private_sources
  hvVTKMesh.cxx)
set(private_headers
  hvRGBAImage.h
  hvVTKMesh.h)

vtk_module_add_module(HybridVolume::Rendering
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(HybridVolume::Rendering PRIVATE
  $<BUILD_INTERFACE:HybridVolumeCore> OpenEXR::OpenEXR)
vtk_module_compile_options(HybridVolume::Rendering PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
