// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a small random grid through the mesh checks and, where they pass,
// through what both renderers prepare from a whole grid (hvFuzzPrepare.h).
#include "hvFuzzPrepare.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const hvfuzz::FuzzMesh mesh = hvfuzz::DecodeMesh(data, size);
  std::string error;
  if (!hv::CheckMesh(mesh.CheckInput(), error))
  {
    // A refusal is the one-line error the command line prints.
    HVFUZZ_CHECK(!error.empty() && error.find('\n') == std::string::npos);
    return 0;
  }
  hvfuzz::PrepareLikeRenderers(mesh);
  return 0;
}
