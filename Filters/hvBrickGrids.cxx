// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvBrickGrids.h"

#include "hvBrickSetArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <cstring>
#include <type_traits>

// hv::MeshArrays reads VTK's cell and face arrays in place.
static_assert(
  std::is_same<vtkTypeInt64, long long>::value, "hv::MeshArrays needs 64-bit ints as long long");
static_assert(std::is_same<vtkTypeInt32, int>::value, "hv::MeshArrays needs 32-bit ints as int");
static_assert(std::is_same<vtkIdType, long long>::value, "hv::MeshArrays needs 64-bit vtkIdType");

namespace hv
{
namespace
{
namespace names = BrickArrays;

/// Gather tuples `ids` of `source` into a new array of the same type and name.
vtkSmartPointer<vtkAbstractArray> Gather(vtkAbstractArray* source, vtkIdTypeArray* ids)
{
  vtkSmartPointer<vtkAbstractArray> out =
    vtkSmartPointer<vtkAbstractArray>::Take(source->NewInstance());
  out->SetName(source->GetName());
  out->SetNumberOfComponents(source->GetNumberOfComponents());
  for (int c = 0; c < source->GetNumberOfComponents(); ++c)
  {
    if (source->GetComponentName(c))
    {
      out->SetComponentName(c, source->GetComponentName(c));
    }
  }
  const vtkIdType n = ids->GetNumberOfTuples();
  out->SetNumberOfTuples(n);
  vtkNew<vtkIdList> list;
  list->SetArray(ids->GetPointer(0), n, /*save: not ours to delete*/ true);
  source->GetTuples(list, out);
  list->Release();
  return out;
}

void CopyActiveAttributes(vtkDataSetAttributes* from, vtkDataSetAttributes* to)
{
  for (int a = 0; a < vtkDataSetAttributes::NUM_ATTRIBUTES; ++a)
  {
    vtkAbstractArray* arr = from->GetAbstractAttribute(a);
    if (arr && arr->GetName() && to->GetAbstractArray(arr->GetName()))
    {
      to->SetActiveAttribute(arr->GetName(), a);
    }
  }
}

// Names reserved for the arrays this filter adds (never copied from the input).
bool IsReserved(const char* name)
{
  return name &&
    (!std::strcmp(name, names::OriginalPointIds) || !std::strcmp(name, names::OriginalCellIds) ||
      !std::strcmp(name, names::ClipFaces) || !std::strcmp(name, names::Owned));
}
}

void RememberSources(vtkDataSetAttributes* attrs, ArraySources& sources)
{
  sources.clear();
  for (int i = 0; i < attrs->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = attrs->GetAbstractArray(i);
    if (a && a->GetName() && !IsReserved(a->GetName()))
    {
      sources[a->GetName()] = { a, a->GetMTime() };
    }
  }
}

/// Re-gather the arrays of `from` whose (object, MTime) differ from `sources` into
/// every brick; drop the ones that disappeared. Returns how many were gathered.
int RefreshArrays(vtkDataSetAttributes* from,
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& bricks, bool points,
  ArraySources& sources)
{
  std::vector<vtkAbstractArray*> changed;
  std::vector<std::string> present;
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = from->GetAbstractArray(i);
    if (!a || !a->GetName() || IsReserved(a->GetName()))
    {
      continue;
    }
    present.emplace_back(a->GetName());
    auto it = sources.find(a->GetName());
    if (it == sources.end() || it->second.Array != a || it->second.MTime != a->GetMTime())
    {
      changed.push_back(a);
    }
  }
  std::vector<std::string> removed;
  for (const auto& kv : sources)
  {
    if (std::find(present.begin(), present.end(), kv.first) == present.end())
    {
      removed.push_back(kv.first);
    }
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(bricks.size()), 1, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType k = b; k < e; ++k)
    {
      vtkUnstructuredGrid* g = bricks[k];
      vtkDataSetAttributes* to =
        points ? static_cast<vtkDataSetAttributes*>(g->GetPointData()) : g->GetCellData();
      auto* ids = vtkIdTypeArray::SafeDownCast(
        to->GetAbstractArray(points ? names::OriginalPointIds : names::OriginalCellIds));
      for (const std::string& name : removed)
      {
        to->RemoveArray(name.c_str());
      }
      for (vtkAbstractArray* a : changed)
      {
        to->RemoveArray(a->GetName());
        to->AddArray(Gather(a, ids));
      }
      CopyActiveAttributes(from, to);
    }
  });
  RememberSources(from, sources);
  return static_cast<int>(changed.size());
}

