// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume crossing count (hvMagnify.h): one crossing of the mesh boundary and
// its |n.v|, the term the boundary samples' colour and opacity depend on
// (optical-model.md). The pass blends output 0 additively, so each pixel gets the
// number of boundary triangles its ray meets and the sum of their |n.v|, and output
// 1 by MIN: the crossing's window depth in 4096 steps with its |n.v| as the fraction,
// so the minimum is the nearest crossing's (red) and, negated, the farthest's (green).
// (Crossings nearer to each other than a step keep the smaller |n.v|.)
uniform vec3 in_eye; // brick-local
// The outputs this draw feeds (1: counts, 2: extremes, 3: both); the other gets the
// identity of its attachment's blend (hvMagnify.cxx).
uniform int in_outputs;
uniform float in_idleCounts;
uniform float in_idleExtremes;
in vec3 position;
layout(location = 0) out vec4 fragOutput0;
layout(location = 1) out vec4 fragOutput1;

void main()
{
  // The triangle's normal from the derivatives of its (planar) positions.
  vec3 n = cross(dFdx(position), dFdy(position));
  vec3 v = position - in_eye;
  float nv = abs(dot(n, v)) / max(length(n) * length(v), 1e-30);
  nv = min(nv, 1.0);
  fragOutput0 = (in_outputs & 1) != 0 ? vec4(1.0, nv, 0.0, 0.0) : vec4(in_idleCounts);
  // (Depth-clamped: the window depth of a triangle across the near plane is not.)
  float depth = floor(clamp(gl_FragCoord.z, 0.0, 1.0) * 4095.0) + 0.999 * nv;
  fragOutput1 = (in_outputs & 2) != 0 ? vec4(depth, -depth, 0.0, 0.0) : vec4(in_idleExtremes);
}
