// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeBrickPartition
 * @brief Splits an unstructured grid into kD-tree bricks of at most 65,536 cells
 * and 65,536 points, for hybrid brick raycasting (Muigg et al. 2007).
 *
 * Output: a vtkPartitionedDataSet with one vtkUnstructuredGrid per brick (brick
 * index = partition index = kD-tree leaf order, depth first, lower child first).
 * Cells are never tetrahedralized: a cell that straddles a split plane stays whole
 * and belongs to every brick its extent overlaps; the brick's box (its kD region)
 * clips it at render time. The split heuristic (median of owned cell centroids on
 * the axis of their largest extent) is documented in hvKdTree.h. This class is the
 * VTK adaptor of the partition's steps, which are plain C++ in hvPartition.h (classify,
 * kD tree, gather, caps, topology); the array names below are in hvBrickSetArrays.h.
 *
 * Every brick carries all input point and cell arrays, plus
 * - point data `vtkOriginalPointIds`, cell data `vtkOriginalCellIds` (vtkIdType);
 * - cell data `hvClipFaces` (uint8): bit 2*axis+side set for each brick face the
 *   cell crosses (side 0 = lower face); `hvOwned` (uint8): 1 in the one brick that
 *   contains the cell's vertex centroid (each input cell is owned exactly once);
 * - field data `hvBrickIndex` (1 int), `hvBrickBounds` (6 doubles, the region),
 *   `hvBrickTopology` (5 vtkIdType: cells, points, distinct faces, cell-face
 *   references, face vertex slots; see hvBrickClassify.h), and the caps: for each
 *   straddling cell and each brick face it crosses, the polygons where the cell
 *   meets that face (hvConvexClip.h), as `hvCapCell` (local cell id per polygon),
 *   `hvCapFace` (face 2*axis+side), `hvCapOffsets` (n+1 offsets into the points) and
 *   `hvCapPoints` (3 doubles per point, oriented along the face's outward normal).
 *   Polygon faces are split by the interpolation core's global diagonal rule (fan
 *   from the smallest input point id).
 * The output's field data holds the kD-tree, one tuple per node: `hvKdAxis` (-1 for
 * a leaf), `hvKdSplit`, `hvKdChildren` (2), `hvKdBrick` (-1 for inner nodes),
 * `hvKdBounds` (6), and `hvPartitionStamp` (incremented by every re-partition), and
 * `hvCellBounds` (6: the bricked cells' bounds, past the root where a region cuts).
 * GetKdTree() rebuilds an hv::KdTree from it; GetFrontToBackOrder() gives the
 * compositing order for an eye point; GetBrickSet() reads the whole output as the
 * typed hv::BrickSet that the classifier, the resampler and the mapper work on.
 *
 * Field-only updates: if the input's points and cells are unchanged (same objects
 * and modification times, or else the same contents by hash) and the limits are
 * unchanged, the partition is reused and only the arrays whose source array changed
 * are gathered again (the other brick arrays keep their object and MTime, so
 * downstream caches stay valid). Changed points or cells re-partition.
 *
 * Caveats: only linear 3D cells are bricked (tetra, voxel, hexahedron, wedge,
 * pyramid, pentagonal/hexagonal prism, polyhedron). 0D/1D/2D cells are ignored and
 * counted (warning). Quadratic and higher-order 3D cells are refused with an error
 * (linearize them first, e.g. with vtkTessellatorFilter), and so is a grid the
 * renderers would refuse (cells or polyhedron faces that index past their arrays,
 * NaN, Inf or beyond-1e18 coordinates, arrays shorter than the points or cells: the
 * checks of hv::CheckMesh): one error line, no bricks. "Overlaps" is decided by
 * per-axis extents, so a cell may be listed in a brick it only meets with its
 * bounding box (its clipped volume there is zero). More cells than the limit at one
 * spot give an over-limit brick and a warning. Input field data is not copied.
 */
#ifndef vtkHybridVolumeBrickPartition_h
#define vtkHybridVolumeBrickPartition_h

#include "HybridVolumeFiltersModule.h" // for export macro
#include "vtkPartitionedDataSetAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkIdList;
class vtkPartitionedDataSet;
class vtkUnstructuredGrid;
#ifndef __VTK_WRAP__
namespace hv
{
class KdTree;
struct BrickSet;
}
#endif

