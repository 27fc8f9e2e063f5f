// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvParallel.h
 * @brief The core's one hook for threads: the VTK adaptors pass vtkSMPTools in, so
 * that the core stays free of VTK and runs serially in its own tests.
 */
#ifndef hvParallel_h
#define hvParallel_h

#include <functional>

namespace hv
{
/// Runs body(begin, end) over the chunks of [0, n), possibly in parallel (the VTK
/// adaptor passes vtkSMPTools); an empty function runs it in one call.
using ParallelFor =
  std::function<void(long long n, const std::function<void(long long, long long)>& body)>;

/// body over [0, n) through parallelFor, or in one call without one.
inline void RunParallel(
  const ParallelFor& parallelFor, long long n, const std::function<void(long long, long long)>& body)
{
  if (parallelFor)
  {
    parallelFor(n, body);
  }
  else
  {
    body(0, n);
  }
}
}

#endif
