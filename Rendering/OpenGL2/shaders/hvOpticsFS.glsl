// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume optics library, joined into the walk and march fragment shaders at
// HV::Optics::Dec (after HV::Ray::Dec): the colour map, the DOI (opacity map,
// brushes), the optical model of a sample, the boundary samples and the front to
// back compositing of a ray, with the opacity-to-extinction rule of
// optical-model.md. It mirrors hvOptics.h (double on the CPU) operation for
// operation in float.
uniform samplerBuffer in_colorMap;   // (x, r, g, b) control points
uniform samplerBuffer in_opacityMap; // (x, d, 0, 0): the DOI as a function of s (HV_DOI_OPACITY_MAP)
uniform int in_colorMapSize;
uniform int in_opacityMapSize;
uniform float in_lc; // world units
uniform vec2 in_window;
uniform float in_focusOpacity;
uniform float in_contextOpacity;
uniform float in_contextLuminance;
uniform vec3 in_boundaryColor;
uniform float in_unitDistance;

vec4 g_acc = vec4(0.0); // premultiplied colour, alpha

//----------------------------------------------------------------------------
// Optical model (hvOptics.h)
vec3 ColorMap(float x)
{
  if (in_colorMapSize <= 0)
  {
    return vec3(x);
  }
  vec4 first = texelFetch(in_colorMap, 0);
  if (x <= first.x)
  {
    return first.yzw;
  }
  vec4 a = first;
  for (int i = 1; i < in_colorMapSize; ++i)
  {
    vec4 b = texelFetch(in_colorMap, i);
    if (x <= b.x)
    {
      float f = (x - a.x) / (b.x - a.x);
      return a.yzw + f * (b.yzw - a.yzw);
    }
    a = b;
  }
  return a.yzw;
}

#if HV_DOI_MODE == HV_DOI_OPACITY_MAP
// The DOI at window position x (unclamped): piecewise linear, constant beyond the ends
// (hvOptics.h EvaluateOpacityMap). A binary search for the first node at or after x: a
// brush's function has about 130 nodes, and the same number of steps in every lane.
float OpacityMap(float x)
{
  vec4 first = texelFetch(in_opacityMap, 0);
  vec4 last = texelFetch(in_opacityMap, in_opacityMapSize - 1);
  if (x <= first.x || in_opacityMapSize < 2)
  {
    return first.y;
  }
  if (x > last.x)
  {
    return last.y;
  }
  int lo = 0, hi = in_opacityMapSize - 1; // x(lo) < x <= x(hi)
  while (hi - lo > 1)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(in_opacityMap, mid).x < x)
    {
      lo = mid;
    }
    else
    {
      hi = mid;
    }
  }
  vec4 a = texelFetch(in_opacityMap, lo);
  vec4 b = texelFetch(in_opacityMap, hi);
  return b.x > a.x ? a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y) : b.y;
}
#endif

#if HV_DOI_MODE == HV_DOI_BRUSHES
uniform vec4 in_brushes[HV_MAX_SAMPLE_BRUSHES]; // (low, high, smooth, not) on the window axis (hvBrush.h)
uniform int in_brushCount;
uniform int in_brushAnd; // combine by min (fuzzy AND), else by max (OR)

// The brushes' DOI at window position x, combined (hvBrush.h EvaluateBrush, CombineBrushes).
float Brushes(float x)
{
  float d = in_brushCount > 0 && in_brushAnd == 0 ? 0.0 : 1.0;
  for (int i = 0; i < in_brushCount; ++i)
  {
    vec4 b = in_brushes[i];
    float dist = max(max(b.x - x, x - b.y), 0.0);
    float t = b.z > 0.0 ? min(dist / b.z, 1.0) : (dist > 0.0 ? 1.0 : 0.0);
    float v = 1.0 - t * t * (3.0 - 2.0 * t);
    v = b.w > 0.5 ? 1.0 - v : v;
    d = in_brushAnd != 0 ? min(d, v) : max(d, v);
  }
  return d;
}
#endif

// Extinction (x) and colour (yzw) of a sample; NaN scalars are transparent.
vec4 Optics(float s, float d)
{
  if (isnan(s))
  {
    return vec4(0.0);
  }
  float x = (s - in_window.x) / (in_window.y - in_window.x);
#if HV_DOI_MODE == HV_DOI_OPACITY_MAP
  d = OpacityMap(x);
#elif HV_DOI_MODE == HV_DOI_BRUSHES
  d = Brushes(x);
#endif
  d = isnan(d) ? 0.0 : clamp(d, 0.0, 1.0);
  float v = clamp(x, 0.0, 1.0);
  vec3 tf = ColorMap(v);
#if HV_MODEL == HV_MODEL_ISO
  float weight = d * max(0.0, 1.0 - abs(2.0 * v - 1.0));
#else
  float weight = d;
#endif
  float a = weight * in_focusOpacity;
  vec3 c = weight * tf + (1.0 - weight) * vec3(in_contextLuminance);
  float sigma = -log(1.0 - min(a, 1.0 - HV_MAX_SAMPLE_OPACITY_GAP)) / in_unitDistance;
  return vec4(sigma, c);
}

void Composite(float alpha, vec3 c)
{
  float w = (1.0 - g_acc.a) * alpha;
  g_acc.rgb += w * c;
  g_acc.a += w;
}

bool Opaque()
{
  return g_acc.a > 1.0 - 1e-6;
}

// 1 - exp(-x), accurate for small x as expm1 is.
float OneMinusExp(float x)
{
  return x < 1e-3 ? x * (1.0 - x * (0.5 - x * (1.0 / 6.0))) : 1.0 - exp(-x);
}

// The boundary sample (HV_BOUNDARY) of a crossing of the boundary with unit normal n.
void BoundarySample(vec3 n)
{
#if HV_BOUNDARY == HV_BOUNDARY_SILHOUETTE
  float nv = min(1.0, abs(dot(n, g_dir)));
  Composite(pow(1.0 - nv, 4.0) * in_contextOpacity, in_boundaryColor);
#elif HV_BOUNDARY == HV_BOUNDARY_SURFACE
  float nv = min(1.0, abs(dot(n, g_dir)));
  Composite(in_contextOpacity, in_boundaryColor * (0.2 + 0.8 * nv));
#endif
}

//----------------------------------------------------------------------------
// Integration of one cell segment (RayCaster::Integrate)
void Segment(float t0, vec2 v0, float t1, vec2 v1)
{
  // Clip to the brick box, with the values of the linear piece at the clip points.
  float a = max(t0, g_tb0), b = min(t1, g_tb1);
  if (!(b > a))
  {
    return;
  }
  if (a > t0 || b < t1)
  {
    vec2 slope = (v1 - v0) / (t1 - t0);
    vec2 va = v0 + (a - t0) * slope, vb = v0 + (b - t0) * slope;
    t0 = a;
    t1 = b;
    v0 = va;
    v1 = vb;
  }
  float len = t1 - t0;
  int n = max(1, int(ceil(len / in_lc)));
  float dt = len / float(n);
  for (int m = 0; m < n; ++m)
  {
    float f = (float(m) + 0.5) / float(n);
    vec4 o = Optics(v0.x + f * (v1.x - v0.x), v0.y + f * (v1.y - v0.y));
    if (o.x > 0.0)
    {
      Composite(OneMinusExp(o.x * dt), o.yzw);
    }
  }
}

