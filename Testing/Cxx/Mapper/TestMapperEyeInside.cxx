// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>

using namespace hvtest;

namespace
{
// An eye inside the mesh: rays start in the cell around it. In one arm of the U block
// looking across the notch into the other arm (the ray leaves and re-enters); in the
// bricked demo channel, with every brick structured but the eye's, which only the
// walk can start in.
void TestEyeInside()
{
  auto g = NewUBlock();
  const double eye[3] = { 0.45, 2.35, 0.55 }, focal[3] = { 2.6, 2.0, 0.45 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"unit_distance\": 0.5"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    Compare("eye inside the U block, surface", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The eye on the face between a hexahedron and tetrahedra (on a tetrahedron edge):
  // each ray starts in the cell it leaves the eye into.
  const double onFace[3] = { 1.0, 0.5, 0.5 }, onFaceFocal[3] = { 2.6, 2.2, 0.45 };
  Images face;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"),
        Camera(onFace, onFaceFocal, up), vtkHybridVolumeMapper::MEAN_VALUE, face))
  {
    Compare("eye on a shared face of the U block", face, 1.0 / 255.0, 2.0 / 255.0);
  }
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const double demoEye[3] = { 0.7, 0.45, 0.4 }, demoFocal[3] = { 3.0, 0.55, 0.3 };
  const MapperSettings budget0 = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  Images channel;
  const bool ok = RenderBoth(demo, "Temperature",
    "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [1.0, 0.71, 0.02, 0.15]], \"window\": [300.0, "
    "400.0], \"boundary\": \"silhouette\", \"unit_distance\": 0.5, \"background\": [0.1, 0.1, "
    "0.15]}",
    Camera(demoEye, demoFocal, up), vtkHybridVolumeMapper::MEAN_VALUE, channel,
    vtkHybridVolumeMapper::STILL, 4000, budget0);
  if (ok)
  {
    std::printf("  eye inside the channel: %d bricks, %d unstructured, %d structured\n",
      channel.Bricks, channel.Unstructured, channel.Structured);
    hvtest::Check(channel.Unstructured == 1, "eye inside, budget 0: the eye's brick is walked");
    Compare("eye inside the bricked demo channel, budget 0", channel, StructuredBound,
      2.0 * StructuredBound);
  }
}
}

int main()
{
  TestEyeInside();
  return ExitStatus();
}
