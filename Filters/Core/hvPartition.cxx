// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The partition's first steps: which cells are bricked, and the kD tree over them.
#include "hvPartition.h"

#include "hvCellTypes.h"
#include "hvLocalFrame.h"

#include <algorithm>
#include <cmath>

namespace hv
{
bool IsBrickable(int vtkCellType)
{
  switch (vtkCellType)
  {
    case Tetra:
    case Voxel:
    case Hexahedron:
    case Wedge:
    case Pyramid:
    case PentagonalPrism:
    case HexagonalPrism:
    case Polyhedron:
      return true;
    default:
      return false;
  }
}

CellCensus ClassifyCells(const MeshArrays& mesh)
{
  CellCensus census;
  census.firstOther.fill(-1);
  census.volumeCells.reserve(static_cast<size_t>(mesh.numberOfCells));
  for (long long c = 0; c < mesh.numberOfCells; ++c)
  {
    const int t = mesh.types[c];
    if (IsBrickable(t))
    {
      census.volumeCells.push_back(static_cast<uint32_t>(c));
      continue;
    }
    if (census.firstOther[t] < 0)
    {
      census.firstOther[t] = c;
    }
    ++census.otherCount[t];
  }
  return census;
}

namespace
{
/// Vertex centroids of the cells (float: 12 bytes per input cell, indexed by cell id).
std::vector<float> CellCentroids(
  const MeshArrays& mesh, const std::vector<uint32_t>& volumeCells, const ParallelFor& parallelFor)
{
  std::vector<float> centroids(3 * static_cast<size_t>(mesh.numberOfCells), 0.0f);
  const double* X = mesh.points;
  auto body = [&](long long b, long long e) {
    for (long long k = b; k < e; ++k)
    {
      const long long c = volumeCells[k];
      const long long n = mesh.CellSize(c);
      double s[3] = { 0, 0, 0 };
      for (long long j = 0; j < n; ++j)
      {
        const double* p = X + 3 * mesh.CellPoint(c, j);
        s[0] += p[0];
        s[1] += p[1];
        s[2] += p[2];
      }
      for (int a = 0; a < 3; ++a)
      {
        centroids[3 * c + a] = static_cast<float>(s[a] / std::max<long long>(1, n));
      }
    }
  };
  RunParallel(parallelFor, static_cast<long long>(volumeCells.size()), body);
  return centroids;
}

/// Bounds of the points the cells use (points of other cells do not widen the root).
Box UsedPointBounds(const MeshArrays& mesh, const std::vector<uint32_t>& volumeCells)
{
  Box root;
  for (int a = 0; a < 3; ++a)
  {
    root.lo[a] = 1e300;
    root.hi[a] = -1e300;
  }
  std::vector<char> used(static_cast<size_t>(mesh.numberOfPoints), 0);
  for (uint32_t c : volumeCells)
  {
    for (long long j = 0, n = mesh.CellSize(c); j < n; ++j)
    {
      used[mesh.CellPoint(c, j)] = 1;
    }
  }
  const double* X = mesh.points;
  for (long long p = 0; p < mesh.numberOfPoints; ++p)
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
  return root;
}
}

KdBuildResult BuildBrickTree(const MeshArrays& mesh, const std::vector<uint32_t>& volumeCells,
  const KdBuildLimits& limits, const std::function<void(double)>& progress,
  const ParallelFor& parallelFor, const Box* region)
{
  // The centroids take an eighth of the step's progress (they are quick, the split is not).
  const double centroidShare = 0.125;
  const std::vector<float> centroids = CellCentroids(mesh, volumeCells, parallelFor);
  if (progress)
  {
    progress(centroidShare);
  }
  // With a region, only the cells that reach into it, and the root clipped to it.
  std::vector<uint32_t> regionCells;
  if (region)
  {
    for (uint32_t c : volumeCells)
    {
      if (CellOverlaps(mesh, c, *region))
      {
        regionCells.push_back(c);
      }
    }
  }
  const std::vector<uint32_t>& cells = region ? regionCells : volumeCells;
  if (cells.empty())
  {
    return KdBuildResult(); // nothing in the region: no tree, no bricks
  }
  const Box cellBounds = UsedPointBounds(mesh, cells);
  Box root = cellBounds;
  if (region)
  {
    for (int a = 0; a < 3; ++a)
    {
      root.lo[a] = std::max(root.lo[a], region->lo[a]);
      root.hi[a] = std::min(root.hi[a], region->hi[a]);
    }
  }

  // Distinct points of a cell list: a stamp per point saves clearing a set per call.
  std::vector<uint32_t> stampOf(static_cast<size_t>(mesh.numberOfPoints), 0);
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
      for (long long j = 0, m = mesh.CellSize(c); j < m; ++j)
      {
        const long long p = mesh.CellPoint(c, j);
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
    for (long long j = 0, m = mesh.CellSize(c); j < m; ++j)
    {
      const double x = mesh.points[3 * mesh.CellPoint(c, j) + a];
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  };
  auto centroid = [&](uint32_t c, int a) { return centroids[3 * static_cast<size_t>(c) + a]; };
  KdBuildResult built =
    BuildKdTree(cells, root, limits, centroid, extent, countPoints, [&](double f) {
      if (progress)
      {
        progress(centroidShare + (1.0 - centroidShare) * f);
      }
    });
  built.cellBounds = cellBounds;
  return built;
}

bool CellOverlaps(const MeshArrays& mesh, long long cell, const Box& box)
{
  for (int a = 0; a < 3; ++a)
  {
    double lo = 1e300, hi = -1e300;
    for (long long j = 0, n = mesh.CellSize(cell); j < n; ++j)
    {
      const double x = mesh.points[3 * mesh.CellPoint(cell, j) + a];
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    if (!(lo < box.hi[a] && hi > box.lo[a]))
    {
      return false;
    }
  }
  return true;
}

double MaxCellDiameter(const MeshArrays& mesh, const std::vector<uint32_t>& cells)
{
  double largest = 0.0;
  std::vector<glm::dvec3> pts;
  for (uint32_t c : cells)
  {
    const long long n = mesh.CellSize(c);
    if (n <= 0)
    {
      continue;
    }
    pts.resize(static_cast<size_t>(n));
    for (long long j = 0; j < n; ++j)
    {
      const double* x = mesh.points + 3 * mesh.CellPoint(c, j);
      pts[j] = glm::dvec3(x[0], x[1], x[2]);
    }
    const int m = static_cast<int>(n);
    const double d = PointSetDiameter(pts.data(), m, VertexCentroid(pts.data(), m));
    if (std::isfinite(d))
    {
      largest = std::max(largest, d);
    }
  }
  return largest;
}

double DuplicationFactor(const KdBuildResult& built)
{
  long long entries = 0, owned = 0;
  for (size_t b = 0; b < built.brickCells.size(); ++b)
  {
    entries += static_cast<long long>(built.brickCells[b].size());
    for (uint8_t o : built.brickOwned[b])
    {
      owned += o;
    }
  }
  return owned > 0 ? static_cast<double>(entries) / owned : 0.0;
}
}
