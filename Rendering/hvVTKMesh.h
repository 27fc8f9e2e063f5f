// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The flat mesh arrays of hvRayMesh.h from a vtkUnstructuredGrid (private to the
// project): the one place where renderers read VTK cells, polyhedron faces included.
#ifndef hvVTKMesh_h
#define hvVTKMesh_h

#include "hvRayMesh.h"

class vtkDataArray;
class vtkUnstructuredGrid;

namespace hv
{
/**
 * Whether both backends can read the grid (Filters/Core/hvMeshCheck.h): cells and
 * polyhedron faces inside their arrays, finite coordinates, point and cell arrays
 * at least as long as the points and cells. False with a one-line `error`. Call it
 * before ToMeshArrays or the brick partition, which trust the arrays.
 */
bool CheckGrid(vtkUnstructuredGrid* grid, std::string& error);
/** Whether a point (or cell) array has a value for every point (cell) of the grid. */
bool CheckArrayLength(
  vtkUnstructuredGrid* grid, vtkDataArray* array, bool onCells, std::string& error);
void ToMeshArrays(vtkUnstructuredGrid* grid, MeshArrays& m);
}

#endif
