// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
// HybridVolume peel test, fragment shader (one full-screen triangle after a peel,
// under an occlusion query): passes where a ray of the brick may go on behind this
// peel, i.e. it had an entry and is not done (opaque or past the box: exit 3e38).
// When no fragment passes, the brick's peels end without another entry pass, which
// would raster every boundary triangle to find nothing.
uniform isampler2D in_entry; // this peel's entry triangle, -1 none
uniform isampler2D in_exit;  // this peel's (floatBitsToInt(exit t), entry triangle)
uniform int in_fromEye;      // this peel started every ray at the eye (no entries)

layout(location = 0) out int fragOutput0;

void main()
{
  ivec2 px = ivec2(gl_FragCoord.xy);
  if ((in_fromEye == 0 && texelFetch(in_entry, px, 0).x < 0) ||
    intBitsToFloat(texelFetch(in_exit, px, 0).x) >= 3.0e38)
  {
    discard;
  }
  fragOutput0 = 0; // colour writes are masked: only the query counts
}
