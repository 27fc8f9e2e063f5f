/* SPDX-FileCopyrightText: 2026 HybridVolume developers
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * glxewInit for GLEW built for GLX only (VTK 9.2 links the system GLEW). glewInit
 * loads the OpenGL entry points, then calls glxewInit, which fails with
 * GLEW_ERROR_NO_GLX_DISPLAY when the current context is EGL's, and VTK's windows take
 * that as fatal. Our EGL window avoids it itself; ParaView's own windows sharing its
 * context (vtkGenericOpenGLRenderWindow) cannot, so hv-pvbatch and hv-pvpython preload
 * this library: its glxewInit runs GLEW's and reports success for that one error
 * while an EGL context is current. Nothing changes under GLX.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stddef.h>
#include <string.h>

typedef unsigned int GLenum;
enum
{
  hvGLEW_OK = 0,
  hvGLEW_ERROR_NO_GLX_DISPLAY = 4
};
typedef GLenum (*hvGlxewInitFn)(void);
typedef void* (*hvEglGetCurrentContextFn)(void);

GLenum glxewInit(void);

static int hvFindGLEW(struct dl_phdr_info* info, size_t size, void* data)
{
  (void)size;
  if (info->dlpi_name && strstr(info->dlpi_name, "libGLEW"))
  {
    *(const char**)data = info->dlpi_name;
    return 1;
  }
  return 0;
}

/* GLEW's own glxewInit: the next definition after this library, or, where this
 * library was loaded after GLEW, the one in libGLEW itself. */
static hvGlxewInitFn hvRealGlxewInit(void)
{
  hvGlxewInitFn real = (hvGlxewInitFn)dlsym(RTLD_NEXT, "glxewInit");
  if (real && real != &glxewInit)
  {
    return real;
  }
  const char* path = NULL;
  dl_iterate_phdr(hvFindGLEW, &path);
  if (!path)
  {
    return NULL;
  }
  void* glew = dlopen(path, RTLD_LAZY | RTLD_NOLOAD);
  real = glew ? (hvGlxewInitFn)dlsym(glew, "glxewInit") : NULL;
  return real != &glxewInit ? real : NULL;
}

__attribute__((visibility("default"))) GLenum glxewInit(void)
{
  static hvGlxewInitFn real = NULL;
  if (!real)
  {
    real = hvRealGlxewInit();
  }
  const GLenum result = real ? real() : hvGLEW_ERROR_NO_GLX_DISPLAY;
  if (result == hvGLEW_ERROR_NO_GLX_DISPLAY)
  {
    hvEglGetCurrentContextFn current =
      (hvEglGetCurrentContextFn)dlsym(RTLD_DEFAULT, "eglGetCurrentContext");
    if (current && current())
    {
      return hvGLEW_OK;
    }
  }
  return result;
}
