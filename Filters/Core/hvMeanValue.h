// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvMeanValue.h
 * @brief Mean value coordinates over a closed triangle mesh (Ju, Schaefer, Warren
 * 2005) with the robustness rules of Documentation/numerics.md.
 *
 * Per vertex u_j = (p_j - x) / d_j. Per edge (once, shared by its two triangles):
 * theta = 2 atan2(|u_a - u_b|, |u_a + u_b|) (accurate on [0, pi]), sin theta =
 * |u_a - u_b| |u_a + u_b| / 2 and the unit normal n of the great circle through
 * u_a, u_b. Per triangle the weights are JSW's, in the vector form
 *   w_k = (theta_k + theta_{k+1} n_k.n_{k+1} + theta_{k+2} n_k.n_{k+2}) sin theta_k
 *         / (d_k det[u_0 u_1 u_2]),
 * (JSW's s_i equals det / (sin theta_{i+1} sin theta_{i-1}) by the spherical law
 * of sines, so no square roots of 1 - c^2 are needed). Why this form:
 *  - near a face the three weights of the nearby triangle share the factor 1/det,
 *    so the round-off of det (the eps (L/delta)^2 of the naive form) cancels in
 *    the normalisation; near an edge both triangles share the edge's n, so the
 *    direction error of that great circle cancels too. Measured: round-off level
 *    down to 1e-12 L from faces, edges and vertices, no snapping needed there.
 *  - where x is near the plane of a triangle but outside it (interiors of warped
 *    cells) the spherical triangle is thin, the n_k are nearly parallel and the
 *    numerators cancel to O(delta^2). For such triangles the numerator is
 *    rewritten exactly: n_k.n_j = sigma (1 - |n_k - sigma n_j|^2 / 2) with sigma =
 *    sign(n_k.n_j), leaving theta combinations theta_a + theta_b - theta_c =
 *    2 (s - theta_c) whose small one comes from the identity
 *    det^2 = 4 sin s prod_k sin(s - theta_k) (s the semi-perimeter).
 * Points within FaceSnap of a triangle take its exact 2D barycentrics (det is 0
 * on the triangle itself); within VertexSnap of a vertex, the vertex. A triangle
 * whose plane contains x (det = 0, x outside it) contributes nothing, as in JSW.
 * Orientation cancels in the normalisation: inverted cells give the same weights.
 */
#ifndef hvMeanValue_h
#define hvMeanValue_h

#include "hvPreparedCell.h"
#include "hvTolerances.h"
#include "hvTriangleWeights.h"

#include <cmath>
#include <vector>

