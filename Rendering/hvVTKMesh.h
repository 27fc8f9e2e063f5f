// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The flat mesh arrays of hvRayMesh.h from a vtkUnstructuredGrid (private to the
// project): the one place where renderers read VTK cells, polyhedron faces included.
#ifndef hvVTKMesh_h
#define hvVTKMesh_h

#include "hvGridCheck.h" // CheckGrid, CheckArrayLength (the partition checks grids too)
#include "hvRayMesh.h"

class vtkUnstructuredGrid;

namespace hv
{
void ToMeshArrays(vtkUnstructuredGrid* grid, MeshArrays& m);
}

#endif
