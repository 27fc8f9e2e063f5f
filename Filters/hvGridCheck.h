// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Whether a vtkUnstructuredGrid can be read by the partition and both renderers (private
// to the project): the adaptor of hv::CheckMesh (Filters/Core/hvMeshCheck.h) to VTK's
// arrays, here so that vtkHybridVolumeBrickPartition checks as the renderers do
// (defined in hvBrickGrids.cxx).
#ifndef hvGridCheck_h
#define hvGridCheck_h

#include <string>

class vtkDataArray;
class vtkUnstructuredGrid;

namespace hv
{
/**
 * Whether both backends can read the grid (Filters/Core/hvMeshCheck.h): cells and
 * polyhedron faces inside their arrays, finite coordinates, point and cell arrays
 * at least as long as the points and cells. False with a one-line `error`. Call it
 * before MeshArraysOf (hvBrickGrids.h), ToMeshArrays (hvVTKMesh.h) or the
 * partition, which trust the arrays.
 */
bool CheckGrid(vtkUnstructuredGrid* grid, std::string& error);
/** Whether a point (or cell) array has a value for every point (cell) of the grid. */
bool CheckArrayLength(
  vtkUnstructuredGrid* grid, vtkDataArray* array, bool onCells, std::string& error);
}

#endif
