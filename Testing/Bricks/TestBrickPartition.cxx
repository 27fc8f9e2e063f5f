// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHybridVolumeBrickPartition on the demo mesh and a warped mixed mesh: every
// cell in a brick and owned once, limits, clipped volumes (cells clipped to their
// bricks with the filter's caps) summing to the grid volume, arrays and original
// ids, the kD-tree's front-to-back order, determinism, field-only updates, edge
// cases (1 cell, identical centroids, >64K cells at one spot, 2D/1D cells,
// quadratic cells).
#include "hvBrickSet.h"
#include "hvBrickSetArrays.h"
#include "hvBrickTestMeshes.h"
#include "hvBrickTestUtil.h"
#include "hvKdTree.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

using hvtest::Expect;
using hvtest::ExpectBelow;

namespace
{
struct Catcher : public vtkCommand
{
  static Catcher* New() { return new Catcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Error : this->Warning) += data ? static_cast<const char*>(data) : "";
  }
  std::string Error, Warning;
};

bool Is3D(int t)
{
  return (t >= VTK_TETRA && t <= VTK_HEXAGONAL_PRISM) || t == VTK_POLYHEDRON;
}

// Everything that must hold for any partition output.
void CheckPartition(const std::string& name, vtkUnstructuredGrid* input, vtkPartitionedDataSet* out,
  vtkIdType maxCells, vtkIdType maxPoints, bool expectWithinLimits = true)
{
  const int nb = static_cast<int>(out->GetNumberOfPartitions());
  std::vector<int> present(input->GetNumberOfCells(), 0), owned(input->GetNumberOfCells(), 0);
  vtkIdType worstCells = 0, worstPoints = 0;
  double gridVolume = 0, clippedVolume = 0, minClipped = 0, capOrientation = 0;
  bool idsOk = true, arraysOk = true, capsOnPlane = true;
  long long numCaps = 0;
  for (int b = 0; b < nb; ++b)
  {
    auto* brick = vtkUnstructuredGrid::SafeDownCast(out->GetPartition(b));
    auto* cids = vtkIdTypeArray::SafeDownCast(
      brick->GetCellData()->GetAbstractArray(hv::BrickArrays::OriginalCellIds));
    auto* pids = vtkIdTypeArray::SafeDownCast(
      brick->GetPointData()->GetAbstractArray(hv::BrickArrays::OriginalPointIds));
    auto* own = vtkUnsignedCharArray::SafeDownCast(
      brick->GetCellData()->GetAbstractArray(hv::BrickArrays::Owned));
    if (!cids || !pids || !own)
    {
      idsOk = false;
      continue;
    }
    worstCells = std::max(worstCells, brick->GetNumberOfCells());
    worstPoints = std::max(worstPoints, brick->GetNumberOfPoints());
    const hv::Box box = hvtest::BrickBox(brick);
    const auto caps = hvtest::BrickCaps(brick);
    for (vtkIdType c = 0; c < brick->GetNumberOfCells(); ++c)
    {
      const vtkIdType g = cids->GetValue(c);
      present[g] += 1;
      owned[g] += own->GetValue(c);
      idsOk = idsOk && brick->GetCellType(c) == input->GetCellType(g);
      hv::CellSurface s;
      if (!hvtest::CellSurfaceOf(brick, c, pids, s))
      {
        idsOk = false;
        continue;
      }
      const double v = hv::ClippedVolume(s, box, caps[c]);
      clippedVolume += v;
      minClipped = std::min(minClipped, v / std::max(1e-300, s.volume));
    }
    {
      // Each cap lies exactly on its face's plane, area vector along the outward normal.
      auto* capFace = vtkUnsignedCharArray::SafeDownCast(
        brick->GetFieldData()->GetAbstractArray(hv::BrickArrays::CapFace));
      auto* capCell = vtkIntArray::SafeDownCast(
        brick->GetFieldData()->GetAbstractArray(hv::BrickArrays::CapCell));
      std::vector<int> next(brick->GetNumberOfCells(), 0);
      for (vtkIdType i = 0; capFace && i < capFace->GetNumberOfTuples(); ++i)
      {
        const int f = capFace->GetValue(i), a = f / 2, cell = capCell->GetValue(i);
        const hv::Polygon& p = caps[cell][next[cell]++];
        const double pos = f % 2 ? box.hi[a] : box.lo[a];
        for (const glm::dvec3& q : p)
          capsOnPlane = capsOnPlane && q[a] == pos;
        const glm::dvec3 av = hv::AreaVector(p);
        capOrientation = std::min(capOrientation, (f % 2 ? av[a] : -av[a]) / std::max(1e-300, glm::length(av)));
        ++numCaps;
      }
    }
    // Arrays: every input array is there, values match at original ids (sampled).
    for (int i = 0; i < input->GetPointData()->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = input->GetPointData()->GetArray(i);
      vtkDataArray* o = a ? brick->GetPointData()->GetArray(a->GetName()) : nullptr;
      if (!a)
        continue;
      if (!o)
      {
        arraysOk = false;
        continue;
      }
      for (vtkIdType p = 0; p < brick->GetNumberOfPoints(); p += 97)
        arraysOk = arraysOk && o->GetComponent(p, 0) == a->GetComponent(pids->GetValue(p), 0);
    }
    for (int i = 0; i < input->GetCellData()->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = input->GetCellData()->GetArray(i);
      vtkDataArray* o = a ? brick->GetCellData()->GetArray(a->GetName()) : nullptr;
      if (!a)
        continue;
      if (!o)
      {
        arraysOk = false;
        continue;
      }
      for (vtkIdType c = 0; c < brick->GetNumberOfCells(); c += 97)
        arraysOk = arraysOk && o->GetComponent(c, 0) == a->GetComponent(cids->GetValue(c), 0);
    }
    for (vtkIdType p = 0; p < brick->GetNumberOfPoints(); p += 31)
    {
      double x[3], y[3];
      brick->GetPoint(p, x);
      input->GetPoint(pids->GetValue(p), y);
      idsOk = idsOk && x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
    }
  }
  vtkIdType missing = 0, badOwner = 0, volumeCells = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (!Is3D(input->GetCellType(c)))
      continue;
    ++volumeCells;
    missing += present[c] == 0 ? 1 : 0;
    badOwner += owned[c] != 1 ? 1 : 0;
    hv::CellSurface s;
    if (hvtest::CellSurfaceOf(input, c, nullptr, s))
      gridVolume += s.volume;
  }
  long long entries = 0;
  for (int v : present)
    entries += v;
  std::printf("%s: %lld 3D cells, %d bricks (%.1f per million cells), duplication %.4f\n", name.c_str(),
    static_cast<long long>(volumeCells), nb, 1e6 * nb / std::max<vtkIdType>(1, volumeCells),
    static_cast<double>(entries) / std::max<vtkIdType>(1, volumeCells));
  Expect(missing == 0, name + ": every 3D cell is in a brick (missing " + std::to_string(missing) + ")");
  Expect(badOwner == 0, name + ": every 3D cell is owned by exactly one brick (" + std::to_string(badOwner) + " not)");
  Expect(idsOk, name + ": original cell/point ids, cell types and point coordinates match the input");
  Expect(arraysOk, name + ": all point and cell arrays preserved, values match at original ids");
  if (expectWithinLimits)
  {
    ExpectBelow(static_cast<double>(worstCells), static_cast<double>(maxCells), name + ": most cells in a brick");
    ExpectBelow(static_cast<double>(worstPoints), static_cast<double>(maxPoints), name + ": most points in a brick");
  }
  ExpectBelow(std::abs(clippedVolume - gridVolume) / gridVolume, 1e-9,
    name + ": |sum of clipped cell volumes - grid volume| / grid volume (grid volume " +
      std::to_string(gridVolume) + ")");
  ExpectBelow(-minClipped, 1e-12, name + ": most negative clipped volume / cell volume");
  Expect(capsOnPlane, name + ": " + std::to_string(numCaps) + " caps, every cap point exactly on its brick face");
  ExpectBelow(-capOrientation, 0, name + ": caps oriented along the brick face's outward normal (-worst cosine)");

  // kD-tree: valid, one leaf per brick, front-to-back order is a visibility order.
  hv::KdTree tree;
  Expect(vtkHybridVolumeBrickPartition::GetKdTree(out, tree) && tree.NumberOfBricks() == nb,
    name + ": kD-tree in the field data is valid with one leaf per brick");
  int violations = 0;
  for (int e = 0; e < 20; ++e)
  {
    const double eye[3] = { -2 + 8 * hvtest::Unit(100 + 3 * e), -2 + 5 * hvtest::Unit(101 + 3 * e),
      -2 + 5 * hvtest::Unit(102 + 3 * e) };
    vtkNew<vtkIdList> order;
    vtkHybridVolumeBrickPartition::GetFrontToBackOrder(out, eye, order);
    std::vector<int> seen(nb, 0);
    for (vtkIdType i = 0; i < order->GetNumberOfIds(); ++i)
      seen[order->GetId(i)] += 1;
    for (int s : seen)
      violations += s != 1 ? 1 : 0;
    // Independent check: an earlier brick A and a later B must not be separated by
    // an axis plane with the eye strictly on B's side unless another plane puts the
    // eye on A's side (then neither can occlude the other).
    for (vtkIdType i = 0; i < order->GetNumberOfIds(); ++i)
      for (vtkIdType j = i + 1; j < order->GetNumberOfIds(); ++j)
      {
        const hv::Box& A = tree.BrickBounds(static_cast<int>(order->GetId(i)));
        const hv::Box& B = tree.BrickBounds(static_cast<int>(order->GetId(j)));
        bool eyeOnB = false, eyeOnA = false;
        for (int a = 0; a < 3; ++a)
        {
          if (A.hi[a] <= B.lo[a]) // B above A along a
          {
            eyeOnB = eyeOnB || eye[a] > B.lo[a];
            eyeOnA = eyeOnA || eye[a] <= B.lo[a];
          }
          if (B.hi[a] <= A.lo[a]) // B below A
          {
            eyeOnB = eyeOnB || eye[a] < B.hi[a];
            eyeOnA = eyeOnA || eye[a] >= B.hi[a];
          }
        }
        violations += eyeOnB && !eyeOnA ? 1 : 0;
      }
  }
  Expect(violations == 0, name + ": front-to-back order from 20 eyes is a visibility order (" +
      std::to_string(violations) + " violations)");

  // The typed brick set views the same output: counts, regions, topology, ids and
  // caps of every brick, and the same compositing order.
  hv::BrickSet set;
  vtkHybridVolumeBrickPartition::GetBrickSet(out, set);
  int setMismatches = set.NumberOfBricks() == nb && set.HasTree ? 0 : 1;
  for (int b = 0; b < std::min(nb, set.NumberOfBricks()); ++b)
  {
    auto* brick = vtkUnstructuredGrid::SafeDownCast(out->GetPartition(b));
    const hv::BrickSetEntry& e = set.Bricks[b];
    auto* pids = vtkIdTypeArray::SafeDownCast(
      brick->GetPointData()->GetAbstractArray(hv::BrickArrays::OriginalPointIds));
    auto* capCell = vtkIntArray::SafeDownCast(
      brick->GetFieldData()->GetAbstractArray(hv::BrickArrays::CapCell));
    auto* topo = vtkIdTypeArray::SafeDownCast(
      brick->GetFieldData()->GetAbstractArray(hv::BrickArrays::BrickTopology));
    const hv::Box box = hvtest::BrickBox(brick);
    bool same = e.NumberOfPoints == brick->GetNumberOfPoints() &&
      e.NumberOfCells == brick->GetNumberOfCells() && e.HasBounds && e.HasTopology && pids &&
      e.InputPointIds.Size == pids->GetNumberOfValues() && capCell &&
      e.Caps.NumberOfPolygons() == capCell->GetNumberOfValues() && topo &&
      e.Topology.faces == topo->GetValue(2) && e.Topology.faceVertexSlots == topo->GetValue(4);
    for (int a = 0; a < 3; ++a)
      same = same && e.Bounds.lo[a] == box.lo[a] && e.Bounds.hi[a] == box.hi[a];
    for (vtkIdType p = 0; same && p < pids->GetNumberOfValues(); ++p)
      same = e.InputPointIds[p] == pids->GetValue(p);
    setMismatches += same ? 0 : 1;
  }
  const double eye[3] = { 7.5, -3.25, 2.0 };
  vtkNew<vtkIdList> order;
  vtkHybridVolumeBrickPartition::GetFrontToBackOrder(out, eye, order);
  const std::vector<int> setOrder = set.Tree.FrontToBack(eye);
  bool sameOrder = static_cast<vtkIdType>(setOrder.size()) == order->GetNumberOfIds();
  for (std::size_t i = 0; sameOrder && i < setOrder.size(); ++i)
    sameOrder = setOrder[i] == order->GetId(static_cast<vtkIdType>(i));
  Expect(setMismatches == 0 && sameOrder,
    name + ": the typed brick set matches the output's arrays brick by brick (" +
      std::to_string(setMismatches) + " bricks differ) and orders the bricks alike");
}

