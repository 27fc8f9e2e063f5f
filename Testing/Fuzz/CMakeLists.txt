# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Fuzz targets (README.md here). Every build has each target's replay driver and the
# ctest fuzz.TARGET that runs it on the target's corpus (seeds and every crash found,
# corpus/TARGET); a clang build with HYBRIDVOLUME_FUZZ also has the libFuzzer
# executables hvFuzzTARGET and the bounded runs fuzz.TARGET.run (label fuzzrun).
set(hv_fuzz_targets MeshPreparation Partition SceneFiles)
set(hv_fuzz_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set(HYBRIDVOLUME_FUZZ_SECONDS 60 CACHE STRING "Length of each bounded fuzz run (fuzz.TARGET.run)")

set(hv_fuzz_libfuzzer OFF)
if (HYBRIDVOLUME_FUZZ)
  if (CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(hv_fuzz_libfuzzer ON)
  else ()
    message(WARNING "HYBRIDVOLUME_FUZZ needs clang (libFuzzer); building the replay drivers only")
  endif ()
endif ()

# What the renderers do with a checked mesh, shared by the mesh and partition targets.
add_library(hvFuzzPrepare STATIC hvFuzzPrepare.cxx)
target_link_libraries(hvFuzzPrepare PUBLIC HybridVolumeCore)
target_include_directories(hvFuzzPrepare PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(hvFuzzPrepare PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})

function (hv_fuzz_target name)
  set(libs hvFuzzPrepare)
  if (name STREQUAL "SceneFiles")
    list(APPEND libs HybridVolume::Rendering HybridVolume::Filters VTK::CommonCore
      VTK::RenderingCore VTK::RenderingVolume)
  endif ()
  add_executable(hvFuzzReplay${name} Fuzz${name}.cxx hvFuzzReplay.cxx)
  target_link_libraries(hvFuzzReplay${name} PRIVATE ${libs})
  target_compile_options(hvFuzzReplay${name} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS})
  add_test(NAME fuzz.${name}
    COMMAND hvFuzzReplay${name} "${hv_fuzz_corpus}/${name}")
  # The driver exits non-zero on an empty corpus; a finding aborts.
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300
    ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}")
  if (hv_fuzz_libfuzzer)
    add_executable(hvFuzz${name} Fuzz${name}.cxx)
    target_link_libraries(hvFuzz${name} PRIVATE ${libs})
    target_compile_options(hvFuzz${name} PRIVATE ${HYBRIDVOLUME_WARNING_FLAGS} -fsanitize=fuzzer)
    target_link_options(hvFuzz${name} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a folder of the build; the source corpus is only read.
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus-${name}")
    file(MAKE_DIRECTORY "${work}")
    add_test(NAME fuzz.${name}.run
      COMMAND hvFuzz${name} -max_total_time=${HYBRIDVOLUME_FUZZ_SECONDS} -rss_limit_mb=2048
        -timeout=10 -print_final_stats=1 "-artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${name}-"
        "${work}" "${hv_fuzz_corpus}/${name}")
    math(EXPR timeout "${HYBRIDVOLUME_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz.${name}.run PROPERTIES LABELS "fuzzrun" TIMEOUT ${timeout}
      ENVIRONMENT "${HYBRIDVOLUME_TEST_ENV}")
  endif ()
endfunction ()

foreach (name IN LISTS hv_fuzz_targets)
  hv_fuzz_target(${name})
endforeach ()
