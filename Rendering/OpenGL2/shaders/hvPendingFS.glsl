// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//HV::Defines
// HybridVolume peel test, fragment shader (one full-screen triangle after a peel,
// under an occlusion query): passes where a ray of the brick may go on behind this
// peel, i.e. it had an entry and is not done (opaque or past the box: exit 3e38).
// When no fragment passes, the brick's peels end without another entry pass, which
// would raster every boundary triangle to find nothing. With in_stepCapTest (once
// after a walked brick's peels) it passes instead where a walk stopped at its step
// cap (hvWalkFS.glsl), which no later peel of the brick overwrites (the ray is done).
uniform isampler2D in_entry; // this peel's entry triangle, -1 none
uniform isampler2D in_exit;  // this peel's (floatBitsToInt(exit t), entry triangle)
uniform int in_fromEye;      // this peel started every ray at the eye (no entries)
uniform int in_stepCapTest;

layout(location = 0) out int fragOutput0;

void main()
{
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 exit = texelFetch(in_exit, px, 0).xy;
  bool done = intBitsToFloat(exit.x) >= 3.0e38;
  if (in_stepCapTest != 0 ? !(done && exit.y == HV_EXIT_STEP_CAPPED)
                          : (in_fromEye == 0 && texelFetch(in_entry, px, 0).x < 0) || done)
  {
    discard;
  }
  fragOutput0 = 0; // colour writes are masked: only the query counts
}
