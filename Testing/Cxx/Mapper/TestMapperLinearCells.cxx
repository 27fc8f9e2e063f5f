// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Linear cells: where a cell's point values are linear within LinearCellTolerance
// (of the scalar range), the walk takes no mean value samples (they would give the
// linear samples' values). On a nearly linear field every hexahedron is linear and
// the image stays within the reference's bound; on a rough field none is, and the
// image is the one without the rule.
void TestLinearCells()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -1, -0.5 }, hi[3] = { 1, 1, 0.5 };
  const int n[3] = { 12, 12, 6 };
  AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  vtkPoints* pts = g->GetPoints();
  vtkNew<vtkDoubleArray> smooth, rough;
  smooth->SetName("smooth");
  rough->SetName("rough");
  for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
  {
    double x[3];
    pts->GetPoint(p, x);
    // Warped, so that the hexahedra are not parallelepipeds.
    x[2] += 0.04 * std::sin(3.0 * x[0]) * std::cos(2.0 * x[1]);
    pts->SetPoint(p, x);
    smooth->InsertNextValue(0.5 + 0.2 * x[0] + 0.15 * x[1] - 0.1 * x[2] + 1e-4 * x[0] * x[1]);
    rough->InsertNextValue(0.5 + 0.45 * std::sin(5.0 * x[0]) * std::cos(4.0 * x[1]));
  }
  g->GetPointData()->AddArray(smooth);
  g->GetPointData()->AddArray(rough);
  const vtkIdType cells = g->GetNumberOfCells();
  const double eye[3] = { -2.6, -3.0, 2.2 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"boundary\": \"surface\", \"unit_distance\": 0.5");
  for (const char* array : { "smooth", "rough" })
  {
    Images ruled, all;
    const bool ok = RenderBoth(g, array, tf, Camera(eye, focal, up),
      vtkHybridVolumeMapper::MEAN_VALUE, ruled, vtkHybridVolumeMapper::STILL, 0);
    const MapperSettings noRule = [](vtkHybridVolumeMapper* m) { m->SetLinearCellTolerance(0.0); };
    const bool ok2 = ok &&
      RenderBoth(g, array, tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, all,
        vtkHybridVolumeMapper::STILL, 0, noRule);
    if (!ok2)
    {
      hvtest::Check(false, std::string("linear cells: ") + array + " renders");
      continue;
    }
    const double difference = MaxDifference(ruled.Mapper, all.Mapper);
    std::printf("  linear cells, %s field: %lld of %lld cells linear (tolerance 0: %lld); "
                "max difference to scheme samples everywhere %.3g\n",
      array, ruled.LinearCells, static_cast<long long>(cells), all.LinearCells, difference);
    hvtest::Check(
      all.LinearCells == 0, std::string("linear cells: tolerance 0 marks none (") + array + ")");
    if (std::string(array) == "smooth")
    {
      hvtest::Check(ruled.LinearCells == cells && difference > 0.0 && difference < 1.0 / 255.0,
        "linear cells: a nearly linear field skips the scheme samples in every cell, within "
        "1/255 of the image with them");
    }
    else
    {
      hvtest::Check(
        ruled.LinearCells < cells / 10 && ruled.LinearCells < all.LinearCells + cells / 10,
        "linear cells: a rough field keeps the scheme samples in most cells");
    }
    Compare(std::string("linear cells, ") + array + " field vs the reference", ruled, 1.0 / 255.0,
      2.0 / 255.0);
  }
}
}

int main()
{
  TestLinearCells();
  return ExitStatus();
}
