// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The VTK adaptor of the brick partition: the grid's arrays in (hv::MeshArrays), the
// steps of hvPartition.h, the bricks out as vtkUnstructuredGrids (hvBrickGrids.h);
// and the cache that turns field-only changes into array refreshes.
#include "vtkHybridVolumeBrickPartition.h"

#include "hvBrickGrids.h"
#include "hvBrickSet.h"
#include "hvBrickSetArrays.h"
#include "hvKdTree.h"
#include "hvPartition.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeBrickPartition);

namespace
{
namespace names = hv::BrickArrays;

// The grid's points as doubles: its own array when it is already double.
vtkSmartPointer<vtkDoubleArray> PointsAsDoubles(vtkUnstructuredGrid* grid)
{
  vtkSmartPointer<vtkDoubleArray> points =
    vtkDoubleArray::SafeDownCast(grid->GetPoints()->GetData());
  if (!points)
  {
    points = vtkSmartPointer<vtkDoubleArray>::New();
    points->DeepCopy(grid->GetPoints()->GetData());
  }
  return points;
}

/// 64-bit content hash of an array's bytes, chunked so it can run in parallel.
uint64_t HashBytes(const void* data, size_t n, uint64_t seed)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  const size_t chunk = size_t(1) << 20;
  const size_t nchunks = (n + chunk - 1) / chunk;
  std::vector<uint64_t> h(nchunks);
  vtkSMPTools::For(0, static_cast<vtkIdType>(nchunks), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType c = b; c < e; ++c)
    {
      const size_t lo = c * chunk, hi = std::min(n, lo + chunk);
      uint64_t x = 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(c);
      size_t i = lo;
      for (; i + 8 <= hi; i += 8)
      {
        uint64_t w;
        std::memcpy(&w, p + i, 8);
        x = (x ^ w) * 0x100000001B3ull;
        x ^= x >> 29;
      }
      for (; i < hi; ++i)
      {
        x = (x ^ p[i]) * 0x100000001B3ull;
      }
      h[c] = x;
    }
  });
  uint64_t x = seed ^ n;
  for (uint64_t v : h)
  {
    x = (x ^ v) * 0xFF51AFD7ED558CCDull;
    x ^= x >> 31;
  }
  return x;
}

uint64_t HashArray(vtkDataArray* a, uint64_t seed)
{
  if (!a)
  {
    return seed;
  }
  const size_t bytes = static_cast<size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize();
  return HashBytes(a->GetVoidPointer(0), bytes, seed ^ static_cast<uint64_t>(a->GetDataType()));
}

/// Per thread: the core's scratch and one brick's results, reused brick after brick.
struct BrickWork
{
  hv::BrickScratch Scratch;
  hv::BrickCells Cells;
  hv::BrickCaps Caps;
};
}

struct vtkHybridVolumeBrickPartition::vtkInternals
{
  // The cached partition.
  hv::KdTree Tree;
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> Bricks;
  vtkIdType Stamp = 0;
  // Signature of the mesh it was built from.
  vtkPoints* Points = nullptr;
  vtkMTimeType PointsMTime = 0, CellsMTime = 0, TypesMTime = 0, FacesMTime = 0;
  vtkIdType NPoints = -1, NCells = -1;
  uint64_t Hash = 0;
  // Limits the partition was built with.
  std::array<long long, 4> Parameters{ { -1, -1, -1, -1 } };
  std::array<double, 6> Region{ { 0, -1, 0, -1, 0, -1 } }; // of the last partition
  hv::Box CellBounds;
  // Source arrays that the bricks' arrays were gathered from.
  hv::ArraySources PointSources, CellSources;

