// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHybridVolumeBrickPartition on its own (not through the mapper) refuses the grids
// the renderers refuse (hv::CheckGrid: Filters/Core/hvMeshCheck.h), with one error and
// no bricks, instead of reading past their arrays: a cell with a point id past the
// points, a hexahedron of 5 points, NaN and 1e30 coordinates, a point or cell array
// shorter than the points or cells, and the same again through a field-only update.
// Then a good grid partitions again with the same filter.
#include "hvBrickTestMeshes.h"
#include "hvBrickTestUtil.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

using hvtest::Expect;

namespace
{
struct Catcher : public vtkCommand
{
  static Catcher* New() { return new Catcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Error += data ? static_cast<const char*>(data) : "";
  }
  std::string Error;
};

vtkSmartPointer<vtkUnstructuredGrid> Good()
{
  return hvtest::MakeMixedMesh(4, 3, 2, 0.2);
}

vtkSmartPointer<vtkUnstructuredGrid> Broken(const std::function<void(vtkUnstructuredGrid*)>& harm)
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  g->DeepCopy(Good());
  harm(g);
  return g;
}

// The filter refuses `grid` (an error naming `expect`, no bricks), then partitions a
// good grid again.
void ExpectRefused(const std::string& what, vtkUnstructuredGrid* grid, const std::string& expect)
{
  vtkNew<vtkHybridVolumeBrickPartition> p;
  p->SetMaxCellsPerBrick(10);
  vtkNew<Catcher> c;
  p->AddObserver(vtkCommand::ErrorEvent, c);
  p->SetInputData(grid);
  p->Update();
  Expect(c->Error.find("invalid mesh: ") != std::string::npos &&
      c->Error.find(expect) != std::string::npos,
    what + ": refused with one error (" + c->Error + ")");
  Expect(p->GetNumberOfBricks() == 0 && p->GetOutput()->GetNumberOfPartitions() == 0,
    what + ": no bricks (" + std::to_string(p->GetNumberOfBricks()) + ")");
  auto good = Good();
  p->SetInputData(good);
  p->Update();
  Expect(p->GetNumberOfBricks() > 1 &&
      static_cast<int>(p->GetOutput()->GetNumberOfPartitions()) == p->GetNumberOfBricks(),
    what + ": then a good grid is partitioned (" + std::to_string(p->GetNumberOfBricks()) +
      " bricks)");
}
}

int main()
{
  ExpectRefused("a point id past the points",
    Broken([](vtkUnstructuredGrid* g)
      { g->GetCells()->GetConnectivityArray()->SetComponent(5, 0, g->GetNumberOfPoints() + 7); }),
    "past the 60 points");
  ExpectRefused("a hexahedron of 5 points",
    Broken(
      [](vtkUnstructuredGrid* g)
      {
        const vtkIdType ids[5] = { 0, 1, 2, 3, 4 };
        g->InsertNextCell(VTK_HEXAHEDRON, 5, ids);
      }),
    "has 5 points instead of 8");
  ExpectRefused("a NaN coordinate",
    Broken([](vtkUnstructuredGrid* g)
      { g->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0); }),
    "");
  ExpectRefused("a coordinate of 1e30",
    Broken([](vtkUnstructuredGrid* g) { g->GetPoints()->SetPoint(3, 0.0, 1e30, 0.0); }), "");
  ExpectRefused("a short point array",
    Broken(
      [](vtkUnstructuredGrid* g)
      {
        vtkNew<vtkFloatArray> a;
        a->SetName("short");
        a->SetNumberOfTuples(g->GetNumberOfPoints() - 1);
        a->FillValue(1.0f);
        g->GetPointData()->AddArray(a);
      }),
    "point array 'short' has");
  ExpectRefused("a short cell array",
    Broken(
      [](vtkUnstructuredGrid* g)
      {
        vtkNew<vtkFloatArray> a;
        a->SetName("short");
        a->SetNumberOfTuples(3);
        a->FillValue(1.0f);
        g->GetCellData()->AddArray(a);
      }),
    "cell array 'short' has 3 values");

  // A field-only update (same points and cells) gathers every array again: a short
  // one is refused there too, and the partition is not kept.
  {
    auto g = Good();
    vtkNew<vtkHybridVolumeBrickPartition> p;
    p->SetMaxCellsPerBrick(10);
    vtkNew<Catcher> c;
    p->AddObserver(vtkCommand::ErrorEvent, c);
    p->SetInputData(g);
    p->Update();
    const int bricks = p->GetNumberOfBricks();
    vtkNew<vtkFloatArray> a;
    a->SetName("short");
    a->SetNumberOfTuples(g->GetNumberOfPoints() / 2);
    a->FillValue(1.0f);
    g->GetPointData()->AddArray(a);
    p->Update();
    Expect(bricks > 1 && c->Error.find("point array 'short' has") != std::string::npos &&
        p->GetOutput()->GetNumberOfPartitions() == 0,
      "a short array in a field-only update: refused (" + c->Error + ")");
  }
  std::printf(
    "%s: %d failure(s)\n", hvtest::BrickFailures() ? "FAILED" : "PASSED", hvtest::BrickFailures());
  return hvtest::BrickFailures() ? 1 : 0;
}
