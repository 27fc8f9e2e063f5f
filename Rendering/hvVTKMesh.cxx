// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvVTKMesh.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <type_traits>

namespace hv
{
static_assert(std::is_same<vtkIdType, long long>::value, "the face arrays are read as long long");

void ToMeshArrays(vtkUnstructuredGrid* grid, MeshArrays& m)
{
  const vtkIdType np = grid->GetNumberOfPoints();
  const vtkIdType nc = grid->GetNumberOfCells();
  m.Points.resize(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    m.Points[p] = glm::dvec3(x[0], x[1], x[2]);
  }
  m.CellTypes.resize(nc);
  m.Offsets.assign(1, 0);
  m.Connectivity.clear();
  m.PolyhedronFaces.assign(nc, {});
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    m.CellTypes[c] = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      m.Connectivity.push_back(ids->GetId(k));
    }
    m.Offsets.push_back(static_cast<long long>(m.Connectivity.size()));
    if (m.CellTypes[c] == VTK_POLYHEDRON)
    {
      vtkIdType nfaces = 0;
      const vtkIdType* stream = nullptr;
      grid->GetFaceStream(c, nfaces, stream);
      for (vtkIdType f = 0; f < nfaces && stream; ++f)
      {
        const vtkIdType n = *stream++;
        m.PolyhedronFaces[c].emplace_back(stream, stream + n);
        stream += n;
      }
    }
  }
}
}