  static uint64_t MeshHash(vtkUnstructuredGrid* g)
  {
    uint64_t h = HashArray(g->GetPoints() ? g->GetPoints()->GetData() : nullptr, 1);
    vtkCellArray* ca = g->GetCells();
    if (ca)
    {
      h = HashArray(ca->GetOffsetsArray(), h);
      h = HashArray(ca->GetConnectivityArray(), h);
    }
    h = HashArray(g->GetCellTypesArray(), h);
    h = HashArray(g->GetFaces(), h);
    return h;
  }
  bool SameMesh(vtkUnstructuredGrid* g, bool& hashComputed, uint64_t& hash) const
  {
    hashComputed = false;
    if (this->Bricks.empty() || g->GetNumberOfPoints() != this->NPoints ||
      g->GetNumberOfCells() != this->NCells)
    {
      return false;
    }
    vtkCellArray* ca = g->GetCells();
    if (g->GetPoints() == this->Points && g->GetPoints()->GetMTime() == this->PointsMTime && ca &&
      ca->GetMTime() == this->CellsMTime && g->GetCellTypesArray() &&
      g->GetCellTypesArray()->GetMTime() == this->TypesMTime &&
      (g->GetFaces() ? g->GetFaces()->GetMTime() : 0) == this->FacesMTime)
    {
      return true;
    }
    hash = MeshHash(g);
    hashComputed = true;
    return hash == this->Hash;
  }
  void Remember(vtkUnstructuredGrid* g, uint64_t hash)
  {
    this->Points = g->GetPoints();
    this->PointsMTime = g->GetPoints() ? g->GetPoints()->GetMTime() : 0;
    this->CellsMTime = g->GetCells() ? g->GetCells()->GetMTime() : 0;
    this->TypesMTime = g->GetCellTypesArray() ? g->GetCellTypesArray()->GetMTime() : 0;
    this->FacesMTime = g->GetFaces() ? g->GetFaces()->GetMTime() : 0;
    this->NPoints = g->GetNumberOfPoints();
    this->NCells = g->GetNumberOfCells();
    this->Hash = hash;
  }
};

vtkHybridVolumeBrickPartition::vtkHybridVolumeBrickPartition()
  : Internals(new vtkInternals)
{
}

vtkHybridVolumeBrickPartition::~vtkHybridVolumeBrickPartition() = default;

int vtkHybridVolumeBrickPartition::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkHybridVolumeBrickPartition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPartitionedDataSet* output = vtkPartitionedDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    return 0;
  }
  vtkInternals& in = *this->Internals;
  output->Initialize();
  this->LastUpdateWasFieldOnly = false;
  this->NumberOfRefreshedArrays = 0;

  const vtkIdType nc = input->GetNumberOfCells();
  const vtkIdType np = input->GetNumberOfPoints();
  if (nc == 0 || np == 0 || !input->GetPoints())
  {
    vtkWarningMacro("Empty input: no bricks.");
    in.Bricks.clear();
    this->NumberOfBricks = 0;
    return 1;
  }
  // The partition trusts the grid's arrays (cells and faces inside them, finite points,
  // arrays as long as the points and cells), as the renderers do: check them first,
  // also before a field-only update, which gathers every array again.
  std::string invalid;
  if (!hv::CheckGrid(input, invalid))
  {
    vtkErrorMacro("invalid mesh: " << invalid << ". No bricks were made.");
    in.Bricks.clear();
    this->NumberOfBricks = 0;
    return 0;
  }

  // Field-only update?
  bool hashComputed = false;
  uint64_t hash = 0;
  // The filter's MTime also changes with its input connection: compare the limits.
  const std::array<long long, 4> params{ { static_cast<long long>(this->MaxCellsPerBrick),
    static_cast<long long>(this->MaxPointsPerBrick), this->MaxDepth, this->ComputeCaps ? 1 : 0 } };
  const std::array<double, 6> region{ { this->Region[0], this->Region[1], this->Region[2],
    this->Region[3], this->Region[4], this->Region[5] } };
  if (params == in.Parameters && region == in.Region && in.SameMesh(input, hashComputed, hash))
  {
    this->NumberOfRefreshedArrays =
      hv::RefreshArrays(input->GetPointData(), in.Bricks, true, in.PointSources) +
      hv::RefreshArrays(input->GetCellData(), in.Bricks, false, in.CellSources);
    in.Remember(input, hashComputed ? hash : in.Hash);
    this->LastUpdateWasFieldOnly = true;
  }
  else
  {
    const int status = this->Repartition(input);
    if (status == 0 || in.Bricks.empty())
    {
      return status;
    }
    in.Parameters = params;
    in.Region = region;
    in.Remember(input, hashComputed ? hash : vtkInternals::MeshHash(input));
    hv::RememberSources(input->GetPointData(), in.PointSources);
    hv::RememberSources(input->GetCellData(), in.CellSources);
  }

  // ---- Output: the bricks and the tree.
  const int nb = static_cast<int>(in.Bricks.size());
  output->SetNumberOfPartitions(nb);
  for (int b = 0; b < nb; ++b)
  {
    output->SetPartition(b, in.Bricks[b]);
  }
  std::vector<int> axis, children, brick;
  std::vector<double> split, bounds;
  in.Tree.ToArrays(axis, split, children, brick, bounds);
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(hv::ArrayOf<vtkIntArray>(names::KdAxis, 1, axis));
  fd->AddArray(hv::ArrayOf<vtkDoubleArray>(names::KdSplit, 1, split));
  fd->AddArray(hv::ArrayOf<vtkIntArray>(names::KdChildren, 2, children));
  fd->AddArray(hv::ArrayOf<vtkIntArray>(names::KdBrick, 1, brick));
  fd->AddArray(hv::ArrayOf<vtkDoubleArray>(names::KdBounds, 6, bounds));
  const hv::Box& cb = in.CellBounds;
  fd->AddArray(hv::ArrayOf<vtkDoubleArray>(names::CellBounds, 6,
    std::vector<double>{ cb.lo[0], cb.hi[0], cb.lo[1], cb.hi[1], cb.lo[2], cb.hi[2] }));
  auto stamp = hv::NamedArray<vtkIdTypeArray>(names::PartitionStamp, 1, 1);
  stamp->SetValue(0, in.Stamp);
  fd->AddArray(stamp);
  this->NumberOfBricks = nb;
  this->UpdateProgress(1.0);
  return 1;
}

