// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume march pass, fragment shader (one full-screen triangle per depth peel,
// or one box march) of structured (HV_STRUCTURED 1) and empty (2) bricks: the ray
// enters through this peel's entry triangle and leaves through the exit triangle of
// the exit pass (hvExitFS.glsl); in between, structured bricks ray-march the brick's
// resampled 3D texture at the midpoints of the intervals [k lc, (k+1) lc] (t from
// the eye, so the samples of neighbouring bricks continue each other and no seam
// shows), clipped to the brick box; empty bricks draw only the boundary samples.
// With HV_BOX_MARCH the ray goes from box face to box face instead (see main).
//HV::Defines

uniform isampler2D in_entry;   // entry triangle of this peel, -1 none
uniform isampler2D in_exitTri; // this peel's exit triangle, -1 none
#if HV_BOX_MARCH
uniform int in_wallFaces; // bit 2k (2k + 1): the box's min (max) face on axis k is a wall
#endif
#if HV_STRUCTURED == 1
uniform sampler3D in_volume;   // unorm (scalar m, doi m, m, 0): m the validity mask
uniform vec2 in_volumeRange;   // scalar = x + y * normalized scalar
uniform vec3 in_volumeOrigin;  // brick-local centre of voxel (0,0,0)
uniform vec3 in_volumeSpacing;
uniform vec3 in_volumeDims;

// The resampled field at x: trilinear, normalized by the interpolated validity mask
// (voxels outside the mesh carry no value); NaN (transparent) where no voxel near x
// is valid.
vec2 VolumeValue(vec3 x)
{
  vec3 tc = ((x - in_volumeOrigin) / in_volumeSpacing + 0.5) / in_volumeDims;
  vec4 v = texture(in_volume, tc);
  if (!(v.z > 1e-4))
  {
    return vec2(intBitsToFloat(0x7fc00000));
  }
  vec2 u = v.xy / v.z;
  return vec2(in_volumeRange.x + in_volumeRange.y * u.x, u.y);
}
#endif

layout(location = 0) out vec4 fragOutput0;  // premultiplied RGBA of this peel
layout(location = 1) out ivec2 fragOutput1; // (floatBitsToInt(exit t), entry triangle)

//HV::Ray::Dec
//HV::Optics::Dec

// Whether the ray misses the entry triangle (corners entry4) only across edges it
// shares with the exit triangle (exitTri, corners exit4), or misses it and has no
// exit: the rasterizer, which snaps corners, gave this pixel to the front (and the
// back) of a silhouette edge that its ray passes outside of.
bool OutsideEdgeTo(ivec4 entry4, int exitTri, ivec4 exit4)
{
  float T;
  vec3 b;
  if (Intersect(texelFetch(in_points, entry4.x).xyz, texelFetch(in_points, entry4.y).xyz,
        texelFetch(in_points, entry4.z).xyz, T, b))
  {
    return false;
  }
  bool outside = false;
  for (int k = 0; k < 3; ++k)
  {
    if (b[k] < 0.0)
    {
      if (exitTri >= 0 &&
        (!any(equal(exit4.xyz, ivec3(entry4[(k + 1) % 3]))) ||
          !any(equal(exit4.xyz, ivec3(entry4[(k + 2) % 3])))))
      {
        return false;
      }
      outside = true;
    }
  }
  return outside;
}

