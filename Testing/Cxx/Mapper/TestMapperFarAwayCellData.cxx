// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"

#include <string>

using namespace hvtest;

namespace
{
// Cell data scalars, linear scheme, no DOI, far from the origin (offset 1e6).
void TestFarAwayCellData()
{
  auto g = NewGrid();
  const double lo[3] = { 1e6, 1e6, 1e6 }, hi[3] = { 1e6 + 1, 1e6 + 1, 1e6 + 1 };
  const int n[3] = { 4, 4, 4 };
  AddBox(g, lo, hi, n, [](int i, int, int) -> std::string { return i % 2 ? "hex" : "wedge"; });
  vtkNew<vtkDoubleArray> cs;
  cs->SetName("cs");
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
  {
    cs->InsertNextValue((c % 7) / 6.0);
  }
  g->GetCellData()->AddArray(cs);
  const double eye[3] = { 1e6 - 1.5, 1e6 - 2.0, 1e6 + 2.5 },
               focal[3] = { 1e6 + 0.5, 1e6 + 0.5, 1e6 + 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "cs", TF(", \"unit_distance\": 0.3"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::LINEAR, im))
  {
    Compare("cell data, linear scheme, offset 1e6", im, 1.0 / 255.0, 2.0 / 255.0);
  }
}
}

int main()
{
  TestFarAwayCellData();
  return ExitStatus();
}