int vtkHybridVolumeBrickPartition::Repartition(vtkUnstructuredGrid* input)
{
  vtkInternals& in = *this->Internals;

  // ---- Classify cells: linear 3D cells are bricked, lower dimensions skipped, the
  // rest refused (bricks keep cells whole, so they cannot hold curved ones).
  hv::MeshArrays mesh = hv::MeshArraysOf(input, nullptr);
  hv::CellCensus census = hv::ClassifyCells(mesh);
  vtkIdType ignored = 0, refused = 0, firstRefused = -1;
  for (int t = 0; t < 256; ++t)
  {
    if (census.otherCount[t] == 0)
    {
      continue;
    }
    if (t == VTK_EMPTY_CELL || vtkCellTypes::GetDimension(static_cast<unsigned char>(t)) < 3)
    {
      ignored += census.otherCount[t];
    }
    else
    {
      refused += census.otherCount[t];
      firstRefused =
        firstRefused < 0 ? census.firstOther[t] : std::min(firstRefused, census.firstOther[t]);
    }
  }
  this->NumberOfIgnoredCells = ignored;
  if (refused > 0)
  {
    vtkErrorMacro("The input has " << refused << " quadratic, higher-order or unsupported 3D cells "
                                   << "(first: cell " << firstRefused << ", "
                                   << vtkCellTypes::GetClassNameFromTypeId(mesh.types[firstRefused])
                                   << "). Bricks keep cells whole and need linear cells: "
                                      "linearize the input first (vtkTessellatorFilter, ParaView's "
                                      "'Tessellate'). No bricks were made.");
    in.Bricks.clear();
    this->NumberOfBricks = 0;
    return 0;
  }
  if (ignored > 0)
  {
    vtkWarningMacro(<< ignored << " 0D/1D/2D cells were ignored (bricks hold 3D cells only).");
  }
  if (census.volumeCells.empty())
  {
    vtkWarningMacro("The input has no 3D cells: no bricks.");
    in.Bricks.clear();
    this->NumberOfBricks = 0;
    return 1;
  }
  if (mesh.numberOfCells > static_cast<vtkIdType>(UINT32_MAX))
  {
    vtkErrorMacro("More than 2^32 cells are not supported.");
    return 0;
  }

  // ---- kD tree, on the points as doubles.
  vtkSmartPointer<vtkDoubleArray> pointsD = PointsAsDoubles(input);
  mesh.points = pointsD->GetPointer(0);
  hv::KdBuildLimits limits;
  limits.maxCells = this->MaxCellsPerBrick;
  limits.maxPoints = this->MaxPointsPerBrick;
  limits.maxDepth = this->MaxDepth;
  const hv::ParallelFor smpFor = [](long long n,
                                   const std::function<void(long long, long long)>& body) {
    vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType b, vtkIdType e) { body(b, e); });
  };
  hv::Box region;
  for (int a = 0; a < 3; ++a)
  {
    region.lo[a] = this->Region[2 * a];
    region.hi[a] = this->Region[2 * a + 1];
  }
  hv::KdBuildResult built = hv::BuildBrickTree(mesh, census.volumeCells, limits,
    [&](double f) { this->UpdateProgress(0.4 * f); }, smpFor, this->HasRegion ? &region : nullptr);
  std::vector<uint32_t>().swap(census.volumeCells);
  if (built.brickCells.empty())
  {
    // No cell reaches into the region: a rank whose box holds none of the mesh.
    in.Bricks.clear();
    this->NumberOfBricks = 0;
    return 1;
  }
  in.CellBounds = built.cellBounds;
  this->NumberOfOverLimitBricks = static_cast<int>(built.overLimit.size());
  for (const auto& ol : built.overLimit)
  {
    vtkWarningMacro("Brick " << ol.first << " is over the limits (" << this->MaxCellsPerBrick
                             << " cells, " << this->MaxPointsPerBrick << " points): " << ol.second
                             << ". It cannot be split further; renderers must cope with it.");
  }

  // ---- Bricks, in parallel, in batches (progress between batches); each brick's cell
  // list is released once its grid is made.
  const int nb = static_cast<int>(built.brickCells.size());
  in.Bricks.assign(nb, nullptr);
  this->DuplicationFactor = hv::DuplicationFactor(built);
  vtkSMPThreadLocal<BrickWork> works;
  auto buildBrick = [&](int b) {
    BrickWork& work = works.Local();
    const hv::Box& box = built.tree.BrickBounds(b);
    hv::GatherBrick(mesh, built.brickCells[b], work.Scratch, work.Cells);
    hv::ComputeClipFacesAndCaps(
      mesh, built.brickCells[b], box, built.cellBounds, this->ComputeCaps, work.Caps);
    const hv::BrickTopology topology = hv::CountBrickTopology(work.Cells);
    in.Bricks[b] = hv::NewBrickGrid(
      input, { work.Cells, built.brickCells[b], built.brickOwned[b], work.Caps, topology, box, b });
  };
  const int batch = 8;
  for (int b0 = 0; b0 < nb; b0 += batch)
  {
    const int b1 = std::min(nb, b0 + batch);
    vtkSMPTools::For(b0, b1, 1, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType k = b; k < e; ++k)
      {
        buildBrick(static_cast<int>(k));
        std::vector<uint32_t>().swap(built.brickCells[k]);
        std::vector<uint8_t>().swap(built.brickOwned[k]);
      }
    });
    this->UpdateProgress(0.4 + 0.6 * b1 / nb);
  }

  in.Tree = std::move(built.tree);
  ++in.Stamp;
  ++this->NumberOfPartitionBuilds;
  return 1;
}

