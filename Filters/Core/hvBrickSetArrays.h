// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvBrickSetArrays.h
 * @brief The names of the arrays a brick set carries from module to module: what
 * vtkHybridVolumeBrickPartition writes, vtkHybridVolumeBrickClassifier and
 * vtkHybridVolumeBrickResampler add, and the renderers read. Spelled once here, so
 * that a writer and its readers cannot drift apart; the partition's are read in one
 * place, vtkHybridVolumeBrickPartition::GetBrickSet, into the typed hv::BrickSet
 * (hvBrickSet.h) that the modules after it work on. Plain C++ (no VTK).
 *
 * Layouts and meanings are documented where the arrays are written
 * (vtkHybridVolumeBrickPartition.h, vtkHybridVolumeBrickClassifier.h,
 * vtkHybridVolumeBrickResampler.h).
 */
#ifndef hvBrickSetArrays_h
#define hvBrickSetArrays_h

namespace hv
{
namespace BrickArrays
{
// Point and cell data of every brick (the partition). The ids keep the names VTK's own
// filters give input ids (vtkDataSetSurfaceFilter, vtkExtractSelection).
constexpr const char* OriginalPointIds = "vtkOriginalPointIds";
constexpr const char* OriginalCellIds = "vtkOriginalCellIds";
constexpr const char* ClipFaces = "hvClipFaces";
constexpr const char* Owned = "hvOwned";

// Field data of every brick (the partition).
constexpr const char* BrickIndex = "hvBrickIndex";
constexpr const char* BrickBounds = "hvBrickBounds";
constexpr const char* BrickTopology = "hvBrickTopology";
constexpr const char* CapCell = "hvCapCell";
constexpr const char* CapFace = "hvCapFace";
constexpr const char* CapOffsets = "hvCapOffsets";
constexpr const char* CapPoints = "hvCapPoints";

// Field data of the brick set: the kD tree (the partition).
constexpr const char* KdAxis = "hvKdAxis";
constexpr const char* KdSplit = "hvKdSplit";
constexpr const char* KdChildren = "hvKdChildren";
constexpr const char* KdBrick = "hvKdBrick";
constexpr const char* KdBounds = "hvKdBounds";
constexpr const char* PartitionStamp = "hvPartitionStamp";
/// Field data, 6 doubles: bounds of the bricked cells' points (KdBuildResult::cellBounds).
constexpr const char* CellBounds = "hvCellBounds";

// Field data of the brick set, one tuple per brick (the classifier).
constexpr const char* BrickClass = "hvBrickClass";
constexpr const char* BrickImportance = "hvBrickImportance";
constexpr const char* BrickMeanDOI = "hvBrickMeanDOI";
constexpr const char* BrickDOIEntropy = "hvBrickDOIEntropy";
constexpr const char* BrickScalarEntropy = "hvBrickScalarEntropy";
constexpr const char* BrickBytes = "hvBrickBytes";
constexpr const char* BrickBytesPerCell = "hvBrickBytesPerCell";

// Point data: the degree of interest (the DOI filter's output, the classifier's and
// the resampler's default input, the resampled images' DOI channel).
constexpr const char* DOI = "DOI";
// Point data of a resampled brick image: 1 where a voxel centre lies in a cell
// (vtkProbeFilter's name for the same mask).
constexpr const char* ValidPointMask = "vtkValidPointMask";

// The scalar channel of an image resampled from the input's fields
// (vtkHybridVolumeBrickResampler::SetInputPointFields, the OpenGL mapper's way).
constexpr const char* RenderedScalar = "hvScalar";
}
}

#endif
