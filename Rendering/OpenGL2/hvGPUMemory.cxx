// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvGPUMemory.h"

#include "hvOpenGL.h"

#include <cstring>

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
  return kib[0] > 0 ? static_cast<long long>(kib[0]) * 1024 : 0;
}
}