namespace
{
static_assert(sizeof(vtkIdType) == sizeof(long long), "the brick set views vtkIdType ids as long long");

// (Field data, point data or cell data: vtkDataSetAttributes is a vtkFieldData.)
template <typename ArrayT, typename T>
hv::ArrayView<T> ViewOf(vtkFieldData* fd, const char* name, int components = 1)
{
  auto* a = ArrayT::SafeDownCast(fd->GetAbstractArray(name));
  if (!a || a->GetNumberOfComponents() != components)
  {
    return {};
  }
  return { reinterpret_cast<const T*>(a->GetPointer(0)), a->GetNumberOfValues() };
}

bool ReadKdTree(vtkFieldData* fd, hv::KdTree& tree)
{
  auto* axis = vtkIntArray::SafeDownCast(fd->GetAbstractArray(names::KdAxis));
  auto* split = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(names::KdSplit));
  auto* children = vtkIntArray::SafeDownCast(fd->GetAbstractArray(names::KdChildren));
  auto* brick = vtkIntArray::SafeDownCast(fd->GetAbstractArray(names::KdBrick));
  auto* bounds = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(names::KdBounds));
  if (!axis || !split || !children || !brick || !bounds || axis->GetNumberOfTuples() == 0)
  {
    return false;
  }
  const vtkIdType n = axis->GetNumberOfTuples();
  if (split->GetNumberOfTuples() != n || children->GetNumberOfTuples() != n ||
    children->GetNumberOfComponents() != 2 || brick->GetNumberOfTuples() != n ||
    bounds->GetNumberOfTuples() != n || bounds->GetNumberOfComponents() != 6)
  {
    return false;
  }
  tree = hv::KdTree::FromArrays(static_cast<size_t>(n), axis->GetPointer(0), split->GetPointer(0),
    children->GetPointer(0), brick->GetPointer(0), bounds->GetPointer(0));
  return tree.Validate();
}
}

