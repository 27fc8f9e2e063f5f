#!/bin/sh
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Lists the EGL devices of this machine and runs the OpenGL mapper's tests on device N
# without X: `Testing/egl_device_check.sh [N] [BUILD]` (N: 0, BUILD: ./build). On a GPU
# node the vendor's EGL (glvnd) lists the GPUs beside Mesa's software device; the same
# binaries pick either by index (HYBRIDVOLUME_EGL_DEVICE).
set -eu
device=${1:-0}
build=${2:-$(cd "$(dirname "$0")/.." && pwd)/build}
unset DISPLAY
export HYBRIDVOLUME_OPENGL_WINDOW=egl HYBRIDVOLUME_EGL_DEVICE="$device"
export PYTHONPATH="$(cat "$build/python_dir.txt")" VTK_SMP_BACKEND_IN_USE=STDThread
/usr/bin/python3 - <<'PY'
import hybridvolume
from vtkmodules.vtkRenderingCore import vtkRenderWindow
W = hybridvolume.vtkHybridVolumeEGLRenderWindow
print("EGL devices (%d):" % W.GetNumberOfEGLDevices())
print(W.GetEGLDeviceDescriptions(), end="")
w = vtkRenderWindow()
w.SetSize(8, 8)
w.Render()
print("device %s: %s" % (w.GetDeviceIndex() if hasattr(w, "GetDeviceIndex") else "?",
                         w.GetDisplayDescription() or w.GetLastError()))
print((w.ReportCapabilities() or "").splitlines()[:3])
PY
cd "$build"
ctest --output-on-failure -R "cxx\.(EGLWindows|TestOpenGLContext|Mapper\.)"
