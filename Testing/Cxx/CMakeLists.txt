set(cxx_tests
  TestOpenGLContext
  TestSceneFiles
  TestDOIFilter
  TestEXRWriter
  TestHybridVolumeMapper)

# The mapper tests share one X connection opened with retries (hvTestDisplay.h).
find_package(X11 REQUIRED)
set(hybridvolume_x11_tests TestHybridVolumeMapper)

foreach (test IN LISTS cxx_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE HybridVolume::Filters HybridVolume::Rendering
    HybridVolume::RenderingOpenGL2
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2 VTK::IOXML VTK::IOImage
    HybridVolumeNumerics OpenEXR::OpenEXR)
  if (test IN_LIST hybridvolume_x11_tests)
    target_link_libraries(${test} PRIVATE X11::X11)
  endif ()
  target_compile_options(${test} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  # Factory overrides (VTK's and vtkOpenGLHybridVolumeMapper) must be registered in a
  # plain executable.
  vtk_module_autoinit(TARGETS ${test}
    MODULES VTK::RenderingOpenGL2 HybridVolume::Rendering HybridVolume::RenderingOpenGL2)
  add_test(NAME cxx.${test} COMMAND ${HYBRIDVOLUME_TEST_LAUNCHER} $<TARGET_FILE:${test}>)
  set_tests_properties(cxx.${test} PROPERTIES ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}" TIMEOUT 600)
endforeach ()

# Benchmark of the OpenGL mapper against vtkProjectedTetrahedraMapper (a program that
# prints a table, not a test): BenchmarkHybridVolumeMapper MESH ARRAY TF CAMERA [SIZE] [FRAMES].
add_executable(BenchmarkHybridVolumeMapper BenchmarkHybridVolumeMapper.cxx)
target_link_libraries(BenchmarkHybridVolumeMapper PRIVATE HybridVolume::Rendering
  HybridVolume::RenderingOpenGL2
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersGeneral VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::IOXML)
target_compile_options(BenchmarkHybridVolumeMapper PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
vtk_module_autoinit(TARGETS BenchmarkHybridVolumeMapper
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 HybridVolume::Rendering
  HybridVolume::RenderingOpenGL2)
