# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# HybridVolume numerics: header-only C++17 + GLM, no VTK (see hvInterpolation.h).
add_library(HybridVolumeNumerics INTERFACE)
target_include_directories(HybridVolumeNumerics INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(HybridVolumeNumerics INTERFACE cxx_std_17)

find_package(glm QUIET CONFIG)
if (TARGET glm::glm)
  target_link_libraries(HybridVolumeNumerics INTERFACE glm::glm)
else ()
  find_path(HV_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  target_include_directories(HybridVolumeNumerics SYSTEM INTERFACE ${HV_GLM_INCLUDE_DIR})
endif ()

# The float path must compute what a shader computes, operation for operation, and
# the ray test is watertight only without fused multiply-add contraction (GCC
# contracts by default when FMA is available, e.g. with -march=native).
target_compile_options(HybridVolumeNumerics INTERFACE
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>,$<CXX_COMPILER_ID:AppleClang>>:-ffp-contract=off>)
