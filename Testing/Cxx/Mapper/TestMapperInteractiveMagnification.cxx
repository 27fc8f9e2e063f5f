// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>
#include <string>
#include <utility>

using namespace hvtest;

namespace
{
// The interactive preset casts one ray per 2 x 2 pixels and magnifies the image
// (hvMagnify.h): a pixel whose ray misses the mesh stays empty, the others
// interpolate among the texels whose rays meet it and, with boundary samples, cross
// the same boundary layers, and composite their own first and last boundary samples.
// Values below are (measured; without matching the layers; plain bilinear
// magnification); where taking the first and last samples at full resolution
// changed them, the value before is given too.
void TestInteractiveMagnification()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -0.8, -0.6 }, hi[3] = { 1, 0.8, 0.6 };
  const int n[3] = { 4, 4, 4 };
  AddBox(
    g, lo, hi, n, [](int i, int j, int) -> std::string { return (i + j) % 2 ? "hex" : "tet"; });
  AddFields(g, 1.0);
  const std::string doi = ", \"doi\": \"doi\", \"context_opacity\": 0.3";
  const std::string surface = TF(doi + ", \"boundary\": \"surface\"");
  const double eye[3] = { 2.2, 1.3, 4.5 }, focal[3] = { 0, 0, 0 }, up[3] = { 0.3, 1, 0 };
  // A box with surfaces, with silhouettes, without boundary. Pixels drawn outside
  // the silhouette: surface (0; 0; 402), silhouette (0; 0; 136), none (0; -; 35).
  // RMSE: surface (0.0042; 0.0095; 0.0333), silhouette (0.0072; 0.0088; 0.0135), none
  // (0.0039; -; 0.0050).
  const std::pair<std::string, double> boxes[] = { { "surface", 2.0 / 255.0 },
    { "silhouette", 2.0 / 255.0 }, { "none", 2.0 / 255.0 } };
  Images oneBrick; // the box with surfaces
  for (const auto& box : boxes)
  {
    Images im;
    if (!RenderBoth(g, "s", TF(doi + ", \"boundary\": \"" + box.first + "\""),
          Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, im,
          vtkHybridVolumeMapper::INTERACTIVE))
    {
      hvtest::Check(false, "interactive magnification: rendered");
      return;
    }
    const int outside = DrawnOutside(im), missed = MissedInside(im);
    const std::string what = "interactive box, half resolution, " + box.first;
    std::printf("%s: %d pixels drawn outside the silhouette, %d inside it missed (bound 0)\n",
      what.c_str(), outside, missed);
    hvtest::Check(
      outside == 0 && missed == 0, what + ": the silhouette's pixels as the reference's");
    Compare(what, im, box.second, box.second);
    if (box.first == "surface")
    {
      oneBrick = im;
    }
  }

  // The same box with surfaces in kD bricks of at most 8 cells: the same image as in
  // one brick. Each brick counts the crossings of the boundary triangles whose centroid
  // lies in its box; counting those of its straddling cells too (in two bricks) gave a
  // max difference of 0.19 here, RMSE 0.0053 against the reference.
  Images bricked;
  if (RenderBoth(g, "s", surface, Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, bricked,
        vtkHybridVolumeMapper::INTERACTIVE, 8))
  {
    const double difference = MaxDifference(bricked.Mapper, oneBrick.Mapper);
    std::printf("  interactive box in %d bricks: max difference %.3g to one brick (bound 0.02)\n",
      bricked.Bricks, difference);
    hvtest::Check(bricked.Bricks > 8, "interactive box: bricked");
    hvtest::Check(difference < 0.02, "interactive box in bricks: the image of one brick");
    Compare("interactive box in bricks, surface", bricked, 2.0 / 255.0, 2.0 / 255.0);
  }

  // Opaque surfaces (context opacity 1): a first sample that hides everything behind
  // it is not un-composited (it would divide by zero); the pixel shows its own. RMSE
  // 0.0028 (llvmpipe gave the same without the guard, clamping the infinities; GLSL
  // leaves NaN in clamp undefined).
  Images opaque;
  if (RenderBoth(g, "s",
        TF(", \"doi\": \"doi\", \"context_opacity\": 1.0, \"boundary\": \"surface\""),
        Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, opaque,
        vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("interactive box, opaque surfaces", opaque, 2.0 / 255.0, 2.0 / 255.0);
  }

  // An eye inside the mesh: every ray meets it, so the magnification is bilinear
  // everywhere (the triangles of the mesh cover only the pixels they are seen in).
  const double inside[3] = { 0.3, 0.2, 0.1 }, ahead[3] = { -1, -0.4, -0.2 };
  Images in;
  if (RenderBoth(g, "s", surface, Camera(inside, ahead, up), vtkHybridVolumeMapper::LINEAR, in,
        vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("interactive, eye inside the box", in, 4.0 / 255.0, 4.0 / 255.0);
    hvtest::Check(MissedInside(in) == 0, "interactive, eye inside: no pixel left empty");
  }

  // The U block seen through both arms with surfaces: the edges of its far walls
  // and of its notch. RMSE (0.011; 0.0169; 0.0325).
  auto u = NewUBlock();
  const double uEye[3] = { -6.0, 2.4, 1.4 }, uFocal[3] = { 1.5, 1.6, 0.5 }, uUp[3] = { 0, 0, 1 };
  Images arms;
  if (RenderBoth(u, "s", surface, Camera(uEye, uFocal, uUp), vtkHybridVolumeMapper::LINEAR, arms,
        vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("interactive, U block through both arms, surface", arms, 3.5 / 255.0, 3.5 / 255.0);
  }

  // A plate seen at a grazing angle, one to three texels tall: every pixel of it is
  // at its silhouette, and every ray through it crosses only its two faces. Pixels
  // drawn outside (0; 0; 304); RMSE (0.0009, 0.0116 before; 0.0138; 0.031), of the
  // window (8-bit; 0.0018, 0.0135 before; 0.0161; 0.0239), bound 1.5/255.
  auto plate = NewGrid();
  const double plo[3] = { -1, -1, -0.004 }, phi[3] = { 1, 1, 0.004 };
  const int pn[3] = { 4, 4, 1 };
  AddBox(plate, plo, phi, pn, [](int, int, int) -> std::string { return "hex"; });
  AddFields(plate, 1.0);
  const double side[3] = { 0.4, 4.2, 0.5 }, plateUp[3] = { 0, 0, 1 };
  Images thin;
  if (RenderBoth(plate, "s", surface, Camera(side, focal, plateUp), vtkHybridVolumeMapper::LINEAR,
        thin, vtkHybridVolumeMapper::INTERACTIVE))
  {
    const int plateOutside = DrawnOutside(thin), plateMissed = MissedInside(thin);
    std::printf("interactive, thin plate: %d pixels drawn outside the silhouette, %d inside it "
                "missed (bound 0)\n",
      plateOutside, plateMissed);
    hvtest::Check(plateOutside == 0 && plateMissed == 0,
      "interactive, thin plate: the silhouette's pixels as the reference's");
    Compare("interactive, thin plate", thin, 1.5 / 255.0, 1.5 / 255.0);
  }
}
}

int main()
{
  TestInteractiveMagnification();
  return ExitStatus();
}
