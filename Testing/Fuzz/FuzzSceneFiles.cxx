// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the scene-file parsers (Documentation/scene-files.md) on the same
// text: tf.json (vtkHybridVolumeScene::ParseTransferFunction), camera.json
// (ParseCamera) and the "doi" value with its brushes (vtkHybridVolumeDOIFilter::
// SetDOIFromJSON). What a parser accepts must be usable: the scene fills a volume
// property, the camera's own JSON parses back, the brushes evaluate in [0, 1]; what
// it refuses leaves the scene as it was.
#include "hvFuzzPrepare.h"

#include "vtkCamera.h"
#include "vtkHybridVolumeDOIFilter.h"
#include "vtkHybridVolumeScene.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  // Refusals are expected by the thousand: their messages would only slow the run.
  static const bool quiet = (vtkObject::GlobalWarningDisplayOff(), true);
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);

  vtkNew<vtkHybridVolumeScene> scene;
  const std::string before = scene->GetCameraJSON();
  if (scene->ParseTransferFunction(text.c_str()))
  {
    const double range[2] = { -1.0, 2.0 };
    double window[2];
    scene->GetEffectiveWindow(range, window);
    HVFUZZ_CHECK(std::isfinite(window[0]) && std::isfinite(window[1]));
    HVFUZZ_CHECK(scene->GetFocusOpacity() >= 0.0 && scene->GetFocusOpacity() <= 1.0);
    HVFUZZ_CHECK(scene->GetUnitDistance() > 0.0);
    vtkNew<vtkVolumeProperty> property;
    // False only for what VTK's mappers cannot show (iso, a DOI of other arrays).
    scene->FillVolumeProperty(property, range, "s", true, 1.0, 16);
  }
  if (scene->ParseCamera(text.c_str()))
  {
    const std::string json = scene->GetCameraJSON();
    vtkNew<vtkHybridVolumeScene> again;
    HVFUZZ_CHECK(again->ParseCamera(json.c_str()));
    HVFUZZ_CHECK(scene->GetSize()[0] >= 1 && scene->GetSize()[1] >= 1);
  }
  else
  {
    HVFUZZ_CHECK(scene->GetCameraJSON() == before);
  }

  vtkNew<vtkHybridVolumeDOIFilter> doi;
  if (doi->SetDOIFromJSON(text.c_str()) && doi->GetNumberOfBrushes() > 0)
  {
    for (double v : { -1e300, -1.0, 0.0, 0.5, 1.0, 1e300, std::nan("") })
    {
      const double d = doi->EvaluateBrushes(v);
      HVFUZZ_CHECK(d >= 0.0 && d <= 1.0);
    }
  }
  return 0;
}
