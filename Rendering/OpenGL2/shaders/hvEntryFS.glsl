// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//HV::Defines
// HybridVolume entry pass, fragment shader: keeps the boundary triangles the ray of
// this pixel enters through (outward normal against the ray) that lie behind the
// exit of the previous depth peel; the depth test then keeps the nearest one, whose
// index the walk pass reads. Where the previous walk handed its ray on (hvRayFS.glsl
// ResumeCode), every fragment gives the face it goes on from instead.
// The triangle of this fragment: primitive gl_PrimitiveID of a draw that starts at
// entry in_firstEntry of the brick's entry list.
uniform isamplerBuffer in_boundary;
uniform int in_firstEntry;
int ip_triangle;

uniform isampler2D in_exit; // previous peel: (floatBitsToInt(exit t), entry triangle)
uniform float in_boxSlack;  // how far outside the box an entry still counts (caps lie on it)

layout(location = 0) out int fragOutput0;

//HV::Ray::Dec

void main()
{
  // Rays that are done (opaque, or past the brick box) skip everything else.
  ivec2 previous = texelFetch(in_exit, ivec2(gl_FragCoord.xy), 0).xy;
  float tExit = intBitsToFloat(previous.x);
  if (tExit >= 3.0e38)
  {
    discard;
  }
  if (IsResumeCode(previous.y))
  {
    // The previous walk stopped inside the cells (out of loop trips): the ray goes on
    // from the face it reached, whichever triangle this fragment is (from an eye
    // outside the brick's cells, the ray entered them through one of these).
    fragOutput0 = ResumedTriangle(previous.y);
#if HV_RANK_BY_BOX
    gl_FragDepth = 0.0;
#endif
    return;
  }
  ip_triangle = texelFetch(in_boundary, gl_PrimitiveID + in_firstEntry).x;
  vec3 dir = PixelRay();
  float nd;
  float tEntry = PlaneT(ip_triangle, dir, nd);
  if (!(nd < 0.0))
  {
    discard; // the ray leaves (or grazes) here: not an entry
  }
  // Only entries a ray meets before it leaves the brick box can draw anything (the
  // walk and the march are clipped to the box).
  vec3 lo, hi;
  BoxSlab(dir, lo, hi);
  float tb0 = max(lo.x, max(lo.y, lo.z)), tb1 = min(hi.x, min(hi.y, hi.z));
  if (!(tb1 > tb0) || tEntry > tb1 + in_boxSlack)
  {
    discard;
  }
#if HV_RANK_BY_BOX
  // Entries inside the brick's box (within slack: caps lie on it) come first; the
  // other ones (mesh boundary and cut faces of straddling cells, outside the box)
  // rank behind all of them, in the far half of the depth range: they only serve a
  // ray that slips through a crack between two caps (caps of neighbouring cells on
  // two box faces share no corners), and the walk from there is clipped to the box.
  vec3 x = in_eye + tEntry * dir;
  bool outside =
    any(lessThan(x, in_boxMin - in_boxSlack)) || any(greaterThan(x, in_boxMax + in_boxSlack));
  // A fallback entry only helps a ray that reaches the box after it.
  if (outside && tEntry > tb1)
  {
    discard;
  }
#endif
  // At equal depth (two touching meshes) leave one mesh, then enter the next one.
  if (ip_triangle == previous.y || tEntry < tExit - 1e-5 * abs(tExit))
  {
    discard;
  }
  fragOutput0 = ip_triangle;
#if HV_RANK_BY_BOX
  gl_FragDepth = outside ? 0.5 + 0.5 * gl_FragCoord.z : 0.5 * gl_FragCoord.z;
#endif
}
