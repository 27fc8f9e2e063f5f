# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests render through EGL where DISPLAY is unset (HybridVolume::RenderingEGL; the
# entry script runs the suite so) and through X where it is set.
if (HYBRIDVOLUME_EGL_WINDOW)
  set(HYBRIDVOLUME_WINDOW_MODULES HybridVolume::RenderingEGL)
else ()
  set(HYBRIDVOLUME_WINDOW_MODULES)
endif ()
set(HYBRIDVOLUME_TEST_ENV
  "PYTHONPATH=${HYBRIDVOLUME_PYTHON_DIR}"
  "VTK_SMP_BACKEND_IN_USE=STDThread"
  "HYBRIDVOLUME_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "HYBRIDVOLUME_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "HYBRIDVOLUME_PLUGIN=${HYBRIDVOLUME_PLUGIN_FILE}")
# Every test runs through this launcher, which reruns a test only when the X server
# refused its connection (see the script).
set(HYBRIDVOLUME_TEST_LAUNCHER "${CMAKE_CURRENT_SOURCE_DIR}/retry_on_x_refusal.sh")
set(HYBRIDVOLUME_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Python interpreter with VTK (Debian's, not the first python3 on PATH)")

# The demo mesh is generated deterministically at build time; tests and the demo share it.
set(HYBRIDVOLUME_DEMO_MESH "${CMAKE_BINARY_DIR}/data/demo.vtu" CACHE INTERNAL "")
add_custom_command(
  OUTPUT "${HYBRIDVOLUME_DEMO_MESH}"
  COMMAND "${HYBRIDVOLUME_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Data/make_demo_mesh.py"
    "${HYBRIDVOLUME_DEMO_MESH}"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Data/make_demo_mesh.py"
  COMMENT "Generating the demo mesh")
add_custom_target(hybridvolume_demo_mesh ALL DEPENDS "${HYBRIDVOLUME_DEMO_MESH}")
list(APPEND HYBRIDVOLUME_TEST_ENV "HYBRIDVOLUME_DEMO_MESH=${HYBRIDVOLUME_DEMO_MESH}")

add_subdirectory(Numerics)
add_subdirectory(Cxx)
add_subdirectory(Bricks)
if (HYBRIDVOLUME_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
# Renders bounded by the mapper's caps (crafted meshes).
add_subdirectory(Timeouts)
# Fuzz targets: their corpora replayed in every build, libFuzzer runs in clang builds.
add_subdirectory(Fuzz)
