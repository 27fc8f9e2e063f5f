// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvRayCast.h
 * @brief Watertight ray / cell intersection (Woop, Benthin, Wald 2013) against
 * the same triangles the interpolation uses.
 *
 * The ray is sheared so that it runs along +z; each triangle's 2D edge functions
 * E(P->Q) = Qx Py - Qy Px are then computed from per-vertex projected coordinates
 * that are identical for every triangle sharing the vertex, and E(Q->P) is
 * exactly -E(P->Q) (products commute, rounding is symmetric). So a ray cannot slip
 * between two triangles of a shared edge. Where an edge function is exactly zero
 * (the ray passes through the edge or a vertex) a top-left rule on the projected
 * edge direction gives the crossing to exactly one of the two triangles (or, on a
 * silhouette edge, to both or neither, which keeps entering and leaving paired).
 * No double-precision refinement is used, so the float path is what a shader
 * would do; it must be compiled without FMA contraction (GLSL: `precise`).
 */
#ifndef hvRayCast_h
#define hvRayCast_h

#include "hvPreparedCell.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hv
{
template <typename Real>
struct RayHit
{
  Real t;        ///< ray parameter: origin + t * dir (t is the same in world units)
  int triangle;  ///< index into PreparedCell::triangles
  Real b[3];     ///< barycentrics of the hit on that triangle (its v[0], v[1], v[2])
  bool entering; ///< the ray crosses the (outward) triangle from outside to inside
};

namespace detail
{
/// Whether a zero edge function on P->Q counts for this triangle (top-left rule;
/// sign = orientation of the projected triangle).
template <typename Real>
bool OwnsEdge(Real px, Real py, Real qx, Real qy, Real sign)
{
  const Real dy = sign * (qy - py);
  const Real dx = sign * (qx - px);
  return dy > 0 || (dy == 0 && dx > 0);
}
}

/**
 * Intersect the ray origin + t dir (local coordinates; use ToLocal /
 * ToLocalDirection, which keep t) with the cell's triangles. Appends the hits
 * with tMin <= t <= tMax, sorted by t (entering first at equal t), and returns how
 * many were found. Triangles parallel to the ray (zero projected area) are not
 * hit. A ray touching the cell at a vertex or an edge from outside gets an
 * entering and a leaving hit whose t may differ by round-off (either order).
 */
template <typename Real>
int IntersectRay(const PreparedCell<Real>& c, const glm::vec<3, Real>& origin,
  const glm::vec<3, Real>& dir, std::vector<RayHit<Real>>& hits, Real tMin = Real(0),
  Real tMax = std::numeric_limits<Real>::infinity())
{
  using Vec3 = glm::vec<3, Real>;
  const size_t first = hits.size();
  const Vec3 ad = glm::abs(dir);
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  if (!(ad[kz] > Real(0)))
  {
    return 0;
  }
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (dir[kz] < 0)
  {
    std::swap(kx, ky); // keep the winding
  }
  const Real sx = dir[kx] / dir[kz], sy = dir[ky] / dir[kz], sz = Real(1) / dir[kz];

  for (size_t t = 0; t < c.triangles.size(); ++t)
  {
    const int* v = c.triangles[t].v;
    Real px[3], py[3], pz[3];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 a = c.points[v[k]] - origin;
      px[k] = a[kx] - sx * a[kz];
      py[k] = a[ky] - sy * a[kz];
      pz[k] = sz * a[kz];
    }
    // e[k]: edge function of the edge opposite corner k (P = k+1, Q = k+2).
    Real e[3];
    for (int k = 0; k < 3; ++k)
    {
      const int p = (k + 1) % 3, q = (k + 2) % 3;
      e[k] = px[q] * py[p] - py[q] * px[p];
    }
    if ((e[0] < 0 || e[1] < 0 || e[2] < 0) && (e[0] > 0 || e[1] > 0 || e[2] > 0))
    {
      continue;
    }
    const Real det = e[0] + e[1] + e[2];
    if (det == Real(0))
    {
      continue;
    }
    const Real sign = det > 0 ? Real(1) : Real(-1);
    bool owned = true;
    for (int k = 0; k < 3 && owned; ++k)
    {
      if (e[k] == Real(0))
      {
        const int p = (k + 1) % 3, q = (k + 2) % 3;
        owned = detail::OwnsEdge(px[p], py[p], px[q], py[q], sign);
      }
    }
    if (!owned)
    {
      continue;
    }
    const Real tt = (e[0] * pz[0] + e[1] * pz[1] + e[2] * pz[2]) / det;
    if (!(tt >= tMin && tt <= tMax))
    {
      continue;
    }
    RayHit<Real> h;
    h.t = tt;
    h.triangle = static_cast<int>(t);
    for (int k = 0; k < 3; ++k)
    {
      h.b[k] = e[k] / det;
    }
    h.entering = det > 0; // det > 0: the projected triangle is clockwise, facing the ray
    hits.push_back(h);
  }
  // Equal t (a ray touching a vertex or edge from outside): entering first.
  std::sort(hits.begin() + first, hits.end(),
    [](const RayHit<Real>& a, const RayHit<Real>& b)
    { return a.t < b.t || (a.t == b.t && a.entering && !b.entering); });
  return static_cast<int>(hits.size() - first);
}
}

#endif
