// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeEGLRenderWindow.h"

#include "hvEGL.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

#if __has_include(<vtk_glad.h>)
#include <vtk_glad.h>
#else
#include <vtk_glew.h>
#endif

#include <EGL/eglext.h>

#include <cstdlib>
#include <sstream>

vtkStandardNewMacro(vtkHybridVolumeEGLRenderWindow);

struct vtkHybridVolumeEGLRenderWindow::vtkInternals
{
  const hv::egl::Api* Api = nullptr;
  hv::egl::Display Display;
  EGLConfig Config = nullptr;
  EGLContext Context = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE;
  std::string LastError;
  bool ErrorReported = false;
  // The display went away under the context (libEGL tears its displays down at
  // process exit, possibly before a window held by a static is released).
  bool Lost = false;
  int ScreenSize[2] = { 1920, 1080 };

  bool HasContext() const { return this->Context != EGL_NO_CONTEXT; }

  // The pbuffer of the window's size: the context's drawable (VTK draws into its own
  // framebuffers and blits to it in Frame).
  bool MakeSurface(int width, int height)
  {
    const EGLint attributes[] = { EGL_WIDTH, width > 0 ? width : 1, EGL_HEIGHT,
      height > 0 ? height : 1, EGL_NONE };
    this->Surface = this->Api->CreatePbufferSurface(this->Display.Handle, this->Config, attributes);
    return this->Surface != EGL_NO_SURFACE;
  }

  // A context on one candidate display; on failure everything made is released and
  // `why` says what failed.
  bool MakeContext(int candidate, int width, int height, std::string& why)
  {
    if (!hv::egl::AcquireDisplay(*this->Api, candidate, this->Display, why))
    {
      return false;
    }
    const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8,
      EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
      EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
    EGLint count = 0;
    if (!this->Api->ChooseConfig(
          this->Display.Handle, configAttributes, &this->Config, 1, &count) ||
      count < 1)
    {
      why = this->Display.Description + ": no RGBA8 pbuffer configuration for desktop OpenGL";
      hv::egl::ReleaseDisplay(*this->Api, this->Display);
      return false;
    }
    // OpenGL 3.2 core, as VTK's X window asks: implementations give their newest.
    const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
    this->Context = this->Api->CreateContext(
      this->Display.Handle, this->Config, EGL_NO_CONTEXT, contextAttributes);
    if (this->Context == EGL_NO_CONTEXT)
    {
      why = this->Display.Description + ": no OpenGL 3.2 core context (" +
        hv::egl::ErrorName(this->Api->GetError()) + ")";
      hv::egl::ReleaseDisplay(*this->Api, this->Display);
      return false;
    }
    if (!this->MakeSurface(width, height) ||
      !this->Api->MakeCurrent(this->Display.Handle, this->Surface, this->Surface, this->Context))
    {
      why = this->Display.Description + ": the context cannot be made current on a pbuffer (" +
        hv::egl::ErrorName(this->Api->GetError()) + ")";
      this->Destroy();
      return false;
    }
    return true;
  }

