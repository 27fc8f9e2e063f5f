// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvLinearFit.h
 * @brief How far a cell's point values are from a linear field: the largest residual
 * of their least-squares linear fit over the points.
 *
 * Mean value coordinates reproduce linear fields exactly (linear precision), and so
 * do barycentric face values and the linear sub-samples between them. In a cell
 * whose point values deviate from a linear field by at most d, the scheme's interior
 * samples therefore differ from the linear walk's by at most about 2d (the weights'
 * absolute sum is 1 in convex cells): the walk may skip them there.
 *
 * Plain C++17 + GLM, no VTK, all in double.
 */
#ifndef hvLinearFit_h
#define hvLinearFit_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hv
{
/**
 * The largest |v_i - f(p_i)| over the n points, f the least-squares linear fit of the
 * values v at the points p. Infinity when the points span no volume (no unique fit)
 * or a value is not finite.
 */
inline double LinearFitDeviation(const glm::dvec3* p, const double* v, int n)
{
  if (n < 4)
  {
    return std::numeric_limits<double>::infinity();
  }
  glm::dvec3 c(0.0);
  double mean = 0.0;
  for (int i = 0; i < n; ++i)
  {
    c += p[i];
    mean += v[i];
  }
  c /= n;
  mean /= n;
  if (!std::isfinite(mean))
  {
    return std::numeric_limits<double>::infinity();
  }
  double scale = 0.0;
  for (int i = 0; i < n; ++i)
  {
    scale = std::max(scale, glm::length(p[i] - c));
  }
  if (!(scale > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  // Normal equations of the gradient in coordinates scaled to the cell (conditioned
  // alike for every cell size).
  glm::dmat3 a(0.0);
  glm::dvec3 b(0.0);
  for (int i = 0; i < n; ++i)
  {
    const glm::dvec3 x = (p[i] - c) / scale;
    a += glm::outerProduct(x, x);
    b += x * (v[i] - mean);
  }
  if (!(std::fabs(glm::determinant(a)) > 1e-9 * n * n * n))
  {
    return std::numeric_limits<double>::infinity(); // flat: no volume to fit
  }
  const glm::dvec3 g = glm::inverse(a) * b;
  double deviation = 0.0;
  for (int i = 0; i < n; ++i)
  {
    deviation = std::max(deviation, std::fabs(v[i] - mean - glm::dot(g, (p[i] - c) / scale)));
  }
  return deviation;
}
}

#endif
