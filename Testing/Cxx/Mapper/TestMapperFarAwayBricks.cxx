// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// kD bricks far from the origin (offset 1e6): caps, welding and the box tests work
// in brick-local floats and size-relative tolerances.
void TestFarAwayBricks()
{
  auto g = NewGrid();
  const double lo[3] = { 1e6, 1e6, 1e6 }, hi[3] = { 1e6 + 2, 1e6 + 1.5, 1e6 + 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, MixedCubes);
  AddFields(g, 2.0);
  const double eye[3] = { 1e6 - 2.0, 1e6 - 2.6, 1e6 + 2.4 },
               focal[3] = { 1e6 + 1.0, 1e6 + 0.75, 1e6 + 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.4"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, im, vtkHybridVolumeMapper::STILL, 40))
  {
    hvtest::Check(
      im.Bricks >= 16, "far bricks: many small bricks (" + std::to_string(im.Bricks) + ")");
    Compare("bricks: 40 cells per brick, offset 1e6", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // Every brick structured: the bricks inside the box-shaped mesh box-march, their
  // walls found within float offsets from brick origins 1e6 away.
  Images structured;
  const MapperSettings budget0 = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  const bool ok =
    RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.4"), Camera(eye, focal, up),
      vtkHybridVolumeMapper::MEAN_VALUE, structured, vtkHybridVolumeMapper::STILL, 40, budget0);
  if (ok)
  {
    std::printf("  far bricks, budget 0: %d of %d drawn bricks box-marched\n",
      structured.BoxMarched, structured.RenderedBricks);
    hvtest::Check(structured.Structured > 0 && structured.BoxMarched > 0,
      "far bricks, budget 0: bricks box-march at offset 1e6");
    Compare("bricks: every brick structured, offset 1e6", structured, StructuredBound,
      2.0 * StructuredBound);
  }
}
}

int main()
{
  TestFarAwayBricks();
  return ExitStatus();
}