// Content signature of a partition output (bricks' cell ids, points and caps).
uint64_t Signature(vtkPartitionedDataSet* out)
{
  uint64_t h = out->GetNumberOfPartitions();
  for (unsigned b = 0; b < out->GetNumberOfPartitions(); ++b)
  {
    auto* brick = vtkUnstructuredGrid::SafeDownCast(out->GetPartition(b));
    for (const char* n : { hv::BrickArrays::OriginalCellIds })
    {
      auto* a = vtkIdTypeArray::SafeDownCast(brick->GetCellData()->GetAbstractArray(n));
      for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
        h = hvtest::Mix(h ^ static_cast<uint64_t>(a->GetValue(i)));
    }
    auto* pids = vtkIdTypeArray::SafeDownCast(
      brick->GetPointData()->GetAbstractArray(hv::BrickArrays::OriginalPointIds));
    for (vtkIdType i = 0; pids && i < pids->GetNumberOfTuples(); ++i)
      h = hvtest::Mix(h ^ static_cast<uint64_t>(pids->GetValue(i)));
    auto* caps = vtkDoubleArray::SafeDownCast(
      brick->GetFieldData()->GetAbstractArray(hv::BrickArrays::CapPoints));
    for (vtkIdType i = 0; caps && i < caps->GetNumberOfValues(); ++i)
    {
      double v = caps->GetValue(i);
      uint64_t u;
      std::memcpy(&u, &v, 8);
      h = hvtest::Mix(h ^ u);
    }
  }
  return h;
}