class HYBRIDVOLUMEFILTERS_EXPORT vtkHybridVolumeBrickPartition : public vtkPartitionedDataSetAlgorithm
{
public:
  static vtkHybridVolumeBrickPartition* New();
  vtkTypeMacro(vtkHybridVolumeBrickPartition, vtkPartitionedDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Sets the input grid (as SetInputDataObject(0, grid)). */
  void SetInputData(vtkDataObject* grid) { this->SetInputDataObject(0, grid); }

  ///@{
  /** Most cells per brick (default 65,536), counting straddling cells in every brick. */
  vtkSetClampMacro(MaxCellsPerBrick, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaxCellsPerBrick, vtkIdType);
  ///@}

  ///@{
  /** Most distinct points per brick (default 65,536). */
  vtkSetClampMacro(MaxPointsPerBrick, vtkIdType, 8, VTK_ID_MAX);
  vtkGetMacro(MaxPointsPerBrick, vtkIdType);
  ///@}

  ///@{
  /** Deepest kD-tree level (default 48); deeper nodes become over-limit bricks. */
  vtkSetClampMacro(MaxDepth, int, 0, 60);
  vtkGetMacro(MaxDepth, int);
  ///@}

  ///@{
  /**
   * The region to brick (none by default): for distributed rendering, one rank's box
   * of a mesh split over ranks, whose piece holds the cells that straddle the box
   * whole. Only cells reaching into the box are bricked; the kD root is the box
   * clipped to their bounds, and the box's faces that cells cross are clip faces with
   * caps, as split planes are. ClearRegionBounds (or bounds with min > max) removes it.
   */
  void SetRegionBounds(const double bounds[6]);
  void ClearRegionBounds();
  bool GetRegionBounds(double bounds[6]) const;
  ///@}

  ///@{
  /** Compute the cap polygons of straddling cells (default on). */
  vtkSetMacro(ComputeCaps, bool);
  vtkGetMacro(ComputeCaps, bool);
  vtkBooleanMacro(ComputeCaps, bool);
  ///@}

  ///@{
  /** Results of the last execution. */
  vtkGetMacro(NumberOfBricks, int);
  /** 0D/1D/2D cells that were skipped. */
  vtkGetMacro(NumberOfIgnoredCells, vtkIdType);
  /** Bricks above a limit (they could not be split further). */
  vtkGetMacro(NumberOfOverLimitBricks, int);
  /** Cell entries in all bricks / bricked input cells (>= 1: straddling duplicates). */
  vtkGetMacro(DuplicationFactor, double);
  /** How many times a full partition ran (field-only updates do not count). */
  vtkGetMacro(NumberOfPartitionBuilds, int);
  /** Whether the last execution reused the partition and only refreshed arrays. */
  vtkGetMacro(LastUpdateWasFieldOnly, bool);
  /** Arrays gathered again by the last field-only update. */
  vtkGetMacro(NumberOfRefreshedArrays, int);
  ///@}

  /**
   * The largest diameter of the grid's brickable cells (twice the largest distance of a
   * cell's points from their mean: the renderers' sampling unit, hv::MaxCellDiameter),
   * 0 for none. For distributed rendering, whose ranks must sample as one would.
   */
  static double ComputeMaxCellDiameter(vtkUnstructuredGrid* grid);

  /**
   * Brick indices in front-to-back order seen from eye, from the kD-tree in the
   * field data of a partition output. Returns false if there is no tree.
   */
  static bool GetFrontToBackOrder(vtkPartitionedDataSet* bricks, const double eye[3], vtkIdList* order);

#ifndef __VTK_WRAP__
  /** The kD-tree stored in the field data of a partition output. */
  static bool GetKdTree(vtkPartitionedDataSet* bricks, hv::KdTree& tree);

  /**
   * The typed brick set of a partition output (hvBrickSet.h): the tree and each brick's
   * region, topology, input ids and caps, as views of the output's arrays (valid while
   * the output lives unchanged). Bricks of another origin get the entries they have.
   */
  static void GetBrickSet(vtkPartitionedDataSet* bricks, hv::BrickSet& set);
#endif

protected:
  vtkHybridVolumeBrickPartition();
  ~vtkHybridVolumeBrickPartition() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType MaxCellsPerBrick = 65536;
  vtkIdType MaxPointsPerBrick = 65536;
  int MaxDepth = 48;
  bool ComputeCaps = true;
  bool HasRegion = false;
  double Region[6] = { 0, -1, 0, -1, 0, -1 };

  int NumberOfBricks = 0;
  vtkIdType NumberOfIgnoredCells = 0;
  int NumberOfOverLimitBricks = 0;
  double DuplicationFactor = 0;
  int NumberOfPartitionBuilds = 0;
  bool LastUpdateWasFieldOnly = false;
  int NumberOfRefreshedArrays = 0;

private:
  vtkHybridVolumeBrickPartition(const vtkHybridVolumeBrickPartition&) = delete;
  void operator=(const vtkHybridVolumeBrickPartition&) = delete;

  // Builds the bricks and the tree of input into Internals: 0 on error, 1 otherwise
  // (no bricks when the input has no 3D cells).
  int Repartition(vtkUnstructuredGrid* input);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
