// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvPartition.h
 * @brief The steps of the brick partition (Muigg et al. 2007) on plain arrays:
 * classify the cells, build the kD tree, gather a brick's cells and points, compute
 * the clip faces and caps of its straddling cells, count its topology. Plain C++17 +
 * GLM, no VTK: vtkHybridVolumeBrickPartition is the adaptor that reads a
 * vtkUnstructuredGrid into MeshArrays and writes the bricks out as VTK grids.
 *
 * The data flow: ClassifyCells lists the brickable cells; BuildBrickTree splits them
 * (hvKdTree.h: median of owned centroids, cells stay whole) into the tree and each
 * brick's cells; for each brick, GatherBrick renumbers its points and cells,
 * ComputeClipFacesAndCaps marks the brick faces each cell crosses and cuts the caps
 * (hvConvexClip.h), and CountBrickTopology gives the counts of the texture-set size
 * model (hvBrickClassify.h). Bricks are independent: gather them in parallel, one
 * BrickScratch per thread.
 */
#ifndef hvPartition_h
#define hvPartition_h

#include "hvBrickClassify.h"
#include "hvKdTree.h"
#include "hvParallel.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace hv
{
/**
 * The input mesh as VTK stores it, read in place: points as doubles, cells as
 * offsets + connectivity (32- or 64-bit: set one pair) + VTK cell types, and
 * polyhedra as VTK's face stream (faceLocations[c] is -1 or indexes faces, where the
 * cell's record is its face count, then per face its size and point ids).
 */
struct MeshArrays
{
  const double* points = nullptr; ///< 3 per point
  long long numberOfPoints = 0;
  long long numberOfCells = 0;
  const unsigned char* types = nullptr;
  const long long* offsets64 = nullptr;
  const long long* connectivity64 = nullptr;
  const int* offsets32 = nullptr;
  const int* connectivity32 = nullptr;
  const long long* faceLocations = nullptr; ///< optional: only meshes with polyhedra
  const long long* faces = nullptr;

  long long CellSize(long long c) const
  {
    return this->offsets64 ? this->offsets64[c + 1] - this->offsets64[c]
                           : this->offsets32[c + 1] - this->offsets32[c];
  }
  long long CellPoint(long long c, long long k) const
  {
    return this->offsets64 ? this->connectivity64[this->offsets64[c] + k]
                           : this->connectivity32[this->offsets32[c] + k];
  }
  /// A polyhedron's face record (face count first), nullptr without one.
  const long long* PolyhedronFaces(long long c) const
  {
    if (!this->faces || !this->faceLocations || this->faceLocations[c] < 0)
    {
      return nullptr;
    }
    return this->faces + this->faceLocations[c];
  }
};

/// The linear 3D cell types a brick holds (they are never tetrahedralized).
bool IsBrickable(int vtkCellType);

/// The cells sorted for the partition: the brickable ones, and how many of each
/// other type there are (the adaptor decides which of those are errors).
struct CellCensus
{
  std::vector<uint32_t> volumeCells; ///< brickable cells, ascending ids
  std::array<long long, 256> otherCount{};
  std::array<long long, 256> firstOther{}; ///< first cell of each other type, -1 for none
};

CellCensus ClassifyCells(const MeshArrays& mesh);

/**
 * The kD tree over volumeCells (< 2^32 cells) and each brick's cells and owned flags
 * (hvKdTree.h), from float centroids (12 bytes per cell) in a root box around the
 * points of volumeCells. progress: fraction of this step in [0, 1].
 *
 * region (optional): the share of the mesh to brick, for distributed rendering (one
 * rank's box of a mesh split over ranks, with the cells that straddle the box whole).
 * Only cells whose extent overlaps its interior are bricked, and the root box is
 * clipped to it; result.cellBounds then reaches past the root where cells cross the
 * region's faces, and those faces become clip faces (ComputeClipFacesAndCaps).
 */
KdBuildResult BuildBrickTree(const MeshArrays& mesh, const std::vector<uint32_t>& volumeCells,
  const KdBuildLimits& limits, const std::function<void(double)>& progress,
  const ParallelFor& parallelFor = {}, const Box* region = nullptr);

/// Whether a cell's extent overlaps the interior of box (touching it is not enough).
bool CellOverlaps(const MeshArrays& mesh, long long cell, const Box& box);

/// The largest cell diameter (PreparedCell::size: twice the largest distance from the
/// vertex centroid) over cells: the sampling step's unit, from the raw points.
double MaxCellDiameter(const MeshArrays& mesh, const std::vector<uint32_t>& cells);

/// Cell entries in all bricks / owned cells (>= 1: straddling cells counted per brick).
double DuplicationFactor(const KdBuildResult& built);

/// One brick's cells renumbered: its points and local cells, as a VTK grid holds them.
struct BrickCells
{
  /// Input ids of the brick's points, ascending: the local id is the index, so that
  /// the rules that split faces by point ids decide in the brick as in the mesh.
  std::vector<long long> pointIds;
  std::vector<int> offsets;      ///< cells + 1, into connectivity
  std::vector<int> connectivity; ///< local point ids
  std::vector<unsigned char> types;
  /// Only when the brick has polyhedra and the mesh faces: per cell -1 or the start of
  /// its record in faces (VTK's face stream, local point ids).
  std::vector<long long> faceLocations;
  std::vector<long long> faces;
};

/// Per thread: the input-to-local point map (all -1 between bricks).
struct BrickScratch
{
  std::vector<int> localPoint;
};

/// Gather the cells (input ids, ascending) of one brick.
void GatherBrick(const MeshArrays& mesh, const std::vector<uint32_t>& cells, BrickScratch& scratch,
  BrickCells& brick);

/**
 * The brick faces each cell crosses and the caps there: the polygons where a
 * straddling cell meets a brick face (hvConvexClip.h), oriented along the face's
 * outward normal. Faces on the bricked cells' bounds are never clip faces (nothing
 * lies beyond); with a region, its faces that cells cross are.
 */
struct BrickCaps
{
  std::vector<unsigned char> clipFaces; ///< per brick cell: bit 2*axis+side per face crossed
  std::vector<int> cell;                ///< per cap polygon: local cell id
  std::vector<unsigned char> face;      ///< per cap polygon: face 2*axis+side
  std::vector<int> offsets;             ///< polygons + 1, into the points
  std::vector<double> points;           ///< 3 per polygon point
};

/// Clip faces of the cells (input ids) of the brick with region box; the caps' polygons
/// too when withCaps. cellBounds: KdBuildResult::cellBounds.
void ComputeClipFacesAndCaps(const MeshArrays& mesh, const std::vector<uint32_t>& cells,
  const Box& box, const Box& cellBounds, bool withCaps, BrickCaps& caps);

/// Counts of the texture-set size model: cells, points, distinct faces (by sorted
/// point ids), cell-face references and face vertex slots.
BrickTopology CountBrickTopology(const BrickCells& brick);
}

#endif
