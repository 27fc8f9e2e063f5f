# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Renders that cannot finish are bounded (issue 17, timeouts): crafted meshes against the
# mapper's caps, through the mapper tests' harness (Testing/Cxx).
add_executable(TestPeelCap TestPeelCap.cxx)
target_link_libraries(TestPeelCap PRIVATE hvMapperTestHarness)
target_compile_options(TestPeelCap PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestPeelCap
  MODULES VTK::RenderingOpenGL2 HybridVolume::Rendering HybridVolume::RenderingOpenGL2
  ${HYBRIDVOLUME_WINDOW_MODULES})
add_test(NAME cxx.Timeouts.PeelCap COMMAND ${HYBRIDVOLUME_TEST_LAUNCHER} $<TARGET_FILE:TestPeelCap>)
set_tests_properties(cxx.Timeouts.PeelCap PROPERTIES ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}"
  TIMEOUT 180)
