// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// Composites the premultiplied image of the volume (one texel per pixel of the
// viewport) over the framebuffer (blend ONE, ONE_MINUS_SRC_ALPHA):
// pixel = C + (1 - A) * background.
uniform sampler2D in_image;
uniform vec2 in_origin; // viewport origin in window pixels
layout(location = 0) out vec4 fragOutput0;
void main()
{
  fragOutput0 = texelFetch(in_image, ivec2(gl_FragCoord.xy - in_origin), 0);
}