  void Destroy()
  {
    if (!this->Api || this->Display.Handle == EGL_NO_DISPLAY)
    {
      return;
    }
    if (this->Lost)
    {
      // Nothing left to release: forget the handles.
      this->Context = EGL_NO_CONTEXT;
      this->Surface = EGL_NO_SURFACE;
      this->Display = hv::egl::Display();
      return;
    }
    if (this->HasContext() && this->Api->GetCurrentContext() == this->Context)
    {
      this->Api->MakeCurrent(this->Display.Handle, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (this->Surface != EGL_NO_SURFACE)
    {
      this->Api->DestroySurface(this->Display.Handle, this->Surface);
      this->Surface = EGL_NO_SURFACE;
    }
    if (this->HasContext())
    {
      this->Api->DestroyContext(this->Display.Handle, this->Context);
      this->Context = EGL_NO_CONTEXT;
    }
    hv::egl::ReleaseDisplay(*this->Api, this->Display);
  }
};

vtkHybridVolumeEGLRenderWindow::vtkHybridVolumeEGLRenderWindow()
  : Internals(new vtkInternals)
{
  // No screen to show on: never mapped, always rendering to VTK's framebuffers.
  this->ShowWindow = false;
  if (const char* device = std::getenv("HYBRIDVOLUME_EGL_DEVICE"))
  {
    if (std::string(device) == "surfaceless")
    {
      this->DeviceIndex = SURFACELESS;
      return;
    }
    char* end = nullptr;
    const long index = std::strtol(device, &end, 10);
    if (end != device && *end == '\0' && index >= 0)
    {
      this->DeviceIndex = static_cast<int>(index);
    }
    else
    {
      // A device index that is not one must not silently render elsewhere.
      this->DeviceIndex = 1 << 30;
      this->Internals->LastError = std::string("HYBRIDVOLUME_EGL_DEVICE=") + device +
        " is not a device index (0, 1, ...) or \"surfaceless\"";
    }
  }
}

vtkHybridVolumeEGLRenderWindow::~vtkHybridVolumeEGLRenderWindow()
{
  this->Finalize();
  vtkCollectionSimpleIterator it;
  this->Renderers->InitTraversal(it);
  while (vtkRenderer* renderer = this->Renderers->GetNextRenderer(it))
  {
    renderer->SetRenderWindow(nullptr);
  }
}

int vtkHybridVolumeEGLRenderWindow::GetNumberOfEGLDevices()
{
  std::string error;
  const hv::egl::Api* api = hv::egl::Load(error);
  return api ? static_cast<int>(hv::egl::DeviceDescriptions(*api).size()) : 0;
}

std::string vtkHybridVolumeEGLRenderWindow::GetEGLDeviceDescriptions()
{
  std::string error;
  const hv::egl::Api* api = hv::egl::Load(error);
  if (!api)
  {
    return error + "\n";
  }
  std::string lines;
  for (const std::string& line : hv::egl::DeviceDescriptions(*api))
  {
    lines += line + "\n";
  }
  return lines;
}

std::string vtkHybridVolumeEGLRenderWindow::GetDisplayDescription() const
{
  return this->Internals->HasContext() ? this->Internals->Display.Description : std::string();
}

std::string vtkHybridVolumeEGLRenderWindow::GetLastError() const
{
  return this->Internals->LastError;
}

void vtkHybridVolumeEGLRenderWindow::CreateAWindow()
{
  vtkInternals& in = *this->Internals;
  if (in.HasContext())
  {
    return;
  }
  if (this->DeviceIndex == (1 << 30))
  {
    return; // the constructor's error stands
  }
  std::string error;
  in.Api = hv::egl::Load(error);
  if (!in.Api)
  {
    in.LastError = error;
    return;
  }
  const int width = this->Size[0] > 0 ? this->Size[0] : 300;
  const int height = this->Size[1] > 0 ? this->Size[1] : 300;
  std::string tried;
  for (int candidate : hv::egl::Candidates(*in.Api, this->DeviceIndex))
  {
    std::string why;
    if (in.MakeContext(candidate, width, height, why))
    {
      in.LastError.clear();
      this->Size[0] = width;
      this->Size[1] = height;
      this->Mapped = 0;
      return;
    }
    tried += (tried.empty() ? "" : "; ") + why;
  }
  in.LastError =
    this->DeviceIndex >= 0 ? tried : "no EGL display makes an OpenGL 3.2 core context: " + tried;
}

void vtkHybridVolumeEGLRenderWindow::DestroyWindow()
{
  vtkInternals& in = *this->Internals;
  if (!in.HasContext())
  {
    return;
  }
  this->MakeCurrent();
  if (!in.Lost)
  {
    this->ReleaseGraphicsResources(this);
  }
  in.Destroy();
  this->Initialized = false;
  this->Mapped = 0;
}

void vtkHybridVolumeEGLRenderWindow::Initialize()
{
  vtkInternals& in = *this->Internals;
  if (in.HasContext())
  {
    return;
  }
  this->CreateAWindow();
  if (!in.HasContext())
  {
    if (!in.ErrorReported)
    {
      // Once per window: every Render would say it again.
      in.ErrorReported = true;
      vtkErrorMacro(<< "HybridVolume EGL window: " << in.LastError);
    }
    return;
  }
  // Renderers made before the context learn of it (as VTK's own windows do).
  vtkCollectionSimpleIterator it;
  this->Renderers->InitTraversal(it);
  while (vtkRenderer* renderer = this->Renderers->GetNextRenderer(it))
  {
    renderer->SetRenderWindow(nullptr);
    renderer->SetRenderWindow(this);
  }
  this->OpenGLInit();
}

void vtkHybridVolumeEGLRenderWindow::OpenGLInitContext()
{
#ifdef GLEW_OK
  if (!this->Initialized)
  {
    // VTK 9.2 links a GLEW built for GLX: glewInit loads the OpenGL entry points, then
    // fails in its GLX step (GLEW_ERROR_NO_GLX_DISPLAY) because an EGL context has no
    // X display, and VTK takes any failure as fatal. That step loads GLX extensions
    // only, so it is accepted here and the context marked initialized, which makes the
    // base class skip its glewInit.
    const GLenum result = glewInit();
    if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
    {
      this->Internals->LastError = std::string("GLEW could not load OpenGL: ") +
        reinterpret_cast<const char*>(glewGetErrorString(result));
      vtkErrorMacro(<< "HybridVolume EGL window: " << this->Internals->LastError);
      return;
    }
    if (!GLEW_VERSION_3_2)
    {
      this->Internals->LastError = "the EGL context has no OpenGL 3.2";
      vtkErrorMacro(<< "HybridVolume EGL window: " << this->Internals->LastError);
      return;
    }
    this->Initialized = true;
    // The base class's other step on a new context, skipped with its glewInit.
    GLfloat range[2] = { 1.0f, 1.0f };
    glGetFloatv(
      this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
    this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? range[1] : 1.0f;
  }
#endif
  this->Superclass::OpenGLInitContext();
}

int vtkHybridVolumeEGLRenderWindow::SupportsOpenGL()
{
  // VTK 9.2's test calls glewInit, which fails without GLX: the same question asked of a
  // context of our own, on the same device.
  if (!this->OpenGLSupportTested)
  {
    const bool wasCurrent = this->IsCurrent();
    vtkNew<vtkHybridVolumeEGLRenderWindow> probe;
    probe->SetDeviceIndex(this->DeviceIndex);
    probe->SetSize(16, 16);
    probe->Initialize();
    int major = 0, minor = 0;
    if (probe->Initialized)
    {
      probe->GetOpenGLVersion(major, minor);
    }
    this->OpenGLSupportResult = probe->Initialized && major * 10 + minor >= 32;
    this->OpenGLSupportMessage = this->OpenGLSupportResult
      ? "OpenGL " + std::to_string(major) + "." + std::to_string(minor) + " through " +
        probe->GetDisplayDescription()
      : "no OpenGL 3.2 through EGL: " + probe->GetLastError();
    probe->Finalize();
    this->OpenGLSupportTested = true;
    if (wasCurrent)
    {
      this->MakeCurrent();
    }
  }
  return this->OpenGLSupportResult;
}

void vtkHybridVolumeEGLRenderWindow::Finalize()
{
  this->DestroyWindow();
}

void vtkHybridVolumeEGLRenderWindow::WindowRemap()
{
  this->Finalize();
  this->Initialize();
}

void vtkHybridVolumeEGLRenderWindow::Start()
{
  this->Initialize();
  if (!this->Internals->HasContext() || !this->Initialized)
  {
    return;
  }
  this->Superclass::Start();
}

void vtkHybridVolumeEGLRenderWindow::Render()
{
  this->Initialize();
  if (!this->Internals->HasContext() || !this->Initialized)
  {
    return; // nothing can be drawn: Initialize said why
  }
  this->Superclass::Render();
}

void vtkHybridVolumeEGLRenderWindow::Frame()
{
  // A pbuffer has no front buffer to swap to; the base class blits VTK's framebuffer.
  this->MakeCurrent();
  this->Superclass::Frame();
}

void vtkHybridVolumeEGLRenderWindow::MakeCurrent()
{
  vtkInternals& in = *this->Internals;
  if (in.HasContext() && !in.Lost && in.Api->GetCurrentContext() != in.Context)
  {
    if (!in.Api->MakeCurrent(in.Display.Handle, in.Surface, in.Surface, in.Context))
    {
      const EGLint error = in.Api->GetError();
      if (error == EGL_BAD_DISPLAY || error == EGL_NOT_INITIALIZED)
      {
        in.Lost = true; // at exit: the window is released without its context
        return;
      }
      vtkWarningMacro(<< "eglMakeCurrent failed: " << hv::egl::ErrorName(error));
    }
  }
}

void vtkHybridVolumeEGLRenderWindow::ReleaseCurrent()
{
  vtkInternals& in = *this->Internals;
  if (this->IsCurrent())
  {
    in.Api->MakeCurrent(in.Display.Handle, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool vtkHybridVolumeEGLRenderWindow::IsCurrent()
{
  vtkInternals& in = *this->Internals;
  return in.HasContext() && in.Api->GetCurrentContext() == in.Context;
}

void vtkHybridVolumeEGLRenderWindow::SetSize(int width, int height)
{
  this->Superclass::SetSize(width, height);
  vtkInternals& in = *this->Internals;
  if (in.Surface == EGL_NO_SURFACE)
  {
    return;
  }
  EGLint w = 0, h = 0;
  in.Api->QuerySurface(in.Display.Handle, in.Surface, EGL_WIDTH, &w);
  in.Api->QuerySurface(in.Display.Handle, in.Surface, EGL_HEIGHT, &h);
  if (w == this->Size[0] && h == this->Size[1])
  {
    return;
  }
  // A pbuffer has a fixed size: a new one, the context kept.
  const bool wasCurrent = this->IsCurrent();
  if (wasCurrent)
  {
    in.Api->MakeCurrent(in.Display.Handle, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  in.Api->DestroySurface(in.Display.Handle, in.Surface);
  in.Surface = EGL_NO_SURFACE;
  if (!in.MakeSurface(this->Size[0], this->Size[1]))
  {
    vtkErrorMacro(<< "HybridVolume EGL window: no pbuffer of " << this->Size[0] << "x"
                  << this->Size[1] << " (" << hv::egl::ErrorName(in.Api->GetError()) << ")");
    return;
  }
  if (wasCurrent)
  {
    this->MakeCurrent();
  }
}

int* vtkHybridVolumeEGLRenderWindow::GetScreenSize()
{
  return this->Internals->ScreenSize;
}

void* vtkHybridVolumeEGLRenderWindow::GetGenericDisplayId()
{
  return this->Internals->Display.Handle;
}

void* vtkHybridVolumeEGLRenderWindow::GetGenericContext()
{
  return this->Internals->Context;
}

void* vtkHybridVolumeEGLRenderWindow::GetGenericDrawable()
{
  return this->Internals->Surface;
}

void vtkHybridVolumeEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DeviceIndex: " << this->DeviceIndex << "\n";
  os << indent << "Display: " << this->GetDisplayDescription() << "\n";
  os << indent << "LastError: " << this->Internals->LastError << "\n";
}
