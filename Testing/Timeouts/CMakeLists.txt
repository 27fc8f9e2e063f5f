# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Renders that cannot finish are bounded (issue 17, timeouts): crafted meshes against the
# mapper's caps, through the mapper tests' harness (Testing/Cxx).
foreach (name IN ITEMS PeelCap WalkCycle)
  add_executable(Test${name} Test${name}.cxx)
  target_link_libraries(Test${name} PRIVATE hvMapperTestHarness)
  target_compile_options(Test${name} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  vtk_module_autoinit(TARGETS Test${name}
    MODULES VTK::RenderingOpenGL2 HybridVolume::Rendering HybridVolume::RenderingOpenGL2
    ${HYBRIDVOLUME_WINDOW_MODULES})
  add_test(NAME cxx.Timeouts.${name} COMMAND ${HYBRIDVOLUME_TEST_LAUNCHER} $<TARGET_FILE:Test${name}>)
  set_tests_properties(cxx.Timeouts.${name} PROPERTIES ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}"
    TIMEOUT 180)
endforeach ()
