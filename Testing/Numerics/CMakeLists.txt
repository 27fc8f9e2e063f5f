# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests and benchmark of Filters/Core (plain C++, no VTK; the cross-check
# compares with VTK through /usr/bin/python3 when that can import vtk).
add_library(hvNumericsTestUtil STATIC hvTestUtil.cxx hvTestShapes.cxx)
target_link_libraries(hvNumericsTestUtil PUBLIC HybridVolumeCore)
set(hv_numerics_warnings
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>,$<CXX_COMPILER_ID:AppleClang>>:-Wall -Wextra>)
target_compile_options(hvNumericsTestUtil PRIVATE ${hv_numerics_warnings})

set(hv_numerics_tests
  TestNumericsBasics
  TestNumericsInvariance
  TestNumericsSweeps
  TestNumericsDegenerate
  TestNumericsContinuity
  TestNumericsPolyhedra
  TestNumericsRay)
foreach (test IN LISTS hv_numerics_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE hvNumericsTestUtil)
  target_compile_options(${test} PRIVATE ${hv_numerics_warnings})
  add_test(NAME ${test} COMMAND ${test})
  set_tests_properties(${test} PROPERTIES LABELS "numerics" TIMEOUT 120)
endforeach ()

# Reads cells and query points on stdin, prints weights (for crosscheck_vtk.py).
add_executable(hvNumericsDump hvNumericsDump.cxx)
target_link_libraries(hvNumericsDump PRIVATE HybridVolumeCore)
target_compile_options(hvNumericsDump PRIVATE ${hv_numerics_warnings})

set(HV_NUMERICS_VTK_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Python that can import vtk, for the numerics cross-check")
add_test(NAME TestNumericsCrossCheckVTK
  COMMAND ${HV_NUMERICS_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_vtk.py
          $<TARGET_FILE:hvNumericsDump>)
# The script exits 125 when vtk cannot be imported.
set_tests_properties(TestNumericsCrossCheckVTK PROPERTIES
  LABELS "numerics" TIMEOUT 120 SKIP_RETURN_CODE 125)

# Benchmark (not a test): always optimised, timings are meaningless otherwise.
add_executable(hvNumericsBench hvNumericsBench.cxx)
target_link_libraries(hvNumericsBench PRIVATE hvNumericsTestUtil)
target_compile_options(hvNumericsBench PRIVATE ${hv_numerics_warnings}
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>,$<CXX_COMPILER_ID:AppleClang>>:-O2>)
