//VTK::System::Dec
// Composites the premultiplied image of the volume over the framebuffer
// (blend ONE, ONE_MINUS_SRC_ALPHA): pixel = C + (1 - A) * background. The image may
// be subsampled (interactive preset): it is then read with bilinear filtering.
uniform sampler2D in_image;
uniform vec2 in_origin;   // viewport origin in window pixels
uniform vec2 in_texScale; // 1 / (image size in texels * pixels per texel)
layout(location = 0) out vec4 fragOutput0;
void main()
{
  fragOutput0 = texture(in_image, (gl_FragCoord.xy - in_origin) * in_texScale);
}
