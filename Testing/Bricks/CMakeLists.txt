# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Brick partition, classification and resampling tests (C++, NO_VALID logic tests),
# and the brick benchmark (not a test: run bin/hvBrickBenchmark).
set(brick_tests
  TestBrickKdTree
  TestBrickPartition
  TestBrickPartitionInvalid
  TestBrickClassifyResample)

# The texture budget rule is part of the VTK-free core: tested without VTK.
add_executable(TestBrickBudget TestBrickBudget.cxx)
target_link_libraries(TestBrickBudget PRIVATE HybridVolumeCore)
target_compile_options(TestBrickBudget PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
add_test(NAME bricks.TestBrickBudget COMMAND TestBrickBudget)
# So is the typed brick set's classification.
add_executable(TestBrickSet TestBrickSet.cxx)
target_link_libraries(TestBrickSet PRIVATE HybridVolumeCore)
target_compile_options(TestBrickSet PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
find_package(Threads REQUIRED)
target_link_libraries(TestBrickSet PRIVATE Threads::Threads)
add_test(NAME bricks.TestBrickSet COMMAND TestBrickSet)
# And the structured-form check.
add_executable(TestStructuredForm TestStructuredForm.cxx)
target_link_libraries(TestStructuredForm PRIVATE HybridVolumeCore)
target_compile_options(TestStructuredForm PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
add_test(NAME bricks.TestStructuredForm COMMAND TestStructuredForm)

foreach (test IN LISTS brick_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE HybridVolume::Filters VTK::CommonCore VTK::CommonDataModel
    VTK::IOXML HybridVolumeCore)
  target_compile_options(${test} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  add_test(NAME bricks.${test} COMMAND ${test})
  set_tests_properties(bricks.${test} PROPERTIES ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}" TIMEOUT 300)
endforeach ()

add_executable(hvBrickBenchmark hvBrickBenchmark.cxx)
target_link_libraries(hvBrickBenchmark PRIVATE HybridVolume::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::IOXML HybridVolumeCore)
target_compile_options(hvBrickBenchmark PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
