// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvLocalFrame.h
 * @brief The double-precision frame a cell is evaluated in: origin at the
 * centroid, unit size, and (for flat or needle-like cells) unit aspect.
 *
 * Rebasing removes the loss at large offsets (float cannot tell 1e-3 cells apart
 * at 1e6); scaling makes every tolerance relative to the cell; the affine
 * normalisation of flat cells (boundary-layer prisms) keeps float accuracy at
 * aspect 1e-6. Face values (2D barycentrics) and linear precision are affine
 * invariant, so neighbours that use different frames still agree on shared faces;
 * interior values of a normalised cell are the mean value coordinates of the
 * normalised cell, not of the original one.
 */
#ifndef hvLocalFrame_h
#define hvLocalFrame_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace hv
{
/// Cells whose smallest principal extent is below this fraction of the largest
/// are normalised to unit aspect (the others are only scaled, so that their
/// interior values are the plain mean value coordinates VTK computes).
constexpr double kFlatAspect = 0.25;
/// Principal extents below this fraction of the largest are treated as zero:
/// that axis is left unscaled (the cell is degenerate there).
constexpr double kZeroExtent = 1e-12;

/// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations
/// (double, converges to round-off in a few sweeps). Columns of `vectors` are
/// the eigenvectors; det(vectors) = +1.
inline void SymmetricEigen(const glm::dmat3& a, glm::dvec3& values, glm::dmat3& vectors)
{
  double m[3][3];
  double v[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m[i][j] = a[j][i]; // glm is column-major: a[col][row]
    }
  }
  for (int sweep = 0; sweep < 50; ++sweep)
  {
    const double off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
    const double diag = m[0][0] * m[0][0] + m[1][1] * m[1][1] + m[2][2] * m[2][2];
    if (off <= 1e-34 * diag || off == 0.0)
    {
      break;
    }
    for (int p = 0; p < 2; ++p)
    {
      for (int q = p + 1; q < 3; ++q)
      {
        if (m[p][q] == 0.0)
        {
          continue;
        }
        // Rotation that zeroes m[p][q] (Numerical Recipes' stable form).
        const double theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
        const double t =
          (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < 3; ++k)
        {
          const double mkp = m[k][p], mkq = m[k][q];
          m[k][p] = c * mkp - s * mkq;
          m[k][q] = s * mkp + c * mkq;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double mpk = m[p][k], mqk = m[q][k];
          m[p][k] = c * mpk - s * mqk;
          m[q][k] = s * mpk + c * mqk;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    values[i] = m[i][i];
    for (int k = 0; k < 3; ++k)
    {
      vectors[i][k] = v[k][i];
    }
  }
  if (glm::determinant(vectors) < 0)
  {
    vectors[2] = -vectors[2]; // a rotation, so that orientation is kept
  }
}

/// The affine map x_local = toLocal * (x - origin) of one cell.
struct LocalFrame
{
  glm::dvec3 origin{ 0.0 };
  glm::dmat3 toLocal{ 1.0 };
  glm::dmat3 toWorld{ 1.0 }; ///< inverse of toLocal
  double size = 1.0;         ///< world diameter of the points about the origin
  double minAspect = 1.0;    ///< smallest / largest principal extent
  bool normalised = false;   ///< anisotropic normalisation applied
};

/// The mean of n > 0 points.
inline glm::dvec3 VertexCentroid(const glm::dvec3* pts, int n)
{
  glm::dvec3 c(0.0);
  for (int i = 0; i < n; ++i)
  {
    c += pts[i];
  }
  return c / static_cast<double>(n);
}

/// Twice the largest distance of the points from centroid: a cell's diameter, the
/// unit of the sampling step (LocalFrame::size, before its fallback for coincident
/// points).
inline double PointSetDiameter(const glm::dvec3* pts, int n, const glm::dvec3& centroid)
{
  double radius = 0;
  for (int i = 0; i < n; ++i)
  {
    radius = std::max(radius, glm::length(pts[i] - centroid));
  }
  return 2.0 * radius;
}

/// Frame of a point set: centroid origin; isotropic scale by the diameter, or
/// principal axes scaled to unit extent when the set is flatter than kFlatAspect.
inline LocalFrame MakeLocalFrame(const glm::dvec3* pts, int n)
{
  LocalFrame f;
  if (n <= 0)
  {
    return f;
  }
  const glm::dvec3 c = VertexCentroid(pts, n);
  f.origin = c;
  glm::dmat3 cov(0.0);
  for (int i = 0; i < n; ++i)
  {
    const glm::dvec3 d = pts[i] - c;
    cov += glm::outerProduct(d, d);
  }
  f.size = PointSetDiameter(pts, n, c);
  if (!(f.size > 0) || !std::isfinite(f.size))
  {
    f.size = 1.0; // all points coincide: nothing to scale
    return f;
  }
  glm::dvec3 values;
  glm::dmat3 axes;
  SymmetricEigen(cov / (f.size * f.size), values, axes);
  glm::dvec3 extent(0.0);
  for (int k = 0; k < 3; ++k)
  {
    double lo = 0, hi = 0;
    for (int i = 0; i < n; ++i)
    {
      const double s = glm::dot(pts[i] - c, axes[k]);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    extent[k] = hi - lo;
  }
  const double emax = std::max(extent[0], std::max(extent[1], extent[2]));
  const double emin = std::min(extent[0], std::min(extent[1], extent[2]));
  f.minAspect = emax > 0 ? emin / emax : 0.0;
  if (f.minAspect >= kFlatAspect)
  {
    f.toLocal = glm::dmat3(1.0 / f.size);
    f.toWorld = glm::dmat3(f.size);
    return f;
  }
  f.normalised = true;
  glm::dmat3 scale(1.0), unscale(1.0);
  for (int k = 0; k < 3; ++k)
  {
    const double e = extent[k] > kZeroExtent * emax ? extent[k] : emax;
    scale[k][k] = 1.0 / e;
    unscale[k][k] = e;
  }
  f.toLocal = scale * glm::transpose(axes);
  f.toWorld = axes * unscale;
  return f;
}
}

#endif