// The one reader of the names the partition writes (hvBrickSetArrays.h): every module
// after it works on the typed set.
void vtkHybridVolumeBrickPartition::GetBrickSet(vtkPartitionedDataSet* bricks, hv::BrickSet& set)
{
  set = hv::BrickSet();
  if (!bricks)
  {
    return;
  }
  set.HasTree = ReadKdTree(bricks->GetFieldData(), set.Tree);
  auto* stamp =
    vtkIdTypeArray::SafeDownCast(bricks->GetFieldData()->GetAbstractArray(names::PartitionStamp));
  set.Stamp = stamp && stamp->GetNumberOfValues() == 1 ? stamp->GetValue(0) : -1;
  auto* cellBounds =
    vtkDoubleArray::SafeDownCast(bricks->GetFieldData()->GetAbstractArray(names::CellBounds));
  set.HasCellBounds = cellBounds && cellBounds->GetNumberOfValues() == 6;
  for (int a = 0; a < 3 && set.HasCellBounds; ++a)
  {
    set.CellBounds.lo[a] = cellBounds->GetValue(2 * a);
    set.CellBounds.hi[a] = cellBounds->GetValue(2 * a + 1);
  }
  const unsigned int nb = bricks->GetNumberOfPartitions();
  set.Bricks.resize(nb);
  for (unsigned int b = 0; b < nb; ++b)
  {
    auto* g = vtkUnstructuredGrid::SafeDownCast(bricks->GetPartition(b));
    if (!g)
    {
      continue;
    }
    hv::BrickSetEntry& e = set.Bricks[b];
    e.NumberOfPoints = g->GetNumberOfPoints();
    e.NumberOfCells = g->GetNumberOfCells();
    vtkFieldData* fd = g->GetFieldData();
    const hv::ArrayView<double> box = ViewOf<vtkDoubleArray, double>(fd, names::BrickBounds, 6);
    e.HasBounds = box.Size == 6;
    for (int k = 0; k < 3 && e.HasBounds; ++k)
    {
      e.Bounds.lo[k] = box[2 * k];
      e.Bounds.hi[k] = box[2 * k + 1];
    }
    const hv::ArrayView<long long> topo =
      ViewOf<vtkIdTypeArray, long long>(fd, names::BrickTopology, 5);
    e.HasTopology = topo.Size == 5;
    if (e.HasTopology)
    {
      e.Topology = { topo[0], topo[1], topo[2], topo[3], topo[4] };
    }
    e.InputPointIds = ViewOf<vtkIdTypeArray, long long>(g->GetPointData(), names::OriginalPointIds);
    e.InputCellIds = ViewOf<vtkIdTypeArray, long long>(g->GetCellData(), names::OriginalCellIds);
    if (e.InputPointIds.Size != e.NumberOfPoints)
    {
      e.InputPointIds = {};
    }
    if (e.InputCellIds.Size != e.NumberOfCells)
    {
      e.InputCellIds = {};
    }
    e.Caps.Cell = ViewOf<vtkIntArray, int>(fd, names::CapCell, 1);
    e.Caps.Face = ViewOf<vtkUnsignedCharArray, unsigned char>(fd, names::CapFace, 1);
    e.Caps.Offsets = ViewOf<vtkIntArray, int>(fd, names::CapOffsets, 1);
    e.Caps.Points = ViewOf<vtkDoubleArray, double>(fd, names::CapPoints, 3);
  }
}

