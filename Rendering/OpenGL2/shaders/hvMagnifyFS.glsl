//VTK::System::Dec
// HybridVolume magnification (hvMagnify.h): the interactive preset's subsampled
// accumulation, one ray through the centre of each in_scale x in_scale block of
// pixels, to full resolution. A pixel whose own ray misses the mesh stays empty; the
// others interpolate bilinearly among the four nearest texels whose rays meet the
// mesh (none of them does only beside a sliver thinner than a texel: the pixel stays
// empty, as the subsampled image has nothing of it).
uniform sampler2D in_image;         // premultiplied RGBA, one texel per ray
uniform sampler2D in_texelCoverage; // 1 where the texel's ray meets the mesh
uniform sampler2D in_coverage;      // 1 where the pixel's ray meets the mesh
uniform int in_scale;
layout(location = 0) out vec4 fragOutput0;

void main()
{
  if (texelFetch(in_coverage, ivec2(gl_FragCoord.xy), 0).r < 0.5)
  {
    fragOutput0 = vec4(0.0);
    return;
  }
  // Texel coordinates of the pixel centre: texel i's ray passes (i + 0.5) * in_scale.
  vec2 x = gl_FragCoord.xy / float(in_scale) - 0.5;
  ivec2 i0 = ivec2(floor(x));
  vec2 f = x - vec2(i0);
  ivec2 last = textureSize(in_image, 0) - 1;
  vec4 sum = vec4(0.0);
  float weight = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 o = ivec2(k & 1, k >> 1);
    ivec2 t = clamp(i0 + o, ivec2(0), last);
    vec2 tent = mix(1.0 - f, f, vec2(o));
    float w = tent.x * tent.y * texelFetch(in_texelCoverage, t, 0).r;
    sum += w * texelFetch(in_image, t, 0);
    weight += w;
  }
  fragOutput0 = weight > 0.0 ? sum / weight : vec4(0.0);
}
