// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The mapper's GL lifecycle: many create / render / release / delete cycles of a
// mapper in one window, many windows each with its own mapper, and one mapper moved
// between two windows. Each render gives the first one's image, no GL error is left,
// and the process's resident memory (VmRSS; llvmpipe's GPU memory is host memory, so
// leaked GL objects show there too) stays flat once warm. HV_LIFECYCLE_CYCLES and
// HV_LIFECYCLE_WINDOWS change the counts (default 1000 and 100).
#include "hvMapperTestHarness.h"
#include "hvTestDisplay.h"

#include "vtkHybridVolumeRenderStatistics.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{

struct Scene
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid = NewUBlock();
  std::string Tf = TF(", \"doi\": \"doi\"");
  std::string Cam;
  vtkNew<vtkHybridVolumeScene> Parsed;
  Scene()
  {
    const double eye[3] = { 5, -4, 6 }, focal[3] = { 1.5, 1.5, 0.5 }, up[3] = { 0, 0, 1 };
    this->Cam = Camera(eye, focal, up);
    this->Parsed->ParseTransferFunction(this->Tf.c_str());
    this->Parsed->ParseCamera(this->Cam.c_str());
  }
};

// One mapper on one volume in a renderer.
struct Volume
{
  vtkNew<vtkHybridVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Prop;

  bool Setup(Scene& scene, vtkRenderer* renderer)
  {
    this->Mapper->SetInputData(scene.Grid);
    this->Mapper->SetScalarArrayName("s");
    this->Mapper->SetMaxCellsPerBrick(16); // two bricks: every kind of GL object
    this->Mapper->CaptureImageOn();
    this->Prop->SetMapper(this->Mapper);
    this->Prop->SetProperty(this->Property);
    renderer->AddVolume(this->Prop);
    return this->Mapper->ApplyScene(scene.Parsed, this->Property, renderer);
  }
};

// The GL error the mapper's last render left (its statistics read glGetError).
unsigned int GLError(vtkHybridVolumeMapper* mapper)
{
  return mapper->GetLastRenderStatistics()->GetLastOpenGLError();
}

void TestCycles(Scene& scene, int cycles)
{
  vtkNew<vtkRenderer> renderer;
  auto window = NewWindow(Size, Size);
  window->AddRenderer(renderer);
  std::vector<float> first;
  double warm = 0, peak = 0;
  int differing = 0, errors = 0, failed = 0;
  const int warmup = cycles / 10;
  for (int c = 0; c < cycles; ++c)
  {
    {
      Volume v;
      if (!v.Setup(scene, renderer))
      {
        ++failed;
        break;
      }
      window->Render();
      const std::vector<float> image = CapturedImage(v.Mapper);
      if (c == 0)
      {
        first = image;
        const int bricks = v.Mapper->GetLastRenderStatistics()->GetLastNumberOfBricks();
        Check(bricks >= 2, "cycles: the mesh is in " + std::to_string(bricks) + " bricks (>= 2)");
      }
      else if (MaxDifference(image, first) > 0)
      {
        ++differing;
      }
      errors += GLError(v.Mapper) != 0;
      v.Mapper->ReleaseGraphicsResources(window);
      renderer->RemoveVolume(v.Prop);
    }
    const double rss = ResidentMiB();
    if (c + 1 == warmup)
    {
      warm = rss;
    }
    peak = std::max(peak, rss);
  }
  const double end = ResidentMiB();
  std::printf("  %d cycles: VmRSS %.1f MiB after %d (warm), %.1f at the end, peak %.1f\n", cycles,
    warm, warmup, end, peak);
  Check(failed == 0 && !first.empty(), "cycles: every scene applied and rendered");
  Check(differing == 0,
    "cycles: every render gives the first image (" + std::to_string(differing) + " differ)");
  Check(errors == 0, "cycles: no GL error (" + std::to_string(errors) + " cycles left one)");
  // A leak of one brick's buffers per cycle (tens of KiB) would pass this bound within
  // 100 cycles; the bound allows the allocator's noise.
  Check(end - warm <= 16.0,
    "cycles: resident memory flat once warm (+" + std::to_string(end - warm) + " MiB, bound 16)");
}

