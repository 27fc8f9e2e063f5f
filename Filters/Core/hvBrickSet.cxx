// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvBrickSet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace hv
{
long long UnstructuredBrickBytes(const BrickSetEntry& brick)
{
  BrickTopology t = brick.Topology;
  if (!brick.HasTopology)
  {
    t = BrickTopology();
    t.cells = brick.NumberOfCells;
    t.points = brick.NumberOfPoints;
    t.faces = 2 * t.cells;
    t.cellFaceRefs = 4 * t.cells;
    t.faceVertexSlots = 4 * t.faces;
  }
  return UnstructuredBytes(t).Total();
}

void BrickFieldRange(int numberOfBricks, const BrickPointValues& values, double range[2],
  const ParallelFor& parallelFor)
{
  range[0] = std::numeric_limits<double>::infinity();
  range[1] = -range[0];
  if (!values)
  {
    return;
  }
  std::mutex merge;
  RunParallel(parallelFor, numberOfBricks,
    [&](long long begin, long long end)
    {
      std::vector<double> v;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (long long b = begin; b < end; ++b)
      {
        v.clear();
        values(static_cast<int>(b), v);
        for (double x : v)
        {
          if (!std::isnan(x))
          {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
          }
        }
      }
      std::lock_guard<std::mutex> lock(merge);
      range[0] = std::min(range[0], lo);
      range[1] = std::max(range[1], hi);
    });
}

void ClassifyBrickSet(const BrickSet& set, const BrickPointValues& scalar,
  const BrickPointValues& doi, const ClassifyOptions& options, BrickClassification& result)
{
  const int nb = set.NumberOfBricks();
  result.Statistics.resize(nb);
  result.Bytes.assign(nb, 0);
  long long cells = 0, bytesAll = 0;
  for (int b = 0; b < nb; ++b)
  {
    result.Bytes[b] = UnstructuredBrickBytes(set.Bricks[b]);
    cells += set.Bricks[b].HasTopology ? set.Bricks[b].Topology.cells : set.Bricks[b].NumberOfCells;
    bytesAll += result.Bytes[b];
  }
  result.BytesPerCell = cells > 0 ? static_cast<double>(bytesAll) / cells : 0.0;
  auto redo = [](const std::vector<char>* mask, long long b)
  { return !mask || (b < static_cast<long long>(mask->size()) && (*mask)[b]); };
  RunParallel(options.Parallel, nb,
    [&](long long begin, long long end)
    {
      std::vector<double> v;
      for (long long b = begin; b < end; ++b)
      {
        BrickStatistics& s = result.Statistics[b];
        if (redo(options.RedoDOI, b))
        {
          v.clear();
          if (doi)
          {
            doi(static_cast<int>(b), v);
          }
          DOIStatistics(v.data(), v.size(), options.Bins, s);
        }
        if (redo(options.RedoScalar, b))
        {
          v.clear();
          if (scalar)
          {
            scalar(static_cast<int>(b), v);
          }
          s.scalarEntropy = ScalarEntropy(
            v.data(), v.size(), options.ScalarRange[0], options.ScalarRange[1], options.Bins);
        }
      }
    });
  result.UnstructuredBytes = ChooseClasses(
    result.Statistics, result.Bytes, options.Budget, result.Classes, &result.ByImportance);
}
}
