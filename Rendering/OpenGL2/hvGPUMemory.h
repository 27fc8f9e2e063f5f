// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The GPU memory the OpenGL driver reports, for the automatic texture budget
// (Filters/Core/hvBrickBudget.h AutomaticTextureBudget). VTK has no such query: NVIDIA's
// GL_NVX_gpu_memory_info (dedicated video memory) or AMD's GL_ATI_meminfo (free texture
// memory), or the host's memory for Mesa's software rasterizers. Private to
// HybridVolume::RenderingOpenGL2.
#ifndef hvGPUMemory_h
#define hvGPUMemory_h

namespace hv
{
/// Bytes reported by the current context's driver; for Mesa's llvmpipe and softpipe,
/// whose textures live in host memory, the machine's physical memory (what Mesa reports
/// as their video memory); 0 where the driver tells nothing (Intel, for one). Needs a
/// current OpenGL 3.2+ context.
long long ReportedGPUMemoryBytes();
}

#endif