/// The grid's points (as doubles) and cells, read in place by the core.
MeshArrays MeshArraysOf(vtkUnstructuredGrid* g, const double* points)
{
  MeshArrays mesh;
  mesh.points = points;
  mesh.numberOfPoints = g->GetNumberOfPoints();
  mesh.numberOfCells = g->GetNumberOfCells();
  mesh.types = g->GetCellTypesArray()->GetPointer(0);
  vtkCellArray* ca = g->GetCells();
  if (ca->IsStorage64Bit())
  {
    mesh.offsets64 = ca->GetOffsetsArray64()->GetPointer(0);
    mesh.connectivity64 = ca->GetConnectivityArray64()->GetPointer(0);
  }
  else
  {
    mesh.offsets32 = ca->GetOffsetsArray32()->GetPointer(0);
    mesh.connectivity32 = ca->GetConnectivityArray32()->GetPointer(0);
  }
  if (g->GetFaces() && g->GetFaceLocations())
  {
    mesh.faces = g->GetFaces()->GetPointer(0);
    mesh.faceLocations = g->GetFaceLocations()->GetPointer(0);
  }
  return mesh;
}

vtkSmartPointer<vtkUnstructuredGrid> NewBrickGrid(vtkUnstructuredGrid* input, const BrickOut& brick)
{
  const BrickCells& cells = brick.Cells;
  const vtkIdType ncb = static_cast<vtkIdType>(cells.types.size());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();

  // Cells and points.
  auto offsets = ArrayOf<vtkTypeInt32Array>(nullptr, 1, cells.offsets);
  auto conn = ArrayOf<vtkTypeInt32Array>(nullptr, 1, cells.connectivity);
  auto types = ArrayOf<vtkUnsignedCharArray>("types", 1, cells.types);
  vtkNew<vtkCellArray> ca;
  ca->SetData(offsets, conn);
  if (!cells.faceLocations.empty())
  {
    auto faceLocations = ArrayOf<vtkIdTypeArray>("faceLocations", 1, cells.faceLocations);
    auto faces = ArrayOf<vtkIdTypeArray>(nullptr, 1, cells.faces);
    grid->SetCells(types, ca, faceLocations, faces);
  }
  else
  {
    grid->SetCells(types, ca);
  }
  auto origPts = ArrayOf<vtkIdTypeArray>(names::OriginalPointIds, 1, cells.pointIds);
  vtkNew<vtkPoints> pts;
  pts->SetDataType(input->GetPoints()->GetDataType());
  vtkSmartPointer<vtkAbstractArray> coords = Gather(input->GetPoints()->GetData(), origPts);
  pts->SetData(vtkDataArray::SafeDownCast(coords));
  grid->SetPoints(pts);

  // The input's arrays, then the partition's.
  auto origCells = NamedArray<vtkIdTypeArray>(names::OriginalCellIds, 1, ncb);
  std::copy(brick.CellIds.begin(), brick.CellIds.end(), origCells->GetPointer(0));
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  for (int i = 0; i < inPD->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = inPD->GetAbstractArray(i);
    if (a && a->GetName() && !IsReserved(a->GetName()))
    {
      grid->GetPointData()->AddArray(Gather(a, origPts));
    }
  }
  for (int i = 0; i < inCD->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = inCD->GetAbstractArray(i);
    if (a && a->GetName() && !IsReserved(a->GetName()))
    {
      grid->GetCellData()->AddArray(Gather(a, origCells));
    }
  }
  CopyActiveAttributes(inPD, grid->GetPointData());
  CopyActiveAttributes(inCD, grid->GetCellData());
  grid->GetPointData()->AddArray(origPts);
  grid->GetCellData()->AddArray(origCells);
  grid->GetCellData()->AddArray(
    ArrayOf<vtkUnsignedCharArray>(names::ClipFaces, 1, brick.Caps.clipFaces));
  grid->GetCellData()->AddArray(ArrayOf<vtkUnsignedCharArray>(names::Owned, 1, brick.Owned));

  // Field data: index, region, topology counts, caps.
  vtkFieldData* fd = grid->GetFieldData();
  auto index = NamedArray<vtkIntArray>(names::BrickIndex, 1, 1);
  index->SetValue(0, brick.Index);
  auto bounds = NamedArray<vtkDoubleArray>(names::BrickBounds, 6, 1);
  for (int a = 0; a < 3; ++a)
  {
    bounds->SetValue(2 * a, brick.Bounds.lo[a]);
    bounds->SetValue(2 * a + 1, brick.Bounds.hi[a]);
  }
  const BrickTopology& topo = brick.Topology;
  auto topology = NamedArray<vtkIdTypeArray>(names::BrickTopology, 5, 1);
  topology->SetValue(0, topo.cells);
  topology->SetValue(1, topo.points);
  topology->SetValue(2, topo.faces);
  topology->SetValue(3, topo.cellFaceRefs);
  topology->SetValue(4, topo.faceVertexSlots);
  fd->AddArray(index);
  fd->AddArray(bounds);
  fd->AddArray(topology);
  fd->AddArray(ArrayOf<vtkIntArray>(names::CapCell, 1, brick.Caps.cell));
  fd->AddArray(ArrayOf<vtkUnsignedCharArray>(names::CapFace, 1, brick.Caps.face));
  fd->AddArray(ArrayOf<vtkIntArray>(names::CapOffsets, 1, brick.Caps.offsets));
  fd->AddArray(ArrayOf<vtkDoubleArray>(names::CapPoints, 3, brick.Caps.points));
  return grid;
}
}
