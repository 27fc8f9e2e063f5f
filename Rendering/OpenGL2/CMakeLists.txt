# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# The OpenGL implementation of vtkHybridVolumeMapper, registered as its
# object-factory override (VTK's way, as RenderingVolumeOpenGL2 does for
# vtkProjectedTetrahedraMapper).
set(classes
  vtkOpenGLHybridVolumeMapper)

# A brick's immutable geometry (hvBrickGeometry), what the GPU holds of it
# (hvBrickResources), what each class needs and costs (hvBrickUpload), the one
# manager of residency, uploads and evictions (hvResidencyManager; the meshes and the
# budget's rule are the core's: Filters/Core/hvGPUMesh.h, hvBrickBudget.h), the
# typed cache keys (hvCacheKeys), a brick's view of the camera, the passes that draw a
# brick, their programs (hvProgramCache: one per variant of the scene) and the
# interactive preset's magnification.
set(private_sources
  hvBrickGeometry.cxx
  hvBrickPasses.cxx
  hvBrickResources.cxx
  hvBrickUpload.cxx
  hvBrickView.cxx
  hvGPUMemory.cxx
  hvMagnify.cxx
  hvProgramCache.cxx
  hvResidencyManager.cxx
  vtkOpenGLHybridVolumeMapperBricks.cxx
  vtkOpenGLHybridVolumeMapperChecks.cxx)
set(private_headers
  hvBrickGeometry.h
  hvBrickPasses.h
  hvBrickResources.h
  hvGPUMemory.h
  hvBrickUpload.h
  hvBrickView.h
  hvCacheKeys.h
  hvGPUBrick.h
  hvMagnify.h
  hvOpenGL.h
  hvProgramCache.h
  hvResidencyManager.h
  vtkOpenGLHybridVolumeMapperInternals.h)

# The shaders, embedded as C strings (hvWalkFS.h declares hvWalkFS, ...): the
# passes' mains and the libraries hvProgramCache joins into them (hvRayFS, hvOpticsFS,
# hvFieldFS, hvCellFS, hvMeanValueFS, hvIsoparametricFS, hvCellWalkFS).
set(shader_files
  shaders/hvCellFS.glsl
  shaders/hvCellWalkFS.glsl
  shaders/hvCompositeFS.glsl
  shaders/hvCrossingFS.glsl
  shaders/hvCrossingVS.glsl
  shaders/hvEntryFS.glsl
  shaders/hvEntryVS.glsl
  shaders/hvExitFS.glsl
  shaders/hvFieldFS.glsl
  shaders/hvIsoparametricFS.glsl
  shaders/hvMagnifyFS.glsl
  shaders/hvMarchFS.glsl
  shaders/hvMeanValueFS.glsl
  shaders/hvOpticsFS.glsl
  shaders/hvPendingFS.glsl
  shaders/hvQuadVS.glsl
  shaders/hvRayFS.glsl
  shaders/hvWalkFS.glsl)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_HEADER "HybridVolumeRenderingOpenGL2Module.h"
    EXPORT_SYMBOL "HYBRIDVOLUMERENDERINGOPENGL2_NO_EXPORT"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND private_sources "${source}")
  list(APPEND private_headers "${header}")
endforeach ()

vtk_object_factory_declare(
  BASE vtkHybridVolumeMapper
  OVERRIDE vtkOpenGLHybridVolumeMapper)
vtk_object_factory_configure(
  SOURCE_FILE factory_source
  HEADER_FILE factory_header
  EXPORT_MACRO "HYBRIDVOLUMERENDERINGOPENGL2_EXPORT")

vtk_module_add_module(HybridVolume::RenderingOpenGL2
  CLASSES ${classes}
  SOURCES ${private_sources} ${factory_source}
  PRIVATE_HEADERS ${private_headers} ${factory_header})
vtk_module_link(HybridVolume::RenderingOpenGL2 PRIVATE
  $<BUILD_INTERFACE:HybridVolumeCore>)
vtk_module_compile_options(HybridVolume::RenderingOpenGL2 PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
