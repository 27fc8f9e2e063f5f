// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"
#include "hvTestDisplay.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace hvtest;

namespace
{
// The mapper's error paths and what it keeps across renders of one window: support
// without a window, an empty grid, a scene without a window over an Inf value,
// missing arrays, AutoInteractive, ReleaseGraphicsResources.
void TestErrors()
{
  vtkNew<vtkHybridVolumeMapper> mapper;
  hvtest::Check(!mapper->IsSupported(nullptr), "IsSupported(nullptr) is false");
  std::printf("  message: %s\n", mapper->GetSupportMessage());
  hvtest::Check(std::string(mapper->GetSupportMessage()).find("render window") != std::string::npos,
    "IsSupported(nullptr) says why");

  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.2, 0.3, 0.4);
  auto window = hvtest::NewWindow(64, 64);
  window->AddRenderer(renderer);
  vtkNew<hvtest::MessageCatcher> catcher;
  catcher->Watch(mapper);

  // An empty grid draws nothing and leaves no GL error.
  auto empty = NewGrid();
  mapper->SetInputData(empty);
  mapper->SetScalarArrayName("s");
  mapper->CaptureImageOn();
  window->Render();
  hvtest::Check(mapper->IsSupported(window),
    std::string("IsSupported(window): ") + mapper->GetSupportMessage());
  window->Render();
  const unsigned int error = mapper->GetLastRenderStatistics()->GetLastOpenGLError();
  hvtest::Check(error == 0, "empty grid: no GL error (" + std::to_string(error) + ")");
  hvtest::Check(catcher->Error.empty(), "empty grid: no VTK error (" + catcher->Error + ")");
  double maxValue = 0.0;
  vtkDataArray* rgba = mapper->GetLastImage()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; rgba && i < rgba->GetNumberOfValues(); ++i)
  {
    maxValue = std::max(maxValue, std::fabs(rgba->GetVariantValue(i).ToDouble()));
  }
  hvtest::Check(rgba && maxValue == 0.0, "empty grid: the volume image is empty");

  // A scene without a window takes the range of the finite values (an Inf value is
  // left out, as the reference renderer leaves it out).
  {
    auto inf = NewGrid();
    const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
    const int n[3] = { 2, 2, 2 };
    AddBox(inf, lo, hi, n, [](int, int, int) -> std::string { return "hex"; });
    AddFields(inf, 1.0);
    vtkDataArray* s = inf->GetPointData()->GetArray("s");
    double finite[2];
    s->GetRange(finite);
    s->SetComponent(0, 0, std::numeric_limits<double>::infinity());
    vtkNew<vtkHybridVolumeMapper> m;
    m->SetInputData(inf);
    m->SetScalarArrayName("s");
    vtkNew<vtkVolumeProperty> p;
    vtkNew<vtkHybridVolumeScene> scene;
    scene->ParseTransferFunction(
      "{\"colormap\": [[0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 0.0, 0.0]], \"background\": [0, 0, 0]}");
    vtkNew<vtkRenderer> r;
    const bool applied = m->ApplyScene(scene, p, r);
    double range[2] = { 0.0, 0.0 };
    if (applied)
    {
      p->GetRGBTransferFunction(0)->GetRange(range);
    }
    std::printf("  no window, one Inf value: window [%g, %g], finite values up to %g\n", range[0],
      range[1], finite[1]);
    hvtest::Check(
      applied && std::isfinite(range[1]) && range[1] <= finite[1] && range[0] >= finite[0],
      "no window, one Inf value: the window is the finite values' range");
  }

  // A missing array is a clear error naming the array and the arrays there are.
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 2, 2, 2 };
  AddBox(g, lo, hi, n, [](int, int, int) -> std::string { return "hex"; });
  AddFields(g, 1.0);
  mapper->SetInputData(g);
  mapper->SetScalarArrayName("NoSuchArray");
  renderer->ResetCamera();
  catcher->Clear();
  window->Render();
  std::printf("  error: %s\n", catcher->Error.c_str());
  hvtest::Check(
    catcher->ErrorContains("scalar array 'NoSuchArray' not found") && catcher->ErrorContains("'s'"),
    "missing scalar array: clear error");
  mapper->SetScalarArrayName("s");
  mapper->SetDOIArrayName("NoDOI");
  catcher->Clear();
  window->Render();
  hvtest::Check(
    catcher->ErrorContains("DOI array 'NoDOI' not found"), "missing DOI array: clear error");
  mapper->SetDOIArrayName(nullptr);
  catcher->Clear();
  window->Render();
  hvtest::Check(catcher->Error.empty(), "valid arrays: no error");
  hvtest::Check(mapper->GetLastRenderStatistics()->GetLastOpenGLError() == 0, "valid render: no GL error");
  hvtest::Check(mapper->GetLastRenderStatistics()->GetLastNumberOfPeels() == 1,
    "convex box: one peel (" + std::to_string(mapper->GetLastRenderStatistics()->GetLastNumberOfPeels()) + ")");
  // AutoInteractive: a window asking for more frames per second than the still rate
  // renders with the interactive preset (half resolution), else with the chosen one.
  mapper->AutoInteractiveOn();
  window->SetDesiredUpdateRate(15.0);
  window->Render();
  hvtest::Check(mapper->GetLastRenderStatistics()->GetLastQualityPreset() == vtkHybridVolumeMapper::INTERACTIVE,
    "AutoInteractive: DesiredUpdateRate 15 renders interactive");
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  hvtest::Check(mapper->GetLastRenderStatistics()->GetLastQualityPreset() == vtkHybridVolumeMapper::STILL,
    "AutoInteractive: DesiredUpdateRate 0.0001 renders still");
  mapper->AutoInteractiveOff();
  hvtest::Check(catcher->Error.empty(), "AutoInteractive renders: no error");
  mapper->ReleaseGraphicsResources(window);
  window->Render();
  hvtest::Check(catcher->Error.empty() && mapper->GetLastRenderStatistics()->GetLastNumberOfPeels() == 1,
    "renders again after ReleaseGraphicsResources");
}
}

int main()
{
  TestErrors();
  return ExitStatus();
}