vtkSmartPointer<vtkUnstructuredGrid> Tets(int n, bool sameSpot)
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < n; ++i)
  {
    const double s = sameSpot ? 0 : 1e-3 * i;
    const double r = sameSpot ? 1 + 1e-3 * (i % 7) : 1;
    pts->InsertNextPoint(s, 0, 0);
    pts->InsertNextPoint(s + r, 0, 0);
    pts->InsertNextPoint(s, r, 0);
    pts->InsertNextPoint(s, 0, r);
    // Shift so that every centroid is exactly the same point when sameSpot.
  }
  g->SetPoints(pts);
  for (int i = 0; i < n; ++i)
  {
    vtkIdType q[4] = { 4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3 };
    g->InsertNextCell(VTK_TETRA, 4, q);
  }
  return g;
}
}

int main()
{
  const double t0 = hvtest::Seconds();
  // ---- The demo mesh.
  const char* demoPath = std::getenv("HYBRIDVOLUME_DEMO_MESH");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(demoPath ? demoPath : "data/demo.vtu");
  reader->Update();
  vtkUnstructuredGrid* demo = reader->GetOutput();
  Expect(demo->GetNumberOfCells() > 70000, "demo mesh read (" + std::to_string(demo->GetNumberOfCells()) + " cells)");

  vtkNew<vtkHybridVolumeBrickPartition> part;
  part->SetInputData(demo);
  double t = hvtest::Seconds();
  part->Update();
  std::printf("partition of the demo mesh: %.3f s\n", hvtest::Seconds() - t);
  CheckPartition("demo, default limits", demo, part->GetOutput(), 65536, 65536);
  const uint64_t sig = Signature(part->GetOutput());

  vtkNew<vtkHybridVolumeBrickPartition> small;
  small->SetInputData(demo);
  small->SetMaxCellsPerBrick(3000);
  small->SetMaxPointsPerBrick(2000);
  small->Update();
  CheckPartition("demo, 3000 cells / 2000 points", demo, small->GetOutput(), 3000, 2000);

  // Determinism: a fresh filter gives the same bytes.
  vtkNew<vtkHybridVolumeBrickPartition> again;
  again->SetInputData(demo);
  again->Update();
  Expect(Signature(again->GetOutput()) == sig, "deterministic: a second run gives identical bricks and caps");

  // ---- Warped mixed mesh (hexes, wedges, tets, polyhedra with non-planar quads).
  auto warped = hvtest::MakeMixedMesh(40, 30, 20, 0.45);
  vtkNew<vtkHybridVolumeBrickPartition> wpart;
  wpart->SetInputData(warped);
  wpart->SetMaxCellsPerBrick(5000);
  wpart->Update();
  CheckPartition("warped mixed mesh, 5000 cells", warped, wpart->GetOutput(), 5000, 65536);

  // ---- Field-only updates.
  {
    const int builds = part->GetNumberOfPartitionBuilds();
    auto* brick0 = vtkUnstructuredGrid::SafeDownCast(part->GetOutput()->GetPartition(0));
    vtkDataArray* pressureBefore = brick0->GetPointData()->GetArray("Pressure");
    vtkNew<vtkFloatArray> temp;
    temp->DeepCopy(demo->GetPointData()->GetArray("Temperature"));
    for (vtkIdType i = 0; i < temp->GetNumberOfTuples(); ++i)
      temp->SetValue(i, static_cast<float>(i % 1000));
    vtkNew<vtkUnstructuredGrid> step;
    step->ShallowCopy(demo);
    step->GetPointData()->RemoveArray("Temperature");
    step->GetPointData()->AddArray(temp);
    part->SetInputData(step);
    t = hvtest::Seconds();
    part->Update();
    const double refresh = hvtest::Seconds() - t;
    brick0 = vtkUnstructuredGrid::SafeDownCast(part->GetOutput()->GetPartition(0));
    auto* pids = vtkIdTypeArray::SafeDownCast(
      brick0->GetPointData()->GetAbstractArray(hv::BrickArrays::OriginalPointIds));
    vtkDataArray* tb = brick0->GetPointData()->GetArray("Temperature");
    bool same = tb != nullptr;
    for (vtkIdType p = 0; same && p < brick0->GetNumberOfPoints(); ++p)
      same = tb->GetComponent(p, 0) == static_cast<double>(pids->GetValue(p) % 1000);
    Expect(part->GetNumberOfPartitionBuilds() == builds && part->GetLastUpdateWasFieldOnly(),
      "new scalar channel on a static mesh reuses the partition (" + std::to_string(refresh) + " s)");
    Expect(same, "the refreshed Temperature matches the new values at original ids");
    Expect(part->GetNumberOfRefreshedArrays() == 1 &&
        brick0->GetPointData()->GetArray("Pressure") == pressureBefore,
      "only the changed array was gathered again (" + std::to_string(part->GetNumberOfRefreshedArrays()) +
        "); the others keep their objects");
    // Same mesh read again (new objects, same contents): reused by content hash.
    vtkNew<vtkUnstructuredGrid> copy;
    copy->DeepCopy(demo);
    part->SetInputData(copy);
    part->Update();
    Expect(part->GetNumberOfPartitionBuilds() == builds && part->GetLastUpdateWasFieldOnly(),
      "a deep copy of the mesh (time step of a static mesh) reuses the partition by content hash");
    // Moved points: re-partition.
    vtkNew<vtkPoints> moved;
    moved->DeepCopy(demo->GetPoints());
    double x[3];
    moved->GetPoint(5, x);
    x[2] += 1e-3;
    moved->SetPoint(5, x);
    copy->SetPoints(moved);
    part->Update();
    Expect(part->GetNumberOfPartitionBuilds() == builds + 1 && !part->GetLastUpdateWasFieldOnly(),
      "changed points re-partition");
    part->SetMaxCellsPerBrick(40000);
    part->Update();
    Expect(part->GetNumberOfPartitionBuilds() == builds + 2, "changed limits re-partition");
  }

  // ---- Edge cases.
  {
    auto one = hvtest::MakeMixedMesh(1, 1, 1, 0.0, false);
    vtkNew<vtkHybridVolumeBrickPartition> p;
    p->SetInputData(one);
    p->Update();
    Expect(p->GetNumberOfBricks() == 1 && p->GetOutput()->GetPartition(0)->GetNumberOfCells() == 1,
      "1-cell grid: one brick with the cell");
    CheckPartition("1-cell grid", one, p->GetOutput(), 1, 8);
  }
  {
    auto same = Tets(50, true);
    vtkNew<vtkHybridVolumeBrickPartition> p;
    p->SetInputData(same);
    p->SetMaxCellsPerBrick(10);
    vtkNew<Catcher> c;
    p->AddObserver(vtkCommand::WarningEvent, c);
    p->Update();
    Expect(p->GetNumberOfBricks() >= 1 && p->GetNumberOfOverLimitBricks() >= 1 &&
        c->Warning.find("over the limits") != std::string::npos,
      "identical centroids over the limit: terminates with a warning (" + std::to_string(p->GetNumberOfBricks()) +
        " bricks, " + std::to_string(p->GetNumberOfOverLimitBricks()) + " over limit)");
  }
  {
    auto spot = Tets(70000, true);
    vtkNew<vtkHybridVolumeBrickPartition> p;
    p->SetInputData(spot);
    vtkNew<Catcher> c;
    p->AddObserver(vtkCommand::WarningEvent, c);
    t = hvtest::Seconds();
    p->Update();
    Expect(p->GetNumberOfOverLimitBricks() == 1 && c->Warning.find("over the limits") != std::string::npos,
      "70,000 cells at one spot: one over-limit brick and a warning (" + std::to_string(p->GetNumberOfBricks()) +
        " bricks, " + std::to_string(hvtest::Seconds() - t) + " s): " + c->Warning.substr(0, 160));
    auto shifted = Tets(70000, false); // distinct centroids, every cell overlaps most others
    p->SetInputData(shifted);
    c->Warning.clear();
    t = hvtest::Seconds();
    p->Update();
    Expect(p->GetNumberOfBricks() >= 1 && hvtest::Seconds() - t < 20,
      "70,000 overlapping cells with distinct centroids terminate (" + std::to_string(p->GetNumberOfBricks()) +
        " bricks, " + std::to_string(p->GetNumberOfOverLimitBricks()) + " over limit, " +
        std::to_string(hvtest::Seconds() - t) + " s)");
    CheckPartition("overlapping cells", shifted, p->GetOutput(), 65536, 65536, false);
  }
  {
    auto mixed = hvtest::MakeMixedMesh(6, 5, 4, 0.3);
    const vtkIdType tri[3] = { 0, 1, 2 }, line[2] = { 3, 4 }, vert[1] = { 5 };
    mixed->InsertNextCell(VTK_TRIANGLE, 3, tri);
    mixed->InsertNextCell(VTK_LINE, 2, line);
    mixed->InsertNextCell(VTK_VERTEX, 1, vert);
    vtkNew<vtkHybridVolumeBrickPartition> p;
    p->SetInputData(mixed);
    p->SetMaxCellsPerBrick(100);
    vtkNew<Catcher> c;
    p->AddObserver(vtkCommand::WarningEvent, c);
    p->Update();
    Expect(p->GetNumberOfIgnoredCells() == 3 && c->Warning.find("3 0D/1D/2D cells were ignored") != std::string::npos,
      "2D/1D/0D cells mixed in are ignored with a count (" + std::to_string(p->GetNumberOfIgnoredCells()) + ")");
    CheckPartition("mixed with 2D/1D cells", mixed, p->GetOutput(), 100, 65536);
  }
  {
    auto quad = hvtest::MakeMixedMesh(2, 2, 2, 0.0, false);
    std::vector<vtkIdType> q(10);
    for (int i = 0; i < 10; ++i)
      q[i] = i;
    quad->InsertNextCell(VTK_QUADRATIC_TETRA, 10, q.data());
    vtkNew<vtkHybridVolumeBrickPartition> p;
    p->SetInputData(quad);
    vtkNew<Catcher> c;
    p->AddObserver(vtkCommand::ErrorEvent, c);
    p->Update();
    Expect(c->Error.find("linearize the input first") != std::string::npos && p->GetNumberOfBricks() == 0,
      "quadratic cells are refused with a clear error");
  }
  std::printf("total time %.2f s\n", hvtest::Seconds() - t0);
  std::printf("%s: %d failure(s)\n", hvtest::BrickFailures() ? "FAILED" : "PASSED", hvtest::BrickFailures());
  return hvtest::BrickFailures() ? 1 : 0;
}
