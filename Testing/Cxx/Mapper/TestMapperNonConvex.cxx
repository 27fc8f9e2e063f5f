// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"

#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// A U-shaped block (hexahedra, tetrahedra and wedges): rays through both arms cross
// the boundary four times.
void TestNonConvex()
{
  auto g = NewUBlock();
  // Looking along +x through both arms (slightly from above and the side).
  const double eye[3] = { -6.0, 2.4, 1.4 }, focal[3] = { 1.5, 1.6, 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    hvtest::Check(
      im.Peels >= 2, "non-convex: at least two depth peels (" + std::to_string(im.Peels) + ")");
    Compare("non-convex U block, 4 boundary crossings", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The interactive preset peels on behind the first exit too (with one peel per
  // brick the far arm is missing: RMSE 0.044 here). At full resolution (no
  // magnification error) it is held to the still bound.
  const MapperSettings fullResolution = [](vtkHybridVolumeMapper* m)
  { m->SetInteractiveSubsampling(1); };
  Images fast;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::LINEAR, fast, vtkHybridVolumeMapper::INTERACTIVE, -1,
        fullResolution))
  {
    Compare("non-convex U block, interactive at full resolution", fast, 1.0 / 255.0, 2.0 / 255.0);
  }
  // DOI data outside [0,1] are clamped before interpolation (optical-model.md), as the
  // reference does: a DOI of 2.4 d - 0.7 (range -0.7..1.7).
  {
    vtkDataArray* doi = g->GetPointData()->GetArray("doi");
    vtkNew<vtkDoubleArray> wide;
    wide->SetName("doiWide");
    for (vtkIdType p = 0; p < doi->GetNumberOfTuples(); ++p)
    {
      wide->InsertNextValue(2.4 * doi->GetComponent(p, 0) - 0.7);
    }
    g->GetPointData()->AddArray(wide);
    Images clamped;
    if (RenderBoth(g, "s", TF(", \"doi\": \"doiWide\", \"unit_distance\": 0.5"),
          Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, clamped))
    {
      Compare(
        "non-convex U block, DOI data outside [0,1] clamped", clamped, 1.0 / 255.0, 2.0 / 255.0);
    }
  }
  // Every brick structured (budget 0, bricks of at most 4 cells, resampled finely: a
  // brick of 4 cells gets 2 voxels per axis at scale 1).
  const MapperSettings budget0 = [](vtkHybridVolumeMapper* m)
  {
    m->SetTextureBudget(0);
    m->SetResampleResolutionScale(16.0);
  };
  Images structured;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, structured, vtkHybridVolumeMapper::STILL, 4, budget0))
  {
    std::printf("  non-convex, budget 0: %d bricks, %d structured, %d unstructured, %d peels\n",
      structured.Bricks, structured.Structured, structured.Unstructured, structured.Peels);
    hvtest::Check(structured.Unstructured == 0 && structured.Structured > 1,
      "non-convex, budget 0: every brick structured");
    Compare("non-convex U block, every brick structured", structured, StructuredBound,
      2.0 * StructuredBound);
  }
}
}

int main()
{
  TestNonConvex();
  return ExitStatus();
}
