// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The EGL window without X: two windows in one process render their own images
// (interleaved, one resized between frames), are released with no EGL or OpenGL
// error, and vtkRenderWindow::New() gives the EGL window when it is selected. A
// device that does not exist gives a one-line error and no context, not a crash.
#include "vtkHybridVolumeEGLRenderWindow.h"
#include "vtkHybridVolumeWindowSelection.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <EGL/egl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#if __has_include(<vtk_glad.h>)
#include <vtk_glad.h>
#else
#include <vtk_glew.h>
#endif

namespace
{
int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

struct Scene
{
  vtkNew<vtkHybridVolumeEGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkSphereSource> Sphere;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;

  Scene(double r, double g, double b, int size)
  {
    this->Mapper->SetInputConnection(this->Sphere->GetOutputPort());
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetColor(1, 1, 1);
    this->Actor->GetProperty()->SetAmbient(1);
    this->Actor->GetProperty()->SetDiffuse(0);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->SetBackground(r, g, b);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(size, size);
  }

  // The pixel at (x, y) of the last frame, 0-255.
  void Pixel(int x, int y, unsigned char rgb[3])
  {
    vtkNew<vtkUnsignedCharArray> pixels;
    this->Window->GetPixelData(x, y, x, y, 0, pixels.Get(), 0);
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = pixels->GetValue(c);
    }
  }

  // The corner shows the background, the centre the white sphere.
  bool Shows(double r, double g, double b)
  {
    const int* size = this->Window->GetSize();
    unsigned char corner[3], centre[3];
    this->Pixel(1, 1, corner);
    this->Pixel(size[0] / 2, size[1] / 2, centre);
    const double want[3] = { r, g, b };
    bool ok = true;
    for (int c = 0; c < 3; ++c)
    {
      ok = ok && std::abs(corner[c] - 255.0 * want[c]) <= 1.0 && centre[c] >= 254;
    }
    if (!ok)
    {
      std::printf("  corner %d %d %d, centre %d %d %d\n", corner[0], corner[1], corner[2],
        centre[0], centre[1], centre[2]);
    }
    return ok;
  }
};

bool NoGLError(vtkHybridVolumeEGLRenderWindow* window)
{
  window->MakeCurrent();
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    std::printf("  glGetError 0x%x\n", error);
  }
  return error == GL_NO_ERROR;
}
}

int main()
{
  Check(vtkHybridVolumeWindowSelection::Install(),
    std::string("the EGL window is selected (") + vtkHybridVolumeWindowSelection::GetReason() +
      ")");
  {
    vtkNew<vtkRenderWindow> window;
    Check(window->IsA("vtkHybridVolumeEGLRenderWindow"),
      std::string("vtkRenderWindow::New() gives ") + window->GetClassName());
    vtkNew<vtkRenderWindowInteractor> interactor;
    Check(!interactor->IsA("vtkXRenderWindowInteractor"),
      std::string("vtkRenderWindowInteractor::New() gives ") + interactor->GetClassName());
  }
  std::printf("EGL devices: %d\n%s", vtkHybridVolumeEGLRenderWindow::GetNumberOfEGLDevices(),
    vtkHybridVolumeEGLRenderWindow::GetEGLDeviceDescriptions().c_str());

  {
    Scene red(1, 0, 0, 64);
    Scene blue(0, 0, 1, 96);
    for (int frame = 0; frame < 3; ++frame)
    {
      red.Window->Render();
      blue.Window->Render();
      if (frame == 1)
      {
        red.Window->SetSize(80, 48); // a new pbuffer, the context kept
      }
    }
    red.Window->Render();
    Check(red.Window->GetLastError().empty(),
      "window 1 made a context: " + red.Window->GetDisplayDescription() +
        red.Window->GetLastError());
    Check(blue.Window->GetLastError().empty(),
      "window 2 made a context: " + blue.Window->GetDisplayDescription() +
        blue.Window->GetLastError());
    int major = 0, minor = 0;
    red.Window->GetOpenGLVersion(major, minor);
    Check(major * 10 + minor >= 32,
      "OpenGL " + std::to_string(major) + "." + std::to_string(minor) + " (bound: >= 3.2)");
    Check(red.Window->GetGenericContext() != blue.Window->GetGenericContext(),
      "two windows, two contexts");
    Check(red.Shows(1, 0, 0), "window 1 shows its red background and white sphere");
    Check(blue.Shows(0, 0, 1), "window 2 shows its blue background and white sphere");
    const int* size = red.Window->GetSize();
    Check(size[0] == 80 && size[1] == 48, "the resized window is 80x48");
    Check(NoGLError(red.Window) && NoGLError(blue.Window), "no OpenGL error after rendering");
    Check(eglGetError() == EGL_SUCCESS, "no EGL error after rendering");
    red.Window->Finalize();
    Check(
      !red.Window->IsCurrent() && red.Window->GetGenericContext() == nullptr, "window 1 released");
    blue.Window->Render(); // the other window still renders after the first is gone
    Check(blue.Shows(0, 0, 1), "window 2 renders after window 1 is released");
    blue.Window->Finalize();
    Check(eglGetError() == EGL_SUCCESS, "no EGL error after releasing both");
    Check(eglGetCurrentContext() == EGL_NO_CONTEXT, "no context current after release");
  }

  {
    // Mesa's surfaceless platform, the fallback where no device makes a context.
    Scene surfaceless(0, 1, 0, 32);
    surfaceless.Window->SetDeviceIndex(vtkHybridVolumeEGLRenderWindow::SURFACELESS);
    surfaceless.Window->Render();
    const std::string made = surfaceless.Window->GetDisplayDescription();
    Check(made.find("surfaceless") != std::string::npos,
      "the surfaceless platform makes a context: " + made + surfaceless.Window->GetLastError());
    Check(surfaceless.Shows(0, 1, 0), "and renders on it");
    surfaceless.Window->Finalize();
  }

  {
    vtkNew<vtkHybridVolumeEGLRenderWindow> missing;
    missing->SetDeviceIndex(99);
    vtkNew<vtkRenderer> renderer;
    missing->AddRenderer(renderer);
    missing->SetSize(16, 16);
    std::printf("(an error line about EGL device 99 follows)\n");
    missing->Render();
    int major = 0, minor = 0;
    missing->GetOpenGLVersion(major, minor);
    Check(missing->GetLastError().find("EGL device 99 does not exist") != std::string::npos,
      "a missing device says so in one line: " + missing->GetLastError());
    // VTK reports 2.0 for a window without a context: below what the mapper needs.
    Check(major * 10 + minor < 33 && missing->GetGenericContext() == nullptr,
      "and makes no context (OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
        " reported)");
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
