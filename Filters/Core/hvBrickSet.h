// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvBrickSet.h
 * @brief The typed brick set that passes from the partition to the classifier, the
 * resampler and the renderers: the kD tree and, per brick, its region, topology
 * counts, input ids and caps. Plain C++17, no VTK.
 *
 * The set views arrays that another object owns (the partition output's
 * vtkPartitionedDataSet; vtkHybridVolumeBrickPartition::GetBrickSet reads one): it
 * is valid while that object lives and is unchanged. It holds no cells: the modules
 * that need them read the brick grids. The array names it replaces between modules
 * are read in one place, the adaptor.
 *
 * ClassifyBrickSet is the classification of Muigg et al. 2007, section 3.3
 * (hvBrickClassify.h), on the set: importance from each brick's DOI and scalar
 * values, the texture-set bytes from its topology, the classes under a byte budget.
 * The values come through a reader, so a renderer reads the input mesh's arrays
 * through each brick's input point ids instead of copying them into the bricks.
 */
#ifndef hvBrickSet_h
#define hvBrickSet_h

#include "hvBrickClassify.h"
#include "hvKdTree.h"
#include "hvParallel.h"

#include <algorithm>
#include <functional>
#include <vector>

namespace hv
{
/// A read-only view of Size values owned elsewhere.
template <typename T>
struct ArrayView
{
  const T* Data = nullptr;
  long long Size = 0;
  const T& operator[](long long i) const { return this->Data[i]; }
  bool Empty() const { return this->Size == 0; }
};

/// A brick's caps (hvPartition.h BrickCaps), viewed: polygon p has the points
/// Points[3 * k .. 3 * k + 2] for k in [Offsets[p], Offsets[p + 1]).
struct BrickCapsView
{
  ArrayView<int> Cell;           ///< local cell id per polygon
  ArrayView<unsigned char> Face; ///< box face 2*axis+side per polygon
  ArrayView<int> Offsets;        ///< polygons + 1
  ArrayView<double> Points;      ///< 3 per point
  long long NumberOfPolygons() const
  {
    return this->Offsets.Size > 0 ? std::min(this->Cell.Size, this->Offsets.Size - 1) : 0;
  }
};

/// One brick of the set.
struct BrickSetEntry
{
  long long NumberOfPoints = 0;
  long long NumberOfCells = 0;
  bool HasBounds = false;
  Box Bounds; ///< the brick's kD region
  bool HasTopology = false;
  BrickTopology Topology;             ///< the counts of the texture-set model
  ArrayView<long long> InputPointIds; ///< per local point (empty: not from a partition)
  ArrayView<long long> InputCellIds;  ///< per local cell
  BrickCapsView Caps;
};

struct BrickSet
{
  std::vector<BrickSetEntry> Bricks;
  bool HasTree = false;
  KdTree Tree;
  long long Stamp = -1; ///< the partition's build counter (-1: unknown)
  /// Bounds of the bricked cells' points: beyond the tree's root where a region cut
  /// the cells (KdBuildResult::cellBounds); the root's bounds when absent.
  bool HasCellBounds = false;
  Box CellBounds;

  int NumberOfBricks() const { return static_cast<int>(this->Bricks.size()); }
};

/// Fills values with a field's value at each of brick b's points (in local order). An
/// empty reader means the field is absent.
using BrickPointValues = std::function<void(int b, std::vector<double>& values)>;

/// The texture-set bytes of a brick (hvBrickClassify.h UnstructuredBytes), from its
/// topology; a brick without one counts as tetrahedra (4 faces per cell, half shared).
long long UnstructuredBrickBytes(const BrickSetEntry& brick);

/// The finite-or-infinite range of a field over all bricks (NaN skipped); lo > hi
/// when there is no value.
void BrickFieldRange(int numberOfBricks, const BrickPointValues& values, double range[2],
  const ParallelFor& parallelFor = {});

struct BrickClassification
{
  std::vector<BrickStatistics> Statistics; ///< per brick
  std::vector<long long> Bytes;            ///< per brick: unstructured texture-set bytes
  std::vector<BrickClass> Classes;         ///< per brick (ChooseClasses)
  std::vector<int> ByImportance;           ///< non-empty bricks, most important first
  long long UnstructuredBytes = 0;         ///< bytes of the unstructured bricks
  double BytesPerCell = 0;                 ///< all bricks' bytes per cell
};

struct ClassifyOptions
{
  int Bins = 64;
  long long Budget = 0;
  double ScalarRange[2] = { 0, 0 }; ///< the scalar histograms' span (all bricks')
  /// Per brick: whether to recompute the DOI / scalar terms (null: all). The others
  /// keep what the classification passed in holds.
  const std::vector<char>* RedoDOI = nullptr;
  const std::vector<char>* RedoScalar = nullptr;
  ParallelFor Parallel; ///< over bricks
};

/// Classify the bricks of set from the two fields (brick by brick, in parallel: the
/// readers must allow concurrent calls). A missing DOI makes every brick empty.
void ClassifyBrickSet(const BrickSet& set, const BrickPointValues& scalar,
  const BrickPointValues& doi, const ClassifyOptions& options, BrickClassification& result);
}

#endif
