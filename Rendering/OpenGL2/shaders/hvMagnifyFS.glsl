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
uniform sampler2D in_image;         // premultiplied RGBA, one texel per ray
uniform sampler2D in_texelCrossings; // the texel's ray: boundary crossings, sum of |n.v|
uniform sampler2D in_crossings;      // the same of the pixel's ray
uniform int in_scale;
uniform int in_matchCrossings;
layout(location = 0) out vec4 fragOutput0;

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
    inside += w * c;
    insideWeight += w;
    bool match = abs(texelCrossings.x - crossings.x) < 0.5 &&
      abs(texelCrossings.y - crossings.y) < MatchTolerance;
    w = in_matchCrossings == 0 || match ? w : 0.0;
    same += w * c;
    sameWeight += w;
  }
  fragOutput0 = sameWeight > 0.0
    ? same / sameWeight
    : (insideWeight > 0.0 ? inside / insideWeight : vec4(0.0));
}
