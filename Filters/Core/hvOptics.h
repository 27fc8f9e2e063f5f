// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The optical model of Documentation/optical-model.md as plain C++: the transfer
// function, both optical models, the extinction conversion and the boundary
// samples. One definition shared by the reference renderer and the tests; the GLSL
// of the OpenGL mapper mirrors it.
#ifndef hvOptics_h
#define hvOptics_h

#include "hvBrush.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace hv
{
/** The most brushes evaluated at every sample (the GLSL's uniform array); with more, the
 *  renderers interpolate the DOI from the points. */
constexpr std::size_t MaxSampleBrushes = 8;

/** A sample's opacity is at most 1 - this, so that its extinction stays finite. */
constexpr double MaxSampleOpacityGap = 1e-6;

/** Where the DOI of a sample comes from (the OpenGL mapper's HV_DOI_MODE). */
enum class DOISource : int
{
  Constant = 0,   // 1 everywhere
  Points = 1,     // a point array, interpolated as the scalar is
  Cells = 2,      // a cell array
  OpacityMap = 3, // the scalar opacity function of the sample's scalar (OpacityDOI)
  Brushes = 4     // the brushes of the sample's scalar (BrushDOI)
};

struct OpticalParameters
{
  enum Model
  {
    EmissionAbsorption,
    Iso
  };
  enum Boundary
  {
    None,
    Silhouette,
    Surface
  };
  Model OpticalModel = EmissionAbsorption;
  double FocusOpacity = 0.8;     // f_alpha
  double ContextOpacity = 0.3;   // c_alpha
  double ContextLuminance = 0.0; // c_l
  Boundary BoundaryMode = Silhouette;
  glm::dvec3 BoundaryColor{ 1.0 };
  double UnitDistance = 1.0; // u
  double WindowMin = 0.0, WindowMax = 1.0;
  // Piecewise linear colour map on the normalised window axis: rows (x, r, g, b).
  std::vector<std::array<double, 4>> ColorMap;
  // With OpacityDOI, the DOI is this function of the scalar at every sample,
  // d = opacity((s - WindowMin) / (WindowMax - WindowMin)) (ParaView's opacity editor):
  // piecewise linear rows (x, d) on the same axis, constant beyond the first and last.
  bool OpacityDOI = false;
  std::vector<std::array<double, 2>> OpacityMap;
  // With BrushDOI, the DOI is the brushes' function of the scalar at every sample
  // (brushes on the rendered array), d = Combine(EvaluateBrush(b, s)).
  bool BrushDOI = false;
  std::vector<Brush> Brushes;
  BrushCombine BrushMode = BrushCombine::Or;
};

/** The opacity map at window position x (unclamped), piecewise linear, constant beyond. */
inline double EvaluateOpacityMap(const std::vector<std::array<double, 2>>& map, double x)
{
  if (map.empty() || std::isnan(x))
  {
    return map.empty() ? 1.0 : 0.0;
  }
  if (x <= map.front()[0])
  {
    return map.front()[1];
  }
  for (std::size_t i = 1; i < map.size(); ++i)
  {
    if (x <= map[i][0])
    {
      const auto& a = map[i - 1];
      const auto& b = map[i];
      return b[0] > a[0] ? a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1]) : b[1];
    }
  }
  return map.back()[1];
}

/** tf(x) for x in [0,1], piecewise linear through the control points (constant beyond). */
inline glm::dvec3 EvaluateColorMap(const std::vector<std::array<double, 4>>& map, double x)
{
  if (map.empty())
  {
    return glm::dvec3(x);
  }
  if (x <= map.front()[0])
  {
    return { map.front()[1], map.front()[2], map.front()[3] };
  }
  for (std::size_t i = 1; i < map.size(); ++i)
  {
    if (x <= map[i][0])
    {
      const auto& a = map[i - 1];
      const auto& b = map[i];
      const double f = (x - a[0]) / (b[0] - a[0]);
      return { a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), a[3] + f * (b[3] - a[3]) };
    }
  }
  return { map.back()[1], map.back()[2], map.back()[3] };
}

/** Extinction sigma and colour c at a point with scalar s and DOI d. NaN s is transparent. */
inline void EvaluateOptics(
  const OpticalParameters& p, double s, double d, double& sigma, glm::dvec3& c)
{
  if (std::isnan(s))
  {
    sigma = 0.0;
    c = glm::dvec3(0.0);
    return;
  }
  const double x = (s - p.WindowMin) / (p.WindowMax - p.WindowMin);
  if (p.OpacityDOI)
  {
    d = EvaluateOpacityMap(p.OpacityMap, x);
  }
  else if (p.BrushDOI)
  {
    double values[MaxSampleBrushes];
    const std::size_t n = std::min<std::size_t>(p.Brushes.size(), MaxSampleBrushes);
    for (std::size_t i = 0; i < n; ++i)
    {
      values[i] = EvaluateBrush(p.Brushes[i], s);
    }
    d = CombineBrushes(values, n, p.BrushMode);
  }
  d = std::isnan(d) ? 0.0 : std::min(1.0, std::max(0.0, d));
  const double v = std::min(1.0, std::max(0.0, x));
  const glm::dvec3 tf = EvaluateColorMap(p.ColorMap, v);
  double weight = d; // eq. 5-6: a = d f_alpha, c = d tf + (1 - d) c_l
  if (p.OpticalModel == OpticalParameters::Iso)
  {
    // eq. 7-9: lambda = d * t01(v), t01(v) = max(0, 1 - |2v - 1|)
    weight = d * std::max(0.0, 1.0 - std::abs(2.0 * v - 1.0));
  }
  const double a = weight * p.FocusOpacity;
  c = weight * tf + (1.0 - weight) * glm::dvec3(p.ContextLuminance);
  sigma = -std::log(1.0 - std::min(a, 1.0 - MaxSampleOpacityGap)) / p.UnitDistance;
}

/**
 * Opacity and colour of a boundary sample; n the unit face normal, v the unit view
 * (ray) direction. Returns false when the boundary mode draws nothing.
 */
inline bool EvaluateBoundary(const OpticalParameters& p, const glm::dvec3& n, const glm::dvec3& v,
  double& alpha, glm::dvec3& c)
{
  const double nv = std::min(1.0, std::abs(glm::dot(n, v)));
  switch (p.BoundaryMode)
  {
    case OpticalParameters::Silhouette:
      alpha = std::pow(1.0 - nv, 4.0) * p.ContextOpacity;
      c = p.BoundaryColor;
      return true;
    case OpticalParameters::Surface:
      alpha = p.ContextOpacity;
      c = p.BoundaryColor * (0.2 + 0.8 * nv);
      return true;
    default:
      return false;
  }
}

/** Front-to-back, premultiplied: C += (1 - A) alpha c, A += (1 - A) alpha. */
struct Accumulator
{
  glm::dvec3 C{ 0.0 };
  double A = 0.0;
  void Add(double alpha, const glm::dvec3& c)
  {
    const double w = (1.0 - this->A) * alpha;
    this->C += w * c;
    this->A += w;
  }
  bool Opaque() const { return this->A > 1.0 - 1e-9; }
};
}

#endif
