// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume exit pass of structured bricks, fragment shader: keeps the boundary
// triangles the ray of this pixel leaves through (outward normal along the ray) that
// lie behind this peel's entry; the depth test then keeps the nearest one, where the
// ray leaves the brick's cells (the ray-march pass reads its index).
// The triangle of this fragment: primitive gl_PrimitiveID of a draw that starts at
// entry in_firstEntry of the brick's entry list.
uniform isamplerBuffer in_boundary;
uniform int in_firstEntry;
int ip_triangle;

uniform isampler2D in_entry; // this peel's entry triangle, -1 none

layout(location = 0) out int fragOutput0;

//HV::Ray::Dec

void main()
{
  ip_triangle = texelFetch(in_boundary, gl_PrimitiveID + in_firstEntry).x;
  int entry = texelFetch(in_entry, ivec2(gl_FragCoord.xy), 0).x;
  if (entry < 0 || entry == ip_triangle)
  {
    discard;
  }
  vec3 dir = PixelRay();
  float nd, ndEntry;
  float tExit = PlaneT(ip_triangle, dir, nd);
  if (!(nd > 0.0))
  {
    discard; // the ray enters (or grazes) here: not an exit
  }
  float tEntry = PlaneT(entry, dir, ndEntry);
  // Behind the entry by more than the peels' tolerance (hvRayFS.glsl PeelExit): a
  // leaving triangle at the entry's depth (a coincident face) is no exit.
  if (!(tExit > tEntry + 2e-5 * abs(tEntry)))
  {
    discard;
  }
  fragOutput0 = ip_triangle;
}
