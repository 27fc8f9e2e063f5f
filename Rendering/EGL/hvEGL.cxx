// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvEGL.h"

#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstdlib>

#include <map>
#include <mutex>
#include <sstream>

namespace hv
{
namespace egl
{
namespace
{
// EGL_MESA_platform_surfaceless: not in every eglext.h.
constexpr EGLenum PlatformSurfaceless = 0x31DD;
constexpr EGLenum PlatformDevice = 0x313F; // EGL_PLATFORM_DEVICE_EXT

using QueryDevicesFn = EGLBoolean (*)(EGLint, void**, EGLint*);
using QueryDeviceStringFn = const char* (*)(void*, EGLint);
using GetPlatformDisplayFn = EGLDisplay (*)(EGLenum, void*, const EGLint*);

// Both outlive static destruction (never freed): windows held by other libraries'
// statics (ParaView's process window) are released after ours would be destroyed.
std::mutex& DisplayMutex()
{
  static auto* m = new std::mutex;
  return *m;
}

// Users of each initialized display: eglTerminate with the last one only, since
// two windows on one device share the EGLDisplay.
std::map<EGLDisplay, int>& DisplayUsers()
{
  static auto* users = new std::map<EGLDisplay, int>;
  return *users;
}

bool HasExtension(const char* list, const char* name)
{
  if (!list)
  {
    return false;
  }
  const std::string all = std::string(" ") + list + " ";
  return all.find(std::string(" ") + name + " ") != std::string::npos;
}

std::vector<void*> QueryDeviceHandles(const Api& api)
{
  std::vector<void*> devices;
  auto query = reinterpret_cast<QueryDevicesFn>(api.QueryDevices);
  EGLint count = 0;
  if (!query || !query(0, nullptr, &count) || count <= 0)
  {
    return devices;
  }
  devices.resize(count);
  if (!query(count, devices.data(), &count))
  {
    devices.clear();
  }
  devices.resize(count > 0 ? count : 0);
  return devices;
}
}

const Api* Load(std::string& error)
{
  static Api api;
  static std::string loadError;
  static std::once_flag once;
  std::call_once(once,
    []
    {
      // glvnd's dispatcher by default: it finds the vendor (Mesa, NVIDIA) by its JSON.
      // HYBRIDVOLUME_EGL_LIBRARY names another (a vendor's libEGL without glvnd).
      const char* requested = std::getenv("HYBRIDVOLUME_EGL_LIBRARY");
      const std::string name = requested && *requested ? requested : "libEGL.so.1";
      void* lib = dlopen(name.c_str(), RTLD_NOW | RTLD_GLOBAL);
      if (!lib)
      {
        const char* why = dlerror();
        loadError = "the EGL library " + name + " could not be loaded (" +
          (why ? why : "unknown reason") +
          "); install libegl1 and a vendor library (libegl-mesa0), or render through X "
          "(HYBRIDVOLUME_OPENGL_WINDOW=x with a DISPLAY)";
        return;
      }
      bool complete = true;
      auto get = [lib, &complete](const char* name)
      {
        void* f = dlsym(lib, name);
        complete = complete && f;
        return f;
      };
      api.GetError = reinterpret_cast<PFNEGLGETERRORPROC>(get("eglGetError"));
      api.QueryString = reinterpret_cast<PFNEGLQUERYSTRINGPROC>(get("eglQueryString"));
      api.GetProcAddress = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(get("eglGetProcAddress"));
      api.Initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(get("eglInitialize"));
      api.Terminate = reinterpret_cast<PFNEGLTERMINATEPROC>(get("eglTerminate"));
      api.BindAPI = reinterpret_cast<PFNEGLBINDAPIPROC>(get("eglBindAPI"));
      api.ChooseConfig = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(get("eglChooseConfig"));
      api.CreateContext = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(get("eglCreateContext"));
      api.DestroyContext = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(get("eglDestroyContext"));
      api.CreatePbufferSurface =
        reinterpret_cast<PFNEGLCREATEPBUFFERSURFACEPROC>(get("eglCreatePbufferSurface"));
      api.DestroySurface = reinterpret_cast<PFNEGLDESTROYSURFACEPROC>(get("eglDestroySurface"));
      api.MakeCurrent = reinterpret_cast<PFNEGLMAKECURRENTPROC>(get("eglMakeCurrent"));
      api.GetCurrentContext =
        reinterpret_cast<PFNEGLGETCURRENTCONTEXTPROC>(get("eglGetCurrentContext"));
      api.QuerySurface = reinterpret_cast<PFNEGLQUERYSURFACEPROC>(get("eglQuerySurface"));
      if (!complete)
      {
        loadError = name + " lacks EGL 1.4 entry points; it is not a usable EGL library";
        return;
      }
      const char* clientExtensions = api.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
      if (HasExtension(clientExtensions, "EGL_EXT_platform_base"))
      {
        api.GetPlatformDisplay =
          reinterpret_cast<void*>(api.GetProcAddress("eglGetPlatformDisplayEXT"));
      }
      if (HasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
        HasExtension(clientExtensions, "EGL_EXT_device_base"))
      {
        api.QueryDevices = reinterpret_cast<void*>(api.GetProcAddress("eglQueryDevicesEXT"));
      }
      if (HasExtension(clientExtensions, "EGL_EXT_device_query") ||
        HasExtension(clientExtensions, "EGL_EXT_device_base"))
      {
        api.QueryDeviceString =
          reinterpret_cast<void*>(api.GetProcAddress("eglQueryDeviceStringEXT"));
      }
    });
  error = loadError;
  return loadError.empty() ? &api : nullptr;
}

std::vector<std::string> DeviceDescriptions(const Api& api)
{
  std::vector<std::string> lines;
  const std::vector<void*> devices = QueryDeviceHandles(api);
  auto queryString = reinterpret_cast<QueryDeviceStringFn>(api.QueryDeviceString);
  for (size_t i = 0; i < devices.size(); ++i)
  {
    std::ostringstream line;
    line << i << ":";
    const char* extensions = queryString ? queryString(devices[i], EGL_EXTENSIONS) : nullptr;
    line << " " << (extensions && *extensions ? extensions : "(no device extensions)");
    lines.push_back(line.str());
  }
  return lines;
}

std::vector<int> Candidates(const Api& api, int requestedDevice)
{
  if (requestedDevice >= 0)
  {
    return { requestedDevice };
  }
  if (requestedDevice == -2)
  {
    return { -1 };
  }
  std::vector<int> order;
  const int count = static_cast<int>(QueryDeviceHandles(api).size());
  for (int i = 0; i < count; ++i)
  {
    order.push_back(i);
  }
  order.push_back(-1);
  return order;
}

bool AcquireDisplay(const Api& api, int candidate, Display& out, std::string& error)
{
  auto getPlatformDisplay = reinterpret_cast<GetPlatformDisplayFn>(api.GetPlatformDisplay);
  EGLDisplay display = EGL_NO_DISPLAY;
  std::ostringstream what;
  if (candidate >= 0)
  {
    const std::vector<void*> devices = QueryDeviceHandles(api);
    if (candidate >= static_cast<int>(devices.size()))
    {
      what << "EGL device " << candidate << " does not exist (";
      if (!api.QueryDevices)
      {
        what << "this EGL cannot list devices: no EGL_EXT_device_enumeration)";
      }
      else
      {
        what << devices.size() << (devices.size() == 1 ? " EGL device" : " EGL devices")
             << " here)";
      }
      error = what.str();
      return false;
    }
    if (getPlatformDisplay)
    {
      display = getPlatformDisplay(PlatformDevice, devices[candidate], nullptr);
    }
    what << "EGL device " << candidate;
  }
  else
  {
    if (getPlatformDisplay)
    {
      display = getPlatformDisplay(PlatformSurfaceless, EGL_DEFAULT_DISPLAY, nullptr);
    }
    what << "the EGL surfaceless platform";
  }
  if (display == EGL_NO_DISPLAY)
  {
    error = what.str() + " gives no display (" + ErrorName(api.GetError()) + ")";
    return false;
  }
  EGLint major = 0, minor = 0;
  {
    std::lock_guard<std::mutex> lock(DisplayMutex());
    if (!api.Initialize(display, &major, &minor))
    {
      error = what.str() + " could not be initialized (" + ErrorName(api.GetError()) + ")";
      return false;
    }
    ++DisplayUsers()[display];
  }
  if (major == 1 && minor < 4)
  {
    error = what.str() + " has EGL " + std::to_string(major) + "." + std::to_string(minor) +
      ": desktop OpenGL needs EGL 1.4";
    out.Handle = display;
    ReleaseDisplay(api, out);
    return false;
  }
  api.BindAPI(EGL_OPENGL_API);
  out.Handle = display;
  out.Device = candidate;
  const char* vendor = api.QueryString(display, EGL_VENDOR);
  out.Description = what.str() + " (EGL " + std::to_string(major) + "." + std::to_string(minor) +
    ", " + (vendor ? vendor : "unknown vendor") + ")";
  return true;
}

void ReleaseDisplay(const Api& api, Display& display)
{
  if (display.Handle == EGL_NO_DISPLAY)
  {
    return;
  }
  std::lock_guard<std::mutex> lock(DisplayMutex());
  auto& users = DisplayUsers();
  auto it = users.find(display.Handle);
  if (it != users.end() && --it->second == 0)
  {
    users.erase(it);
    api.Terminate(display.Handle);
  }
  display = Display();
}

std::string ErrorName(EGLint code)
{
  static const std::map<EGLint, const char*> names = { { EGL_SUCCESS, "EGL_SUCCESS" },
    { EGL_NOT_INITIALIZED, "EGL_NOT_INITIALIZED" }, { EGL_BAD_ACCESS, "EGL_BAD_ACCESS" },
    { EGL_BAD_ALLOC, "EGL_BAD_ALLOC" }, { EGL_BAD_ATTRIBUTE, "EGL_BAD_ATTRIBUTE" },
    { EGL_BAD_CONFIG, "EGL_BAD_CONFIG" }, { EGL_BAD_CONTEXT, "EGL_BAD_CONTEXT" },
    { EGL_BAD_CURRENT_SURFACE, "EGL_BAD_CURRENT_SURFACE" }, { EGL_BAD_DISPLAY, "EGL_BAD_DISPLAY" },
    { EGL_BAD_MATCH, "EGL_BAD_MATCH" }, { EGL_BAD_NATIVE_PIXMAP, "EGL_BAD_NATIVE_PIXMAP" },
    { EGL_BAD_NATIVE_WINDOW, "EGL_BAD_NATIVE_WINDOW" }, { EGL_BAD_PARAMETER, "EGL_BAD_PARAMETER" },
    { EGL_BAD_SURFACE, "EGL_BAD_SURFACE" }, { EGL_CONTEXT_LOST, "EGL_CONTEXT_LOST" } };
  std::ostringstream s;
  auto it = names.find(code);
  s << (it != names.end() ? it->second : "EGL error") << " (0x" << std::hex << code << ")";
  return s.str();
}
}
}
