// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkDataArray.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Distributed rendering's unit: a mapper given a region box (SetRegionBounds) renders
// that box's share of every ray, so the images of boxes that tile the mesh, composited
// front to back (premultiplied: C = Cf + (1 - Af) Cb), are the whole mesh's image. Each
// box's mapper gets the whole mesh's cell diameter and scalar range, as the ParaView
// representation passes them. A seam would show as large differences on the pixels
// whose rays cross the cut plane: the maximum difference is bounded too.
std::vector<float> Over(const std::vector<float>& front, const std::vector<float>& back)
{
  std::vector<float> out(front.size());
  for (std::size_t p = 0; p + 3 < front.size(); p += 4)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[p + c] = front[p + c] + (1.0f - front[p + 3]) * back[p + c];
    }
  }
  return out;
}

void CheckSplit(const std::string& what, vtkUnstructuredGrid* g, double split,
  const std::string& tf, const double eye[3], const double focal[3])
{
  const double up[3] = { 0, 0, 1 };
  double bounds[6];
  g->GetBounds(bounds);
  const double diameter = vtkHybridVolumeBrickPartition::ComputeMaxCellDiameter(g);
  double range[2];
  g->GetPointData()->GetArray("s")->GetRange(range);
  Images whole, lower, upper, outside;
  auto region = [&](double lo, double hi)
  {
    return [=](vtkHybridVolumeMapper* m)
    {
      const double box[6] = { lo, hi, bounds[2], bounds[3], bounds[4], bounds[5] };
      m->SetRegionBounds(box);
      m->SetGlobalMaxCellDiameter(diameter);
      m->SetGlobalScalarRange(range);
    };
  };
  const std::string cam = Camera(eye, focal, up);
  const int scheme = vtkHybridVolumeMapper::MEAN_VALUE;
  const int still = vtkHybridVolumeMapper::STILL;
  if (!RenderBoth(g, "s", tf, cam, scheme, whole, still) ||
    !RenderBoth(g, "s", tf, cam, scheme, lower, still, -1, region(bounds[0] - 1.0, split)) ||
    !RenderBoth(g, "s", tf, cam, scheme, upper, still, -1, region(split, bounds[1] + 1.0)) ||
    !RenderBoth(g, "s", tf, cam, scheme, outside, still, -1, region(bounds[1] + 1, bounds[1] + 2)))
  {
    return;
  }
  hvtest::Check(lower.GLError == 0 && upper.GLError == 0 && outside.GLError == 0,
    what + ": no GL error");
  // The eye is on the lower side of the cut: the lower box is in front.
  const bool lowerInFront = eye[0] < split;
  Images composite = whole;
  composite.Mapper =
    lowerInFront ? Over(lower.Mapper, upper.Mapper) : Over(upper.Mapper, lower.Mapper);
  composite.Reference = whole.Mapper;
  std::printf("  %s: %d + %d bricks (whole: %d)\n", what.c_str(), lower.Bricks, upper.Bricks,
    whole.Bricks);
  // Compare's float bound is on the composite against the whole mapper image; its
  // window check does not apply (the window holds the last box's image only).
  double sum = 0.0;
  for (std::size_t i = 0; i < composite.Mapper.size(); ++i)
  {
    const double d = composite.Mapper[i] - whole.Mapper[i];
    sum += d * d;
  }
  const double rmse = std::sqrt(sum / std::max<std::size_t>(1, composite.Mapper.size()));
  const double maxError = MaxDifference(composite.Mapper, whole.Mapper);
  std::printf("  %s: composite vs whole RMSE %.2e, max %.2e\n", what.c_str(), rmse, maxError);
  hvtest::Check(rmse <= 1.0 / 255.0, what + ": the two boxes composite to the whole image (RMSE " +
      std::to_string(rmse) + ", bound 1/255)");
  hvtest::Check(maxError < 0.1, what + ": no seam (max " + std::to_string(maxError) + ")");
  // Each box alone is not the whole: both draw something.
  hvtest::Check(MaxDifference(lower.Mapper, whole.Mapper) > 0.02 &&
      MaxDifference(upper.Mapper, whole.Mapper) > 0.02,
    what + ": each box draws its share only");
  float drawn = 0.0f;
  for (std::size_t p = 3; p < outside.Mapper.size(); p += 4)
  {
    drawn = std::max(drawn, outside.Mapper[p]);
  }
  hvtest::Check(outside.Bricks == 0 && drawn == 0.0f,
    what + ": a box outside the mesh has no bricks and draws nothing");
}

void TestRegions()
{
  const double focal[3] = { 1.0, 0.75, 0.5 };
  const double front[3] = { -2.0, -2.6, 2.4 }, back[3] = { 4.0, -2.6, 2.4 };
  const std::string tf = TF(", \"doi\": \"doi\", \"unit_distance\": 0.4");
  // Mixed cells (tets, pyramids, wedges, hexahedra), cut through cells, from both sides.
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 2, 1.5, 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, MixedCubes);
  AddFields(g, 2.0);
  CheckSplit("mixed cells cut at x = 0.93, eye in front", g, 0.93, tf, front, focal);
  CheckSplit("mixed cells cut at x = 0.93, eye behind", g, 0.93, tf, back, focal);
  // A cut along cell faces (x = 1.0 is a grid plane): the cells on either side touch
  // the other box only with a face.
  CheckSplit("mixed cells cut along cell faces", g, 1.0, tf, front, focal);
  // Two touching meshes with duplicated interface points, a surface boundary, cut on
  // the interface: both boundary copies stay, one in each box.
  auto t = NewGrid();
  const double lo0[3] = { 0, 0, 0 }, hi0[3] = { 1, 1, 1 }, lo1[3] = { 1, 0, 0 },
               hi1[3] = { 2, 1, 1 };
  const int m[3] = { 3, 3, 3 };
  AddBox(t, lo0, hi0, m, [](int, int, int) -> std::string { return "tet"; });
  AddBox(t, lo1, hi1, m, [](int, int, int) -> std::string { return "hex"; });
  AddFields(t, 2.0);
  const std::string surface =
    TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2");
  CheckSplit("touching meshes cut at x = 0.6, surface", t, 0.6, surface, front, focal);
}
}

int main()
{
  TestRegions();
  return ExitStatus();
}
