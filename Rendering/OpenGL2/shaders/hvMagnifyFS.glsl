// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume magnification (hvMagnify.h): the interactive preset's subsampled
// accumulation, one ray through the centre of each in_scale x in_scale block of
// pixels, to full resolution. A pixel whose own ray misses the mesh stays empty.
// Without in_matchCrossings the others are bilinear in the four nearest texels (the
// volume alone fades to nothing at the silhouette, as do those texels). With it
// (boundary samples, whose every layer and every change of |n.v| is a step in the
// image) they interpolate among those whose rays cross the same boundary layers as
// the pixel's: as many triangles, with |n.v| summing to within MatchTolerance. Where
// none does (the pixel's ray crosses a fold or sliver that falls between the texels'
// rays) it takes all that meet the mesh; where no texel's ray meets it the pixel
// stays empty, as the subsampled image has nothing of it.
// With in_boundary, what is interpolated is each texel's accumulation between its
// ray's first and last boundary samples (the first and last things it composites),
// and the pixel composites its own first and last samples around it.
uniform sampler2D in_image;         // premultiplied RGBA, one texel per ray
uniform sampler2D in_texelCrossings; // the texel's ray: boundary crossings, sum of |n.v|
uniform sampler2D in_crossings;      // the same of the pixel's ray
// The nearest and (negated) the farthest crossing: depth step + 0.999 |n.v|
// (hvCrossingFS.glsl), of the texel's ray and of the pixel's.
uniform sampler2D in_texelExtremes;
uniform sampler2D in_extremes;
uniform int in_scale;
uniform int in_matchCrossings;
uniform int in_boundary;             // 0 none, 1 silhouette, 2 surface
uniform float in_boundaryOpacity;
uniform vec3 in_boundaryColor;
uniform int in_lastComposited;       // the farthest crossing is the last sample
layout(location = 0) out vec4 fragOutput0;

// A boundary sample at |n.v| = nv, premultiplied (hvOpticsFS.glsl BoundarySample).
vec4 BoundarySample(float nv)
{
  if (in_boundary == 1)
  {
    float a = pow(1.0 - nv, 4.0) * in_boundaryOpacity;
    return vec4(a * in_boundaryColor, a);
  }
  return in_boundaryOpacity * vec4(in_boundaryColor * (0.2 + 0.8 * nv), 1.0);
}

vec4 Over(vec4 front, vec4 back)
{
  return front + (1.0 - front.a) * back;
}

// The ray's first and last boundary samples (vec4(0): none) from its crossings.
void Extremes(vec2 crossings, vec2 extremes, out vec4 first, out vec4 last)
{
  bool crossed = in_boundary != 0 && crossings.x > 0.5;
  vec2 nv = clamp(fract(vec2(extremes.x, -extremes.y)) / 0.999, 0.0, 1.0);
  first = crossed ? BoundarySample(nv.x) : vec4(0.0);
  last = crossed && crossings.x > 1.5 && in_lastComposited != 0 ? BoundarySample(nv.y) : vec4(0.0);
}

// What a texel's accumulation c holds between its first and last samples:
// c = first over (middle over last).
vec4 Middle(vec4 c, vec2 crossings, vec2 extremes)
{
  vec4 first, last;
  Extremes(crossings, extremes, first, last);
  // An opaque first sample (surfaces of context opacity 1) hides the rest; behind an
  // opaque last one, what lies between keeps its colour and takes its opacity.
  const float opaque = 1.0 - 1e-4;
  vec4 rest = first.a < opaque ? (c - first) / (1.0 - first.a) : vec4(0.0);
  float a = last.a < opaque ? 1.0 - (1.0 - rest.a) / (1.0 - last.a) : 1.0;
  return clamp(vec4(rest.rgb - (1.0 - a) * last.rgb, a), 0.0, 1.0);
}

// A change of |n.v| by 0.1 changes a surface sample's colour by 8% of the boundary
// colour times its opacity, a silhouette sample's opacity by at most 34% of the
// boundary opacity (optical-model.md): smaller steps are left to the filter, which
// keeps smoothly curved surfaces interpolated.
const float MatchTolerance = 0.1;

void main()
{
  vec2 crossings = texelFetch(in_crossings, ivec2(gl_FragCoord.xy), 0).rg;
  if (crossings.x < 0.5)
  {
    fragOutput0 = vec4(0.0);
    return;
  }
  // Texel coordinates of the pixel centre: texel i's ray passes (i + 0.5) * in_scale.
  vec2 x = gl_FragCoord.xy / float(in_scale) - 0.5;
  ivec2 i0 = ivec2(floor(x));
  vec2 f = x - vec2(i0);
  ivec2 last = textureSize(in_image, 0) - 1;
  vec4 same = vec4(0.0), inside = vec4(0.0);
  float sameWeight = 0.0, insideWeight = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 o = ivec2(k & 1, k >> 1);
    ivec2 t = clamp(i0 + o, ivec2(0), last);
    vec2 tent = mix(1.0 - f, f, vec2(o));
    vec2 texelCrossings = texelFetch(in_texelCrossings, t, 0).rg;
    float w = in_matchCrossings == 0 || texelCrossings.x > 0.5 ? tent.x * tent.y : 0.0;
    vec4 c = texelFetch(in_image, t, 0);
    c = in_boundary != 0 ? Middle(c, texelCrossings, texelFetch(in_texelExtremes, t, 0).rg) : c;
    inside += w * c;
    insideWeight += w;
    bool match = abs(texelCrossings.x - crossings.x) < 0.5 &&
      abs(texelCrossings.y - crossings.y) < MatchTolerance;
    w = in_matchCrossings == 0 || match ? w : 0.0;
    same += w * c;
    sameWeight += w;
  }
  if (!(sameWeight > 0.0 || insideWeight > 0.0))
  {
    fragOutput0 = vec4(0.0);
    return;
  }
  vec4 middle = sameWeight > 0.0 ? same / sameWeight : inside / insideWeight;
  vec4 firstSample, lastSample;
  Extremes(crossings, texelFetch(in_extremes, ivec2(gl_FragCoord.xy), 0).rg, firstSample,
    lastSample);
  fragOutput0 = Over(firstSample, Over(middle, lastSample));
}
