# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkHybridVolumeDOIFilter
  vtkHybridVolumeBrickPartition
  vtkHybridVolumeBrickClassifier
  vtkHybridVolumeBrickResampler)

vtk_module_add_module(HybridVolume::Filters
  CLASSES ${classes}
  SOURCES hvBrickGrids.cxx hvGridCheck.cxx
  PRIVATE_HEADERS hvBrickGrids.h hvGridCheck.h hvVTKArrays.h)
# The core is a static library, never installed: link it for the build tree only.
vtk_module_link(HybridVolume::Filters PRIVATE $<BUILD_INTERFACE:HybridVolumeCore>)
vtk_module_compile_options(HybridVolume::Filters PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
