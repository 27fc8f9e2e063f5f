// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// EGL without X: the library loaded at run time (so that a machine without libEGL
// gets a one-line error instead of a loader failure), its devices, and displays
// shared between windows. VTK 9.2 as Debian builds it has no EGL window, hence ours.
#ifndef hvEGL_h
#define hvEGL_h

#include <EGL/egl.h>

#include <string>
#include <vector>

namespace hv
{
namespace egl
{
// The EGL entry points the window uses, from libEGL.so.1 (glvnd or a vendor's).
struct Api
{
  PFNEGLGETERRORPROC GetError = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
  PFNEGLQUERYSURFACEPROC QuerySurface = nullptr;
  // Extensions (null where absent): devices and platform displays.
  void* QueryDevices = nullptr;       // eglQueryDevicesEXT
  void* QueryDeviceString = nullptr;  // eglQueryDeviceStringEXT
  void* GetPlatformDisplay = nullptr; // eglGetPlatformDisplayEXT
};

// The loaded API, or null with `error` set to one line saying what is missing.
const Api* Load(std::string& error);

// A display made for one device index (-1: the surfaceless platform), initialized,
// with OpenGL bound. Displays are shared: Acquire counts users, Release terminates
// the display with its last user (Mesa returns one EGLDisplay per device).
struct Display
{
  EGLDisplay Handle = EGL_NO_DISPLAY;
  int Device = -2; // -2: none, -1: surfaceless, >= 0: eglQueryDevicesEXT index
  std::string Description;
};

// The EGL devices, a line each ("0: EGL_MESA_device_software ..."), empty without
// EGL_EXT_device_enumeration.
std::vector<std::string> DeviceDescriptions(const Api& api);

// The displays to try, in order: the requested device alone (>= 0), the surfaceless
// platform alone (-2), or (-1) every device and then the surfaceless platform (-1 in
// the list).
std::vector<int> Candidates(const Api& api, int requestedDevice);

// Opens one candidate: its display, initialized, with the OpenGL API bound. Errors
// are one line.
bool AcquireDisplay(const Api& api, int candidate, Display& out, std::string& error);
void ReleaseDisplay(const Api& api, Display& display);

// "EGL_BAD_MATCH (0x3009)" for an eglGetError code.
std::string ErrorName(EGLint code);
}
}

#endif
