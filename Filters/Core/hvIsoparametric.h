// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvIsoparametric.h
 * @brief Barycentric weights on tetrahedra and isoparametric (VTK shape function)
 * weights on voxels, hexahedra, wedges and pyramids.
 *
 * Shape functions, parametric conventions and the Newton inverse follow
 * vtkHexahedron/vtkVoxel/vtkWedge/vtkPyramid::EvaluatePosition (VTK 9.2): start at
 * the centre (pyramids at 1/3), at most 10 Cramer-rule Newton steps, stop when
 * every parametric step is below 1e-5, give up when a parametric coordinate
 * exceeds 1e6 or the Jacobian is singular. Deviations, all towards accuracy: VTK
 * stops wedges and pyramids at steps below 1e-3 (one more quadratic step here, so
 * VTK's values differ by ~1e-6); an iterate that reproduces x to round-off
 * (Tolerances::NewtonResidual) is accepted without the confirming step, also
 * after 10 steps without convergence (near a pyramid's apex r and s stay
 * ill-determined in float while x is matched); VTK's snap of
 * points within 1e-3 of the apex height to the apex is only used when Newton
 * fails there. Evaluation happens in the
 * cell's local frame: the map is affine-equivariant, so the parametric coordinates
 * are those of the world cell.
 */
#ifndef hvIsoparametric_h
#define hvIsoparametric_h

#include "hvMeanValue.h"
#include "hvPreparedCell.h"
#include "hvShapeFunctions.h"
#include "hvTolerances.h"

#include <cmath>

namespace hv
{
/// VTK's Newton iteration (hvIsoparametricFS.glsl gets these as HV_NEWTON_* defines):
/// at most this many steps,
constexpr int kNewtonMaxSteps = 10;
/// converged when every parametric step is below this,
constexpr double kNewtonStep = 1e-5;
/// given up when a parametric coordinate exceeds this,
constexpr double kNewtonDivergence = 1e6;
/// or when |det J| (local units) falls below this.
constexpr double kNewtonSingular = 1e-20;
/// Pyramids start at (1/3, 1/3, 1/3) (VTK's start, rounded as VTK writes it).
constexpr double kPyramidStart = 0.3333333;
/// Squared distance to the apex, relative to the squared apex height, below which a
/// pyramid point takes the apex value (VTK's 1e-3 of the height).
constexpr double kApexSnap2 = 1e-6;
}

namespace hv
{
/// Barycentric weights of a tetrahedron from the four sub-volumes about x
/// (normalised by their sum, so they sum to 1 to round-off). Returns false, with
/// the fallback, for a degenerate tetrahedron or a non-tetrahedral cell.
template <typename Real>
bool BarycentricWeights(const PreparedCell<Real>& c, const glm::vec<3, Real>& x, Real* w)
{
  if (c.points.size() != 4 || c.degenerate)
  {
    return FallbackWeights(c, x, w);
  }
  const glm::vec<3, Real> a0 = c.points[0] - x, a1 = c.points[1] - x, a2 = c.points[2] - x,
                          a3 = c.points[3] - x;
  const Real v[4] = { glm::dot(a1, glm::cross(a2, a3)), -glm::dot(a0, glm::cross(a2, a3)),
    glm::dot(a0, glm::cross(a1, a3)), -glm::dot(a0, glm::cross(a1, a2)) };
  const Real sum = v[0] + v[1] + v[2] + v[3];
  if (!(std::abs(sum) > Real(0)) || !std::isfinite(sum))
  {
    return FallbackWeights(c, x, w);
  }
  for (int i = 0; i < 4; ++i)
  {
    w[i] = v[i] / sum;
  }
  return true;
}

/**
 * Isoparametric weights at local x; pcoords (optional) receives the parametric
 * coordinates. Tetrahedra: barycentric (pcoords = weights 1..3, as vtkTetra).
 * Prisms with 5/6-gon bases and polyhedra have no shape functions here: mean value
 * weights (returned as such; pcoords untouched). Returns false if Newton failed
 * (diverged, singular Jacobian, no convergence in 10 steps); the weights are then
 * the mean value weights (finite, sum 1).
 */
template <typename Real>
bool IsoparametricWeights(
  const PreparedCell<Real>& c, const glm::vec<3, Real>& x, Real* w, Real* pcoords = nullptr)
{
  using Vec3 = glm::vec<3, Real>;
  const int n = static_cast<int>(c.points.size());
  if (c.type == Tetra)
  {
    const bool ok = BarycentricWeights(c, x, w);
    if (pcoords)
    {
      pcoords[0] = w[1];
      pcoords[1] = w[2];
      pcoords[2] = w[3];
    }
    return ok;
  }
  Real pc[3] = { Real(0.5), Real(0.5), Real(0.5) };
  bool nearApex = false;
  if (c.type == Pyramid)
  {
    // VTK snaps points within 1e-3 of the apex height to the apex (Newton
    // struggles there). Here that is only the fallback when Newton fails, since
    // the snap alone costs up to 1e-3 of the height in accuracy.
    const Vec3 base = (c.points[0] + c.points[1] + c.points[2] + c.points[3]) / Real(4);
    const Vec3 da = x - c.points[4], dl = base - c.points[4];
    const Real dist2 = glm::dot(da, da), length2 = glm::dot(dl, dl);
    nearApex = dist2 == Real(0) || (length2 != Real(0) && dist2 / length2 < Real(kApexSnap2));
    pc[0] = pc[1] = pc[2] = Real(kPyramidStart);
  }
  if (c.degenerate || !c.hasIsoMap || CellPointCount(c.type) != n)
  {
    MeanValueWeights(c, x, w);
    return c.type == PentagonalPrism || c.type == HexagonalPrism || c.type == Polyhedron
      ? !c.degenerate
      : false;
  }
  // Newton on x(r,s,t) = sum_m isoMap[m] monomial_m (see hvShapeFunctions.h): the
  // same iteration as VTK's (Cramer's rule, here as triple products), cheaper.
  const Vec3* m = c.isoMap.data();
  auto position = [m](const Real* p)
  {
    const Real r = p[0], s = p[1], t = p[2];
    return m[0] + r * m[1] + s * m[2] + t * m[3] + (r * s) * m[4] + (s * t) * m[5] +
      (r * t) * m[6] + (r * s * t) * m[7];
  };
  const Real residual2 =
    Real(Tolerances<Real>::NewtonResidual) * Real(Tolerances<Real>::NewtonResidual);
  bool converged = false;
  for (int it = 0; it < kNewtonMaxSteps && !converged; ++it)
  {
    const Real r = pc[0], s = pc[1], t = pc[2];
    const Vec3 f = position(pc) - x;
    if (glm::dot(f, f) < residual2)
    {
      converged = true; // x reproduced to round-off: VTK's next step would be < 1e-5
      break;
    }
    const Vec3 dr = m[1] + s * m[4] + t * m[6] + (s * t) * m[7];
    const Vec3 ds = m[2] + r * m[4] + t * m[5] + (r * t) * m[7];
    const Vec3 dt = m[3] + s * m[5] + r * m[6] + (r * s) * m[7];
    const Vec3 a = glm::cross(ds, dt), b = glm::cross(dt, dr), e = glm::cross(dr, ds);
    const Real d = glm::dot(dr, a);
    if (!(std::abs(d) >= Real(kNewtonSingular)))
    {
      break; // singular Jacobian (local units: relative to the cell)
    }
    const Real inv = Real(1) / d;
    const Real next[3] = { r - glm::dot(f, a) * inv, s - glm::dot(f, b) * inv,
      t - glm::dot(f, e) * inv };
    const Real step = Real(kNewtonStep);
    converged =
      std::abs(next[0] - r) < step && std::abs(next[1] - s) < step && std::abs(next[2] - t) < step;
    pc[0] = next[0], pc[1] = next[1], pc[2] = next[2];
    if (!converged &&
      (std::abs(pc[0]) > Real(kNewtonDivergence) || std::abs(pc[1]) > Real(kNewtonDivergence) ||
        std::abs(pc[2]) > Real(kNewtonDivergence)))
    {
      break;
    }
  }
  if (!converged && std::abs(pc[0]) <= Real(kNewtonDivergence) &&
    std::abs(pc[1]) <= Real(kNewtonDivergence) && std::abs(pc[2]) <= Real(kNewtonDivergence))
  {
    // Out of steps: accept if the point is reproduced to round-off anyway (near
    // a pyramid's apex r and s stay ill-determined while x is matched).
    converged = glm::length(position(pc) - x) < Real(10) * Real(Tolerances<Real>::NewtonResidual);
  }
  if (!converged && nearApex)
  {
    pc[0] = pc[1] = Real(0);
    pc[2] = Real(1);
    converged = true; // VTK's answer at the apex
  }
  if (!converged)
  {
    MeanValueWeights(c, x, w);
    return false;
  }
  ShapeFunctions(c.type, pc, w);
  if (pcoords)
  {
    pcoords[0] = pc[0], pcoords[1] = pc[1], pcoords[2] = pc[2];
  }
  return true;
}
}

#endif
