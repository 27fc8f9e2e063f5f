// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Opens an offscreen render window and checks for OpenGL 3.2 core or newer, which
// every HybridVolume shader path needs. Prints the GL renderer string.
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <string>

int main()
{
  vtkNew<vtkRenderWindow> window;
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    std::printf("FAIL: the render window is not an OpenGL window (%s)\n", window->GetClassName());
    return 1;
  }
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->Render();
  int major = 0, minor = 0;
  gl->GetOpenGLVersion(major, minor);
  const std::string capabilities = gl->ReportCapabilities();
  std::printf("OpenGL %d.%d\n%s\n", major, minor, capabilities.c_str());
  if (major * 10 + minor < 32)
  {
    std::printf("FAIL: OpenGL %d.%d is older than 3.2 core\n", major, minor);
    return 1;
  }
  if (!gl->SupportsOpenGL())
  {
    std::printf("FAIL: vtkOpenGLRenderWindow::SupportsOpenGL() is false: %s\n",
      gl->GetOpenGLSupportMessage().c_str());
    return 1;
  }
  std::printf("OK: OpenGL %d.%d (bound: >= 3.2)\n", major, minor);
  return 0;
}
