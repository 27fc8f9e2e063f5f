// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvFuzzPrepare.h
 * @brief What the renderers do with a grid that passed hv::CheckMesh: read it as
 * ToMeshArrays does (hvVTKMesh.cxx), build the reference renderer's RayMesh, then
 * the GPU mesh of a brick (hvBrickGeometry.cxx BuildBrickGeometry), its eye cells,
 * its boundary shell and its box contact. Aborts where an invariant of the result
 * fails, so that a wrong mesh is a fuzz finding as a crash is.
 */
#ifndef hvFuzzPrepare_h
#define hvFuzzPrepare_h

#include "hvFuzzMesh.h"

namespace hvfuzz
{
/// The grid's 64-bit arrays are read (Points, Offsets, Connectivity, the face stream).
void PrepareLikeRenderers(const FuzzMesh& mesh);

/// Aborts with a message on stderr: a finding for libFuzzer and a failure for the replay.
[[noreturn]] void Fail(const char* what);
}

#define HVFUZZ_CHECK(condition)                                                                    \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      ::hvfuzz::Fail(#condition);                                                                  \
    }                                                                                              \
  } while (false)

#endif
