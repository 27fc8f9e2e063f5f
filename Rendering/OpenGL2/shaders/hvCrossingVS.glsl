// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume crossing count (hvMagnify.h), vertex shader: the corners of the mesh
// boundary's triangles, fetched from the brick's points by gl_VertexID as in the
// entry pass (hvEntryVS.glsl), with their brick-local positions for the shading term.
uniform samplerBuffer in_points; // brick-local point positions
uniform mat4 in_mcdc;
out vec3 position;

void main()
{
  position = texelFetch(in_points, gl_VertexID).xyz;
  gl_Position = in_mcdc * vec4(position, 1.0);
}
