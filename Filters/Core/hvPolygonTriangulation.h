// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvPolygonTriangulation.h
 * @brief Triangles of a simple planar polygon, convex or not (ear clipping).
 *
 * The caps of a brick (hvConvexClip.h's FaceCaps) are the sections of cells with a
 * box face. A warped cell's section is not convex, and a fan over it covers pixels
 * outside it and misses some inside: rays would start in the cell where they never
 * cross it. Cap polygons have a handful of corners, so O(n^2) ear clipping is the
 * simple choice (vtkPolygon::Triangulate would do the same with VTK types).
 *
 * Plain C++17 + GLM, no VTK, all in double.
 */
#ifndef hvPolygonTriangulation_h
#define hvPolygonTriangulation_h

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace hv
{
namespace detail
{
inline double Cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c)
{
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
}

/**
 * Triangulate the polygon `loop` (corners in order, the last joined to the first)
 * that lies in a plane with normal along `axis` (0, 1, 2: the other two coordinates
 * span it). The triangles index into `loop` and keep its orientation. Appends
 * loop.size() - 2 triangles (collinear corners give triangles of zero area). A loop
 * that is not simple (no ear left) has its remaining corners fanned.
 */
inline void TriangulatePlanarPolygon(
  const std::vector<glm::dvec3>& loop, int axis, std::vector<std::array<int, 3>>& triangles)
{
  const int n = static_cast<int>(loop.size());
  if (n < 3)
  {
    return;
  }
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<glm::dvec2> p(n);
  double area = 0.0;
  for (int i = 0; i < n; ++i)
  {
    p[i] = glm::dvec2(loop[i][u], loop[i][v]);
  }
  for (int i = 0; i < n; ++i)
  {
    const glm::dvec2& a = p[i];
    const glm::dvec2& b = p[(i + 1) % n];
    area += a.x * b.y - a.y * b.x;
  }
  const double sign = area < 0.0 ? -1.0 : 1.0;
  std::vector<int> left(n);
  for (int i = 0; i < n; ++i)
  {
    left[i] = i;
  }
  // Whether q lies in the closed triangle abc (oriented by sign).
  auto inside = [&](const glm::dvec2& q, const glm::dvec2& a, const glm::dvec2& b,
                  const glm::dvec2& c)
  {
    return sign * detail::Cross2(a, b, q) >= 0.0 && sign * detail::Cross2(b, c, q) >= 0.0 &&
      sign * detail::Cross2(c, a, q) >= 0.0;
  };
  while (left.size() > 3)
  {
    const int m = static_cast<int>(left.size());
    int ear = -1;
    for (int k = 0; k < m && ear < 0; ++k)
    {
      const int ia = left[(k + m - 1) % m], ib = left[k], ic = left[(k + 1) % m];
      const glm::dvec2 &a = p[ia], &b = p[ib], &c = p[ic];
      if (!(sign * detail::Cross2(a, b, c) > 0.0))
      {
        continue; // a reflex or collinear corner is no ear
      }
      bool empty = true;
      for (int j = 0; j < m && empty; ++j)
      {
        const int iq = left[j];
        const glm::dvec2& q = p[iq];
        if (iq == ia || iq == ib || iq == ic || q == a || q == b || q == c)
        {
          continue;
        }
        empty = !inside(q, a, b, c);
      }
      if (empty)
      {
        ear = k;
      }
    }
    if (ear < 0)
    {
      break; // not simple (or all corners collinear): fan what is left
    }
    triangles.push_back({ left[(ear + m - 1) % m], left[ear], left[(ear + 1) % m] });
    left.erase(left.begin() + ear);
  }
  for (std::size_t k = 1; k + 1 < left.size(); ++k)
  {
    triangles.push_back({ left[0], left[k], left[k + 1] });
  }
}
}

#endif
