// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvInterpolation.h
 * @brief Umbrella header of HybridVolume's numerics: interpolation inside the
 * linear 3D cells of a mixed unstructured mesh, and ray / cell intersection.
 *
 * Plain C++17 + GLM, no VTK. Templated on Real (float or double): the float path
 * does what a GLSL shader would do, operation for operation; only PrepareCell
 * (once per cell, on the CPU) uses double. Usage:
 * @code
 *   hv::PreparedCell<float> cell;
 *   hv::PrepareCell(VTK_HEXAHEDRON, pts, 8, ids, nullptr, cell);
 *   float w[8];
 *   hv::Weights(hv::Scheme::MeanValue, cell, hv::ToLocal(cell, x), w);
 * @endcode
 * See Documentation/numerics.md for the rules these follow.
 */
#ifndef hvInterpolation_h
#define hvInterpolation_h

#include "hvCellTypes.h"
#include "hvIsoparametric.h"
#include "hvLocalFrame.h"
#include "hvMeanValue.h"
#include "hvPreparedCell.h"
#include "hvRayCast.h"
#include "hvTolerances.h"
#include "hvTriangleWeights.h"

namespace hv
{
/// Interpolation scheme inside a cell. Linear: barycentric on the face triangles,
/// and linear along the ray between its face crossings (the renderer does that
/// part with IntersectRay's barycentrics). For tetrahedra all three coincide.
enum class Scheme
{
  MeanValue,
  Isoparametric,
  Linear
};

/**
 * Weights (size npts, sum 1) at local point x for the chosen scheme. Tetrahedra
 * always use BarycentricWeights. Scheme::Linear at a single point (no ray) gives
 * the face barycentrics if x lies on a face triangle and mean value weights
 * otherwise (both linear-precise, so it agrees on linear fields). Returns false
 * if the scheme had no value and w holds a fallback (see the scheme functions).
 */
template <typename Real>
bool Weights(Scheme scheme, const PreparedCell<Real>& c, const glm::vec<3, Real>& x, Real* w)
{
  if (c.type == Tetra && c.points.size() == 4)
  {
    return BarycentricWeights(c, x, w);
  }
  switch (scheme)
  {
    case Scheme::Isoparametric:
      return IsoparametricWeights(c, x, w);
    case Scheme::Linear:
    case Scheme::MeanValue:
    default:
      return MeanValueWeights(c, x, w);
  }
}

/// Interpolate point values (one per cell point, in VTK order) at local x.
template <typename Real>
Real Interpolate(
  Scheme scheme, const PreparedCell<Real>& c, const glm::vec<3, Real>& x, const Real* values)
{
  detail::Scratch<Real, 32> w(c.points.size());
  Weights(scheme, c, x, w.data);
  Real f = 0;
  for (size_t i = 0; i < c.points.size(); ++i)
  {
    f += w[i] * values[i];
  }
  return f;
}
}

#endif
