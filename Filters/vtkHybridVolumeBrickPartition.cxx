// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeBrickPartition.h"

#include "hvBrickClassify.h"
#include "hvConvexClip.h"
#include "hvKdTree.h"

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
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeBrickPartition);

namespace
{
/// Read-only access to the input's cells without vtkCell objects (thread safe).
struct CellAccess
{
  const vtkTypeInt64* Off64 = nullptr;
  const vtkTypeInt64* Conn64 = nullptr;
  const vtkTypeInt32* Off32 = nullptr;
  const vtkTypeInt32* Conn32 = nullptr;
  const unsigned char* Types = nullptr;

  explicit CellAccess(vtkUnstructuredGrid* g)
  {
    vtkCellArray* ca = g->GetCells();
    if (ca->IsStorage64Bit())
    {
      this->Off64 = ca->GetOffsetsArray64()->GetPointer(0);
      this->Conn64 = ca->GetConnectivityArray64()->GetPointer(0);
    }
    else
    {
      this->Off32 = ca->GetOffsetsArray32()->GetPointer(0);
      this->Conn32 = ca->GetConnectivityArray32()->GetPointer(0);
    }
    this->Types = g->GetCellTypesArray()->GetPointer(0);
  }
  vtkIdType Size(vtkIdType c) const
  {
    return this->Off64 ? this->Off64[c + 1] - this->Off64[c] : this->Off32[c + 1] - this->Off32[c];
  }
  vtkIdType Point(vtkIdType c, vtkIdType k) const
  {
    return this->Off64 ? this->Conn64[this->Off64[c] + k] : this->Conn32[this->Off32[c] + k];
  }
};

bool IsBrickable(int type)
{
  switch (type)
  {
    case VTK_TETRA:
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
    case VTK_WEDGE:
    case VTK_PYRAMID:
    case VTK_PENTAGONAL_PRISM:
    case VTK_HEXAGONAL_PRISM:
    case VTK_POLYHEDRON:
      return true;
    default:
      return false;
  }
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

/// Gather tuples `ids` of `source` into a new array of the same type and name.
vtkSmartPointer<vtkAbstractArray> Gather(vtkAbstractArray* source, vtkIdTypeArray* ids)
{
  vtkSmartPointer<vtkAbstractArray> out = vtkSmartPointer<vtkAbstractArray>::Take(source->NewInstance());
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

template <typename T>
vtkSmartPointer<T> NamedArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<T>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}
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
  // Source arrays (object, MTime) that the bricks' arrays were gathered from.
  struct Source
  {
    vtkAbstractArray* Array;
    vtkMTimeType MTime;
  };
  std::map<std::string, Source> PointSources, CellSources;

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
  static void RememberSources(vtkDataSetAttributes* attrs, std::map<std::string, Source>& sources)
  {
    sources.clear();
    for (int i = 0; i < attrs->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* a = attrs->GetAbstractArray(i);
      if (a && a->GetName())
      {
        sources[a->GetName()] = { a, a->GetMTime() };
      }
    }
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

namespace
{
// Names reserved for the arrays this filter adds (never copied from the input).
bool IsReserved(const char* name)
{
  return name &&
    (!std::strcmp(name, "vtkOriginalPointIds") || !std::strcmp(name, "vtkOriginalCellIds") ||
      !std::strcmp(name, "hvClipFaces") || !std::strcmp(name, "hvOwned"));
}

/// Re-gather the arrays of `from` whose (object, MTime) differ from `sources` into
/// every brick; drop the ones that disappeared. Returns how many were gathered.
int RefreshArrays(vtkDataSetAttributes* from, const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& bricks,
  bool points, std::map<std::string, std::pair<vtkAbstractArray*, vtkMTimeType>>& sources)
{
  int refreshed = 0;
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
    if (it == sources.end() || it->second.first != a || it->second.second != a->GetMTime())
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
        to->GetAbstractArray(points ? "vtkOriginalPointIds" : "vtkOriginalCellIds"));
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
  sources.clear();
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = from->GetAbstractArray(i);
    if (a && a->GetName() && !IsReserved(a->GetName()))
    {
      sources[a->GetName()] = { a, a->GetMTime() };
    }
  }
  refreshed += static_cast<int>(changed.size());
  return refreshed;
}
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

  // Field-only update?
  bool hashComputed = false;
  uint64_t hash = 0;
  // The filter's MTime also changes with its input connection: compare the limits.
  const std::array<long long, 4> params{ { static_cast<long long>(this->MaxCellsPerBrick),
    static_cast<long long>(this->MaxPointsPerBrick), this->MaxDepth, this->ComputeCaps ? 1 : 0 } };
  if (params == in.Parameters && in.SameMesh(input, hashComputed, hash))
  {
    std::map<std::string, std::pair<vtkAbstractArray*, vtkMTimeType>> ps, cs;
    for (const auto& kv : in.PointSources)
    {
      ps[kv.first] = { kv.second.Array, kv.second.MTime };
    }
    for (const auto& kv : in.CellSources)
    {
      cs[kv.first] = { kv.second.Array, kv.second.MTime };
    }
    this->NumberOfRefreshedArrays = RefreshArrays(input->GetPointData(), in.Bricks, true, ps) +
      RefreshArrays(input->GetCellData(), in.Bricks, false, cs);
    in.PointSources.clear();
    in.CellSources.clear();
    for (const auto& kv : ps)
    {
      in.PointSources[kv.first] = { kv.second.first, kv.second.second };
    }
    for (const auto& kv : cs)
    {
      in.CellSources[kv.first] = { kv.second.first, kv.second.second };
    }
    in.Remember(input, hashComputed ? hash : in.Hash);
    this->LastUpdateWasFieldOnly = true;
  }
  else
  {
    // ---- Classify cells.
    CellAccess cells(input);
    std::vector<uint32_t> volumeCells;
    volumeCells.reserve(nc);
    vtkIdType ignored = 0, refused = 0, firstRefused = -1;
    for (vtkIdType c = 0; c < nc; ++c)
    {
      const int t = cells.Types[c];
      if (IsBrickable(t))
      {
        volumeCells.push_back(static_cast<uint32_t>(c));
      }
      else if (t == VTK_EMPTY_CELL || vtkCellTypes::GetDimension(static_cast<unsigned char>(t)) < 3)
      {
        ++ignored;
      }
      else
      {
        if (firstRefused < 0)
        {
          firstRefused = c;
        }
        ++refused;
      }
    }
    this->NumberOfIgnoredCells = ignored;
    if (refused > 0)
    {
      vtkErrorMacro("The input has " << refused << " quadratic, higher-order or unsupported 3D cells "
                                     << "(first: cell " << firstRefused << ", "
                                     << vtkCellTypes::GetClassNameFromTypeId(cells.Types[firstRefused])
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
    if (volumeCells.empty())
    {
      vtkWarningMacro("The input has no 3D cells: no bricks.");
      in.Bricks.clear();
      this->NumberOfBricks = 0;
      return 1;
    }
    if (nc > static_cast<vtkIdType>(UINT32_MAX))
    {
      vtkErrorMacro("More than 2^32 cells are not supported.");
      return 0;
    }

    // ---- Points as double (the input's array when it is already double).
    vtkSmartPointer<vtkDoubleArray> pointsD = vtkDoubleArray::SafeDownCast(input->GetPoints()->GetData());
    if (!pointsD)
    {
      pointsD = vtkSmartPointer<vtkDoubleArray>::New();
      pointsD->DeepCopy(input->GetPoints()->GetData());
    }
    const double* X = pointsD->GetPointer(0);

    // ---- Centroids (float: 12 bytes per cell) in parallel.
    std::vector<float> centroids(3 * static_cast<size_t>(nc), 0.0f);
    vtkSMPTools::For(0, static_cast<vtkIdType>(volumeCells.size()), [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType k = b; k < e; ++k)
      {
        const vtkIdType c = volumeCells[k];
        const vtkIdType n = cells.Size(c);
        double s[3] = { 0, 0, 0 };
        for (vtkIdType j = 0; j < n; ++j)
        {
          const double* p = X + 3 * cells.Point(c, j);
          s[0] += p[0];
          s[1] += p[1];
          s[2] += p[2];
        }
        for (int a = 0; a < 3; ++a)
        {
          centroids[3 * c + a] = static_cast<float>(s[a] / std::max<vtkIdType>(1, n));
        }
      }
    });
    this->UpdateProgress(0.05);

    // Root region: bounds of the 3D cells' points.
    hv::Box root;
    for (int a = 0; a < 3; ++a)
    {
      root.lo[a] = 1e300;
      root.hi[a] = -1e300;
    }
    {
      std::vector<char> used(np, 0);
      for (uint32_t c : volumeCells)
      {
        for (vtkIdType j = 0, n = cells.Size(c); j < n; ++j)
        {
          used[cells.Point(c, j)] = 1;
        }
      }
      for (vtkIdType p = 0; p < np; ++p)
      {
        if (used[p])
        {
          for (int a = 0; a < 3; ++a)
          {
            root.lo[a] = std::min(root.lo[a], X[3 * p + a]);
            root.hi[a] = std::max(root.hi[a], X[3 * p + a]);
          }
        }
      }
    }

    // ---- kD-tree.
    std::vector<uint32_t> stampOf(np, 0);
    uint32_t stamp = 0;
    auto countPoints = [&](const std::vector<uint32_t>& list) -> long long {
      if (++stamp == 0)
      {
        std::fill(stampOf.begin(), stampOf.end(), 0);
        stamp = 1;
      }
      long long n = 0;
      for (uint32_t c : list)
      {
        for (vtkIdType j = 0, m = cells.Size(c); j < m; ++j)
        {
          const vtkIdType p = cells.Point(c, j);
          if (stampOf[p] != stamp)
          {
            stampOf[p] = stamp;
            ++n;
          }
        }
      }
      return n;
    };
    auto extent = [&](uint32_t c, int a, double& lo, double& hi) {
      lo = 1e300;
      hi = -1e300;
      for (vtkIdType j = 0, m = cells.Size(c); j < m; ++j)
      {
        const double x = X[3 * cells.Point(c, j) + a];
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    };
    auto centroid = [&](uint32_t c, int a) { return centroids[3 * static_cast<size_t>(c) + a]; };
    hv::KdBuildLimits limits;
    limits.maxCells = this->MaxCellsPerBrick;
    limits.maxPoints = this->MaxPointsPerBrick;
    limits.maxDepth = this->MaxDepth;
    hv::KdBuildResult built = hv::BuildKdTree(volumeCells, root, limits, centroid, extent, countPoints,
      [&](double f) { this->UpdateProgress(0.05 + 0.35 * f); });
    std::vector<uint32_t>().swap(stampOf);
    std::vector<uint32_t>().swap(volumeCells);
    std::vector<float>().swap(centroids);

    this->NumberOfOverLimitBricks = static_cast<int>(built.overLimit.size());
    for (const auto& ol : built.overLimit)
    {
      vtkWarningMacro("Brick " << ol.first << " is over the limits (" << this->MaxCellsPerBrick
                               << " cells, " << this->MaxPointsPerBrick << " points): " << ol.second
                               << ". It cannot be split further; renderers must cope with it.");
    }

    // ---- Bricks, in parallel, in batches (progress between batches).
    const int nb = static_cast<int>(built.brickCells.size());
    in.Bricks.assign(nb, nullptr);
    vtkSMPThreadLocal<std::vector<vtkTypeInt32>> localMaps;
    vtkPointData* inPD = input->GetPointData();
    vtkCellData* inCD = input->GetCellData();
    vtkIdTypeArray* inFaces = input->GetFaces();
    const bool caps = this->ComputeCaps;
    const int pointsType = input->GetPoints()->GetDataType();
    auto buildBrick = [&](int b) {
      std::vector<vtkTypeInt32>& map = localMaps.Local();
      if (map.size() != static_cast<size_t>(np))
      {
        map.assign(np, -1);
      }
      const std::vector<uint32_t>& list = built.brickCells[b];
      const std::vector<uint8_t>& owned = built.brickOwned[b];
      const hv::Box& box = built.tree.BrickBounds(b);
      const vtkIdType ncb = static_cast<vtkIdType>(list.size());
      auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();

      // Points: in ascending input id, so that the rules that triangulate faces by
      // point ids (a quad's diagonal through its smallest id) decide in the brick as in
      // the whole mesh and in the caps below (which use input ids). Ordered by first
      // use instead, a non-planar quad could be split along its other diagonal here:
      // another boundary than the reference renderer's, and caps that do not fit it.
      auto origPts = NamedArray<vtkIdTypeArray>("vtkOriginalPointIds", 1, 0);
      auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
      auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
      auto types = NamedArray<vtkUnsignedCharArray>("types", 1, ncb);
      offsets->SetNumberOfTuples(ncb + 1);
      vtkIdType total = 0;
      for (uint32_t c : list)
      {
        total += cells.Size(c);
      }
      conn->SetNumberOfTuples(total);
      std::vector<vtkIdType> used;
      for (uint32_t c : list)
      {
        for (vtkIdType j = 0, m = cells.Size(c); j < m; ++j)
        {
          const vtkIdType g = cells.Point(c, j);
          if (map[g] < 0)
          {
            map[g] = 0;
            used.push_back(g);
          }
        }
      }
      std::sort(used.begin(), used.end());
      const vtkIdType npl = static_cast<vtkIdType>(used.size());
      origPts->SetNumberOfTuples(npl);
      for (vtkIdType i = 0; i < npl; ++i)
      {
        map[used[i]] = static_cast<vtkTypeInt32>(i);
        origPts->SetValue(i, used[i]);
      }
      vtkIdType at = 0;
      bool polyhedra = false;
      for (vtkIdType k = 0; k < ncb; ++k)
      {
        const uint32_t c = list[k];
        offsets->SetValue(k, static_cast<vtkTypeInt32>(at));
        types->SetValue(k, cells.Types[c]);
        polyhedra = polyhedra || cells.Types[c] == VTK_POLYHEDRON;
        for (vtkIdType j = 0, m = cells.Size(c); j < m; ++j)
        {
          conn->SetValue(at++, static_cast<vtkTypeInt32>(map[cells.Point(c, j)]));
        }
      }
      offsets->SetValue(ncb, static_cast<vtkTypeInt32>(at));
      vtkNew<vtkCellArray> ca;
      ca->SetData(offsets, conn);
      vtkSmartPointer<vtkIdTypeArray> faceLocations, faces;
      if (polyhedra && inFaces)
      {
        faceLocations = NamedArray<vtkIdTypeArray>("faceLocations", 1, ncb);
        faces = vtkSmartPointer<vtkIdTypeArray>::New();
        for (vtkIdType k = 0; k < ncb; ++k)
        {
          const uint32_t c = list[k];
          if (cells.Types[c] != VTK_POLYHEDRON)
          {
            faceLocations->SetValue(k, -1);
            continue;
          }
          faceLocations->SetValue(k, faces->GetNumberOfTuples());
          const vtkIdType* fs = input->GetFaces(c);
          const vtkIdType nf = fs[0];
          faces->InsertNextValue(nf);
          const vtkIdType* f = fs + 1;
          for (vtkIdType i = 0; i < nf; ++i)
          {
            const vtkIdType n = *f++;
            faces->InsertNextValue(n);
            for (vtkIdType j = 0; j < n; ++j)
            {
              faces->InsertNextValue(map[*f++]);
            }
          }
        }
        grid->SetCells(types, ca, faceLocations, faces);
      }
      else
      {
        grid->SetCells(types, ca);
      }
      vtkNew<vtkPoints> pts;
      pts->SetDataType(pointsType);
      vtkSmartPointer<vtkAbstractArray> coords = Gather(input->GetPoints()->GetData(), origPts);
      pts->SetData(vtkDataArray::SafeDownCast(coords));
      grid->SetPoints(pts);

      // Arrays.
      auto origCells = NamedArray<vtkIdTypeArray>("vtkOriginalCellIds", 1, ncb);
      for (vtkIdType k = 0; k < ncb; ++k)
      {
        origCells->SetValue(k, list[k]);
      }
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

      // Clip faces, ownership, caps.
      auto clipFaces = NamedArray<vtkUnsignedCharArray>("hvClipFaces", 1, ncb);
      auto ownedArr = NamedArray<vtkUnsignedCharArray>("hvOwned", 1, ncb);
      auto capCell = NamedArray<vtkIntArray>("hvCapCell", 1, 0);
      auto capFace = NamedArray<vtkUnsignedCharArray>("hvCapFace", 1, 0);
      auto capOffsets = NamedArray<vtkIntArray>("hvCapOffsets", 1, 0);
      auto capPoints = NamedArray<vtkDoubleArray>("hvCapPoints", 3, 0);
      capOffsets->InsertNextValue(0);
      hv::CellSurface surface;
      std::vector<glm::dvec3> cp;
      std::vector<long long> gids;
      std::vector<std::vector<int>> polyFaces;
      std::vector<hv::Polygon> polys;
      for (vtkIdType k = 0; k < ncb; ++k)
      {
        const uint32_t c = list[k];
        ownedArr->SetValue(k, owned[k]);
        unsigned char mask = 0;
        for (int a = 0; a < 3; ++a)
        {
          double lo, hi;
          extent(c, a, lo, hi);
          if (box.lo[a] > root.lo[a] && lo < box.lo[a])
          {
            mask |= static_cast<unsigned char>(1u << (2 * a));
          }
          if (box.hi[a] < root.hi[a] && hi > box.hi[a])
          {
            mask |= static_cast<unsigned char>(1u << (2 * a + 1));
          }
        }
        clipFaces->SetValue(k, mask);
        if (!mask || !caps)
        {
          continue;
        }
        const int n = static_cast<int>(cells.Size(c));
        cp.resize(n);
        gids.resize(n);
        for (int j = 0; j < n; ++j)
        {
          const vtkIdType g = cells.Point(c, j);
          gids[j] = g;
          cp[j] = glm::dvec3(X[3 * g], X[3 * g + 1], X[3 * g + 2]);
        }
        polyFaces.clear();
        if (cells.Types[c] == VTK_POLYHEDRON && inFaces)
        {
          const vtkIdType* fs = input->GetFaces(c);
          const vtkIdType* f = fs + 1;
          for (vtkIdType i = 0; i < fs[0]; ++i)
          {
            const vtkIdType m = *f++;
            std::vector<int> loop;
            for (vtkIdType j = 0; j < m; ++j, ++f)
            {
              const auto it = std::find(gids.begin(), gids.end(), static_cast<long long>(*f));
              loop.push_back(static_cast<int>(it - gids.begin()));
            }
            polyFaces.push_back(loop);
          }
        }
        if (!hv::BuildCellSurface(cells.Types[c], cp.data(), n, gids.data(), &polyFaces, surface))
        {
          continue;
        }
        for (int face = 0; face < 6; ++face)
        {
          if (!(mask & (1u << face)))
          {
            continue;
          }
          polys.clear();
          hv::FaceCaps(surface, box, face / 2, face % 2, polys);
          for (const hv::Polygon& poly : polys)
          {
            capCell->InsertNextValue(static_cast<int>(k));
            capFace->InsertNextValue(static_cast<unsigned char>(face));
            for (const glm::dvec3& q : poly)
            {
              capPoints->InsertNextTuple3(q.x, q.y, q.z);
            }
            capOffsets->InsertNextValue(static_cast<int>(capPoints->GetNumberOfTuples()));
          }
        }
      }
      grid->GetCellData()->AddArray(clipFaces);
      grid->GetCellData()->AddArray(ownedArr);

      // Topology counts for the texture-set size model (distinct faces by sorted ids).
      hv::BrickTopology topo;
      topo.cells = ncb;
      topo.points = npl;
      std::vector<uint64_t> keys;
      std::vector<std::vector<vtkIdType>> bigFaces;
      keys.reserve(4 * ncb);
      const bool pack = npl < 65535;
      std::vector<std::array<uint32_t, 4>> wide;
      auto addFace = [&](vtkIdType* ids, int n) {
        topo.cellFaceRefs += 1;
        std::sort(ids, ids + n);
        if (n > 4)
        {
          bigFaces.emplace_back(ids, ids + n);
          return;
        }
        std::array<uint32_t, 4> w = { 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu };
        for (int i = 0; i < n; ++i)
        {
          w[i] = static_cast<uint32_t>(ids[i]);
        }
        if (pack)
        {
          uint64_t key = 0;
          for (int i = 0; i < 4; ++i)
          {
            key = (key << 16) | (w[i] & 0xFFFFu);
          }
          keys.push_back(key);
        }
        else
        {
          wide.push_back(w);
        }
      };
      vtkIdType fids[64];
      for (vtkIdType k = 0; k < ncb; ++k)
      {
        const uint32_t c = list[k];
        const int t = cells.Types[c];
        if (t == VTK_POLYHEDRON && inFaces)
        {
          const vtkIdType* fs = input->GetFaces(c);
          const vtkIdType* f = fs + 1;
          for (vtkIdType i = 0; i < fs[0]; ++i)
          {
            const vtkIdType m = *f++;
            for (vtkIdType j = 0; j < m; ++j, ++f)
            {
              fids[std::min<vtkIdType>(j, 63)] = map[*f];
            }
            addFace(fids, static_cast<int>(std::min<vtkIdType>(m, 64)));
          }
          continue;
        }
        for (const std::vector<int>& loop : hv::CellFaces(t))
        {
          for (size_t j = 0; j < loop.size(); ++j)
          {
            fids[j] = map[cells.Point(c, loop[j])];
          }
          addFace(fids, static_cast<int>(loop.size()));
        }
      }
      std::sort(keys.begin(), keys.end());
      keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
      std::sort(wide.begin(), wide.end());
      wide.erase(std::unique(wide.begin(), wide.end()), wide.end());
      std::sort(bigFaces.begin(), bigFaces.end());
      bigFaces.erase(std::unique(bigFaces.begin(), bigFaces.end()), bigFaces.end());
      topo.faces = static_cast<long long>(keys.size() + wide.size() + bigFaces.size());
      // Triangles and quads take 4 slots, larger polygons a multiple of 4.
      topo.faceVertexSlots = 4 * static_cast<long long>(keys.size() + wide.size());
      for (const auto& f : bigFaces)
      {
        topo.faceVertexSlots += 4 * ((static_cast<long long>(f.size()) + 3) / 4);
      }

      // Field data of the brick.
      vtkFieldData* fd = grid->GetFieldData();
      auto index = NamedArray<vtkIntArray>("hvBrickIndex", 1, 1);
      index->SetValue(0, b);
      auto bounds = NamedArray<vtkDoubleArray>("hvBrickBounds", 6, 1);
      for (int a = 0; a < 3; ++a)
      {
        bounds->SetValue(2 * a, box.lo[a]);
        bounds->SetValue(2 * a + 1, box.hi[a]);
      }
      auto topology = NamedArray<vtkIdTypeArray>("hvBrickTopology", 5, 1);
      topology->SetValue(0, topo.cells);
      topology->SetValue(1, topo.points);
      topology->SetValue(2, topo.faces);
      topology->SetValue(3, topo.cellFaceRefs);
      topology->SetValue(4, topo.faceVertexSlots);
      fd->AddArray(index);
      fd->AddArray(bounds);
      fd->AddArray(topology);
      fd->AddArray(capCell);
      fd->AddArray(capFace);
      fd->AddArray(capOffsets);
      fd->AddArray(capPoints);

      for (vtkIdType i = 0; i < npl; ++i)
      {
        map[origPts->GetValue(i)] = -1;
      }
      in.Bricks[b] = grid;
    };
    // Cell lists are released as their bricks are made (they are counted first).
    long long entries = 0, owned = 0;
    for (int b = 0; b < nb; ++b)
    {
      entries += static_cast<long long>(built.brickCells[b].size());
      for (uint8_t o : built.brickOwned[b])
      {
        owned += o;
      }
    }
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

    this->DuplicationFactor = owned > 0 ? static_cast<double>(entries) / owned : 0.0;
    in.Tree = std::move(built.tree);
    ++in.Stamp;
    ++this->NumberOfPartitionBuilds;
    in.Parameters = params;
    in.Remember(input, hashComputed ? hash : vtkInternals::MeshHash(input));
    std::map<std::string, vtkInternals::Source> ps, cs;
    vtkInternals::RememberSources(inPD, ps);
    vtkInternals::RememberSources(inCD, cs);
    for (const char* r : { "vtkOriginalPointIds", "vtkOriginalCellIds", "hvClipFaces", "hvOwned" })
    {
      ps.erase(r);
      cs.erase(r);
    }
    in.PointSources = ps;
    in.CellSources = cs;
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
  const vtkIdType nn = static_cast<vtkIdType>(axis.size());
  auto aAxis = NamedArray<vtkIntArray>("hvKdAxis", 1, nn);
  auto aSplit = NamedArray<vtkDoubleArray>("hvKdSplit", 1, nn);
  auto aChildren = NamedArray<vtkIntArray>("hvKdChildren", 2, nn);
  auto aBrick = NamedArray<vtkIntArray>("hvKdBrick", 1, nn);
  auto aBounds = NamedArray<vtkDoubleArray>("hvKdBounds", 6, nn);
  std::copy(axis.begin(), axis.end(), aAxis->GetPointer(0));
  std::copy(split.begin(), split.end(), aSplit->GetPointer(0));
  std::copy(children.begin(), children.end(), aChildren->GetPointer(0));
  std::copy(brick.begin(), brick.end(), aBrick->GetPointer(0));
  std::copy(bounds.begin(), bounds.end(), aBounds->GetPointer(0));
  auto aStamp = NamedArray<vtkIdTypeArray>("hvPartitionStamp", 1, 1);
  aStamp->SetValue(0, in.Stamp);
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(aAxis);
  fd->AddArray(aSplit);
  fd->AddArray(aChildren);
  fd->AddArray(aBrick);
  fd->AddArray(aBounds);
  fd->AddArray(aStamp);
  this->NumberOfBricks = nb;
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkHybridVolumeBrickPartition::GetKdTree(vtkPartitionedDataSet* bricks, hv::KdTree& tree)
{
  tree = hv::KdTree();
  if (!bricks)
  {
    return false;
  }
  vtkFieldData* fd = bricks->GetFieldData();
  auto* axis = vtkIntArray::SafeDownCast(fd->GetAbstractArray("hvKdAxis"));
  auto* split = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("hvKdSplit"));
  auto* children = vtkIntArray::SafeDownCast(fd->GetAbstractArray("hvKdChildren"));
  auto* brick = vtkIntArray::SafeDownCast(fd->GetAbstractArray("hvKdBrick"));
  auto* bounds = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("hvKdBounds"));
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

void vtkHybridVolumeBrickPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxCellsPerBrick: " << this->MaxCellsPerBrick << "\n";
  os << indent << "MaxPointsPerBrick: " << this->MaxPointsPerBrick << "\n";
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "ComputeCaps: " << this->ComputeCaps << "\n";
  os << indent << "NumberOfBricks: " << this->NumberOfBricks << "\n";
  os << indent << "NumberOfIgnoredCells: " << this->NumberOfIgnoredCells << "\n";
  os << indent << "NumberOfOverLimitBricks: " << this->NumberOfOverLimitBricks << "\n";
  os << indent << "DuplicationFactor: " << this->DuplicationFactor << "\n";
  os << indent << "NumberOfPartitionBuilds: " << this->NumberOfPartitionBuilds << "\n";
}
