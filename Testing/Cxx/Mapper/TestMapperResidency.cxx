// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkCamera.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{
// The texture memory manager: the budget goes to the bricks in view. Zoomed in, the
// bricks out of view are evicted (they hold no textures), the brick textures stay
// within the budget and more of the visible bricks are cell by cell than in the full
// view; back in the full view, the classes and the image are the first render's.
void TestResidency()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [1.0, 0.71, 0.02, 0.15]], "
                         "\"window\": [300.0, 400.0], \"boundary\": \"surface\", "
                         "\"unit_distance\": 0.5, \"background\": [0.1, 0.1, 0.15]}";
  const double fullEye[3] = { -0.1, -6.7, 4.1 }, fullFocal[3] = { 1.95, 0.5, 0.35 };
  const double zoomEye[3] = { 0.3, -1.2, 0.6 }, zoomFocal[3] = { 0.3, 0.5, 0.45 };
  const double up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, tf, Camera(fullEye, fullFocal, up), "residency"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderer* renderer = kept.Renderer;
  vtkRenderWindow* window = kept.Window;
  vtkHybridVolumeScene* scene = kept.Scene;
  vtkCamera* camera = renderer->GetActiveCamera();
  // The budget's estimate of each resident brick's form against what its uploads
  // allocated (one layout for both: they must agree), over every view below.
  int estimateMismatches = 0;
  auto view = [&](const double eye[3], const double focal[3])
  {
    camera->SetPosition(eye[0], eye[1], eye[2]);
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetViewUp(up[0], up[1], up[2]);
    renderer->ResetCameraClippingRange();
    window->Render();
    estimateMismatches += mapper->GetLastRenderStatistics()->GetLastBudgetEstimateMismatches();
  };
  auto brickBytes = [&]()
  { return mapper->GetLastRenderStatistics()->GetUnstructuredTextureBytes() + mapper->GetLastRenderStatistics()->GetStructuredTextureBytes(); };
  // The budget: the full view's structured forms and a third of what promoting every
  // brick would add.
  mapper->SetTextureBudget(0);
  view(fullEye, fullFocal);
  const vtkIdType structured = brickBytes();
  mapper->SetTextureBudget(VTK_ID_MAX);
  view(fullEye, fullFocal);
  const vtkIdType unstructured = brickBytes();
  const vtkIdType budget = structured + (unstructured - structured) / 3;
  mapper->SetTextureBudget(budget);
  view(fullEye, fullFocal);
  const int bricks = mapper->GetLastRenderStatistics()->GetLastNumberOfBricks();
  const int fullResident = mapper->GetLastRenderStatistics()->GetNumberOfResidentBricks();
  const int fullUnstructured = mapper->GetLastRenderStatistics()->GetNumberOfUnstructuredBricks();
  const std::vector<float> full = CapturedImage(mapper);
  const int evictedBefore = mapper->GetLastRenderStatistics()->GetNumberOfEvictedBricks();

  view(zoomEye, zoomFocal);
  const int zoomResident = mapper->GetLastRenderStatistics()->GetNumberOfResidentBricks();
  const int zoomUnstructured = mapper->GetLastRenderStatistics()->GetNumberOfUnstructuredBricks();
  const int evicted = mapper->GetLastRenderStatistics()->GetNumberOfEvictedBricks() - evictedBefore;
  const vtkIdType zoomBytes = brickBytes();
  std::printf("  residency: %d bricks, budget %.2f MiB; full view %d resident, %d unstructured; "
              "zoomed %d resident, %d unstructured, %d evicted, %.2f MiB\n",
    bricks, budget / 1048576.0, fullResident, fullUnstructured, zoomResident, zoomUnstructured,
    evicted, zoomBytes / 1048576.0);
  hvtest::Check(fullUnstructured > 0 && fullUnstructured < fullResident,
    "residency: the budget promotes some of the full view's bricks");
  hvtest::Check(zoomResident < fullResident && evicted == fullResident - zoomResident,
    "residency: zoomed in, the bricks out of view are evicted");
  hvtest::Check(zoomBytes <= budget, "residency: the brick textures stay within the budget");
  hvtest::Check(estimateMismatches == 0,
    "residency: each resident brick holds the bytes the budget estimated for its form");
  hvtest::Check(zoomUnstructured > 0 && zoomUnstructured <= zoomResident &&
      zoomUnstructured >= std::min(zoomResident, fullUnstructured),
    "residency: zoomed in, the budget goes to the visible bricks");
  Images zoomed;
  zoomed.Mapper = CapturedImage(mapper);
  zoomed.Window = WindowPixels(window);
  scene->ParseCamera(Camera(zoomEye, zoomFocal, up).c_str());
  zoomed.Reference = ReferenceImage(
    demo, "Temperature", scene, vtkHybridVolumeMapper::MEAN_VALUE, vtkHybridVolumeMapper::STILL);
  scene->GetBackground(zoomed.Background);
  Compare("residency: zoomed in, the visible bricks under the budget", zoomed, StructuredBound,
    2.0 * StructuredBound);

  view(fullEye, fullFocal);
  const double back = MaxDifference(CapturedImage(mapper), full);
  hvtest::Check(mapper->GetLastRenderStatistics()->GetNumberOfResidentBricks() == fullResident &&
      mapper->GetLastRenderStatistics()->GetNumberOfUnstructuredBricks() == fullUnstructured && back < 1e-6,
    "residency: back in the full view, the first render's classes and image (max difference " +
      std::to_string(back) + ")");
}
}

int main()
{
  TestResidency();
  return ExitStatus();
}
