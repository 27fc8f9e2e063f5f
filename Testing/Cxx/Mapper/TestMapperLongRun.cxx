// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Long runs of one mapper: frames with an orbiting camera and the interactive and
// still presets in turn, then field changes (the scalar's values, the rendered array,
// the DOI array, brushes). Resident memory stays flat once warm, no GL error is left,
// and back in the first state the image is the first one. Frame-time percentiles are
// printed (not asserted: the machine is shared). HV_LONGRUN_FRAMES and
// HV_LONGRUN_CHANGES change the counts (default 2000 and 1000).
#include "hvMapperTestHarness.h"
#include "hvTestDisplay.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkHybridVolumeRenderStatistics.h"
#include "vtkPointData.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// "p50 p95 p99" of the frame times in ms.
std::string Percentiles(std::vector<double> ms)
{
  if (ms.empty())
  {
    return "-";
  }
  std::sort(ms.begin(), ms.end());
  auto at = [&ms](double q) { return ms[static_cast<std::size_t>(q * (ms.size() - 1))]; };
  char text[96];
  std::snprintf(text, sizeof text, "p50 %.1f, p95 %.1f, p99 %.1f ms", at(0.5), at(0.95), at(0.99));
  return text;
}
}

int main()
{
  const int frames = EnvCount("HV_LONGRUN_FRAMES", 2000);
  const int changes = EnvCount("HV_LONGRUN_CHANGES", 1000);
  auto grid = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 3, 3, 1 };
  const int n[3] = { 6, 6, 2 };
  AddBox(grid, lo, hi, n, MixedCubes);
  AddFields(grid, 3.0);
  auto* s = vtkDoubleArray::SafeDownCast(grid->GetPointData()->GetArray("s"));
  const std::vector<double> base(s->GetPointer(0), s->GetPointer(0) + s->GetNumberOfValues());
  vtkNew<vtkDoubleArray> s2;
  s2->SetName("s2");
  for (double v : base)
  {
    s2->InsertNextValue(v * v);
  }
  grid->GetPointData()->AddArray(s2);

  const double eye[3] = { 1.5, -4.5, 4 }, focal[3] = { 1.5, 1.5, 0.5 }, up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"doi\": \"doi\"");
  vtkNew<vtkHybridVolumeScene> scene;
  scene->ParseTransferFunction(tf.c_str());
  scene->ParseCamera(Camera(eye, focal, up).c_str());
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  mapper->SetInputData(grid);
  mapper->SetScalarArrayName("s");
  mapper->SetMaxCellsPerBrick(200);
  mapper->SetStructuredErrorTolerance(0.0);
  mapper->CaptureImageOn();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  auto window = NewWindow(32, 32);
  window->AddRenderer(renderer);
  Check(mapper->ApplyScene(scene, property, renderer), "scene applied");
  vtkCamera* camera = renderer->GetActiveCamera();
  const vtkHybridVolumeRenderStatistics* stats = mapper->GetLastRenderStatistics();
  auto home = [&]()
  {
    camera->SetPosition(eye[0], eye[1], eye[2]);
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetViewUp(up[0], up[1], up[2]);
    renderer->ResetCameraClippingRange();
  };
  mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
  window->Render();
  const std::vector<float> first = CapturedImage(mapper);

  // Frames: the camera orbits (3 degrees a frame), the preset alternates.
  std::vector<double> ms;
  int glErrors = 0;
  double warm = 0;
  for (int f = 0; f < frames; ++f)
  {
    mapper->SetQualityPreset(
      f % 2 ? vtkHybridVolumeMapper::STILL : vtkHybridVolumeMapper::INTERACTIVE);
    camera->Azimuth(3.0);
    renderer->ResetCameraClippingRange();
    const double t = Now();
    window->Render();
    ms.push_back(1000.0 * (Now() - t));
    glErrors += stats->GetLastOpenGLError() != 0;
    if (f + 1 == frames / 10)
    {
      warm = ResidentMiB();
    }
  }
  const double afterFrames = ResidentMiB();
  const std::size_t tenth = std::max<std::size_t>(1, ms.size() / 10);
  std::printf("  %d frames: first tenth %s; last tenth %s\n", frames,
    Percentiles(std::vector<double>(ms.begin(), ms.begin() + tenth)).c_str(),
    Percentiles(std::vector<double>(ms.end() - tenth, ms.end())).c_str());
  std::printf("  VmRSS %.1f MiB after a tenth, %.1f at the end\n", warm, afterFrames);
  Check(afterFrames - warm <= 16.0,
    "frames: resident memory flat (+" + std::to_string(afterFrames - warm) + " MiB, bound 16)");
  Check(glErrors == 0, "frames: no GL error (" + std::to_string(glErrors) + ")");
  home();
  mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
  window->Render();
  Check(MaxDifference(CapturedImage(mapper), first) == 0,
    "frames: back home, the first image (max difference " +
      std::to_string(MaxDifference(CapturedImage(mapper), first)) + ")");

  // Field changes: the scalar's values, the rendered array, the DOI array, brushes.
  std::vector<double> changeMs;
  double warmChanges = 0;
  int applied = 0, brushings = 0;
  for (int k = 0; k < changes; ++k)
  {
    switch (k % 4)
    {
      case 0:
        for (vtkIdType i = 0; i < s->GetNumberOfValues(); ++i)
        {
          s->SetValue(i, base[i] * (1.0 + 0.01 * (k % 7)));
        }
        s->Modified();
        break;
      case 1:
        mapper->SetScalarArrayName(k % 8 == 1 ? "s2" : "s");
        break;
      case 2:
        mapper->SetDOIArrayName(k % 8 == 2 ? nullptr : "doi");
        break;
      default:
      {
        const double c = 0.3 + 0.4 * ((k / 4) % 5) / 4.0;
        const std::string brushed =
          TF(", \"doi\": {\"combine\": \"or\", \"brushes\": [{\"array\": \"s\", \"range\": [" +
            std::to_string(c - 0.1) + ", " + std::to_string(c + 0.1) + "], \"smooth\": 0.05}]}");
        applied += scene->ParseTransferFunction(brushed.c_str()) &&
          mapper->ApplyScene(scene, property, renderer);
        ++brushings;
        break;
      }
    }
    const double t = Now();
    window->Render();
    changeMs.push_back(1000.0 * (Now() - t));
    glErrors += stats->GetLastOpenGLError() != 0;
    if (k + 1 == changes / 10)
    {
      warmChanges = ResidentMiB();
    }
  }
  const double afterChanges = ResidentMiB();
  std::printf("  %d field changes: %s; VmRSS %.1f MiB after a tenth, %.1f at the end\n", changes,
    Percentiles(changeMs).c_str(), warmChanges, afterChanges);
  Check(afterChanges - warmChanges <= 16.0,
    "changes: resident memory flat (+" + std::to_string(afterChanges - warmChanges) +
      " MiB, bound 16)");
  Check(glErrors == 0, "changes: no GL error (" + std::to_string(glErrors) + ")");
  Check(brushings > 0 && applied == brushings,
    "changes: every brush scene parsed and applied (" + std::to_string(applied) + " of " +
      std::to_string(brushings) + ")");
  // The first state again: its values, array, DOI and no brushes.
  for (vtkIdType i = 0; i < s->GetNumberOfValues(); ++i)
  {
    s->SetValue(i, base[i]);
  }
  s->Modified();
  mapper->SetScalarArrayName("s");
  scene->ParseTransferFunction(tf.c_str());
  mapper->ApplyScene(scene, property, renderer);
  mapper->SetDOIArrayName("doi");
  home();
  window->Render();
  const double back = MaxDifference(CapturedImage(mapper), first);
  Check(back == 0,
    "changes: back in the first state, the first image (max difference " + std::to_string(back) +
      ")");
  return ExitStatus();
}
