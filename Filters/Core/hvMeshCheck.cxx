// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMeshCheck.h"

#include "hvCellTypes.h"

#include <cmath>
#include <sstream>

namespace hv
{
namespace
{
template <typename T>
bool CheckPoints(const T* x, long long n, bool hasCells, std::string& error)
{
  double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (long long p = 0; p < n; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double v = static_cast<double>(x[3 * p + k]);
      if (!std::isfinite(v) || std::fabs(v) > MaxCoordinate)
      {
        std::ostringstream s;
        s << "point " << p << " has the coordinate " << v
          << (std::isfinite(v) ? " (beyond +-1e18: rescale the mesh)" : "");
        error = s.str();
        return false;
      }
      lo[k] = p == 0 ? v : std::fmin(lo[k], v);
      hi[k] = p == 0 ? v : std::fmax(hi[k], v);
    }
  }
  if (hasCells && n > 0 && lo[0] == hi[0] && lo[1] == hi[1] && lo[2] == hi[2])
  {
    error = "all " + std::to_string(n) + " points are at one position (zero extent)";
    return false;
  }
  return true;
}

long long Offset(const MeshCheckInput& m, long long c)
{
  return m.Offsets64 ? m.Offsets64[c] : m.Offsets32[c];
}

long long Id(const MeshCheckInput& m, long long i)
{
  return m.Connectivity64 ? m.Connectivity64[i] : m.Connectivity32[i];
}

std::string PastPoints(long long c, long long id, long long np)
{
  return "cell " + std::to_string(c) + " refers to point " + std::to_string(id) +
    (id < 0 ? "" : ", past the " + std::to_string(np) + " points");
}

// The record of polyhedron c must lie inside the face array and use only points.
bool CheckFaceRecord(const MeshCheckInput& m, long long c, std::string& error)
{
  const std::string cell = "polyhedron cell " + std::to_string(c);
  const long long start = m.Faces && m.FaceLocations ? m.FaceLocations[c] : -1;
  if (start < 0 || start >= m.FacesSize)
  {
    error = cell + " has no face stream";
    return false;
  }
  const long long nfaces = m.Faces[start];
  if (nfaces < 4 || nfaces > m.FacesSize - start - 1)
  {
    error = cell + "'s face stream has " + std::to_string(nfaces) + " faces, which " +
      (nfaces < 4 ? "cannot close a cell" : "run past the face array");
    return false;
  }
  long long at = start + 1;
  for (long long f = 0; f < nfaces; ++f)
  {
    const long long n = at < m.FacesSize ? m.Faces[at] : -1;
    if (n < 3 || n > m.FacesSize - at - 1)
    {
      error = cell + "'s face " + std::to_string(f) +
        (n < 0 ? " runs past the face array" : " has " + std::to_string(n) + " points") +
        (n >= 3 ? ", past the face array" : "");
      return false;
    }
    for (long long k = 1; k <= n; ++k)
    {
      const long long id = m.Faces[at + k];
      if (id < 0 || id >= m.NumberOfPoints)
      {
        error = cell + "'s face " + std::to_string(f) + " refers to point " + std::to_string(id) +
          (id < 0 ? "" : ", past the " + std::to_string(m.NumberOfPoints) + " points");
        return false;
      }
    }
    at += n + 1;
  }
  return true;
}
}

bool CheckMesh(const MeshCheckInput& m, std::string& error)
{
  const long long nc = m.NumberOfCells, np = m.NumberOfPoints;
  if (nc > 0 && ((!m.Offsets64 && !m.Offsets32) || !m.Types))
  {
    error = "the cells have no offsets or types";
    return false;
  }
  if (nc > 0 && (Offset(m, 0) != 0 || Offset(m, nc) != m.ConnectivitySize))
  {
    error = "the cell offsets do not span the connectivity array";
    return false;
  }
  for (long long c = 0; c < nc; ++c)
  {
    const long long b = Offset(m, c), e = Offset(m, c + 1);
    if (e < b || e > m.ConnectivitySize)
    {
      error =
        "the offsets of cell " + std::to_string(c) + " run backwards or past the connectivity";
      return false;
    }
    for (long long i = b; i < e; ++i)
    {
      const long long id = Id(m, i);
      if (id < 0 || id >= np)
      {
        error = PastPoints(c, id, np);
        return false;
      }
    }
    // The face tables of a fixed-shape cell index its points: the partition and both
    // renderers would read past a shorter cell.
    const int need = CellPointCount(m.Types[c]);
    if (need > 0 && e - b != need)
    {
      error = "cell " + std::to_string(c) + " of type " + std::to_string(m.Types[c]) + " has " +
        std::to_string(e - b) + " points instead of " + std::to_string(need);
      return false;
    }
    if (m.Types[c] == Polyhedron && !CheckFaceRecord(m, c, error))
    {
      return false;
    }
  }
  if (np > 0 && !m.PointsD && !m.PointsF)
  {
    error = "the points have no coordinates";
    return false;
  }
  return m.PointsD ? CheckPoints(m.PointsD, np, nc > 0, error)
                   : CheckPoints(m.PointsF, np, nc > 0, error);
}
}
