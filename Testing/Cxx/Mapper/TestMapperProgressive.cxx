// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkCamera.h"

#include <cstdio>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{
// Progressive still rendering: renders of an unchanged view go on brick by brick,
// the accumulation only grows, and the last one is the image of a single render;
// a camera change starts over.
void TestProgressive()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [1.0, 0.71, 0.02, 0.15]], "
                         "\"window\": [300.0, 400.0], \"boundary\": \"silhouette\", "
                         "\"unit_distance\": 0.5, \"background\": [0.1, 0.1, 0.15]}";
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, tf, Camera(eye, focal, up), "progressive"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderer* renderer = kept.Renderer;
  vtkRenderWindow* window = kept.Window;
  auto grab = [&]() { return CapturedImage(mapper); };
  window->Render();
  const std::vector<float> single = grab();
  const int bricks = mapper->GetLastRenderStatistics()->GetLastNumberOfRenderedBricks();
  hvtest::Check(mapper->GetLastRenderComplete(), "progressive: off, one render is complete");

  mapper->SetProgressiveBricks(3);
  std::vector<float> previous(single.size(), 0.0f);
  int renders = 0, drawn = 0;
  bool grows = true, bounded = true;
  do
  {
    window->Render();
    ++renders;
    drawn += mapper->GetLastRenderStatistics()->GetLastNumberOfRenderedBricks();
    bounded = bounded && mapper->GetLastRenderStatistics()->GetLastNumberOfRenderedBricks() <= 3;
    const std::vector<float> image = grab();
    for (std::size_t i = 3; i < image.size(); i += 4)
    {
      grows = grows && image[i] >= previous[i] - 1e-6f;
    }
    previous = image;
  } while (!mapper->GetLastRenderComplete() && renders < 100);
  double maxDiff = MaxDifference(previous, single);
  std::printf("  progressive: %d bricks in %d renders of at most 3 (%d drawn); max difference "
              "to the single render %g\n",
    bricks, renders, drawn, maxDiff);
  hvtest::Check(bounded && drawn == bricks && renders >= (bricks + 2) / 3,
    "progressive: at most 3 bricks per render, each brick once");
  hvtest::Check(grows, "progressive: the accumulated opacity only grows");
  hvtest::Check(maxDiff < 1e-6, "progressive: the last render is the single render's image");

  // A camera change in the middle starts over: the bricks drawn for the old view
  // would show in the new view's final image.
  window->Render(); // the first 3 bricks of a new accumulation of the same view
  renderer->GetActiveCamera()->Azimuth(10.0);
  renders = 0;
  do
  {
    window->Render();
  } while (!mapper->GetLastRenderComplete() && ++renders < 100);
  const std::vector<float> moved = grab();
  mapper->SetProgressiveBricks(0);
  window->Render();
  const std::vector<float> movedSingle = grab();
  maxDiff = MaxDifference(moved, movedSingle);
  hvtest::Check(maxDiff < 1e-6,
    "progressive: a camera change starts over (max difference " + std::to_string(maxDiff) + ")");
}
}

int main()
{
  TestProgressive();
  return ExitStatus();
}
