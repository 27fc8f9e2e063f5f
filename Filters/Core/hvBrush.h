// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Smooth brushes of the degree of interest (DOI), as defined in
// Documentation/scene-files.md. Plain C++ so that the CPU reference renderer, the
// DOI filter and the unit tests share exactly one definition.
#ifndef hvBrush_h
#define hvBrush_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace hv
{
struct Brush
{
  double Low = 0.0;
  double High = 1.0;
  double Smooth = 0.0; // distance over which the DOI falls from 1 to 0 outside [Low, High]
  bool Negate = false;
};

enum class BrushCombine
{
  Or, // fuzzy OR: max
  And // fuzzy AND: min
};

/** DOI of one brush at value v. NaN values get 0 (no interest) so they stay transparent. */
inline double EvaluateBrush(const Brush& b, double v)
{
  if (std::isnan(v))
  {
    return 0.0;
  }
  double d = 1.0;
  const double distance = v < b.Low ? b.Low - v : (v > b.High ? v - b.High : 0.0);
  if (distance > 0.0)
  {
    if (!(b.Smooth > 0.0))
    {
      d = 0.0; // smooth 0 is a sharp box
    }
    else
    {
      const double t = distance / b.Smooth;
      d = t >= 1.0 ? 0.0 : 1.0 - (3.0 * t * t - 2.0 * t * t * t);
    }
  }
  return b.Negate ? 1.0 - d : d;
}

/** Combines per-brush values; an empty list means "everything is of interest". */
inline double CombineBrushes(const double* values, std::size_t n, BrushCombine mode)
{
  if (n == 0)
  {
    return 1.0;
  }
  double d = values[0];
  for (std::size_t i = 1; i < n; ++i)
  {
    d = mode == BrushCombine::Or ? std::max(d, values[i]) : std::min(d, values[i]);
  }
  return d;
}

/** A DOI value from any source, clamped to [0,1]; NaN becomes 0. */
inline double ClampDOI(double d)
{
  return std::isnan(d) ? 0.0 : std::min(1.0, std::max(0.0, d));
}
}

#endif
