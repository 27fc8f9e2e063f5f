// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// A render that would need more depth peels than allowed ends at the cap with a
// warning (issue 17, timeouts): a stack of 12 separate slabs seen through, each ray
// entering and leaving the mesh 12 times, under MaximumNumberOfPeels 3, then 64.
#include "hvMapperTestHarness.h"

#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkStringOutputWindow.h"

#include <string>

using namespace hvtest;

namespace
{
const int Slabs = 12;

// The warnings of one render, caught instead of printed.
std::string WarningsOf(const std::function<void()>& render)
{
  vtkNew<vtkStringOutputWindow> caught;
  vtkOutputWindow* previous = vtkOutputWindow::GetInstance();
  previous->Register(nullptr);
  vtkOutputWindow::SetInstance(caught);
  render();
  vtkOutputWindow::SetInstance(previous);
  previous->UnRegister(nullptr);
  return caught->GetOutput();
}

void TestPeelCap()
{
  auto g = NewGrid();
  const int n[3] = { 2, 2, 1 };
  for (int k = 0; k < Slabs; ++k)
  {
    // Gaps as thick as the slabs: every slab is its own boundary, one peel each.
    const double lo[3] = { 0.0, 0.0, 0.2 * k }, hi[3] = { 1.0, 1.0, 0.2 * k + 0.1 };
    AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  }
  AddFields(g, 1.0);
  const double eye[3] = { 0.55, 0.45, -4.0 }, focal[3] = { 0.5, 0.5, 1.2 }, up[3] = { 0, 1, 0 };
  const std::string tf = TF(", \"doi\": \"doi\", \"unit_distance\": 2.0");

  for (int cap : { 3, 64 })
  {
    Images im;
    bool rendered = false;
    const std::string warnings = WarningsOf(
      [&]
      {
        rendered = RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, im,
          vtkHybridVolumeMapper::STILL, -1,
          [cap](vtkHybridVolumeMapper* m) { m->SetMaximumNumberOfPeels(cap); });
      });
    const std::string what = "cap " + std::to_string(cap);
    Check(rendered, what + ": the scene renders");
    const bool warned = warnings.find("depth peels") != std::string::npos;
    if (cap < Slabs)
    {
      Check(im.Peels == cap,
        what + ": the render stops at the cap (" + std::to_string(im.Peels) + " peels)");
      Check(warned, what + ": a warning says so");
      Check(im.GLError == 0, what + ": no GL error");
    }
    else
    {
      Check(im.Peels >= Slabs && im.Peels < cap,
        what + ": every slab peeled (" + std::to_string(im.Peels) + " peels)");
      Check(!warned, what + ": no warning (" + warnings + ")");
      Compare(what + ": 12 slabs, all peeled", im, 1.0 / 255.0, 2.0 / 255.0);
    }
  }
}
}

int main()
{
  TestPeelCap();
  return ExitStatus();
}
