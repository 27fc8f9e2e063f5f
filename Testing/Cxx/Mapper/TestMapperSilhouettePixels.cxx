// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkMath.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Pixels at the silhouette: a box seen straight on, whose front face ends 1/1000
// pixel short of rows and columns of pixel centres. The rasterizer snaps corners
// (llvmpipe: to 1/256 pixel), so it gives pixels whose rays miss the box (by far
// more than float rounding) to the front face. They must stay empty, not get the
// surface's two samples. (A box reaching 1/1000 pixel past them has the converse:
// pixels whose rays meet it that the rasterizer gives to no front triangle; see the
// mapper's caveats.)
void TestSilhouettePixels()
{
  const double distance = 5.0, tanHalf = std::tan(vtkMath::RadiansFromDegrees(15.0));
  const double offset = -0.001; // pixels
  // ndc of the centre of pixel row (column) 100 of 128, plus the offset in pixels.
  const double ndc = (100.5 / Size) * 2.0 - 1.0 + offset * 2.0 / Size;
  const double half = ndc * tanHalf * (distance - 1.0);
  auto g = NewGrid();
  const double lo[3] = { -half, -half, -1 }, hi[3] = { half, half, 1 };
  const int n[3] = { 4, 4, 4 };
  AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  AddFields(g, 1.0);
  const double eye[3] = { 0, 0, distance }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 1, 0 };
  Images im;
  if (!RenderBoth(g, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.3"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    hvtest::Check(false, "silhouette pixels: rendered");
    return;
  }
  const int outside = DrawnOutside(im), missed = MissedInside(im);
  const std::string what = "box ending just short of pixel centres";
  std::printf("%s: %d pixels drawn outside the silhouette, %d inside it missed (bound 0)\n",
    what.c_str(), outside, missed);
  hvtest::Check(outside == 0 && missed == 0, what + ": the silhouette's pixels as the reference's");
  Compare(what + ", surface", im, 1.0 / 255.0, 2.0 / 255.0);
}
}

int main()
{
  TestSilhouettePixels();
  return ExitStatus();
}
