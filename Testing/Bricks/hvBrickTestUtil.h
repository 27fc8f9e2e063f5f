// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the brick tests: checks that print measured values next to
// their bounds, and per-brick geometry (cell surfaces, caps) read back from a
// partition output.
#ifndef hvBrickTestUtil_h
#define hvBrickTestUtil_h

#include "hvBrickSetArrays.h"
#include "hvConvexClip.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace hvtest
{
inline int& BrickFailures()
{
  static int n = 0;
  return n;
}
inline void Expect(bool ok, const std::string& what)
{
  std::printf("%s %s\n", ok ? "OK  " : "FAIL", what.c_str());
  BrickFailures() += ok ? 0 : 1;
}
/// "name: measured M (bound B)" with OK/FAIL for measured <= bound.
inline void ExpectBelow(double measured, double bound, const std::string& what)
{
  const bool ok = measured <= bound;
  std::printf("%s %s: %.3e (bound %.1e)\n", ok ? "OK  " : "FAIL", what.c_str(), measured, bound);
  BrickFailures() += ok ? 0 : 1;
}
inline double Seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Closed surface of cell c of grid g (global diagonal rule with the ids given
/// by `ids`, e.g. vtkOriginalPointIds of a brick; nullptr: the grid's own ids).
inline bool CellSurfaceOf(vtkUnstructuredGrid* g, vtkIdType c, vtkIdTypeArray* ids, hv::CellSurface& s)
{
  vtkNew<vtkIdList> pts;
  g->GetCellPoints(c, pts);
  const int n = static_cast<int>(pts->GetNumberOfIds());
  std::vector<glm::dvec3> x(n);
  std::vector<long long> gid(n);
  for (int j = 0; j < n; ++j)
  {
    double p[3];
    g->GetPoint(pts->GetId(j), p);
    x[j] = glm::dvec3(p[0], p[1], p[2]);
    gid[j] = ids ? ids->GetValue(pts->GetId(j)) : pts->GetId(j);
  }
  std::vector<std::vector<int>> faces;
  const int type = g->GetCellType(c);
  if (type == VTK_POLYHEDRON)
  {
    vtkNew<vtkIdList> stream;
    g->GetFaceStream(c, stream);
    vtkIdType at = 1;
    for (vtkIdType f = 0; f < stream->GetId(0); ++f)
    {
      const vtkIdType m = stream->GetId(at++);
      std::vector<int> loop;
      for (vtkIdType j = 0; j < m; ++j)
      {
        const vtkIdType p = stream->GetId(at++);
        for (int k = 0; k < n; ++k)
        {
          if (pts->GetId(k) == p)
          {
            loop.push_back(k);
            break;
          }
        }
      }
      faces.push_back(loop);
    }
  }
  return hv::BuildCellSurface(type, x.data(), n, gid.data(), &faces, s);
}

/// Caps stored in a brick's field data, per local cell.
inline std::vector<std::vector<hv::Polygon>> BrickCaps(vtkUnstructuredGrid* brick)
{
  std::vector<std::vector<hv::Polygon>> caps(brick->GetNumberOfCells());
  vtkFieldData* fd = brick->GetFieldData();
  auto* cell = vtkIntArray::SafeDownCast(fd->GetAbstractArray(hv::BrickArrays::CapCell));
  auto* off = vtkIntArray::SafeDownCast(fd->GetAbstractArray(hv::BrickArrays::CapOffsets));
  auto* pts = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(hv::BrickArrays::CapPoints));
  if (!cell || !off || !pts)
  {
    return caps;
  }
  for (vtkIdType i = 0; i < cell->GetNumberOfTuples(); ++i)
  {
    hv::Polygon p;
    for (int k = off->GetValue(i); k < off->GetValue(i + 1); ++k)
    {
      double q[3];
      pts->GetTuple(k, q);
      p.emplace_back(q[0], q[1], q[2]);
    }
    caps[cell->GetValue(i)].push_back(p);
  }
  return caps;
}

inline hv::Box BrickBox(vtkUnstructuredGrid* brick)
{
  hv::Box b;
  auto* bounds = vtkDoubleArray::SafeDownCast(
    brick->GetFieldData()->GetAbstractArray(hv::BrickArrays::BrickBounds));
  for (int a = 0; a < 3 && bounds; ++a)
  {
    b.lo[a] = bounds->GetValue(2 * a);
    b.hi[a] = bounds->GetValue(2 * a + 1);
  }
  return b;
}
}

#endif
