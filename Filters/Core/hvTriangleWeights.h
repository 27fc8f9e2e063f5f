// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvTriangleWeights.h
 * @brief Exact 2D barycentric weights on a face triangle, and the fallback used
 * where no interpolant exists (degenerate cells): the weights of the closest
 * point of the closest triangle, or of the nearest vertex.
 */
#ifndef hvTriangleWeights_h
#define hvTriangleWeights_h

#include "hvPreparedCell.h"

#include <cmath>
#include <limits>

namespace hv
{
/// Barycentrics of the projection of x onto the triangle's plane (they sum to 1;
/// negative outside the triangle). Affine invariant, hence the same in every frame.
template <typename Real>
void TriangleBarycentrics(const TriangleFrame<Real>& f, const glm::vec<3, Real>& x, Real b[3])
{
  for (int k = 0; k < 3; ++k)
  {
    b[k] = glm::dot(f.grad[k], x) + f.grad0[k];
  }
  const Real s = b[0] + b[1] + b[2]; // 1 up to round-off: renormalise for partition of unity
  for (int k = 0; k < 3; ++k)
  {
    b[k] /= s;
  }
}

/// Weights (size npts, zero off the triangle) of x on triangle `triangle`: the exact
/// 2D barycentrics of its projection. Returns false for a bad triangle index.
template <typename Real>
bool TriangleWeights(const PreparedCell<Real>& c, int triangle, const glm::vec<3, Real>& x, Real* w)
{
  const int n = static_cast<int>(c.points.size());
  for (int i = 0; i < n; ++i)
  {
    w[i] = Real(0);
  }
  if (triangle < 0 || triangle >= static_cast<int>(c.triangles.size()))
  {
    return false;
  }
  Real b[3];
  TriangleBarycentrics(c.frames[triangle], x, b);
  for (int k = 0; k < 3; ++k)
  {
    w[c.triangles[triangle].v[k]] += b[k];
  }
  return true;
}

namespace detail
{
/// Closest point of segment [a, b] to x, as the parameter along it.
template <typename Real>
Real SegmentParameter(
  const glm::vec<3, Real>& a, const glm::vec<3, Real>& b, const glm::vec<3, Real>& x)
{
  const glm::vec<3, Real> d = b - a;
  const Real dd = glm::dot(d, d);
  if (!(dd > Real(0)))
  {
    return Real(0);
  }
  return glm::clamp(glm::dot(x - a, d) / dd, Real(0), Real(1));
}
}

/**
 * Fallback weights, always finite and summing to 1: the barycentrics of the
 * point of the cell's boundary triangles closest to x (so a degenerate cell still
 * shows its face values on its faces); the nearest vertex if there are no
 * triangles. Returns false (callers pass that on: "no sensible value").
 */
template <typename Real>
bool FallbackWeights(const PreparedCell<Real>& c, const glm::vec<3, Real>& x, Real* w)
{
  using Vec3 = glm::vec<3, Real>;
  const int n = static_cast<int>(c.points.size());
  for (int i = 0; i < n; ++i)
  {
    w[i] = Real(0);
  }
  if (n == 0)
  {
    return false;
  }
  Real best = std::numeric_limits<Real>::max();
  int bestTri = -1;
  Real bestB[3] = { 1, 0, 0 };
  for (size_t t = 0; t < c.triangles.size(); ++t)
  {
    const TriangleFrame<Real>& f = c.frames[t];
    const int* v = c.triangles[t].v;
    Real b[3];
    TriangleBarycentrics(f, x, b);
    Real d2;
    if (b[0] >= 0 && b[1] >= 0 && b[2] >= 0)
    {
      const Real h = glm::dot(f.normal, x) - f.offset;
      d2 = h * h;
    }
    else
    {
      // Outside the triangle: the closest point lies on one of its edges.
      d2 = std::numeric_limits<Real>::max();
      Real eb[3] = { 1, 0, 0 };
      for (int k = 0; k < 3; ++k)
      {
        const Vec3& a = c.points[v[(k + 1) % 3]];
        const Vec3& e = c.points[v[(k + 2) % 3]];
        const Real s = detail::SegmentParameter(a, e, x);
        const Vec3 p = a + s * (e - a);
        const Real dk = glm::dot(x - p, x - p);
        if (dk < d2)
        {
          d2 = dk;
          eb[k] = 0;
          eb[(k + 1) % 3] = 1 - s;
          eb[(k + 2) % 3] = s;
        }
      }
      b[0] = eb[0];
      b[1] = eb[1];
      b[2] = eb[2];
    }
    if (d2 < best)
    {
      best = d2;
      bestTri = static_cast<int>(t);
      bestB[0] = b[0];
      bestB[1] = b[1];
      bestB[2] = b[2];
    }
  }
  if (bestTri >= 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      w[c.triangles[bestTri].v[k]] += bestB[k];
    }
    return false;
  }
  int nearest = 0;
  Real dn = std::numeric_limits<Real>::max();
  for (int i = 0; i < n; ++i)
  {
    const Real d2 = glm::dot(x - c.points[i], x - c.points[i]);
    if (d2 < dn)
    {
      dn = d2;
      nearest = i;
    }
  }
  w[nearest] = Real(1);
  return false;
}
}

#endif
