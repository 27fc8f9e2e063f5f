// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <string>

using namespace hvtest;

namespace
{
// Two boxes that touch along x = 1, each with its own points: the interface keeps both
// boundary copies (two boundary samples there).
void TestTouching()
{
  auto g = NewGrid();
  const double lo0[3] = { 0, 0, 0 }, hi0[3] = { 1, 1, 1 }, lo1[3] = { 1, 0, 0 },
               hi1[3] = { 2, 1, 1 };
  const int n[3] = { 3, 3, 3 };
  AddBox(g, lo0, hi0, n, [](int, int, int) -> std::string { return "tet"; });
  AddBox(g, lo1, hi1, n, [](int, int, int) -> std::string { return "hex"; });
  AddFields(g, 2.0);
  const double eye[3] = { -3.0, -2.5, 2.2 }, focal[3] = { 1.0, 0.5, 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    hvtest::Check(
      im.Peels >= 2, "touching: at least two depth peels (" + std::to_string(im.Peels) + ")");
    Compare("two touching meshes, surface boundary", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // Interactive (at full resolution: no magnification error) goes on into the second
  // body too.
  const MapperSettings fullResolution = [](vtkHybridVolumeMapper* m)
  { m->SetInteractiveSubsampling(1); };
  Images fast;
  if (RenderBoth(g, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, fast,
        vtkHybridVolumeMapper::INTERACTIVE, -1, fullResolution))
  {
    Compare("two touching meshes, interactive at full resolution", fast, 1.0 / 255.0, 2.0 / 255.0);
  }
}
}

int main()
{
  TestTouching();
  return ExitStatus();
}
