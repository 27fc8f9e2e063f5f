// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The DOI filter against the brush formula of scene-files.md at sampled points,
// combination modes, pass-through, cell arrays, NaN handling and error paths.
#include "hvTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeDOIFilter.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

using hvtest::Check;

namespace
{
// Independent statement of the brush formula (not the library's code).
double Expected(double v, double lo, double hi, double smooth, bool negate)
{
  double d;
  if (v >= lo && v <= hi)
  {
    d = 1.0;
  }
  else
  {
    const double dist = v < lo ? lo - v : v - hi;
    const double t = smooth > 0 ? dist / smooth : 2.0;
    d = t >= 1.0 ? 0.0 : 1.0 - 3.0 * t * t + 2.0 * t * t * t;
  }
  return negate ? 1.0 - d : d;
}
}

int main()
{
  // A line of hexahedra along x with a point array "T" = x and "U" = 10 - x.
  const int n = 101;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> t, u;
  t->SetName("T");
  u->SetName("U");
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      points->InsertNextPoint(0.1 * i, k & 1, (k >> 1) & 1);
      t->InsertNextValue(0.1 * i);
      u->InsertNextValue(10.0 - 0.1 * i);
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkDoubleArray> cellT;
  cellT->SetName("CellT");
  for (int i = 0; i + 1 < n; ++i)
  {
    vtkIdType ids[8] = { 4 * i, 4 * i + 4, 4 * i + 6, 4 * i + 2, 4 * i + 1, 4 * i + 5, 4 * i + 7,
      4 * i + 3 };
    grid->InsertNextCell(12, 8, ids);
    cellT->InsertNextValue(0.1 * i + 0.05);
  }
  grid->GetPointData()->AddArray(t);
  grid->GetPointData()->AddArray(u);
  grid->GetCellData()->AddArray(cellT);

  vtkNew<vtkHybridVolumeDOIFilter> filter;
  vtkNew<hvtest::MessageCatcher> catcher;
  catcher->Watch(filter);
  filter->SetInputData(grid);

  auto worst = [&](auto expected)
  {
    filter->Update();
    auto* doi = vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("DOI"));
    if (!doi)
    {
      return 1e30;
    }
    double err = 0;
    for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    {
      err = std::max(err, std::abs(doi->GetValue(p) - expected(p)));
    }
    return err;
  };

  filter->AddBrush("T", 3.0, 5.0, 2.0);
  double e = worst([&](vtkIdType p) { return Expected(t->GetValue(p), 3, 5, 2, false); });
  std::printf("single smooth brush: worst %.3g (bound 1e-6)\n", e);
  Check(e < 1e-6, "single smooth brush matches the formula");

  filter->RemoveAllBrushes();
  filter->AddBrush("T", 3.0, 5.0, 0.0, true);
  e = worst([&](vtkIdType p) { return Expected(t->GetValue(p), 3, 5, 0, true); });
  Check(e < 1e-6, "sharp NOT brush");

  Check(filter->SetDOIFromJSON(
          R"({"combine": "or", "brushes": [{"array": "T", "range": [1, 2], "smooth": 1},
                                            {"array": "U", "range": [1, 2], "smooth": 0.5}]})"),
    "OR brushes from JSON");
  e = worst(
    [&](vtkIdType p)
    {
      return std::max(
        Expected(t->GetValue(p), 1, 2, 1, false), Expected(u->GetValue(p), 1, 2, 0.5, false));
    });
  Check(e < 1e-6, "fuzzy OR is the max");

  Check(filter->SetDOIFromJSON(
          R"({"combine": "and", "brushes": [{"array": "T", "range": [1, 6], "smooth": 1},
                                             {"array": "U", "range": [1, 6], "smooth": 1, "not": true}]})"),
    "AND brushes from JSON");
  e = worst(
    [&](vtkIdType p)
    {
      return std::min(
        Expected(t->GetValue(p), 1, 6, 1, false), Expected(u->GetValue(p), 1, 6, 1, true));
    });
  Check(e < 1e-6, "fuzzy AND is the min, NOT is 1 - d");

  // Cell array brushes: mean over the cells around each point.
  filter->RemoveAllBrushes();
  filter->AddBrush("CellT", 2.0, 3.0, 1.0);
  e = worst(
    [&](vtkIdType p)
    {
      const int i = static_cast<int>(p / 4);
      double sum = 0;
      int cnt = 0;
      for (int c : { i - 1, i })
      {
        if (c >= 0 && c < n - 1)
        {
          sum += Expected(0.1 * c + 0.05, 2, 3, 1, false);
          ++cnt;
        }
      }
      return sum / cnt;
    });
  Check(e < 1e-6, "cell array brush averaged to points");

  // Pass-through, clamped.
  Check(filter->SetDOIFromJSON("\"T\""), "pass-through by name");
  e = worst([&](vtkIdType p) { return std::min(1.0, std::max(0.0, t->GetValue(p))); });
  Check(e < 1e-6, "pass-through clamps to [0,1]");

  // NaN values: DOI 0 and a warning with the count.
  t->SetValue(7, std::numeric_limits<double>::quiet_NaN());
  t->Modified();
  catcher->Clear();
  filter->Update();
  auto* doi = vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("DOI"));
  Check(doi && doi->GetValue(7) == 0.0f && filter->GetNumberOfNaNValues() == 1 &&
      catcher->Warning.find("1 NaN") != std::string::npos,
    "NaN gets DOI 0 and a counted warning");

  // Errors.
  catcher->Clear();
  Check(
    !filter->SetDOIFromJSON(R"({"brushes": [{"array": "T", "range": [1, 2], "smoothe": 1}]})") &&
      catcher->ErrorContains("unknown key"),
    "unknown brush key is an error");
  filter->SetInputDOIArrayName(nullptr);
  filter->RemoveAllBrushes();
  filter->AddBrush("Pressure", 0, 1, 0);
  catcher->Clear();
  filter->Update();
  Check(catcher->ErrorContains("'Pressure' not found") && catcher->ErrorContains("'T'"),
    "missing array: clear error listing the arrays");

  std::printf("%d failures\n", hvtest::Failures());
  return hvtest::Failures() == 0 ? 0 : 1;
}
