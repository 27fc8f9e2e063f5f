// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// One X display connection per test process, opened with retries.
//
// Why: the shared Xvfb of the test machines refuses a few percent of new
// connections (measured: xdpyinfo failed 2 times in 50 on :99, and about one run in
// four of the mapper tests, then one executable, aborted with "bad X server connection").
// vtkXOpenGLRenderWindow opens its own connection per window and aborts the
// process when that fails, so a test with several windows fails often. Opening the
// display once, retrying, and handing it to every window (SetDisplayId) removes
// that. Off X11 (no DISPLAY) windows are left to VTK.
#ifndef hvTestDisplay_h
#define hvTestDisplay_h

#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"

#include <X11/Xlib.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace hvtest
{
inline Display* SharedDisplay()
{
  static Display* display = []() -> Display* {
    if (!std::getenv("DISPLAY"))
    {
      return nullptr;
    }
    for (int attempt = 0; attempt < 50; ++attempt)
    {
      if (Display* d = XOpenDisplay(nullptr))
      {
        if (attempt > 0)
        {
          std::printf("  (X display opened after %d refused attempts)\n", attempt);
        }
        return d;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return nullptr;
  }();
  return display;
}

/** An off-screen render window of the given size on the shared display. */
inline vtkSmartPointer<vtkRenderWindow> NewWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (Display* d = SharedDisplay())
  {
    window->SetDisplayId(d);
  }
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  return window;
}
}

#endif
