# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
set(cxx_tests
  TestOpenGLContext
  TestSceneFiles
  TestDOIFilter
  TestEXRWriter)

foreach (test IN LISTS cxx_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE ${HYBRIDVOLUME_WINDOW_MODULES} HybridVolume::Filters HybridVolume::Rendering
    HybridVolume::RenderingOpenGL2
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2 VTK::IOXML VTK::IOImage
    HybridVolumeCore OpenEXR::OpenEXR)
  target_compile_options(${test} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  # Factory overrides (VTK's and vtkOpenGLHybridVolumeMapper) must be registered in a
  # plain executable.
  vtk_module_autoinit(TARGETS ${test}
    MODULES VTK::RenderingOpenGL2 HybridVolume::Rendering HybridVolume::RenderingOpenGL2
    ${HYBRIDVOLUME_WINDOW_MODULES})
  add_test(NAME cxx.${test} COMMAND ${HYBRIDVOLUME_TEST_LAUNCHER} $<TARGET_FILE:${test}>)
  set_tests_properties(cxx.${test} PROPERTIES ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}" TIMEOUT 600)
endforeach ()

# The harness of the mapper's image tests (hvMapperTestHarness.h): both backends'
# renders of a scene, the image comparisons, the grid builders. A scenario's windows
# share one X connection opened with retries (hvTestDisplay.h).
find_package(X11 REQUIRED)
add_library(hvMapperTestHarness STATIC hvMapperTestHarness.cxx)
target_include_directories(hvMapperTestHarness PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hvMapperTestHarness PUBLIC ${HYBRIDVOLUME_WINDOW_MODULES} HybridVolume::Rendering
  HybridVolume::RenderingOpenGL2
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOXML
  X11::X11)
target_compile_options(hvMapperTestHarness PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})

# The mapper's scenarios, one executable and ctest entry each (Mapper/TestMapperX.cxx
# is cxx.Mapper.X), so that each runs alone and fails on its own. No name is part of
# another, so `ctest -R cxx.Mapper.X` runs just that one.
set(mapper_tests
  Factory
  Errors
  Demo
  NonConvex
  Touching
  FarAwayCellData
  FarAwayBricks
  FieldOnlyUpdates
  BrickSeams
  StructuredBricks
  StructuredErrors
  InteractiveStructured
  LinearCells
  OnDemandResampling
  Progressive
  Residency
  EyeInside
  AxisAlignedLattice
  Warped
  SilhouettePixels
  InteractiveMagnification
  ProgramsPerVariant
  Lifecycle
  BudgetPressure
  LongRun
  Regions)

foreach (scenario IN LISTS mapper_tests)
  set(test TestMapper${scenario})
  add_executable(${test} Mapper/${test}.cxx)
  target_link_libraries(${test} PRIVATE hvMapperTestHarness)
  target_compile_options(${test} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  # Factory overrides (VTK's and vtkOpenGLHybridVolumeMapper) must be registered in a
  # plain executable.
  vtk_module_autoinit(TARGETS ${test}
    MODULES VTK::RenderingOpenGL2 HybridVolume::Rendering HybridVolume::RenderingOpenGL2
    ${HYBRIDVOLUME_WINDOW_MODULES})
  add_test(NAME cxx.Mapper.${scenario}
    COMMAND ${HYBRIDVOLUME_TEST_LAUNCHER} $<TARGET_FILE:${test}>)
  # The longest (AxisAlignedLattice, Warped, Demo) take about 11 s on llvmpipe, alone on
  # 2 cores; loaded, twice that. The timeout leaves room for a slow machine.
  set_tests_properties(cxx.Mapper.${scenario} PROPERTIES
    ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}" TIMEOUT 180)
endforeach ()

# 1,000 mapper lifecycles and 3 x 100 windows (about 2 minutes alone on llvmpipe).
set_tests_properties(cxx.Mapper.Lifecycle PROPERTIES TIMEOUT 900)
# 1,200 frames under a changing budget (about 70 s alone).
set_tests_properties(cxx.Mapper.BudgetPressure PROPERTIES TIMEOUT 600)
# 2,000 frames and 1,000 field changes.
set_tests_properties(cxx.Mapper.LongRun PROPERTIES TIMEOUT 600)

# The GLSL kernels (interpolation, optics) against the C++ core on the numerics
# tests' cells: the shader libraries composed as the passes compose them
# (hv::ComposeFragment, a private header of the OpenGL module).
add_executable(TestShaderKernels TestShaderKernels.cxx)
target_include_directories(TestShaderKernels PRIVATE
  "${PROJECT_SOURCE_DIR}/Rendering/OpenGL2" "${PROJECT_SOURCE_DIR}/Testing/Numerics")
find_package(OpenGL REQUIRED)
target_link_libraries(TestShaderKernels PRIVATE hvMapperTestHarness hvNumericsTestUtil
  HybridVolumeCore OpenGL::GL)
target_compile_options(TestShaderKernels PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestShaderKernels
  MODULES VTK::RenderingOpenGL2 HybridVolume::Rendering HybridVolume::RenderingOpenGL2
  ${HYBRIDVOLUME_WINDOW_MODULES})
add_test(NAME cxx.ShaderKernels
  COMMAND ${HYBRIDVOLUME_TEST_LAUNCHER} $<TARGET_FILE:TestShaderKernels>)
set_tests_properties(cxx.ShaderKernels PROPERTIES ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}"
  TIMEOUT 300)

# Benchmark of the OpenGL mapper against vtkProjectedTetrahedraMapper (a program that
# prints a table, not a test): BenchmarkHybridVolumeMapper MESH ARRAY TF CAMERA [SIZE] [FRAMES].
add_executable(BenchmarkHybridVolumeMapper BenchmarkHybridVolumeMapper.cxx)
target_link_libraries(BenchmarkHybridVolumeMapper PRIVATE ${HYBRIDVOLUME_WINDOW_MODULES} HybridVolume::Rendering
  HybridVolume::RenderingOpenGL2
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersGeneral VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::IOXML)
target_compile_options(BenchmarkHybridVolumeMapper PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
vtk_module_autoinit(TARGETS BenchmarkHybridVolumeMapper
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 HybridVolume::Rendering
  HybridVolume::RenderingOpenGL2 ${HYBRIDVOLUME_WINDOW_MODULES})

# The EGL window (Rendering/EGL): two windows in one process, a missing device.
if (HYBRIDVOLUME_EGL_WINDOW)
  add_executable(TestEGLWindows TestEGLWindows.cxx)
  target_link_libraries(TestEGLWindows PRIVATE HybridVolume::RenderingEGL
    VTK::CommonCore VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
  target_include_directories(TestEGLWindows PRIVATE "${HYBRIDVOLUME_EGL_INCLUDE_DIR}")
  find_library(HYBRIDVOLUME_EGL_LIBRARY EGL REQUIRED)
  target_link_libraries(TestEGLWindows PRIVATE "${HYBRIDVOLUME_EGL_LIBRARY}" OpenGL::GL)
  target_compile_options(TestEGLWindows PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  vtk_module_autoinit(TARGETS TestEGLWindows
    MODULES VTK::RenderingOpenGL2 HybridVolume::RenderingEGL)
  add_test(NAME cxx.EGLWindows COMMAND $<TARGET_FILE:TestEGLWindows>)
  set_tests_properties(cxx.EGLWindows PROPERTIES
    ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV};HYBRIDVOLUME_OPENGL_WINDOW=egl" TIMEOUT 120)
endif ()
