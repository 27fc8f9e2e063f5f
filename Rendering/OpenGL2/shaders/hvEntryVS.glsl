// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume entry pass, vertex shader: the corners of the brick's entry triangles,
// drawn indexed from their element buffer (hvGPUBrick.h EntryCorners), so each
// vertex is a point of the brick, fetched from the mesh buffer by gl_VertexID (no
// vertex arrays), and a corner shared by several triangles is transformed once.
// Positions are brick-local float offsets; in_mcdc folds the brick origin into the
// camera's world-to-clip matrix (composed in double on the CPU).
uniform samplerBuffer in_points; // brick-local point positions
uniform mat4 in_mcdc;

void main()
{
  gl_Position = in_mcdc * vec4(texelFetch(in_points, gl_VertexID).xyz, 1.0);
}
