// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"
#include "hvTestDisplay.h"

#include "vtkDoubleArray.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

double RMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    sum += (a[i] - b[i]) * (a[i] - b[i]);
  }
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

void Print(const char* what, const Images& im)
{
  std::printf("  %s: %d empty, %d unstructured, %d structured (%d within the tolerance), "
              "largest brick error %.4f, over the scene %.4f\n",
    what, im.Empty, im.Unstructured, im.Structured, im.Accurate, im.MaxStructuredError,
    im.StructuredSceneError);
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
      checked.Accurate == checked.Structured && checked.StructuredSceneError > 0 &&
      checked.StructuredSceneError <= tolerance,
    "structured errors: a smooth field keeps every brick structured, each within the "
    "tolerance");
  Compare("structured errors: smooth, checked bricks vs the reference", checked, StructuredBound,
    2.0 * StructuredBound);

  // A steep layer narrower than a cell, brushed at its middle: only the bricks it
  // crosses are not empty, and their textures smear it.
  const std::string steep = BrushOn("layer", 0.35, 0.65, 0.1);
  Images layerChecked, layerStructured;
  // Tolerance 1: every brick structured, and the error they would leave over the scene.
  const MapperSettings allStructured = [](vtkHybridVolumeMapper* m)
  { m->SetStructuredErrorTolerance(1.0); };
  if (!RenderBoth(bar, "layer", steep, cam, vtkHybridVolumeMapper::MEAN_VALUE, layerChecked,
        vtkHybridVolumeMapper::STILL, cellsPerBrick, check) ||
    !RenderBoth(bar, "layer", steep, cam, vtkHybridVolumeMapper::MEAN_VALUE, layerStructured,
      vtkHybridVolumeMapper::STILL, cellsPerBrick, allStructured))
  {
    return;
  }
  Print("steep layer, default tolerance", layerChecked);
  Print("steep layer, tolerance 1", layerStructured);
  // The bricks whose textures are off by more than the tolerance are walked: some of
  // the layer's bricks (its brush's tails leave others within it).
  hvtest::Check(layerStructured.Unstructured == 0 &&
      layerStructured.MaxStructuredError > tolerance && layerChecked.Unstructured > 0 &&
      layerChecked.Unstructured + layerChecked.Accurate == layerStructured.Structured &&
      layerChecked.StructuredSceneError <= tolerance,
    "structured errors: the layer's bricks whose textures are off by more than the "
    "tolerance are walked, the others stay structured");
  // What the walked bricks buy: the image is within the walk's bound of the reference
  // (measured 0.0015 float RMSE), and far closer to it than with every brick structured.
  Compare("structured errors: steep layer, checked bricks vs the reference", layerChecked,
    1.0 / 255.0, 2.0 / 255.0);
  const double structuredError = RMSE(layerStructured.Mapper, layerStructured.Reference);
  const double checkedError = RMSE(layerChecked.Mapper, layerChecked.Reference);
  std::printf("  steep layer: RMSE to the reference %.5f checked, %.5f all structured\n",
    checkedError, structuredError);
  hvtest::Check(checkedError < 0.25 * structuredError,
    "structured errors: walking the layer's worst bricks brings the image closer to the "
    "reference");
}
}

int main()
{
  TestStructuredErrors();
  return ExitStatus();
}
