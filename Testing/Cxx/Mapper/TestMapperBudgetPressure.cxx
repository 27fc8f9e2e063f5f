// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The texture budget under pressure: a mesh of many small bricks rendered with a budget
// that changes every frame (0, less than one brick, a share of the bricks, all) while
// the camera goes in and out (bricks leave and enter the view: evicted, reloaded).
// Every frame the bricks' texture bytes stay within the budget (or, where even the
// structured forms exceed it, every brick is structured and the mapper says so), the
// budget's estimates match the uploads, no GL error is left, and each (budget, view)
// gives the same image every time it comes back. HV_PRESSURE_FRAMES changes the
// number of frames (default 1200: about 10,000 evictions and reloads). Each image is
// within StructuredBound (RMSE) of the all-walked image of its view.
#include "hvMapperTestHarness.h"
#include "hvTestDisplay.h"

#include "vtkCamera.h"
#include "vtkHybridVolumeRenderStatistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace hvtest;

int main()
{
  const int frames = EnvCount("HV_PRESSURE_FRAMES", 1200);
  auto grid = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 4, 4, 1 };
  const int n[3] = { 12, 12, 3 };
  AddBox(grid, lo, hi, n, MixedCubes);
  AddFields(grid, 4.0);
  const double fullEye[3] = { 2, -5, 6 }, fullFocal[3] = { 2, 2, 0.5 };
  const double zoomEye[3] = { 0.6, -0.4, 1.6 }, zoomFocal[3] = { 0.8, 0.8, 0.5 };
  const double up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"doi\": \"doi\"");

  vtkNew<vtkHybridVolumeScene> scene;
  scene->ParseTransferFunction(tf.c_str());
  scene->ParseCamera(Camera(fullEye, fullFocal, up).c_str());
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  mapper->SetInputData(grid);
  mapper->SetScalarArrayName("s");
  mapper->SetMaxCellsPerBrick(150);
  mapper->SetStructuredErrorTolerance(0.0);
  mapper->CaptureImageOn();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  auto window = NewWindow(48, 48);
  window->AddRenderer(renderer);
  Check(mapper->ApplyScene(scene, property, renderer), "scene applied");
  vtkCamera* camera = renderer->GetActiveCamera();
  const vtkHybridVolumeRenderStatistics* stats = mapper->GetLastRenderStatistics();
  auto brickBytes = [&]()
  { return stats->GetUnstructuredTextureBytes() + stats->GetStructuredTextureBytes(); };

  // The budgets: what the structured forms of the full view take, what promoting every
  // brick takes, and shares between.
  mapper->SetTextureBudget(0);
  window->Render();
  const vtkIdType structured = brickBytes();
  const int bricks = stats->GetLastNumberOfBricks();
  mapper->SetTextureBudget(VTK_ID_MAX);
  window->Render();
  const vtkIdType all = brickBytes();
  std::printf("  %d bricks; full view: structured forms %lld bytes, all cell by cell %lld\n",
    bricks, static_cast<long long>(structured), static_cast<long long>(all));
  Check(bricks >= 16 && all > structured, "many bricks, and promoting them costs bytes");
  const std::vector<vtkIdType> budgets = { 0, 1, structured / 2,
    structured + (all - structured) / 4, structured + (all - structured) / 2, VTK_ID_MAX };

  std::map<std::pair<int, int>, std::vector<float>> seen;
  int overBudget = 0, notAllStructured = 0, mismatches = 0, glErrors = 0, differing = 0;
  long long moves = 0; // evictions + reloads
  int lastResident = stats->GetNumberOfResidentBricks();
  int lastEvicted = stats->GetNumberOfEvictedBricks();
  unsigned int seed = 12345;
  for (int f = 0; f < frames; ++f)
  {
    seed = seed * 1103515245u + 12345u;
    const int b = static_cast<int>((seed >> 16) % budgets.size());
    const int zoomed = f % 2; // in and out every frame
    mapper->SetTextureBudget(budgets[b]);
    const double* eye = zoomed ? zoomEye : fullEye;
    const double* focal = zoomed ? zoomFocal : fullFocal;
    camera->SetPosition(eye[0], eye[1], eye[2]);
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetViewUp(up[0], up[1], up[2]);
    renderer->ResetCameraClippingRange();
    window->Render();
    const vtkIdType bytes = brickBytes();
    // Budget 0 asks for every brick structured (documented, without the warning).
    if (stats->GetTextureBudgetExceeded() || budgets[b] == 0)
    {
      notAllStructured += stats->GetNumberOfUnstructuredBricks() != 0;
    }
    else
    {
      if (bytes > budgets[b])
      {
        if (overBudget++ < 5)
        {
          std::printf("  frame %d: budget %lld (%d), %s view: %lld bytes (%d resident, %d "
                      "unstructured)\n",
            f, static_cast<long long>(budgets[b]), b, zoomed ? "zoomed" : "full",
            static_cast<long long>(bytes), stats->GetNumberOfResidentBricks(),
            stats->GetNumberOfUnstructuredBricks());
        }
      }
    }
    mismatches += stats->GetLastBudgetEstimateMismatches() != 0;
    glErrors += stats->GetLastOpenGLError() != 0;
    const int evicted = stats->GetNumberOfEvictedBricks() - lastEvicted;
    const int reloaded = std::max(0, stats->GetNumberOfResidentBricks() - lastResident + evicted);
    moves += evicted + reloaded;
    lastEvicted = stats->GetNumberOfEvictedBricks();
    lastResident = stats->GetNumberOfResidentBricks();
    const std::vector<float> image = CapturedImage(mapper);
    auto key = std::make_pair(b, zoomed);
    auto it = seen.find(key);
    if (it == seen.end())
    {
      seen[key] = image;
    }
    else if (MaxDifference(image, it->second) > 0)
    {
      ++differing;
    }
  }
  std::printf("  %d frames: %lld evictions and reloads, %zu (budget, view) images\n", frames, moves,
    seen.size());
  // Every budget's image against the all-walked one (the last budget) of its view.
  double worst = 0;
  const int walked = static_cast<int>(budgets.size()) - 1;
  for (const auto& entry : seen)
  {
    auto all = seen.find(std::make_pair(walked, entry.first.second));
    if (all == seen.end() || all->second.size() != entry.second.size())
    {
      continue;
    }
    double sum = 0;
    for (std::size_t i = 0; i < entry.second.size(); ++i)
    {
      const double d = entry.second[i] - all->second[i];
      sum += d * d;
    }
    worst = std::max(worst, std::sqrt(sum / std::max<std::size_t>(1, entry.second.size())));
  }
  std::printf("  worst RMSE of a budget's image against the all-walked one: %.5f\n", worst);
  Check(seen.size() == 2 * budgets.size() && worst <= StructuredBound,
    "every budget's image within " + std::to_string(StructuredBound) +
      " RMSE of the all-walked one of its view");
  Check(overBudget == 0,
    "brick bytes within the budget on every frame (" + std::to_string(overBudget) +
      " frames over)");
  Check(notAllStructured == 0,
    "over the budget (or at 0) only with every brick structured (" +
      std::to_string(notAllStructured) + ")");
  Check(mismatches == 0,
    "the budget's estimates match the uploads (" + std::to_string(mismatches) + " frames differ)");
  Check(glErrors == 0, "no GL error (" + std::to_string(glErrors) + ")");
  Check(differing == 0,
    "each (budget, view) gives the same image each time (" + std::to_string(differing) +
      " frames differ)");
  Check(moves >= frames, "bricks were evicted and reloaded: " + std::to_string(moves));
  return ExitStatus();
}
