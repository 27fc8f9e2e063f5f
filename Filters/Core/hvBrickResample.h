// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvBrickResample.h
 * @brief Numerics of the on-demand resampling of a brick onto a regular grid
 * (Muigg et al. 2007, section 3.5): the grid resolution, the Gaussian splat
 * footprint of a cell, and a point-in-cell test. Plain C++17 + GLM, no VTK.
 *
 * Grid: every axis has a power-of-two number of voxels; the longest brick axis
 * gets the smallest power of two >= cbrt(n cells) (times a scale factor), the
 * others proportionally (rounded up to a power of two, at least 2). Values live at
 * voxel centres: lo + (i + 1/2) h.
 *
 * Splat: each cell adds its mean vertex value at its vertex centroid c with the
 * weight exp(-1/2 sum_a ((x_a - c_a) / sigma_a)^2) to every voxel centre x with
 * |x_a - c_a| <= R_a, where R_a = max(half the cell's extent on axis a, h_a) and
 * sigma_a = R_a / 2; a voxel's value is the weighted mean. Because R_a >= h_a, a
 * cell smaller than a voxel still reaches the 8 voxel centres around it; because
 * R_a covers the cell's bounding box, every voxel centre inside a cell gets weight.
 */
#ifndef hvBrickResample_h
#define hvBrickResample_h

#include "hvConvexClip.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace hv
{
inline int NextPowerOfTwo(double x)
{
  int p = 1;
  while (p < x && p < (1 << 30))
  {
    p <<= 1;
  }
  return p;
}

/// Voxel counts per axis for a brick of `ncells` cells and extents e.
inline void ResampleResolution(long long ncells, const double e[3], double scale, int dims[3])
{
  // cbrt of a perfect cube may round just above the integer: trim by 1e-9.
  const double target = std::max(1.0, scale * std::cbrt(static_cast<double>(std::max(1LL, ncells))) - 1e-9);
  const int longest = std::max(2, NextPowerOfTwo(target));
  const double emax = std::max({ e[0], e[1], e[2] });
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = emax > 0 ? std::max(2, NextPowerOfTwo(longest * e[a] / emax - 1e-9)) : 2;
  }
}

/// Splat footprint of a cell: centre, per-axis support half-width R and sigma.
struct SplatFootprint
{
  glm::dvec3 centre;
  glm::dvec3 radius;
  glm::dvec3 sigma;
};

inline SplatFootprint MakeFootprint(const glm::dvec3& centre, const glm::dvec3& lo, const glm::dvec3& hi,
  const glm::dvec3& voxel)
{
  SplatFootprint f;
  f.centre = centre;
  for (int a = 0; a < 3; ++a)
  {
    f.radius[a] = std::max(0.5 * (hi[a] - lo[a]), voxel[a]);
    f.sigma[a] = 0.5 * f.radius[a];
  }
  return f;
}

inline double SplatWeight(const SplatFootprint& f, const glm::dvec3& x)
{
  const glm::dvec3 d = (x - f.centre) / f.sigma;
  return std::exp(-0.5 * glm::dot(d, d));
}

/**
 * Point-in-cell test on the cell's closed surface: x is inside if it lies in one of
 * the tetrahedra (centroid, triangle), which is exact for cells star-shaped about
 * their vertex centroid (every valid linear cell). tol is relative to the cell's
 * size (points within tol * size of the surface count as inside).
 */
inline bool InsideCell(const CellSurface& s, const glm::dvec3& centroid, double size, const glm::dvec3& x,
  double tol = 1e-9)
{
  const double eps = tol * size * size * size;
  for (const auto& t : s.triangles)
  {
    const glm::dvec3 a = s.points[t[0]] - x, b = s.points[t[1]] - x, c = s.points[t[2]] - x;
    const glm::dvec3 o = centroid - x;
    // Signed volumes of the four sub-tets (x replaces one vertex each) share the
    // sign of the tet's volume when x is inside: outward triangle => the tet
    // (o, a, b, c) has negative orientation det(a-o, b-o, c-o) < 0 with o inside.
    const double v0 = glm::dot(a, glm::cross(b, c));  // x on the inner side of the triangle: >= 0
    if (v0 < -eps)
    {
      continue;
    }
    const double v1 = glm::dot(o, glm::cross(b, a)); // side faces of the cone from o
    const double v2 = glm::dot(o, glm::cross(c, b));
    const double v3 = glm::dot(o, glm::cross(a, c));
    if (v1 >= -eps && v2 >= -eps && v3 >= -eps)
    {
      return true;
    }
  }
  return false;
}
}

#endif
