// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvShapeFunctions.h
 * @brief VTK's isoparametric shape functions of voxels, hexahedra, wedges and
 * pyramids (vtkHexahedron/vtkVoxel/vtkWedge/vtkPyramid::InterpolationFunctions
 * and InterpolationDerivs), and the same maps as monomial coefficients.
 *
 * All four maps x(r,s,t) = sum_i p_i sf_i(r,s,t) lie in the span of the monomials
 * 1, r, s, t, rs, st, rt, rst, so each cell's map is stored once (in double on the
 * CPU, see PrepareCell) as 8 coefficient vectors; Newton then costs a few
 * multiply-adds per step instead of 3 n shape-function products.
 */
#ifndef hvShapeFunctions_h
#define hvShapeFunctions_h

#include "hvCellTypes.h"

#include <glm/glm.hpp>

namespace hv
{
/// Shape functions and their r, s, t derivatives (VTK's InterpolationFunctions /
/// InterpolationDerivs layout: derivs[0..n) d/dr, [n..2n) d/ds, [2n..3n) d/dt).
/// Returns the number of points, 0 for types without shape functions here.
template <typename Real>
int ShapeFunctions(int type, const Real pc[3], Real* sf, Real* derivs = nullptr)
{
  const Real r = pc[0], s = pc[1], t = pc[2];
  const Real rm = 1 - r, sm = 1 - s, tm = 1 - t;
  switch (type)
  {
    case Hexahedron:
    case Voxel:
    {
      // Voxel points are hexahedron points 0 1 3 2 4 5 7 6.
      static const int hexToVoxel[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
      const int* m = hexToVoxel;
      static const int identity[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
      if (type == Hexahedron)
      {
        m = identity;
      }
      const Real f[8] = { rm * sm * tm, r * sm * tm, r * s * tm, rm * s * tm, rm * sm * t,
        r * sm * t, r * s * t, rm * s * t };
      for (int i = 0; i < 8; ++i)
      {
        sf[m[i]] = f[i];
      }
      if (derivs)
      {
        const Real dr[8] = { -sm * tm, sm * tm, s * tm, -s * tm, -sm * t, sm * t, s * t, -s * t };
        const Real ds[8] = { -rm * tm, -r * tm, r * tm, rm * tm, -rm * t, -r * t, r * t, rm * t };
        const Real dt[8] = { -rm * sm, -r * sm, -r * s, -rm * s, rm * sm, r * sm, r * s, rm * s };
        for (int i = 0; i < 8; ++i)
        {
          derivs[m[i]] = dr[i];
          derivs[8 + m[i]] = ds[i];
          derivs[16 + m[i]] = dt[i];
        }
      }
      return 8;
    }
    case Wedge:
    {
      const Real u = 1 - r - s;
      sf[0] = u * tm;
      sf[1] = r * tm;
      sf[2] = s * tm;
      sf[3] = u * t;
      sf[4] = r * t;
      sf[5] = s * t;
      if (derivs)
      {
        const Real d[18] = { -tm, tm, 0, -t, t, 0, -tm, 0, tm, -t, 0, t, -u, -r, -s, u, r, s };
        for (int i = 0; i < 18; ++i)
        {
          derivs[i] = d[i];
        }
      }
      return 6;
    }
    case Pyramid:
    {
      sf[0] = rm * sm * tm;
      sf[1] = r * sm * tm;
      sf[2] = r * s * tm;
      sf[3] = rm * s * tm;
      sf[4] = t;
      if (derivs)
      {
        const Real d[15] = { -sm * tm, sm * tm, s * tm, -s * tm, 0, -rm * tm, -r * tm, r * tm,
          rm * tm, 0, -rm * sm, -r * sm, -r * s, -rm * s, 1 };
        for (int i = 0; i < 15; ++i)
        {
          derivs[i] = d[i];
        }
      }
      return 5;
    }
    default:
      return 0;
  }
}

/// Coefficients of x(r,s,t) = c0 + c1 r + c2 s + c3 t + c4 rs + c5 st + c6 rt + c7 rst
/// for a cell of the given type with points q (VTK order). Returns false for
/// types without shape functions. The coefficients follow from the values at the
/// 8 corners of the parametric unit cube (Moebius inversion), where every one of
/// these polynomial maps is defined (wedges extended beyond r + s = 1).
inline bool IsoMapCoefficients(int type, const glm::dvec3* q, glm::dvec3 c[8])
{
  glm::dvec3 g[2][2][2];
  for (int a = 0; a < 2; ++a)
  {
    for (int b = 0; b < 2; ++b)
    {
      for (int e = 0; e < 2; ++e)
      {
        const double pc[3] = { double(a), double(b), double(e) };
        double sf[8];
        const int n = ShapeFunctions<double>(type, pc, sf);
        if (n == 0)
        {
          return false;
        }
        g[a][b][e] = glm::dvec3(0.0);
        for (int i = 0; i < n; ++i)
        {
          g[a][b][e] += sf[i] * q[i];
        }
      }
    }
  }
  c[0] = g[0][0][0];
  c[1] = g[1][0][0] - g[0][0][0];
  c[2] = g[0][1][0] - g[0][0][0];
  c[3] = g[0][0][1] - g[0][0][0];
  c[4] = g[1][1][0] - g[1][0][0] - g[0][1][0] + g[0][0][0];
  c[5] = g[0][1][1] - g[0][1][0] - g[0][0][1] + g[0][0][0];
  c[6] = g[1][0][1] - g[1][0][0] - g[0][0][1] + g[0][0][0];
  c[7] = g[1][1][1] - g[1][1][0] - g[0][1][1] - g[1][0][1] + g[1][0][0] + g[0][1][0] + g[0][0][1] -
    g[0][0][0];
  return true;
}
}

#endif
