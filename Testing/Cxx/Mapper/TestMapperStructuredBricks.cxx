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
// Structured bricks: a texture budget of 0 makes every non-empty brick structured
// (ray-marched in its resampled 3D texture); DOI 0 everywhere makes every brick
// empty (boundary only).
void TestStructuredBricks()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = DemoTransferFunction();
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  Images unstructured, structured;
  const bool ok = RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
    vtkHybridVolumeMapper::MEAN_VALUE, unstructured, vtkHybridVolumeMapper::STILL, 10000);
  const MapperSettings budget0 = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  const bool ok2 = ok &&
    RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE,
      structured, vtkHybridVolumeMapper::STILL, 10000, budget0);
  if (ok2)
  {
    std::printf(
      "  default budget: %d empty, %d unstructured, %d structured bricks; %lld + %lld bytes\n",
      unstructured.Empty, unstructured.Unstructured, unstructured.Structured,
      unstructured.UnstructuredBytes, unstructured.StructuredBytes);
    std::printf("  budget 0: %d empty, %d unstructured, %d structured bricks; %lld + %lld bytes\n",
      structured.Empty, structured.Unstructured, structured.Structured,
      structured.UnstructuredBytes, structured.StructuredBytes);
    hvtest::Check(unstructured.Structured == 0 && unstructured.Unstructured > 0,
      "structured: the default budget keeps the demo's bricks unstructured");
    hvtest::Check(structured.Unstructured == 0 && structured.UnstructuredBytes == 0 &&
        structured.Structured > 0 &&
        structured.Empty + structured.Structured == unstructured.Empty + unstructured.Unstructured,
      "structured: budget 0 makes every non-empty brick structured");
    hvtest::Check(structured.GLError == 0, "structured: no OpenGL error");
    // The channel's bricks away from the obstacle lie inside the mesh, walls on
    // their faces: one box march each (the silhouettes of the walls included).
    std::printf("  budget 0: %d of %d drawn bricks box-marched, %d peels\n", structured.BoxMarched,
      structured.RenderedBricks, structured.Peels);
    hvtest::Check(structured.BoxMarched > 0 && structured.BoxMarched < structured.RenderedBricks,
      "structured: bricks inside the mesh are box-marched, the others peel");
    // Measured (EXACT resampling, about one voxel per cell): 2.1e-3 against the
    // reference (the all-unstructured image has 1.9e-3, one silhouette pixel), 8.8e-4
    // against the unstructured image (max 0.017: no seam), 1.8e-3 over the covered
    // pixels. The bound leaves 5x for the resampling error of rougher fields.
    Compare("structured: demo mesh, every brick structured vs the reference", structured,
      StructuredBound, 2.0 * StructuredBound);
    Images diff = structured;
    diff.Reference = unstructured.Mapper;
    Compare("structured: every brick structured vs every brick unstructured", diff, StructuredBound,
      2.0 * StructuredBound);
    const double maxError = MaxDifference(structured.Mapper, structured.Reference);
    // Against the reference, not the unstructured image: that one has a silhouette
    // pixel off by 0.24 (a ray grazing a wall), which the box march of the structured
    // bricks draws from the wall's plane. Measured: max 0.017.
    hvtest::Check(maxError < 0.1,
      "structured: no seam against the reference image (max difference " +
        std::to_string(maxError) + ")");
    // The same over the pixels the volume covers (reference alpha > 0.01), so the
    // empty background does not dilute it; and the volume is really drawn (the
    // structured image is not the boundary alone).
    double sum = 0.0, volume = 0.0;
    std::size_t covered = 0;
    for (std::size_t p = 0; p < structured.Mapper.size() / 4; ++p)
    {
      if (structured.Reference[4 * p + 3] > 0.01)
      {
        ++covered;
        for (int c = 0; c < 4; ++c)
        {
          const double d = structured.Mapper[4 * p + c] - unstructured.Mapper[4 * p + c];
          sum += d * d;
        }
        volume += structured.Mapper[4 * p + 3];
      }
    }
    const double coveredRMSE = covered ? std::sqrt(sum / (4.0 * covered)) : 0.0;
    std::printf("  structured vs unstructured over %zu covered pixels: RMSE %.3g (bound %.3g); "
                "mean alpha %.3g\n",
      covered, coveredRMSE, StructuredBound, covered ? volume / covered : 0.0);
    hvtest::Check(covered > 100 && coveredRMSE <= StructuredBound && volume > 0.05 * covered,
      "structured: covered pixels within the bound of the unstructured image");

    // A budget halfway between all structured and all unstructured: a mix of both
    // classes, every brick texture within the budget.
    const long long budget = structured.StructuredBytes +
      (unstructured.UnstructuredBytes - structured.StructuredBytes) / 2;
    const MapperSettings half = [budget](vtkHybridVolumeMapper* m) { m->SetTextureBudget(budget); };
    Images mixed;
    if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
          vtkHybridVolumeMapper::MEAN_VALUE, mixed, vtkHybridVolumeMapper::STILL, 10000, half))
    {
      std::printf(
        "  budget %lld: %d empty, %d unstructured, %d structured bricks; %lld + %lld bytes\n",
        budget, mixed.Empty, mixed.Unstructured, mixed.Structured, mixed.UnstructuredBytes,
        mixed.StructuredBytes);
      hvtest::Check(mixed.Unstructured > 0 && mixed.Structured > 0,
        "structured: half the budget mixes both classes");
      hvtest::Check(mixed.UnstructuredBytes + mixed.StructuredBytes <= budget,
        "structured: the bricks' textures within the budget");
      Compare("structured: mixed classes vs the reference", mixed, StructuredBound,
        2.0 * StructuredBound);
    }
  }

  // DOI 0 everywhere: every brick empty, the boundary only, as the reference draws it.
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 2, 1.5, 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, MixedCubes);
  AddFields(g, 2.0);
  vtkNew<vtkDoubleArray> zero;
  zero->SetName("zero");
  zero->SetNumberOfTuples(g->GetNumberOfPoints());
  zero->Fill(0.0);
  g->GetPointData()->AddArray(zero);
  const double eye2[3] = { -2.0, -2.6, 2.4 }, focal2[3] = { 1.0, 0.75, 0.5 };
  Images boundary;
  if (RenderBoth(g, "s",
        TF(", \"doi\": \"zero\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye2, focal2, up), vtkHybridVolumeMapper::MEAN_VALUE, boundary,
        vtkHybridVolumeMapper::STILL, 40))
  {
    std::printf("  DOI 0: %d bricks, %d empty, %d unstructured, %d structured\n", boundary.Bricks,
      boundary.Empty, boundary.Unstructured, boundary.Structured);
    hvtest::Check(boundary.Bricks >= 16 && boundary.Unstructured == 0 && boundary.Structured == 0 &&
        boundary.Empty > 0,
      "structured: DOI 0 makes every brick empty");
    Compare("structured: DOI 0, boundary only (surface) vs the reference", boundary, 1.0 / 255.0,
      2.0 / 255.0);
  }

  // Budget changes on one mapper in one window: the bricks are classified again
  // without preparing the mesh again, and going back gives the first image exactly.
  {
    vtkNew<vtkHybridVolumeScene> scene;
    scene->ParseTransferFunction(TF(", \"doi\": \"doi\", \"unit_distance\": 0.4").c_str());
    scene->ParseCamera(Camera(eye2, focal2, up).c_str());
    vtkNew<vtkHybridVolumeMapper> mapper;
    mapper->SetInputData(g);
    mapper->SetScalarArrayName("s");
    mapper->SetMaxCellsPerBrick(40);
    mapper->CaptureImageOn();
    mapper->SetStructuredErrorTolerance(0.0); // the budget's classes alone, as RenderBoth
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(volume);
    auto window = hvtest::NewWindow(64, 64);
    window->AddRenderer(renderer);
    mapper->ApplyScene(scene, property, renderer);
    renderer->ResetCameraClippingRange();
    auto render = [&]()
    {
      window->Render();
      return CapturedImage(mapper);
    };
    const auto maxDiff = MaxDifference;
    const std::vector<float> first = render();
    const int unstructuredFirst = mapper->GetLastRenderStatistics()->GetNumberOfUnstructuredBricks();
    mapper->SetTextureBudget(0);
    const std::vector<float> zero = render();
    const int structuredZero = mapper->GetLastRenderStatistics()->GetNumberOfStructuredBricks();
    mapper->SetTextureBudget(vtkIdType(512) << 20);
    const std::vector<float> back = render();
    std::printf("  budget switch: %d unstructured, then %d structured; difference %.3g, back %.3g; "
                "%d mesh preparations\n",
      unstructuredFirst, structuredZero, maxDiff(first, zero), maxDiff(first, back),
      mapper->GetLastRenderStatistics()->GetNumberOfMeshBuilds());
    hvtest::Check(unstructuredFirst > 1 && structuredZero == unstructuredFirst &&
        mapper->GetLastRenderStatistics()->GetNumberOfStructuredBricks() == 0 && mapper->GetLastRenderStatistics()->GetNumberOfMeshBuilds() == 1,
      "structured: budget changes reclassify without preparing the mesh again");
    hvtest::Check(maxDiff(first, zero) > 0.0 && maxDiff(first, back) == 0.0 &&
        mapper->GetLastRenderStatistics()->GetLastOpenGLError() == 0,
      "structured: back to the large budget gives the first image exactly");
  }
}
}

int main()
{
  TestStructuredBricks();
  return ExitStatus();
}
