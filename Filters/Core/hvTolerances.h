// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvTolerances.h
 * @brief Every tolerance of the evaluation, in local units (the cell has size 1
 * there), so all of them are relative to the cell size.
 *
 * The mean value formula of hvMeanValue.h stays at round-off level down to a few
 * ulps from faces, edges and vertices (TestNumericsSweeps measures it), so the
 * snap distances only need to keep det[u0 u1 u2] = 0 (x exactly on a triangle)
 * and d = 0 (x on a vertex) away: a few hundred ulps of the local coordinates.
 * Snapping a point at distance d costs an error of d.
 */
#ifndef hvTolerances_h
#define hvTolerances_h

namespace hv
{
template <typename Real>
struct Tolerances;

template <>
struct Tolerances<double>
{
  /// Points closer than this to a triangle take its exact 2D barycentrics.
  static constexpr double FaceSnap = 1e-13;
  /// Points closer than this to a vertex take the vertex value.
  static constexpr double VertexSnap = 1e-13;
  /// Newton stops once |x(r,s,t) - x| is below this (x reproduced to round-off);
  /// after 10 steps without convergence it still accepts 10 times this.
  static constexpr double NewtonResidual = 1e-13;
};

template <>
struct Tolerances<float>
{
  static constexpr float FaceSnap = 2e-7f;
  static constexpr float VertexSnap = 2e-7f;
  static constexpr float NewtonResidual = 1e-7f;
};

/// The OpenGL mapper's snap distances (hvMeanValueFS.glsl, float, local units;
/// hvProgramCache writes them as HV_FACE_SNAP, HV_EDGE_SNAP, HV_VERTEX_SNAP). Looser
/// than Tolerances<float>: the shader tests a triangle for the snap only when x lies
/// within EdgeSnap of its plane, and then also snaps points within EdgeSnap of its
/// edges, so the rays' face crossings near edges take the face's exact values.
struct ShaderTolerances
{
  static constexpr float FaceSnap = 1e-6f;
  static constexpr float EdgeSnap = 3e-4f;
  static constexpr float VertexSnap = 1e-6f;
};
}

#endif
