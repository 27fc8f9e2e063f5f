// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvTestProperties.h
 * @brief Property checks shared by several numerics tests: partition of unity,
 * linear precision, the Lagrange property and non-negativity on one cell, with
 * the tolerances of Documentation/numerics.md.
 */
#ifndef hvTestProperties_h
#define hvTestProperties_h

#include "hvTestUtil.h"

#include <string>
#include <vector>

namespace hvtest
{
/// numerics.md's bounds (float64 / float32).
template <typename Real>
struct Bounds;
template <>
struct Bounds<double>
{
  static constexpr double Partition = 1e-13;
  static constexpr double Linear = 1e-12;    // interior
  static constexpr double LinearNear = 1e-5; // within 1e-3 L of a face
  static constexpr double Lagrange = 1e-12;
  static constexpr double Negative = 1e-13; // allowed negative weight in convex cells
  static constexpr double Agree = 1e-12;    // weights / values that should agree
  /// Isoparametric results stop where VTK's Newton stops (steps < 1e-5): the
  /// residual is then ~(1e-5)^2 times the map's curvature, not round-off.
  static constexpr double Newton = 1e-9;
};
template <>
struct Bounds<float>
{
  static constexpr double Partition = 1e-5;
  static constexpr double Linear = 1e-5;
  static constexpr double LinearNear = 1e-3;
  static constexpr double Lagrange = 1e-5;
  static constexpr double Negative = 1e-6;
  static constexpr double Agree = 1e-5;
  static constexpr double Newton = 1e-5;
};

/// The bound for a quantity computed by `scheme` (Newton-limited for iso).
template <typename Real>
double SchemeBound(hv::Scheme scheme, double bound)
{
  return scheme == hv::Scheme::Isoparametric ? std::max(bound, Bounds<Real>::Newton) : bound;
}

inline const char* SchemeName(hv::Scheme s)
{
  return s == hv::Scheme::MeanValue ? "MVC" : s == hv::Scheme::Isoparametric ? "iso" : "linear";
}

/// Worst partition-of-unity and linear-precision errors over random interior
/// points, accumulated into the two measures.
template <typename Real>
void InteriorProperties(
  const Cell& c, hv::Scheme scheme, Rng& rng, int samples, Measure& partition, Measure& linear)
{
  hv::PreparedCell<Real> pc;
  if (!c.Prepare(pc))
  {
    partition.Add(1e300);
    return;
  }
  std::vector<Real> w(c.N());
  for (int s = 0; s < samples; ++s)
  {
    const dvec3 x = InteriorPoint(c, rng);
    hv::Weights(scheme, pc, hv::ToLocal(pc, x), w.data());
    partition.Add(PartitionError(c.N(), w.data()));
    linear.Add(LinearError(c, w.data(), x));
  }
}

/// Lagrange property: at vertex i the weights are e_i.
template <typename Real>
void LagrangeProperty(const Cell& c, hv::Scheme scheme, Measure& m)
{
  hv::PreparedCell<Real> pc;
  c.Prepare(pc);
  std::vector<Real> w(c.N());
  for (int i = 0; i < c.N(); ++i)
  {
    hv::Weights(scheme, pc, hv::ToLocal(pc, c.pts[i]), w.data());
    for (int j = 0; j < c.N(); ++j)
    {
      m.Add(std::abs(double(w[j]) - (i == j ? 1.0 : 0.0)));
    }
  }
}

/// Most negative weight (as a positive number) at interior points.
template <typename Real>
void NonNegative(const Cell& c, hv::Scheme scheme, Rng& rng, int samples, Measure& m)
{
  hv::PreparedCell<Real> pc;
  c.Prepare(pc);
  std::vector<Real> w(c.N());
  for (int s = 0; s < samples; ++s)
  {
    hv::Weights(scheme, pc, hv::ToLocal(pc, InteriorPoint(c, rng)), w.data());
    for (int j = 0; j < c.N(); ++j)
    {
      m.Add(std::max(0.0, -double(w[j])));
    }
  }
}

/// Reduction to 2D barycentrics: at random points of every boundary triangle the
/// weights are that triangle's barycentrics (measured against double ones).
template <typename Real>
void FaceReduction(const Cell& c, hv::Scheme scheme, Rng& rng, int perTriangle, Measure& m)
{
  hv::PreparedCell<Real> pc;
  hv::PreparedCell<double> pd;
  c.Prepare(pc);
  c.Prepare(pd);
  std::vector<Real> w(c.N());
  for (size_t t = 0; t < pd.triangles.size(); ++t)
  {
    const int* v = pd.triangles[t].v;
    for (int s = 0; s < perTriangle; ++s)
    {
      double b[3] = { rng.Uniform(), rng.Uniform(), 0 };
      if (b[0] + b[1] > 1)
      {
        b[0] = 1 - b[0];
        b[1] = 1 - b[1];
      }
      b[2] = 1 - b[0] - b[1];
      const dvec3 x = b[0] * c.pts[v[0]] + b[1] * c.pts[v[1]] + b[2] * c.pts[v[2]];
      hv::Weights(scheme, pc, hv::ToLocal(pc, x), w.data());
      std::vector<double> expect(c.N(), 0.0);
      for (int k = 0; k < 3; ++k)
      {
        expect[v[k]] += b[k];
      }
      for (int j = 0; j < c.N(); ++j)
      {
        m.Add(std::abs(double(w[j]) - expect[j]));
      }
    }
  }
}
}

#endif
