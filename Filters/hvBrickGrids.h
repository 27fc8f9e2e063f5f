// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The brick partition's VTK side (private to HybridVolume::Filters): the grid read in
// place as the core's hv::MeshArrays, the core's bricks written out as
// vtkUnstructuredGrids with the input's arrays gathered to them, and the refresh of
// those arrays when only they changed.
#ifndef hvBrickGrids_h
#define hvBrickGrids_h

#include "hvGridCheck.h" // CheckGrid before MeshArraysOf
#include "hvPartition.h"

#include "vtkDataSetAttributes.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

class vtkIdTypeArray;

namespace hv
{
template <typename T>
vtkSmartPointer<T> NamedArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<T>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

/// A VTK array holding a copy of `values` (components per tuple).
template <typename ArrayT, typename T>
vtkSmartPointer<ArrayT> ArrayOf(const char* name, int components, const std::vector<T>& values)
{
  auto a = NamedArray<ArrayT>(name, components, static_cast<vtkIdType>(values.size() / components));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

/// The grid's cells read in place; points: its points as doubles (3 per point).
MeshArrays MeshArraysOf(vtkUnstructuredGrid* grid, const double* points);

/// One brick of the output, as the core made it.
struct BrickOut
{
  const BrickCells& Cells;
  const std::vector<uint32_t>& CellIds; ///< input ids of its cells
  const std::vector<uint8_t>& Owned;
  const BrickCaps& Caps;
  const BrickTopology& Topology;
  const Box& Bounds;
  int Index;
};

/// The brick as a VTK grid with every input array gathered to it, and the
/// partition's arrays (vtkHybridVolumeBrickPartition.h lists them).
vtkSmartPointer<vtkUnstructuredGrid> NewBrickGrid(
  vtkUnstructuredGrid* input, const BrickOut& brick);

/// An input array the bricks were gathered from, as it was then (object and MTime).
struct ArraySource
{
  vtkAbstractArray* Array;
  vtkMTimeType MTime;
};
using ArraySources = std::map<std::string, ArraySource>;

/// The named arrays of attrs that the bricks carry (those the partition adds are not).
void RememberSources(vtkDataSetAttributes* attrs, ArraySources& sources);

/// Re-gather the arrays of `from` (point data if points, else cell data) that differ
/// from `sources` into every brick, drop the ones that disappeared, and remember the
/// new sources. Returns how many arrays were gathered.
int RefreshArrays(vtkDataSetAttributes* from,
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& bricks, bool points,
  ArraySources& sources);
}

#endif