void main()
{
  ivec2 px = ivec2(gl_FragCoord.xy);
#if !HV_BOX_MARCH
  int entry = texelFetch(in_entry, px, 0).x;
  if (entry < 0)
  {
    discard;
  }
#endif
  g_dir = PixelRay();
  SetupRay(in_eye, g_dir);
  vec3 lo, hi;
  SetupBox(lo, hi);
#if HV_BOX_MARCH
  // A brick inside the mesh, the eye outside its box (vtkHybridVolumeMapper): the ray
  // meets its cells exactly from g_tb0 to g_tb1, with no boundary between, so one
  // pass does what the entry, exit and peel passes do for other bricks.
  if (!(g_tb1 > g_tb0))
  {
    discard;
  }
  float tIn = g_tb0, tOut = g_tb1;
  // The faces the ray enters and leaves the box through: the slab bounds that give
  // g_tb0 and g_tb1 (min face on axis k when the ray goes along +k).
  int kIn = lo.x >= lo.y && lo.x >= lo.z ? 0 : (lo.y >= lo.z ? 1 : 2);
  int kOut = hi.x <= hi.y && hi.x <= hi.z ? 0 : (hi.y <= hi.z ? 1 : 2);
  int faceIn = 2 * kIn + (g_dir[kIn] < 0.0 ? 1 : 0);
  int faceOut = 2 * kOut + (g_dir[kOut] < 0.0 ? 0 : 1);
  if ((in_wallFaces & (1 << faceIn)) != 0)
  {
    BoundarySample(vec3(kIn == 0, kIn == 1, kIn == 2));
  }
#else
  float nd; // (PlaneT's normal along the ray, not needed here)
  float tIn = PlaneT(entry, g_dir, nd);
  ivec4 entry4 = texelFetch(in_triangles, entry);
  int exitTri = texelFetch(in_exitTri, px, 0).x;
  if (entry4.w == HV_NEIGHBOUR_MESH_BOUNDARY &&
    OutsideEdgeTo(entry4, exitTri, texelFetch(in_triangles, max(exitTri, 0))))
  {
    // Past a silhouette edge (see OutsideEdgeTo): the ray misses the mesh here.
    fragOutput0 = vec4(0.0);
    fragOutput1 = ivec2(floatBitsToInt(PeelExit(tIn, tIn)), entry);
    return;
  }
  if (entry4.w == HV_NEIGHBOUR_MESH_BOUNDARY && InBox(tIn))
  {
    BoundarySample(TriangleNormal(entry));
  }
  if (exitTri < 0)
  {
    // No exit behind the entry (a grazing ray): end this pixel's peels here.
    fragOutput0 = g_acc;
    fragOutput1 = ivec2(floatBitsToInt(3.0e38), entry);
    return;
  }
  float tOut = max(tIn, PlaneT(exitTri, g_dir, nd));
  int exitNeighbour = texelFetch(in_triangles, exitTri).w;
#endif
#if HV_STRUCTURED == 1
  float a = max(tIn, g_tb0), b = min(tOut, g_tb1);
  if (b > a)
  {
    float k = floor(a / in_lc);
    for (int m = 0; m < (1 << 22); ++m, k += 1.0)
    {
      float s0 = max(a, k * in_lc), s1 = min(b, (k + 1.0) * in_lc);
      if (s0 >= b || Opaque())
      {
        break;
      }
      if (s1 > s0)
      {
        vec2 v = VolumeValue(in_eye + 0.5 * (s0 + s1) * g_dir);
        vec4 o = Optics(v.x, v.y);
        if (o.x > 0.0)
        {
          Composite(OneMinusExp(o.x * (s1 - s0)), o.yzw);
        }
      }
    }
  }
#endif
#if HV_BOX_MARCH
  if ((in_wallFaces & (1 << faceOut)) != 0 && !Opaque())
  {
    BoundarySample(vec3(kOut == 0, kOut == 1, kOut == 2));
  }
  fragOutput0 = g_acc;
  fragOutput1 = ivec2(floatBitsToInt(3.0e38), -1);
#else
  if (exitNeighbour == HV_NEIGHBOUR_MESH_BOUNDARY && !Opaque() && InBox(tOut))
  {
    BoundarySample(TriangleNormal(exitTri));
  }
  fragOutput0 = g_acc;
  // Done when opaque or past the box; a cut face (-2) lies outside the open box, so
  // leaving through one after reaching the box is leaving the box.
  bool done = Opaque() || tOut >= g_tb1 || (exitNeighbour == HV_NEIGHBOUR_BRICK_CUT && tOut >= g_tb0);
  fragOutput1 = ivec2(floatBitsToInt(done ? 3.0e38 : PeelExit(tIn, tOut)), entry);
#endif
}
