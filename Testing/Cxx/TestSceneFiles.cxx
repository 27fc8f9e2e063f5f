// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Scene files (Documentation/scene-files.md): defaults, full files, and that every
// malformed or unknown key is an error that leaves the scene unchanged.
#include "hvTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkHybridVolumeScene.h"
#include "vtkNew.h"

#include <cmath>

using hvtest::Check;

int main()
{
  vtkNew<vtkHybridVolumeScene> scene;
  vtkNew<hvtest::MessageCatcher> catcher;
  catcher->Watch(scene);

  Check(scene->ParseTransferFunction("{}"), "empty tf.json gives defaults");
  Check(scene->GetFocusOpacity() == 0.8 && scene->GetContextOpacity() == 0.3 &&
      scene->GetContextLuminance() == 0.0 && scene->GetUnitDistance() == 1.0,
    "default opacities and unit distance");
  Check(scene->GetBoundaryMode() == vtkHybridVolumeScene::BOUNDARY_SILHOUETTE, "default boundary");
  Check(!scene->GetWindowSet(), "window defaults to the array range");
  double rgb[3];
  scene->GetColorMap()->GetColor(0.5, rgb);
  Check(std::abs(rgb[0] - 0.87) < 1e-12, "default colour map centre");
  double range[2] = { 2.0, 6.0 }, window[2];
  scene->GetEffectiveWindow(range, window);
  Check(window[0] == 2.0 && window[1] == 6.0, "effective window is the array range");

  const char* full = R"({"colormap": [[0, 0, 0, 1], [1, 1, 0, 0]], "window": [10, 20],
    "optical_model": "iso", "focus_opacity": 0.5, "context_opacity": 0.1,
    "context_luminance": 0.25, "boundary": "surface", "boundary_color": [1, 0.5, 0],
    "unit_distance": 2.5, "background": [0.1, 0.2, 0.3],
    "doi": {"combine": "and", "brushes": [{"array": "T", "range": [1, 2], "smooth": 0.5, "not": true}]}})";
  Check(scene->ParseTransferFunction(full), "full tf.json parses");
  Check(scene->GetOpticalModel() == vtkHybridVolumeScene::ISO && scene->GetFocusOpacity() == 0.5 &&
      scene->GetContextLuminance() == 0.25 && scene->GetUnitDistance() == 2.5,
    "full tf.json values");
  Check(scene->GetWindowSet() && scene->GetWindow()[0] == 10 && scene->GetWindow()[1] == 20,
    "window read");
  scene->GetColorMap()->GetColor(0.25, rgb);
  Check(std::abs(rgb[0] - 0.25) < 1e-12 && std::abs(rgb[2] - 0.75) < 1e-12,
    "colour map interpolates linearly in RGB");
  Check(scene->GetDOIJSON().find("\"and\"") != std::string::npos, "doi kept as JSON");

  const char* bad[] = {
    R"({"focus_opacityy": 0.5})",                        // typo
    R"({"focus_opacity": 1.5})",                         // out of range
    R"({"window": [1, 1]})",                             // empty window
    R"({"colormap": [[0.5, 0, 0, 0], [0.2, 1, 1, 1]]})", // decreasing
    R"({"colormap": [[0, 0, 0]]})",                      // short row
    R"({"boundary": "outline"})",
    R"({"optical_model": "mip"})",
    R"({"unit_distance": 0})",
    R"({"doi": {"brushes": [{"array": "T", "range": [1, 2], "smoth": 1}]}})",
    R"({"doi": {"brushes": [{"array": "T", "range": [3, 2]}]}})",
    R"({"doi": 3})",
    R"([1, 2])",
    R"({"focus_opacity": 0.5,)",
  };
  for (const char* text : bad)
  {
    catcher->Clear();
    const bool ok = scene->ParseTransferFunction(text);
    Check(!ok && !catcher->Error.empty(), std::string("rejected: ") + text);
  }
  Check(scene->GetFocusOpacity() == 0.5, "a rejected file leaves the scene unchanged");

  Check(scene->ParseCamera(R"({"position": [1, 2, 3], "focal_point": [0, 0, 0],
      "view_up": [0, 0, 1], "view_angle": 45, "size": [320, 200]})"),
    "camera.json parses");
  Check(scene->GetCameraSet() && scene->GetSize()[0] == 320 && scene->GetSize()[1] == 200 &&
      scene->GetCamera()->GetViewAngle() == 45.0 && scene->GetCamera()->GetPosition()[2] == 3.0,
    "camera values");
  const char* badCameras[] = {
    R"({"positon": [1, 2, 3]})",
    R"({"position": [0, 0, 0], "focal_point": [0, 0, 0]})",
    R"({"position": [0, 0, 5], "view_up": [0, 0, 1]})",
    R"({"size": [0, 10]})",
    R"({"size": [10.5, 10]})",
    R"({"view_angle": 180})",
  };
  for (const char* text : badCameras)
  {
    catcher->Clear();
    Check(!scene->ParseCamera(text) && !catcher->Error.empty(),
      std::string("rejected camera: ") + text);
  }
  catcher->Clear();
  Check(
    !scene->LoadTransferFunction("/nonexistent/tf.json") && catcher->ErrorContains("cannot read"),
    "missing file is a clear error");

  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  scene->SetSize(512, 512);
  scene->GetCamera()->SetViewAngle(30);
  scene->ResetCamera(bounds);
  const double expected = std::sqrt(3.0) / std::sin(15.0 * 3.14159265358979323846 / 180.0);
  Check(std::abs(scene->GetCamera()->GetPosition()[2] - expected) < 1e-9,
    "ResetCamera distance matches vtkRenderer::ResetCamera");
  std::printf("%d failures\n", hvtest::Failures());
  return hvtest::Failures() == 0 ? 0 : 1;
}
