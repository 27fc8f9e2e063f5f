# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Rendering without X for VTK builds that have no EGL window of their own (Debian's
# ParaView 5.11 VTK is built for X only). libEGL is loaded at run time (hvEGL), so a
# machine without it gets a one-line error rather than a loader failure.
set(classes
  vtkHybridVolumeEGLRenderWindow
  vtkHybridVolumeWindowSelection)

vtk_module_add_module(HybridVolume::RenderingEGL
  CLASSES ${classes}
  SOURCES hvEGL.cxx
  PRIVATE_HEADERS hvEGL.h)
vtk_module_include(HybridVolume::RenderingEGL PRIVATE "${HYBRIDVOLUME_EGL_INCLUDE_DIR}")
vtk_module_link(HybridVolume::RenderingEGL PRIVATE ${CMAKE_DL_LIBS})
vtk_module_compile_options(HybridVolume::RenderingEGL PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})

# The GLEW shim that hv-pvbatch and hv-pvpython preload (see hvGLEWShim.c): only for
# VTK versions whose loader is GLEW (before 9.4).
get_target_property(_hv_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
find_file(HYBRIDVOLUME_VTK_GLEW_HEADER vtk_glew.h HINTS ${_hv_gl_includes} NO_DEFAULT_PATH)
if (HYBRIDVOLUME_VTK_GLEW_HEADER)
  add_library(HybridVolumeGLEWShim SHARED hvGLEWShim.c)
  target_link_libraries(HybridVolumeGLEWShim PRIVATE ${CMAKE_DL_LIBS})
  target_compile_options(HybridVolumeGLEWShim PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  set(HYBRIDVOLUME_GLEW_SHIM "$<TARGET_FILE:HybridVolumeGLEWShim>" CACHE INTERNAL "")
else ()
  set(HYBRIDVOLUME_GLEW_SHIM "" CACHE INTERNAL "")
endif ()
