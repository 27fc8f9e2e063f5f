// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume isoparametric interpolation (hvIsoparametric.h, in float) of the cell
// hvCellFS.glsl loaded, joined in at HV::Isoparametric::Dec (HV_SCHEME_ISOPARAMETRIC); other
// cells and points where Newton fails take the mean value. The cell types (HV_HEXAHEDRON,
// ...) and Newton's limits (HV_NEWTON_*) are the core's (hvProgramCache SharedDefines).

// hvIsoparametric.h: VTK's shape functions, inverted by Newton from the centre.
int ShapeFunctions(int type, vec3 pc, out float sf[8], out float dr[8], out float ds[8],
  out float dt[8])
{
  float r = pc.x, s = pc.y, t = pc.z, rm = 1.0 - r, sm = 1.0 - s, tm = 1.0 - t;
  for (int i = 0; i < 8; ++i)
  {
    sf[i] = 0.0;
    dr[i] = 0.0;
    ds[i] = 0.0;
    dt[i] = 0.0;
  }
  if (type == HV_HEXAHEDRON || type == HV_VOXEL)
  {
    float f[8] = float[8](rm * sm * tm, r * sm * tm, r * s * tm, rm * s * tm, rm * sm * t,
      r * sm * t, r * s * t, rm * s * t);
    float fr[8] = float[8](-sm * tm, sm * tm, s * tm, -s * tm, -sm * t, sm * t, s * t, -s * t);
    float fs[8] = float[8](-rm * tm, -r * tm, r * tm, rm * tm, -rm * t, -r * t, r * t, rm * t);
    float ft[8] = float[8](-rm * sm, -r * sm, -r * s, -rm * s, rm * sm, r * sm, r * s, rm * s);
    // Voxel points are hexahedron points 0 1 3 2 4 5 7 6.
    int m[8] = int[8](0, 1, 2, 3, 4, 5, 6, 7);
    if (type == HV_VOXEL)
    {
      m = int[8](0, 1, 3, 2, 4, 5, 7, 6);
    }
    for (int i = 0; i < 8; ++i)
    {
      sf[m[i]] = f[i];
      dr[m[i]] = fr[i];
      ds[m[i]] = fs[i];
      dt[m[i]] = ft[i];
    }
    return 8;
  }
  if (type == HV_WEDGE)
  {
    float u = 1.0 - r - s;
    sf[0] = u * tm; sf[1] = r * tm; sf[2] = s * tm; sf[3] = u * t; sf[4] = r * t; sf[5] = s * t;
    dr[0] = -tm; dr[1] = tm; dr[2] = 0.0; dr[3] = -t; dr[4] = t; dr[5] = 0.0;
    ds[0] = -tm; ds[1] = 0.0; ds[2] = tm; ds[3] = -t; ds[4] = 0.0; ds[5] = t;
    dt[0] = -u; dt[1] = -r; dt[2] = -s; dt[3] = u; dt[4] = r; dt[5] = s;
    return 6;
  }
  if (type == HV_PYRAMID)
  {
    sf[0] = rm * sm * tm; sf[1] = r * sm * tm; sf[2] = r * s * tm; sf[3] = rm * s * tm; sf[4] = t;
    dr[0] = -sm * tm; dr[1] = sm * tm; dr[2] = s * tm; dr[3] = -s * tm; dr[4] = 0.0;
    ds[0] = -rm * tm; ds[1] = -r * tm; ds[2] = r * tm; ds[3] = rm * tm; ds[4] = 0.0;
    dt[0] = -rm * sm; dt[1] = -r * sm; dt[2] = -r * s; dt[3] = -rm * s; dt[4] = 1.0;
    return 5;
  }
  return 0;
}

float Det3(vec3 a, vec3 b, vec3 c)
{
  return dot(a, cross(b, c));
}

vec2 IsoparametricValue(int type, int n, int first, int count, vec3 x)
{
  HV_IF(type != HV_HEXAHEDRON && type != HV_VOXEL && type != HV_WEDGE && type != HV_PYRAMID)
  {
    return MeanValue(n, first, count, x);
  }
  float sf[8], dr[8], ds[8], dt[8];
  vec3 pc = vec3(0.5);
  if (type == HV_PYRAMID)
  {
    vec3 base = (g_p[0] + g_p[1] + g_p[2] + g_p[3]) / 4.0;
    vec3 da = x - g_p[4], dl = base - g_p[4];
    float dist2 = dot(da, da), length2 = dot(dl, dl);
    if (dist2 == 0.0 || (length2 != 0.0 && dist2 / length2 < HV_APEX_SNAP2))
    {
      return g_pv[4];
    }
    pc = vec3(HV_PYRAMID_START);
  }
  bool converged = false;
  for (int it = 0; it < HV_NEWTON_MAX_STEPS && !converged; ++it)
  {
    ShapeFunctions(type, pc, sf, dr, ds, dt);
    vec3 f = vec3(0.0), rc = vec3(0.0), sc = vec3(0.0), tc = vec3(0.0);
    for (int i = 0; i < n; ++i)
    {
      f += g_p[i] * sf[i];
      rc += g_p[i] * dr[i];
      sc += g_p[i] * ds[i];
      tc += g_p[i] * dt[i];
    }
    f -= x;
    float d = Det3(rc, sc, tc);
    if (!(abs(d) >= HV_NEWTON_SINGULAR))
    {
      break;
    }
    vec3 next = vec3(pc.x - Det3(f, sc, tc) / d, pc.y - Det3(rc, f, tc) / d, pc.z - Det3(rc, sc, f) / d);
    converged = all(lessThan(abs(next - pc), vec3(HV_NEWTON_STEP)));
    pc = next;
    if (!converged && any(greaterThan(abs(pc), vec3(HV_NEWTON_DIVERGENCE))))
    {
      break;
    }
  }
  HV_IF(!converged)
  {
    return MeanValue(n, first, count, x);
  }
  ShapeFunctions(type, pc, sf, dr, ds, dt);
  vec2 v = vec2(0.0);
  for (int i = 0; i < n; ++i)
  {
    v += sf[i] * g_pv[i];
  }
  return v;
}
