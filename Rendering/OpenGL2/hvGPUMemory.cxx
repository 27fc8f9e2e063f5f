// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvGPUMemory.h"

#include "hvOpenGL.h"

#include <cstring>
#if defined(__unix__)
#include <unistd.h>
#endif

namespace hv
{
long long ReportedGPUMemoryBytes()
{
  // The enums of the two extensions (not in every loader's headers).
  const GLenum dedicatedVideoMemoryNVX = 0x9047; // GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX
  const GLenum textureFreeMemoryATI = 0x87FC;    // GL_TEXTURE_FREE_MEMORY_ATI
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  bool nvx = false, ati = false;
  for (GLint i = 0; i < count; ++i)
  {
    const char* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
    nvx = nvx || (name && std::strcmp(name, "GL_NVX_gpu_memory_info") == 0);
    ati = ati || (name && std::strcmp(name, "GL_ATI_meminfo") == 0);
  }
  GLint kib[4] = { 0, 0, 0, 0 }; // ATI's query fills four values, the first is the pool's free KiB
  if (nvx)
  {
    glGetIntegerv(dedicatedVideoMemoryNVX, kib);
  }
  else if (ati)
  {
    glGetIntegerv(textureFreeMemoryATI, kib);
  }
  if (kib[0] > 0)
  {
    return static_cast<long long>(kib[0]) * 1024;
  }
  // Mesa's software rasterizers keep textures in host memory and report the machine's
  // memory as their video memory (GLX_MESA_query_renderer, which EGL lacks): the same
  // figure, so that a large mesh on llvmpipe is not held to the 128 MiB fallback.
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const bool software = renderer &&
    (std::strncmp(renderer, "llvmpipe", 8) == 0 || std::strncmp(renderer, "softpipe", 8) == 0);
#if defined(__unix__)
  if (software)
  {
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? static_cast<long long>(pages) * pageSize : 0;
  }
#else
  (void)software;
#endif
  return 0;
}
}
