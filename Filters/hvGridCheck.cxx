// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvGridCheck.h"

#include "hvMeshCheck.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <string>

namespace hv
{
bool CheckArrayLength(
  vtkUnstructuredGrid* grid, vtkDataArray* array, bool onCells, std::string& error)
{
  const vtkIdType need = onCells ? grid->GetNumberOfCells() : grid->GetNumberOfPoints();
  if (!array || array->GetNumberOfTuples() >= need)
  {
    return true;
  }
  error = std::string(onCells ? "cell" : "point") + " array '" +
    (array->GetName() ? array->GetName() : "") + "' has " +
    std::to_string(array->GetNumberOfTuples()) + " values for " + std::to_string(need) +
    (onCells ? " cells" : " points");
  return false;
}

bool CheckGrid(vtkUnstructuredGrid* grid, std::string& error)
{
  MeshCheckInput m;
  m.NumberOfCells = grid->GetNumberOfCells();
  vtkPoints* points = grid->GetPoints();
  m.NumberOfPoints = points ? points->GetNumberOfPoints() : 0;
  // Points of other types (integers, rare) are checked as a double copy.
  vtkNew<vtkDoubleArray> converted;
  if (points)
  {
    vtkDataArray* x = points->GetData();
    if (auto* d = vtkDoubleArray::SafeDownCast(x))
    {
      m.PointsD = d->GetPointer(0);
    }
    else if (auto* f = vtkFloatArray::SafeDownCast(x))
    {
      m.PointsF = f->GetPointer(0);
    }
    else
    {
      converted->DeepCopy(x);
      m.PointsD = converted->GetPointer(0);
    }
  }
  vtkCellArray* cells = grid->GetCells();
  if (m.NumberOfCells > 0 && cells)
  {
    m.Types = grid->GetCellTypesArray() ? grid->GetCellTypesArray()->GetPointer(0) : nullptr;
    if (grid->GetCellTypesArray() &&
      grid->GetCellTypesArray()->GetNumberOfTuples() < m.NumberOfCells)
    {
      m.Types = nullptr;
    }
    if (cells->GetOffsetsArray()->GetNumberOfTuples() == m.NumberOfCells + 1)
    {
      if (cells->IsStorage64Bit())
      {
        m.Offsets64 = cells->GetOffsetsArray64()->GetPointer(0);
        m.Connectivity64 = cells->GetConnectivityArray64()->GetPointer(0);
      }
      else
      {
        m.Offsets32 = cells->GetOffsetsArray32()->GetPointer(0);
        m.Connectivity32 = cells->GetConnectivityArray32()->GetPointer(0);
      }
    }
    m.ConnectivitySize = cells->GetConnectivityArray()->GetNumberOfTuples();
  }
  if (grid->GetFaces() && grid->GetFaceLocations() &&
    grid->GetFaceLocations()->GetNumberOfTuples() >= m.NumberOfCells)
  {
    m.Faces = grid->GetFaces()->GetPointer(0);
    m.FacesSize = grid->GetFaces()->GetNumberOfTuples();
    m.FaceLocations = grid->GetFaceLocations()->GetPointer(0);
  }
  if (!CheckMesh(m, error))
  {
    return false;
  }
  // Every array, not only the rendered one: the brick partition copies them all.
  for (int onCells = 0; onCells < 2; ++onCells)
  {
    vtkDataSetAttributes* data = onCells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData())
                                         : static_cast<vtkDataSetAttributes*>(grid->GetPointData());
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      if (!CheckArrayLength(grid, data->GetArray(i), onCells != 0, error))
      {
        return false;
      }
    }
  }
  return true;
}
}
