// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkPoints.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Warped hexahedra: jittered corners make every face non-planar, so the boundary and
// the cells depend on how each quad is split into triangles (along its diagonal
// through the smallest point id). Bricks must split them as the whole mesh does,
// whatever order their points come in; a cap that did not fit its cell's triangles
// or a boundary split along the other diagonal shows along the kD planes.
void TestWarped()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 10, 10, 10 };
  AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  vtkPoints* pts = g->GetPoints();
  for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
  {
    double x[3];
    pts->GetPoint(p, x);
    const double d = static_cast<double>(p);
    for (int a = 0; a < 3; ++a)
    {
      // Deterministic jitter of up to a quarter of the spacing 0.2, then a twist.
      x[a] += 0.05 * std::sin(12.9898 * d + 78.233 * a + 0.5 * a * d);
    }
    const double angle = 0.6 * (x[2] + 1.0);
    const double rx = x[0] * std::cos(angle) - x[1] * std::sin(angle);
    const double ry = x[0] * std::sin(angle) + x[1] * std::cos(angle);
    pts->SetPoint(p, rx, ry, x[2] + 0.3 * x[0]);
  }
  AddFields(g, 1.0);
  const double eye[3] = { -3.2, -3.6, 2.6 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
  for (const char* boundary : { "silhouette", "surface" })
  {
    const std::string tf = TF(std::string(", \"doi\": \"doi\", \"boundary\": \"") + boundary +
      "\", \"context_opacity\": 0.25, \"unit_distance\": 0.5");
    Images one, many;
    if (RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, one,
          vtkHybridVolumeMapper::STILL, 0) &&
      RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, many,
        vtkHybridVolumeMapper::STILL, 120))
    {
      std::printf("  warped hexahedra: %d bricks\n", many.Bricks);
      hvtest::Check(many.Bricks >= 8, "warped hexahedra: many bricks");
      Compare(
        std::string("warped hexahedra, one brick, ") + boundary, one, 1.0 / 255.0, 2.0 / 255.0);
      Compare(std::string("warped hexahedra, 120 cells per brick, ") + boundary, many, 1.0 / 255.0,
        2.0 / 255.0);
      // Measured: max 5.6e-4 (silhouette) and 4.2e-4 (surface), as in one brick; with
      // quads split by local point order 0.49 and 0.63, with caps fanned 0.14, with
      // rays nudged into the rasterizer's triangle instead of entering the one across
      // the edge they pass 0.019.
      const double maxError = MaxDifference(many.Mapper, many.Reference);
      std::printf(
        "  warped hexahedra in bricks, %s: max difference %.3g (bound 0.01)\n", boundary, maxError);
      hvtest::Check(
        maxError < 0.01, std::string("warped hexahedra in bricks: no seam, ") + boundary);
      // Pixels at the silhouette that the rasterizer gives to a boundary triangle their
      // ray misses: nothing to draw there (surfaces: two samples of opacity 0.25).
      const int outside = DrawnOutside(one) + DrawnOutside(many);
      std::printf("  warped hexahedra, %s: %d pixels drawn outside the silhouette (bound 0)\n",
        boundary, outside);
      hvtest::Check(
        outside == 0, std::string("warped hexahedra: nothing outside the silhouette, ") + boundary);
    }
  }
}
}

int main()
{
  TestWarped();
  return ExitStatus();
}