bool vtkHybridVolumeBrickPartition::GetKdTree(vtkPartitionedDataSet* bricks, hv::KdTree& tree)
{
  tree = hv::KdTree();
  return bricks && ReadKdTree(bricks->GetFieldData(), tree);
}

bool vtkHybridVolumeBrickPartition::GetFrontToBackOrder(
  vtkPartitionedDataSet* bricks, const double eye[3], vtkIdList* order)
{
  hv::KdTree tree;
  if (!order || !GetKdTree(bricks, tree))
  {
    return false;
  }
  const std::vector<int> o = tree.FrontToBack(eye);
  order->SetNumberOfIds(static_cast<vtkIdType>(o.size()));
  for (size_t i = 0; i < o.size(); ++i)
  {
    order->SetId(static_cast<vtkIdType>(i), o[i]);
  }
  return true;
}

double vtkHybridVolumeBrickPartition::ComputeMaxCellDiameter(vtkUnstructuredGrid* grid)
{
  if (!grid || !grid->GetPoints() || grid->GetNumberOfCells() == 0)
  {
    return 0.0;
  }
  vtkSmartPointer<vtkDoubleArray> pointsD = PointsAsDoubles(grid);
  const hv::MeshArrays mesh = hv::MeshArraysOf(grid, pointsD->GetPointer(0));
  return hv::MaxCellDiameter(mesh, hv::ClassifyCells(mesh).volumeCells);
}

void vtkHybridVolumeBrickPartition::SetRegionBounds(const double bounds[6])
{
  const bool has = bounds && bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5];
  if (!has)
  {
    this->ClearRegionBounds();
    return;
  }
  if (this->HasRegion && std::equal(bounds, bounds + 6, this->Region))
  {
    return;
  }
  this->HasRegion = true;
  std::copy(bounds, bounds + 6, this->Region);
  this->Modified();
}

void vtkHybridVolumeBrickPartition::ClearRegionBounds()
{
  if (this->HasRegion)
  {
    this->HasRegion = false;
    const double none[6] = { 0, -1, 0, -1, 0, -1 };
    std::copy(none, none + 6, this->Region);
    this->Modified();
  }
}

bool vtkHybridVolumeBrickPartition::GetRegionBounds(double bounds[6]) const
{
  std::copy(this->Region, this->Region + 6, bounds);
  return this->HasRegion;
}

void vtkHybridVolumeBrickPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxCellsPerBrick: " << this->MaxCellsPerBrick << "\n";
  os << indent << "MaxPointsPerBrick: " << this->MaxPointsPerBrick << "\n";
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "ComputeCaps: " << this->ComputeCaps << "\n";
  os << indent << "RegionBounds: ";
  if (this->HasRegion)
  {
    os << this->Region[0] << " " << this->Region[1] << " " << this->Region[2] << " "
       << this->Region[3] << " " << this->Region[4] << " " << this->Region[5] << "\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "NumberOfBricks: " << this->NumberOfBricks << "\n";
  os << indent << "NumberOfIgnoredCells: " << this->NumberOfIgnoredCells << "\n";
  os << indent << "NumberOfOverLimitBricks: " << this->NumberOfOverLimitBricks << "\n";
  os << indent << "DuplicationFactor: " << this->DuplicationFactor << "\n";
  os << indent << "NumberOfPartitionBuilds: " << this->NumberOfPartitionBuilds << "\n";
}
