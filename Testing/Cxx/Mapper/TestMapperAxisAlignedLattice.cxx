// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{
// A camera along a lattice axis puts whole rows of rays in the planes of faces (the
// diagonal faces of wedges and Kuhn tetrahedra, seen edge-on along the image
// diagonals): such a ray crosses them at a grazing angle or not at all, where
// round-off says, and its walk must go on all the same. Both backends against the
// reference renderer of the view turned by 1e-4 rad, where no ray lies in a face.
void TestAxisAlignedLattice()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 24, 24, 24 };
  AddBox(g, lo, hi, n,
    [](int i, int j, int k)
    {
      const char* kinds[3] = { "wedge", "tet", "hex" };
      return std::string(kinds[(i + 2 * j + k) % 3]);
    });
  AddFields(g, 1.0);
  const std::string tf =
    TF(", \"doi\": \"doi\", \"boundary\": \"silhouette\", \"unit_distance\": 0.5");
  const double eye[3] = { 0, 0, 5 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 1, 0 };
  Images axis;
  if (!RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, axis))
  {
    hvtest::Check(false, "axis-aligned lattice: rendered");
    return;
  }
  const double turn = 1e-4;
  const double turnedEye[3] = { 5 * std::sin(turn), 5 * std::sin(0.7 * turn), 5 * std::cos(turn) };
  vtkNew<vtkHybridVolumeScene> turnedScene;
  turnedScene->ParseTransferFunction(tf.c_str());
  turnedScene->ParseCamera(Camera(turnedEye, focal, up).c_str());
  const std::vector<float> turned = ReferenceImage(
    g, "s", turnedScene, vtkHybridVolumeMapper::MEAN_VALUE, vtkHybridVolumeMapper::STILL);
  auto report = [&](const char* what, const std::vector<float>& image)
  {
    double sum = 0.0;
    int off = 0;
    for (std::size_t p = 0; p < turned.size() / 4; ++p)
    {
      double worst = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        const double d = image[4 * p + c] - turned[4 * p + c];
        sum += d * d;
        worst = std::max(worst, std::fabs(d));
      }
      off += worst > 0.05 ? 1 : 0;
    }
    const double rmse = std::sqrt(sum / turned.size());
    std::printf("axis-aligned lattice, %s against the turned view: RMSE %.3g (bound %.3g), %d "
                "pixels off by more than 0.05 (bound 0)\n",
      what, rmse, 1.0 / 255.0, off);
    hvtest::Check(rmse <= 1.0 / 255.0, std::string("axis-aligned lattice: ") + what + " RMSE");
    hvtest::Check(off == 0, std::string("axis-aligned lattice: ") + what + " has no lost rays");
  };
  report("OpenGL", axis.Mapper);
  report("reference", axis.Reference);
  // Turned by 1e-7 rad, rays run at grazing angles to the face planes instead: their
  // crossings fall behind the entry by more than the float tolerance.
  const double nearly = 1e-7;
  const double nearlyEye[3] = { 5 * std::sin(nearly), 5 * std::sin(0.7 * nearly),
    5 * std::cos(nearly) };
  Images grazing;
  if (RenderBoth(
        g, "s", tf, Camera(nearlyEye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, grazing))
  {
    report("OpenGL, turned by 1e-7,", grazing.Mapper);
  }
}
}

int main()
{
  TestAxisAlignedLattice();
  return ExitStatus();
}
