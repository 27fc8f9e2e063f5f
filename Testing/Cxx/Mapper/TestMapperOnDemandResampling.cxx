// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Resampling on demand: zoomed in on the inlet, the bricks outside the view are
// neither resampled nor given a 3D texture, and the image still matches the reference.
void TestOnDemandResampling()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, "
                         "0.71, 0.02, 0.15]], \"window\": [300.0, 400.0], \"focus_opacity\": 0.8, "
                         "\"context_opacity\": 0.3, \"boundary\": \"surface\", "
                         "\"unit_distance\": 0.5, \"background\": [0.1, 0.1, 0.15]}";
  const double eye[3] = { 0.3, -1.2, 0.6 }, focal[3] = { 0.3, 0.5, 0.45 }, up[3] = { 0, 0, 1 };
  Images zoomed;
  const MapperSettings budget0 = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  const bool ok = RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
    vtkHybridVolumeMapper::MEAN_VALUE, zoomed, vtkHybridVolumeMapper::STILL, 4000, budget0);
  if (!ok)
  {
    hvtest::Check(false, "on demand: rendered");
    return;
  }
  std::printf("  on demand: %d bricks, %d structured, %d drawn, %d resampled\n", zoomed.Bricks,
    zoomed.Structured, zoomed.RenderedBricks, zoomed.Resampled);
  hvtest::Check(zoomed.Unstructured == 0 && zoomed.Resampled > 0 &&
      zoomed.Resampled <= zoomed.RenderedBricks && zoomed.Resampled < zoomed.Structured,
    "on demand: only the drawn structured bricks are resampled");
  Compare("on demand: zoomed in, every brick structured, surface", zoomed, StructuredBound,
    2.0 * StructuredBound);
}
}

int main()
{
  TestOnDemandResampling();
  return ExitStatus();
}
