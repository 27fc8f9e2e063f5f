# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(HybridVolume VERSION 0.1.0 LANGUAGES C CXX)

# One module definition per folder, built either as plain VTK modules (a VTK-only
# application links them) or, in addition, as a ParaView plugin.
option(HYBRIDVOLUME_USE_PARAVIEW "Build against ParaView and build the ParaView plugin" ON)
option(HYBRIDVOLUME_WRAP_PYTHON "Build the Python package 'hybridvolume'" ON)
option(BUILD_TESTING "Build the tests" ON)
option(HYBRIDVOLUME_SANITIZE
  "Build the project's own code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYBRIDVOLUME_FUZZ "Build the libFuzzer harnesses of Testing/Fuzz (clang only)" OFF)
if (HYBRIDVOLUME_SANITIZE)
  # Directory-wide, so that every target of this tree (VTK modules, core, tests) is
  # instrumented and none of VTK's; UBSan reports abort so that they fail the tests.
  # Testing/Sanitizers/README.md says how to run them.
  set(_hv_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_compile_options(${_hv_sanitize_flags})
  add_link_options(${_hv_sanitize_flags})
endif ()
if (HYBRIDVOLUME_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Coverage for libFuzzer in all of our code; Testing/Fuzz links the fuzzer itself.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif ()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

# Warnings apply to project code only (VTK headers come in as system includes).
set(HYBRIDVOLUME_WARNING_FLAGS -Wall -Wextra)

set(hybridvolume_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore FiltersGeneral FiltersGeometry FiltersExtraction IOCore IOImage IOXML IOLegacy
  RenderingCore RenderingOpenGL2 RenderingUI RenderingVolume RenderingVolumeOpenGL2 ImagingCore jsoncpp
  FiltersSources
  TestingRendering)
if (HYBRIDVOLUME_USE_PARAVIEW)
  # ParaView brings its own VTK: never call find_package(VTK) after it.
  # Only the components the plugin needs, so that configuring does not require the
  # development packages of every library ParaView links (HDF5, GDAL, FFMPEG...).
  find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews
    OPTIONAL_COMPONENTS Python)
  if (HYBRIDVOLUME_WRAP_PYTHON AND NOT PARAVIEW_USE_PYTHON)
    message(FATAL_ERROR "This ParaView has no Python support; configure with -DHYBRIDVOLUME_WRAP_PYTHON=OFF")
  endif ()
else ()
  set(_python_component)
  if (HYBRIDVOLUME_WRAP_PYTHON)
    set(_python_component Python WrappingPythonCore)
  endif ()
  find_package(VTK REQUIRED COMPONENTS ${hybridvolume_vtk_components} ${_python_component})
endif ()
message(STATUS "HybridVolume: building against VTK ${VTK_VERSION}")

find_package(OpenEXR REQUIRED CONFIG)
find_package(glm QUIET CONFIG)
if (NOT TARGET glm::glm)
  # Debian's libglm-dev 0.9.9.8 is header-only; fall back to the include path.
  find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  add_library(glm::glm INTERFACE IMPORTED)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GLM_INCLUDE_DIR}")
endif ()

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
endif ()

# The VTK-free core (Filters/Core): numerics, ray walk, meshes, budget, camera, presets.
add_subdirectory(Filters/Core)

set(hybridvolume_module_dirs "${CMAKE_CURRENT_SOURCE_DIR}/Filters" "${CMAKE_CURRENT_SOURCE_DIR}/Rendering"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/OpenGL2")
set(hybridvolume_requested_modules HybridVolume::Filters HybridVolume::Rendering
  HybridVolume::RenderingOpenGL2)

# Rendering without X (Rendering/EGL): our EGL window where VTK has none of its own.
# A VTK built with EGL or OSMesa (VTK_OPENGL_HAS_*; 9.4+ selects its window at run
# time) renders without X by itself, and its windows are used instead.
get_target_property(_hv_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
find_file(HYBRIDVOLUME_VTK_GL_CONFIGURE vtkRenderingOpenGLConfigure.h
  HINTS ${_hv_gl_includes} NO_DEFAULT_PATH)
set(_hv_vtk_has_headless OFF)
if (HYBRIDVOLUME_VTK_GL_CONFIGURE)
  file(STRINGS "${HYBRIDVOLUME_VTK_GL_CONFIGURE}" _hv_headless_defines
    REGEX "^#define VTK_OPENGL_HAS_(EGL|OSMESA)")
  if (_hv_headless_defines)
    set(_hv_vtk_has_headless ON)
  endif ()
endif ()
find_path(HYBRIDVOLUME_EGL_INCLUDE_DIR EGL/egl.h)
if (_hv_vtk_has_headless)
  message(STATUS "HybridVolume: this VTK renders without X itself; no EGL window of ours")
  set(HYBRIDVOLUME_EGL_WINDOW OFF CACHE INTERNAL "Whether Rendering/EGL is built")
elseif (NOT HYBRIDVOLUME_EGL_INCLUDE_DIR OR NOT UNIX OR APPLE)
  message(STATUS "HybridVolume: no EGL headers (libegl-dev): rendering needs an X server")
  set(HYBRIDVOLUME_EGL_WINDOW OFF CACHE INTERNAL "Whether Rendering/EGL is built")
else ()
  set(HYBRIDVOLUME_EGL_WINDOW ON CACHE INTERNAL "Whether Rendering/EGL is built")
  list(APPEND hybridvolume_module_dirs "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/EGL")
  list(APPEND hybridvolume_requested_modules HybridVolume::RenderingEGL)
endif ()
if (HYBRIDVOLUME_USE_PARAVIEW)
  # The ParaView representation needs ParaView::RemotingViews: a module of its own.
  list(APPEND hybridvolume_module_dirs "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Representation")
  list(APPEND hybridvolume_requested_modules HybridVolume::Representation)
endif ()
# The header that defines VTK_MODULE_AUTOINIT, for the module headers of
# HybridVolume::Rendering (IMPLEMENTABLE) and its OpenGL2 override (VTK sets the same).
set_property(GLOBAL PROPERTY "_vtk_module_autoinit_include" "\"vtkAutoInit.h\"")
vtk_module_find_modules(hybridvolume_module_files ${hybridvolume_module_dirs})
vtk_module_scan(
  MODULE_FILES ${hybridvolume_module_files}
  REQUEST_MODULES ${hybridvolume_requested_modules}
  PROVIDES_MODULES hybridvolume_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${hybridvolume_modules}
  PACKAGE HybridVolumeModules
  INSTALL_HEADERS OFF
  INSTALL_EXPORT HybridVolumeModules)

if (HYBRIDVOLUME_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

if (HYBRIDVOLUME_USE_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    ENABLE_BY_DEFAULT ON
    PROVIDES_PLUGINS hybridvolume_plugins)
  paraview_plugin_build(
    PLUGINS ${hybridvolume_plugins}
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    TARGET HybridVolumePlugins)
  set(HYBRIDVOLUME_PLUGIN_FILE
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/HybridVolume/HybridVolume.so")
  # bin/hv-pvbatch, bin/hv-pvpython and bin/hv-pvserver: ParaView's with this build's plugin loaded at
  # start (PV_PLUGIN_PATH). Without X the plugin selects the EGL window, and the GLEW
  # shim (Rendering/EGL/hvGLEWShim.c) lets ParaView's own windows share its context.
  get_filename_component(_hv_plugin_dir "${HYBRIDVOLUME_PLUGIN_FILE}" DIRECTORY)
  set(_hv_preload "")
  if (HYBRIDVOLUME_EGL_WINDOW AND HYBRIDVOLUME_GLEW_SHIM)
    set(_hv_preload "LD_PRELOAD=\"${HYBRIDVOLUME_GLEW_SHIM}\${LD_PRELOAD:+:\$LD_PRELOAD}\" ")
  endif ()
  foreach (_hv_program IN ITEMS pvbatch pvpython pvserver)
    find_program(HYBRIDVOLUME_${_hv_program} ${_hv_program})
    file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/hv-${_hv_program}"
      CONTENT "#!/bin/sh\n# Generated by CMake: ${_hv_program} with the HybridVolume plugin of this build, rendering without X where there is no DISPLAY.\n${_hv_preload}PV_PLUGIN_PATH=\"${_hv_plugin_dir}\${PV_PLUGIN_PATH:+:\$PV_PLUGIN_PATH}\" PYTHONPATH=\"${HYBRIDVOLUME_PYTHON_DIR}\${PYTHONPATH:+:\$PYTHONPATH}\" VTK_SMP_BACKEND_IN_USE=\${VTK_SMP_BACKEND_IN_USE:-STDThread} exec \"${HYBRIDVOLUME_${_hv_program}}\" \"\$@\"\n"
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  endforeach ()
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
