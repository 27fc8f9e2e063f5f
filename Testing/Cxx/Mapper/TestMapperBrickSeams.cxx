// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Bricks: the same scene forced into many small kD bricks against one brick, and
// against the reference. Straddling cells are clipped to each brick's box, so every
// cell segment is integrated once; a seam would show as large errors on pixels
// whose rays cross brick faces, so the maximum difference is bounded too.
void TestBrickSeams()
{
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 2, 1.5, 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, MixedCubes);
  AddFields(g, 2.0);
  const double eye[3] = { -2.0, -2.6, 2.4 }, focal[3] = { 1.0, 0.75, 0.5 }, up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"doi\": \"doi\", \"unit_distance\": 0.4");
  Images one, many;
  if (RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, one,
        vtkHybridVolumeMapper::STILL, 0) &&
    RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, many,
      vtkHybridVolumeMapper::STILL, 40))
  {
    std::printf("  %d cells in %d bricks (%d drawn)\n", static_cast<int>(g->GetNumberOfCells()),
      many.Bricks, many.RenderedBricks);
    hvtest::Check(one.Bricks == 1 && many.Bricks >= 16,
      "bricks: many small bricks (" + std::to_string(many.Bricks) + ")");
    Compare("bricks: 40 cells per brick vs the reference", many, 1.0 / 255.0, 2.0 / 255.0);
    Images diff = many;
    diff.Reference = one.Mapper;
    // Measured: RMSE 1.5e-4, max 2.3e-3 (float); the window check compares the 8-bit
    // window of the bricked render with the one-brick float image.
    Compare("bricks: 40 cells per brick vs one brick (seams)", diff, 1.0 / 255.0, 2.0 / 255.0);
    const double maxError = MaxDifference(many.Mapper, one.Mapper);
    hvtest::Check(
      maxError < 0.1, "bricks: no seam (max difference " + std::to_string(maxError) + ")");
  }

  // Two touching meshes (duplicated interface faces at x = 1, a likely split plane),
  // a surface boundary, small bricks.
  auto t = NewGrid();
  const double lo0[3] = { 0, 0, 0 }, hi0[3] = { 1, 1, 1 }, lo1[3] = { 1, 0, 0 },
               hi1[3] = { 2, 1, 1 };
  const int m[3] = { 3, 3, 3 };
  AddBox(t, lo0, hi0, m, [](int, int, int) -> std::string { return "tet"; });
  AddBox(t, lo1, hi1, m, [](int, int, int) -> std::string { return "hex"; });
  AddFields(t, 2.0);
  const double eye2[3] = { -3.0, -2.5, 2.2 }, focal2[3] = { 1.0, 0.5, 0.5 };
  Images touching;
  if (RenderBoth(t, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye2, focal2, up), vtkHybridVolumeMapper::MEAN_VALUE, touching,
        vtkHybridVolumeMapper::STILL, 30))
  {
    std::printf("  touching meshes: %d bricks\n", touching.Bricks);
    Compare("bricks: two touching meshes, 30 cells per brick, surface", touching, 1.0 / 255.0,
      2.0 / 255.0);
  }
  // The same with every brick structured (budget 0): entry and exit peeled
  // separately, so the duplicated interface faces leave one mesh and enter the next.
  const MapperSettings budget0 = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  Images touchingStructured;
  if (RenderBoth(t, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye2, focal2, up), vtkHybridVolumeMapper::MEAN_VALUE, touchingStructured,
        vtkHybridVolumeMapper::STILL, 30, budget0))
  {
    std::printf("  touching meshes, budget 0: %d bricks, %d structured, %d unstructured\n",
      touchingStructured.Bricks, touchingStructured.Structured, touchingStructured.Unstructured);
    hvtest::Check(touchingStructured.Unstructured == 0 && touchingStructured.Structured > 0,
      "bricks: touching meshes, budget 0: every brick structured");
    Compare("bricks: two touching meshes, every brick structured, surface", touchingStructured,
      StructuredBound, 2.0 * StructuredBound);
  }
}
}

int main()
{
  TestBrickSeams();
  return ExitStatus();
}
