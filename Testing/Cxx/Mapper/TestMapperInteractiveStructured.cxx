// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{
// The interactive preset draws more bricks structured: under a budget that walks
// some bricks in still frames, interactive frames walk only the promotions within
// InteractiveUnstructuredShare of the room, resampling at most
// InteractiveResampleLimit bricks a frame; every brick texture stays within the
// budget in both presets, and switching back and forth resamples nothing more and
// gives each preset's image exactly.
void TestInteractiveStructured()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = DemoTransferFunction();
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, tf, Camera(eye, focal, up), "interactive structured"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderWindow* window = kept.Window;
  vtkHybridVolumeScene* scene = kept.Scene;
  mapper->SetMaxCellsPerBrick(10000);
  long long worstBytes = 0;
  int estimateMismatches = 0; // the budget's estimates against the allocations
  auto render = [&]()
  {
    window->Render();
    estimateMismatches += mapper->GetLastRenderStatistics()->GetLastBudgetEstimateMismatches();
    worstBytes = std::max<long long>(
      worstBytes, mapper->GetLastRenderStatistics()->GetUnstructuredTextureBytes() + mapper->GetLastRenderStatistics()->GetStructuredTextureBytes());
    return CapturedImage(mapper);
  };
  // Budget: all bricks structured, plus 60% of what walking every brick adds.
  mapper->SetTextureBudget(0);
  render();
  const long long structuredBytes = mapper->GetLastRenderStatistics()->GetStructuredTextureBytes();
  mapper->SetTextureBudget(vtkIdType(1) << 30);
  render();
  const long long unstructuredBytes = mapper->GetLastRenderStatistics()->GetUnstructuredTextureBytes();
  const long long budget = structuredBytes + 6 * (unstructuredBytes - structuredBytes) / 10;
  mapper->SetTextureBudget(budget);
  mapper->SetInteractiveUnstructuredShare(0.25);
  mapper->SetInteractiveResampleLimit(2);
  worstBytes = 0;
  const std::vector<float> still = render();
  const int stillWalked = mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks();
  const int stillResampled = mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks();

  mapper->SetQualityPreset(vtkHybridVolumeMapper::INTERACTIVE);
  std::vector<float> interactive;
  int frames = 0, mostPerFrame = 0, firstWalked = -1;
  for (int before = -1; before != mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks() && frames < 64; ++frames)
  {
    before = mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks();
    interactive = render();
    mostPerFrame = std::max(mostPerFrame, mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks() - before);
    firstWalked = firstWalked < 0 ? mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks() : firstWalked;
  }
  const int interactiveWalked = mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks();
  const int interactiveResampled = mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks();
  Images im;
  im.Mapper = interactive;
  im.Window = WindowPixels(window);
  scene->GetBackground(im.Background);
  im.Reference = ReferenceImage(
    demo, "Temperature", scene, vtkHybridVolumeMapper::LINEAR, vtkHybridVolumeMapper::INTERACTIVE);

  mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
  const std::vector<float> stillAgain = render();
  const int stillAgainWalked = mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks();
  mapper->SetQualityPreset(vtkHybridVolumeMapper::INTERACTIVE);
  const std::vector<float> interactiveAgain = render();
  std::printf("  interactive structured: budget %lld; still walks %d of %d bricks, interactive %d "
              "(%d in its first frame), after %d frames resampling at most %d bricks each; %d "
              "resampled before, %d after; most brick texture bytes %lld\n",
    budget, stillWalked, mapper->GetLastRenderStatistics()->GetLastNumberOfRenderedBricks(), interactiveWalked, firstWalked,
    frames, mostPerFrame, stillResampled, interactiveResampled, worstBytes);
  hvtest::Check(
    stillWalked > 1 && interactiveWalked < stillWalked && firstWalked > interactiveWalked,
    "interactive structured: interactive frames walk fewer bricks once resampled");
  hvtest::Check(mostPerFrame <= 2 && frames > 2,
    "interactive structured: at most InteractiveResampleLimit (2) bricks resampled a frame");
  hvtest::Check(worstBytes <= budget, "interactive structured: brick textures within the budget");
  hvtest::Check(MaxDifference(still, stillAgain) == 0.0 && stillAgainWalked == stillWalked &&
      MaxDifference(interactive, interactiveAgain) == 0.0 &&
      mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks() == interactiveResampled,
    "interactive structured: switching presets resamples nothing and gives each image exactly");
  hvtest::Check(mapper->GetLastRenderStatistics()->GetLastOpenGLError() == 0, "interactive structured: no OpenGL error");
  hvtest::Check(estimateMismatches == 0,
    "interactive structured: each resident brick (one form or both) holds the bytes the "
    "budget estimated");
  // Measured: 7.7e-3 float, 5.8e-3 window, as with every brick walked (7.6e-3, 5.7e-3
  // in TestMapperDemo): the magnification's error, not the resampling's. The same bound.
  Compare("interactive structured: demo mesh, interactive with structured bricks", im, 2.5 / 255.0,
    2.5 / 255.0);

  // Share 1: interactive frames walk what still frames walk.
  mapper->SetInteractiveUnstructuredShare(1.0);
  render();
  const int shareOneWalked = mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks();
  mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
  render();
  hvtest::Check(shareOneWalked == mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks(),
    "interactive structured: share 1 walks the still frames' bricks");
}
}

int main()
{
  TestInteractiveStructured();
  return ExitStatus();
}