namespace hv
{
/// Spherical triangles whose angles all have |sin| below this are "thin": the
/// numerators are then rewritten exactly (ThinNumerators). The direct form loses
/// about eps / this of a weight, so the switch is not for speed only. One value for
/// the CPU and the GLSL (hvMeanValueFS.glsl gets it as HV_THIN_SPHERICAL);
/// Documentation/numerics.md has the measurement that chose it.
constexpr double kThinSpherical = 0.3;

namespace detail
{
/// Fixed storage for the usual cell sizes, heap beyond (no allocation per sample
/// for the fixed-shape types).
template <typename T, int N>
struct Scratch
{
  T local[N];
  std::vector<T> heap;
  T* data;
  explicit Scratch(size_t n)
    : data(local)
  {
    if (n > static_cast<size_t>(N))
    {
      heap.resize(n);
      data = heap.data();
    }
  }
  T& operator[](size_t i) { return data[i]; }
};

/// atan(t) for t in [0, 1]. Double: the C library. Float: Cephes' atanf
/// polynomial after a pi/4 reduction (max error ~2e-7 relative, about what GPU
/// atan gives; glibc's atan2f/atanf took half of the float evaluation time).
inline double AtanUnit(double t)
{
  return std::atan(t);
}
inline float AtanUnit(float t)
{
  // Written as selects, not branches: the octant is data dependent.
  const bool reduce = t > 0.41421356237f; // tan(pi/8)
  const float base = reduce ? 0.78539816340f : 0.0f;
  t = reduce ? (t - 1.0f) / (t + 1.0f) : t;
  const float z = t * t;
  return base +
    ((((8.05374449538e-2f * z - 1.38776856032e-1f) * z + 1.99777106478e-1f) * z -
       3.33329491539e-1f) *
        z * t +
      t);
}

/// atan2(y, x) for y, x >= 0 (not both 0), in [0, pi/2].
template <typename Real>
Real AtanPositive(Real y, Real x)
{
  const Real a = AtanUnit(std::min(x, y) / std::max(x, y));
  return y > x ? Real(1.57079632679489662) - a : a;
}

/// Snap x onto a triangle it lies on (within FaceSnap, in and across the plane).
/// Returns the triangle, or -1.
template <typename Real>
int SnapToTriangle(const PreparedCell<Real>& c, const glm::vec<3, Real>& x, Real b[3])
{
  using Tol = Tolerances<Real>;
  for (size_t t = 0; t < c.frames.size(); ++t)
  {
    const TriangleFrame<Real>& f = c.frames[t];
    if (std::abs(glm::dot(f.normal, x) - f.offset) > Tol::FaceSnap)
    {
      continue;
    }
    bool inside = true;
    for (int k = 0; k < 3; ++k)
    {
      b[k] = glm::dot(f.grad[k], x) + f.grad0[k];
      inside = inside && b[k] * f.height[k] >= -Tol::FaceSnap; // in-plane distance to edge k
    }
    if (!inside)
    {
      continue;
    }
    const Real s = b[0] + b[1] + b[2];
    for (int k = 0; k < 3; ++k)
    {
      b[k] /= s;
    }
    return static_cast<int>(t);
  }
  return -1;
}

/// Exact rewrite of the three numerators theta_k + theta_{k+1} n_k.n_{k+1} +
/// theta_{k+2} n_k.n_{k+2} of a thin spherical triangle, free of cancellation
/// (see the file comment).
template <typename Real>
void ThinNumerators(const Real th[3], const glm::vec<3, Real> nk[3], Real det, Real num[3])
{
  const Real sumTh = th[0] + th[1] + th[2]; // 2 s
  Real defect[3], sines[3];                 // 2 (s - theta_j) and sin(s - theta_j)
  for (int j = 0; j < 3; ++j)
  {
    defect[j] = sumTh - Real(2) * th[j];
    sines[j] = std::sin(Real(0.5) * defect[j]);
  }
  const Real sinS = std::sin(Real(0.5) * sumTh);
  for (int j = 0; j < 3; ++j)
  {
    const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    // Only the smallest factor of det^2 = 4 sin s prod sin(s - theta) is inaccurate.
    if (defect[j] < Real(1.5) && sines[j] < sines[j1] && sines[j] < sines[j2] && sines[j] < sinS &&
      sines[j1] > 0 && sines[j2] > 0 && sinS > 0)
    {
      const Real sj = det * det / (Real(4) * sinS * sines[j1] * sines[j2]);
      defect[j] = Real(2) * std::asin(std::min(sj, Real(1)));
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const Real s1 = glm::dot(nk[k], nk[k1]) >= 0 ? Real(1) : Real(-1);
    const Real s2 = glm::dot(nk[k], nk[k2]) >= 0 ? Real(1) : Real(-1);
    // theta_k + s1 theta_k1 + s2 theta_k2 is one of 2s, 2(s - theta_j), -2(s - theta_k).
    const Real combo = s1 > 0 ? (s2 > 0 ? sumTh : defect[k2]) : (s2 > 0 ? defect[k1] : -defect[k]);
    const glm::vec<3, Real> e1 = nk[k] - s1 * nk[k1], e2 = nk[k] - s2 * nk[k2];
    num[k] = combo - Real(0.5) * (s1 * th[k1] * glm::dot(e1, e1) + s2 * th[k2] * glm::dot(e2, e2));
  }
}
}

/**
 * Mean value weights (size npts, sum 1) at local point x. Returns false when
 * no value exists (degenerate cell, or the sum vanished, e.g. far outside a
 * non-convex cell); w then holds FallbackWeights (finite, sum 1).
 */
template <typename Real>
bool MeanValueWeights(const PreparedCell<Real>& c, const glm::vec<3, Real>& x, Real* w)
{
  using Vec3 = glm::vec<3, Real>;
  using Tol = Tolerances<Real>;
  const int n = static_cast<int>(c.points.size());
  if (c.degenerate || c.triangles.empty())
  {
    return FallbackWeights(c, x, w);
  }
  for (int i = 0; i < n; ++i)
  {
    w[i] = Real(0);
  }
  Real b[3];
  const int snapped = detail::SnapToTriangle(c, x, b);
  if (snapped >= 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      w[c.triangles[snapped].v[k]] += b[k];
    }
    return true;
  }

