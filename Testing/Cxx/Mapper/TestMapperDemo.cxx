// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace hvtest;

namespace
{
// The demo mesh with demo_tf.json's scene at 128x128: still (mean value with
// silhouettes, isoparametric with the iso model and surfaces), in kD bricks, and
// interactive at half resolution.
void TestDemo()
{
  const char* source = std::getenv("HYBRIDVOLUME_SOURCE_DIR");
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo || !source)
  {
    hvtest::Check(source != nullptr, "HYBRIDVOLUME_SOURCE_DIR set");
    return;
  }
  vtkNew<vtkHybridVolumeScene> scene;
  const std::string data = std::string(source) + "/Testing/Data/";
  if (!scene->LoadTransferFunction((data + "demo_tf.json").c_str()) ||
    !scene->LoadCamera((data + "demo_camera.json").c_str()))
  {
    hvtest::Check(false, "demo scene files load");
    return;
  }
  // The demo scene at 128x128: the same files, as text.
  std::string tf =
    "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, "
    "0.02, 0.15]], \"window\": [300.0, 400.0], \"focus_opacity\": 0.8, "
    "\"context_opacity\": 0.3, \"boundary\": \"silhouette\", \"unit_distance\": 0.5, "
    "\"background\": [0.1, 0.1, 0.15], \"doi\": \"DOI\"}";
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(
        demo, "Temperature", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    // Measured 1.9e-3: one silhouette pixel where the rasterizer's sub-pixel coverage of a
    // grazing boundary triangle differs from the exact ray (0.24 there); elsewhere < 1e-2.
    Compare("demo mesh, still, mean value, silhouette", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  Images iso;
  std::string tfIso = tf;
  tfIso.insert(tfIso.size() - 1, ", \"optical_model\": \"iso\"");
  tfIso.replace(tfIso.find("\"silhouette\""), 12, "\"surface\"");
  if (RenderBoth(demo, "Temperature", tfIso, Camera(eye, focal, up),
        vtkHybridVolumeMapper::ISOPARAMETRIC, iso))
  {
    Compare("demo mesh, still, isoparametric, iso model, surface", iso, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The still scene in kD bricks of at most 10,000 cells.
  Images bricked;
  if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE,
        bricked, vtkHybridVolumeMapper::STILL, 10000))
  {
    hvtest::Check(bricked.Bricks >= 8,
      "demo mesh: bricks of 10,000 cells (" + std::to_string(bricked.Bricks) + ", " +
        std::to_string(bricked.RenderedBricks) + " drawn)");
    Compare("demo mesh, still, mean value, silhouette, bricks of 10,000 cells", bricked,
      1.0 / 255.0, 2.0 / 255.0);
    // A ray that misses the cap triangle the rasterizer gave its pixel is aimed at the
    // triangle's nearest point. Measured: max 2.9e-4 (2.9e-3 with the ray aimed at
    // clamped barycentrics, which moves it far along a thin ear-clipped triangle).
    const double maxError = MaxDifference(bricked.Mapper, bricked.Reference);
    std::printf("  bricks of 10,000 cells: max difference %.3g (bound 1e-3)\n", maxError);
    hvtest::Check(maxError < 1e-3, "demo mesh in bricks: no pixel off at the caps");
  }
  // Interactive: faces-only (linear) scheme, lc = 1/8, half resolution, against the
  // full-resolution reference of the same scheme and spacing. The error is the
  // magnification: measured 7.6e-3 float, 5.7e-3 window (1.0e-2 and 1.1e-2 when the
  // first and last boundary samples were interpolated with the rest: the silhouette
  // lines, thinner than a texel; 1.1e-2 float with plain bilinear magnification), so
  // the bound is 2.5/255 for both.
  Images fast;
  if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR,
        fast, vtkHybridVolumeMapper::INTERACTIVE))
  {

    hvtest::Check(fast.Preset == vtkHybridVolumeMapper::INTERACTIVE, "interactive preset used");
    Compare("demo mesh, interactive (half resolution), linear, silhouette", fast, 2.5 / 255.0,
      2.5 / 255.0);
  }
}
}

int main()
{
  TestDemo();
  return ExitStatus();
}