void TestWindows(Scene& scene, int count)
{
  const double before = ResidentMiB();
  std::vector<float> first;
  int differing = 0, errors = 0, failed = 0;
  std::vector<double> rounds;
  for (int round = 0; round < 3; ++round)
  {
    struct Window
    {
      vtkNew<vtkRenderer> Renderer;
      vtkSmartPointer<vtkRenderWindow> RenderWindow;
      Volume V;
    };
    std::vector<std::unique_ptr<Window>> windows;
    for (int w = 0; w < count; ++w)
    {
      windows.emplace_back(new Window);
      Window& win = *windows.back();
      win.RenderWindow = NewWindow(Size, Size);
      win.RenderWindow->AddRenderer(win.Renderer);
      failed += !win.V.Setup(scene, win.Renderer);
    }
    for (auto& win : windows) // all alive at once, rendered in turn
    {
      win->RenderWindow->Render();
      const std::vector<float> image = CapturedImage(win->V.Mapper);
      if (first.empty())
      {
        first = image;
      }
      else if (MaxDifference(image, first) > 0)
      {
        ++differing;
      }
      errors += GLError(win->V.Mapper) != 0;
    }
    for (auto& win : windows)
    {
      win->V.Mapper->ReleaseGraphicsResources(win->RenderWindow);
      win->RenderWindow->Finalize();
    }
    rounds.push_back(ResidentMiB());
    std::printf("  round %d: %d windows made, rendered and released: VmRSS %.1f MiB\n", round + 1,
      count, rounds.back());
  }
  // The first round grows the process by what llvmpipe and the allocator keep for
  // reuse; later rounds reuse it. A window or mapper that is not released shows as
  // the same growth in every round.
  const double grown = rounds[0] - before, last = rounds[2] - rounds[1];
  std::printf("  windows: VmRSS +%.1f MiB in round 1, +%.1f in round 3\n", grown, last);
  Check(last <= 0.1 * grown + 4.0,
    "windows: resident memory flat from round to round (+" + std::to_string(last) +
      " MiB in round 3, bound 10% of round 1's +" + std::to_string(grown) + " and 4 MiB)");
  Check(failed == 0, "windows: every scene applied");
  Check(differing == 0,
    "windows: every window's image is the first (" + std::to_string(differing) + " differ)");
  Check(errors == 0, "windows: no GL error (" + std::to_string(errors) + ")");
}

void TestMovedMapper(Scene& scene)
{
  vtkNew<vtkRenderer> a, b;
  auto windowA = NewWindow(Size, Size);
  auto windowB = NewWindow(Size, Size);
  windowA->AddRenderer(a);
  windowB->AddRenderer(b);
  Volume v;
  Check(v.Setup(scene, a), "moved: scene applied");
  std::vector<std::vector<float>> images;
  vtkRenderer* renderers[3] = { a, b, a };
  vtkRenderWindow* windows[3] = { windowA, windowB, windowA };
  unsigned int errors = 0;
  for (int step = 0; step < 3; ++step)
  {
    if (step > 0)
    {
      renderers[step - 1]->RemoveVolume(v.Prop);
      renderers[step]->AddVolume(v.Prop);
      v.Mapper->ApplyScene(scene.Parsed, v.Property, renderers[step]);
    }
    windows[step]->Render();
    images.push_back(CapturedImage(v.Mapper));
    errors += GLError(v.Mapper);
  }
  Check(!images[0].empty() && MaxDifference(images[0], images[1]) == 0 &&
      MaxDifference(images[0], images[2]) == 0,
    "moved: the mapper renders the same image in window A, B and A again");
  Check(errors == 0, "moved: no GL error");
  v.Mapper->ReleaseGraphicsResources(windowA);
}
}

int main()
{
  Scene scene;
  TestCycles(scene, EnvCount("HV_LIFECYCLE_CYCLES", 1000));
  TestWindows(scene, EnvCount("HV_LIFECYCLE_WINDOWS", 100));
  TestMovedMapper(scene);
  return ExitStatus();
}
