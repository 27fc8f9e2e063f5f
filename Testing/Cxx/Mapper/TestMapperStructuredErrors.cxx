// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"
#include "hvTestDisplay.h"

#include "vtkDoubleArray.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// A box of 24 x 8 x 8 mixed cubes over [0, 3] x [0, 1]^2 (about 4.6K cells) with two
// point fields: "ramp", nearly linear along x, and "layer", a tanh step of width 0.02
// at x = 1.62 (narrower than a cell, so that a texture of about one voxel per cell
// smears it).
vtkSmartPointer<vtkUnstructuredGrid> NewBar()
{
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 3, 1, 1 };
  const int n[3] = { 24, 8, 8 };
  AddBox(g, lo, hi, n, MixedCubes);
  vtkNew<vtkDoubleArray> ramp, layer;
  ramp->SetName("ramp");
  layer->SetName("layer");
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
  {
    double x[3];
    g->GetPoint(p, x);
    ramp->InsertNextValue(x[0] / 3.0 + 0.05 * x[1] * x[2]);
    layer->InsertNextValue(0.5 + 0.5 * std::tanh((x[0] - 1.62) / 0.02));
  }
  g->GetPointData()->AddArray(ramp);
  g->GetPointData()->AddArray(layer);
  return g;
}

std::string BrushOn(const char* array, double low, double high, double smooth)
{
  char buf[256];
  std::snprintf(buf, sizeof(buf),
    ", \"focus_opacity\": 0.8, \"boundary\": \"none\", \"doi\": {\"combine\": \"or\", "
    "\"brushes\": [{\"array\": \"%s\", \"range\": [%g, %g], \"smooth\": %g}]}",
    array, low, high, smooth);
  return TF(buf);
}

void Print(const char* what, const Images& im)
{
  std::printf("  %s: %d empty, %d unstructured, %d structured (%d within the tolerance), "
              "largest structured error %.4f\n",
    what, im.Empty, im.Unstructured, im.Structured, im.Accurate, im.MaxStructuredError);
}

// StructuredErrorTolerance: still frames walk a brick only where its structured form
// would show. The budget fits every brick here, so without the check every non-empty
// brick is walked.
void TestStructuredErrors()
{
  vtkSmartPointer<vtkUnstructuredGrid> bar = NewBar();
  const double eye[3] = { 1.5, -4.5, 2.2 }, focal[3] = { 1.5, 0.5, 0.5 }, up[3] = { 0, 0, 1 };
  const std::string cam = Camera(eye, focal, up);
  const vtkIdType cellsPerBrick = 500;
  // The harness turns the check off; these renders use the mapper's default.
  vtkNew<vtkHybridVolumeMapper> fresh;
  const double tolerance = fresh->GetStructuredErrorTolerance();
  const MapperSettings check = [tolerance](vtkHybridVolumeMapper* m)
  { m->SetStructuredErrorTolerance(tolerance); };

  // A smooth field and a brush whose edges span several cells: every brick's texture
  // is as good as its walk.
  const std::string smooth = BrushOn("ramp", 0.3, 0.7, 0.3);
  Images checked, walked;
  if (!RenderBoth(bar, "ramp", smooth, cam, vtkHybridVolumeMapper::MEAN_VALUE, checked,
        vtkHybridVolumeMapper::STILL, cellsPerBrick, check) ||
    !RenderBoth(bar, "ramp", smooth, cam, vtkHybridVolumeMapper::MEAN_VALUE, walked,
      vtkHybridVolumeMapper::STILL, cellsPerBrick))
  {
    return;
  }
  Print("smooth, default tolerance", checked);
  Print("smooth, tolerance 0", walked);
  std::printf("  the mapper's default tolerance: %g\n", tolerance);
  hvtest::Check(walked.Structured == 0 && walked.Unstructured > 1 && walked.Accurate == 0,
    "structured errors: without the check the budget walks every non-empty brick");
  hvtest::Check(checked.Unstructured == 0 && checked.Structured == walked.Unstructured &&
      checked.Accurate == checked.Structured && checked.MaxStructuredError > 0 &&
      checked.MaxStructuredError <= tolerance,
    "structured errors: a smooth field keeps every brick structured, each within the "
    "tolerance");
  Compare("structured errors: smooth, checked bricks vs the reference", checked, StructuredBound,
    2.0 * StructuredBound);

  // A steep layer narrower than a cell, brushed at its middle: only the bricks it
  // crosses are not empty, and their textures smear it.
  const std::string steep = BrushOn("layer", 0.35, 0.65, 0.1);
  Images layerChecked, layerStructured;
  const MapperSettings allStructured = [tolerance](vtkHybridVolumeMapper* m)
  {
    m->SetTextureBudget(0);
    m->SetStructuredErrorTolerance(tolerance);
  };
  if (!RenderBoth(bar, "layer", steep, cam, vtkHybridVolumeMapper::MEAN_VALUE, layerChecked,
        vtkHybridVolumeMapper::STILL, cellsPerBrick, check) ||
    !RenderBoth(bar, "layer", steep, cam, vtkHybridVolumeMapper::MEAN_VALUE, layerStructured,
      vtkHybridVolumeMapper::STILL, cellsPerBrick, allStructured))
  {
    return;
  }
  Print("steep layer, default tolerance", layerChecked);
  Print("steep layer, budget 0", layerStructured);
  // The bricks the layer's brush only touches with its tails stay structured; exactly
  // those whose textures are off by more than the tolerance are walked.
  const int offBricks = layerStructured.Structured - layerStructured.Accurate;
  hvtest::Check(offBricks > 0 && layerChecked.Unstructured == offBricks &&
      layerChecked.Accurate == layerStructured.Accurate &&
      layerStructured.MaxStructuredError > tolerance,
    "structured errors: the bricks whose textures miss the steep layer (" +
      std::to_string(offBricks) + ") are walked, the others stay structured");
  // The walked image is the walk's (within 1/255 of the reference, as every walked
  // scene); the all-structured one is not, which is why the check walks them.
  Compare("structured errors: steep layer, checked bricks vs the reference", layerChecked,
    1.0 / 255.0, 2.0 / 255.0);
  const double structuredError = MaxDifference(layerStructured.Mapper, layerStructured.Reference);
  const double checkedError = MaxDifference(layerChecked.Mapper, layerChecked.Reference);
  std::printf("  steep layer: max difference to the reference %.4f walked, %.4f structured\n",
    checkedError, structuredError);
  hvtest::Check(structuredError > 4.0 * checkedError,
    "structured errors: the structured form of the layer's bricks would show");
}
}

int main()
{
  TestStructuredErrors();
  return ExitStatus();
}