  detail::Scratch<Vec3, 32> u(n);
  detail::Scratch<Real, 32> invD(n);
  for (int i = 0; i < n; ++i)
  {
    const Vec3 v = c.points[i] - x;
    const Real d = glm::length(v);
    if (d < Tol::VertexSnap)
    {
      w[i] = Real(1);
      return true;
    }
    invD[i] = Real(1) / d;
    u[i] = v * invD[i];
  }

  const size_t ne = c.edges.size();
  detail::Scratch<Real, 96> theta(ne), sinTheta(ne);
  detail::Scratch<Vec3, 96> normal(ne);
  for (size_t e = 0; e < ne; ++e)
  {
    const Vec3& ua = u[c.edges[e][0]];
    const Vec3& ub = u[c.edges[e][1]];
    const Real lm = glm::length(ua - ub);              // 2 sin(theta / 2)
    const Real lp = glm::length(ua + ub);              // 2 cos(theta / 2)
    theta[e] = Real(2) * detail::AtanPositive(lm, lp); // 2 atan2(lm, lp)
    sinTheta[e] = Real(0.5) * lm * lp;
    normal[e] = glm::cross(ua, ub) * (Real(1) / sinTheta[e]);
  }

  for (size_t t = 0; t < c.triangles.size(); ++t)
  {
    const int* v = c.triangles[t].v;
    const int* te = c.triEdges[t].data();
    Real th[3], st[3];
    Vec3 nk[3];
    for (int k = 0; k < 3; ++k)
    {
      th[k] = theta[te[k]];
      st[k] = sinTheta[te[k]];
      // n_k is the normal of the great circle from u_{k+1} to u_{k+2}.
      nk[k] = c.edges[te[k]][0] == v[(k + 1) % 3] ? normal[te[k]] : -normal[te[k]];
    }
    const Real det = glm::dot(u[v[0]], glm::cross(u[v[1]], u[v[2]]));
    if (det == Real(0))
    {
      continue; // x in the plane of the triangle, outside it
    }
    const Real g01 = glm::dot(nk[0], nk[1]), g12 = glm::dot(nk[1], nk[2]),
               g20 = glm::dot(nk[2], nk[0]);
    Real num[3] = { th[0] + th[1] * g01 + th[2] * g20, th[1] + th[2] * g12 + th[0] * g01,
      th[2] + th[0] * g20 + th[1] * g12 };
    // Thin spherical triangle (every |sin phi_k| = |det| / (st_{k+1} st_{k+2}) small):
    // the numerators may cancel, take the exact rewrite.
    const Real minPair = std::min(st[0] * st[1], std::min(st[1] * st[2], st[2] * st[0]));
    if (std::abs(det) < Real(kThinSpherical) * minPair)
    {
      detail::ThinNumerators(th, nk, det, num);
    }
    const Real invDet = Real(1) / det;
    Real wt[3];
    for (int k = 0; k < 3; ++k)
    {
      wt[k] = num[k] * st[k] * invD[v[k]] * invDet;
    }
    if (std::isfinite(wt[0]) && std::isfinite(wt[1]) && std::isfinite(wt[2]))
    {
      for (int k = 0; k < 3; ++k)
      {
        w[v[k]] += wt[k];
      }
    }
  }

  Real sum = 0;
  for (int i = 0; i < n; ++i)
  {
    sum += w[i];
  }
  if (!std::isfinite(sum) || sum == Real(0))
  {
    return FallbackWeights(c, x, w);
  }
  for (int i = 0; i < n; ++i)
  {
    w[i] /= sum;
  }
  return true;
}
}

#endif
