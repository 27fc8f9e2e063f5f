// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvFuzzMesh.h
 * @brief A small mesh decoded from fuzz bytes, as a vtkUnstructuredGrid stores it
 * (points, types, offsets + connectivity, polyhedron face stream), with the faults
 * the mesh checks and the preparation must survive made likely: cell types near the
 * supported ones, point counts that do not fit the type, repeated and out-of-range
 * ids, coincident points (degenerate and inverted cells), NaN/Inf/1e30 coordinates,
 * face streams with wrong counts and open faces, offsets that run backwards.
 *
 * Every byte sequence decodes (missing bytes read as 0), so the harnesses need no
 * format checks of their own. Header only and free of the two hv::MeshArrays (one
 * per core header): each harness adapts FuzzMesh to the one it drives.
 */
#ifndef hvFuzzMesh_h
#define hvFuzzMesh_h

#include "hvMeshCheck.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace hvfuzz
{
/// Reads the fuzz bytes front to back; past the end it reads zeros.
class ByteReader
{
public:
  ByteReader(const uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }
  uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  double Raw64()
  {
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i)
    {
      bits |= static_cast<uint64_t>(this->Byte()) << (8 * i);
    }
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  bool Empty() const { return this->At >= this->Size; }

private:
  const uint8_t* Data;
  size_t Size;
  size_t At = 0;
};

struct FuzzMesh
{
  std::vector<double> Points; ///< 3 per point
  std::vector<float> PointsF; ///< the same as float, when UseFloat
  std::vector<unsigned char> Types;
  std::vector<long long> Offsets; ///< cells + 1
  std::vector<long long> Connectivity;
  std::vector<int> Offsets32, Connectivity32; ///< when Use32
  std::vector<long long> FaceLocations;       ///< per cell; empty without polyhedra
  std::vector<long long> Faces;
  bool Use32 = false;
  bool UseFloat = false;

  long long NumberOfPoints() const { return static_cast<long long>(this->Points.size() / 3); }
  long long NumberOfCells() const { return static_cast<long long>(this->Types.size()); }

  /// The arrays as hv::CheckMesh reads them (as hvVTKMesh.cxx CheckGrid fills it).
  hv::MeshCheckInput CheckInput() const
  {
    hv::MeshCheckInput m;
    m.NumberOfPoints = this->NumberOfPoints();
    if (this->UseFloat)
    {
      m.PointsF = this->PointsF.data();
    }
    else
    {
      m.PointsD = this->Points.data();
    }
    m.NumberOfCells = this->NumberOfCells();
    m.Types = this->Types.data();
    if (this->Use32)
    {
      m.Offsets32 = this->Offsets32.data();
      m.Connectivity32 = this->Connectivity32.data();
    }
    else
    {
      m.Offsets64 = this->Offsets.data();
      m.Connectivity64 = this->Connectivity.data();
    }
    m.ConnectivitySize = static_cast<long long>(this->Connectivity.size());
    if (!this->FaceLocations.empty())
    {
      m.FaceLocations = this->FaceLocations.data();
      m.Faces = this->Faces.data();
      m.FacesSize = static_cast<long long>(this->Faces.size());
    }
    return m;
  }
};

namespace detail
{
inline double Coordinate(ByteReader& in)
{
  const uint8_t b = in.Byte();
  // Mostly a coarse lattice (coincident points, flat and inverted cells are likely).
  if (b < 240)
  {
    return (b % 16) * 0.25 - 1.0 + (b / 16) * 1e-3;
  }
  switch (b)
  {
    case 240:
      return std::numeric_limits<double>::quiet_NaN();
    case 241:
      return std::numeric_limits<double>::infinity();
    case 242:
      return -std::numeric_limits<double>::infinity();
    case 243:
      return 1e30;
    case 244:
      return -1e30;
    case 245:
      return hv::MaxCoordinate;
    case 246:
      return 1e-300;
    case 247:
      return std::numeric_limits<double>::denorm_min();
    case 248:
      return -0.0;
    case 249:
      return 1e17;
    case 250:
      return 1e-9;
    case 251:
      return 3.4e38;
    default:
      return in.Raw64(); // any bit pattern
  }
}

inline long long PointId(ByteReader& in, long long np)
{
  const uint8_t b = in.Byte();
  if (b < 248)
  {
    return np > 0 ? b % np : b;
  }
  const long long special[8] = { -1, np, np + 1, -2, 2147483647LL, 2147483648LL,
    std::numeric_limits<long long>::max(), std::numeric_limits<long long>::min() };
  return special[b - 248];
}

inline unsigned char CellType(ByteReader& in)
{
  // Mostly the supported types (10-16, 42), sometimes a 2D or quadratic one, or any byte.
  static const unsigned char common[16] = { 10, 10, 11, 12, 12, 13, 14, 15, 16, 42, 42, 42, 5, 9,
    24, 0 };
  const uint8_t b = in.Byte();
  return b < 224 ? common[b % 16] : static_cast<unsigned char>(in.Byte());
}

inline int NaturalCount(unsigned char type)
{
  switch (type)
  {
    case 10:
      return 4;
    case 11:
    case 12:
      return 8;
    case 13:
      return 6;
    case 14:
      return 5;
    case 15:
      return 10;
    case 16:
      return 12;
    case 5:
      return 3;
    case 9:
      return 4;
    case 24:
      return 10;
    case 42:
      return 4; // a polyhedron's least point list (DecodeMesh adds some)
    default:
      return 0;
  }
}
}

/**
 * Decodes: a header (points, cells, flags), the points, then per cell its type, its
 * point count (the type's own most of the time), ids and, for polyhedra, a face
 * stream whose counts are taken as given. A last pair of bytes may corrupt one offset
 * or face location (CheckMesh must catch those).
 */
inline FuzzMesh DecodeMesh(const uint8_t* data, size_t size)
{
  ByteReader in(data, size);
  FuzzMesh m;
  const long long np = in.Byte() % 64;
  const long long nc = in.Byte() % 48;
  const uint8_t flags = in.Byte();
  m.Use32 = (flags & 1) != 0;
  m.UseFloat = (flags & 2) != 0;
  m.Points.resize(3 * np);
  for (double& x : m.Points)
  {
    x = detail::Coordinate(in);
  }
  m.Offsets.assign(1, 0);
  bool polyhedra = false;
  std::vector<long long> locations;
  for (long long c = 0; c < nc; ++c)
  {
    const unsigned char type = detail::CellType(in);
    m.Types.push_back(type);
    const uint8_t countByte = in.Byte();
    const long long n = countByte < 200
      ? detail::NaturalCount(type) + (type == 42 ? countByte % 9 : 0)
      : countByte % 16;
    for (long long k = 0; k < n; ++k)
    {
      m.Connectivity.push_back(detail::PointId(in, np));
    }
    m.Offsets.push_back(static_cast<long long>(m.Connectivity.size()));
    if (type != 42)
    {
      locations.push_back(-1);
      continue;
    }
    polyhedra = true;
    locations.push_back(static_cast<long long>(m.Faces.size()));
    const long long* ids = m.Connectivity.data() + m.Offsets[c];
    const long long nfaces = in.Byte() % 10;
    m.Faces.push_back(nfaces);
    for (long long f = 0; f < nfaces; ++f)
    {
      const uint8_t sizeByte = in.Byte();
      const long long fn = sizeByte < 250 ? 3 + sizeByte % 4 : sizeByte - 250; // 0..5 some
      m.Faces.push_back(fn);
      for (long long k = 0; k < fn; ++k)
      {
        const uint8_t b = in.Byte();
        // Mostly a point of the cell (closed or open faces), else any id.
        m.Faces.push_back(b < 224 && n > 0 ? ids[b % n] : detail::PointId(in, np));
      }
    }
  }
  if (polyhedra)
  {
    m.FaceLocations = locations;
  }
  // One corruption of the stored arrays (VTK's readers can leave such grids).
  const uint8_t what = in.Byte();
  const uint8_t where = in.Byte();
  if (what >= 240 && !m.Types.empty())
  {
    const size_t i = where % m.Offsets.size();
    m.Offsets[i] += static_cast<int8_t>(what * 7);
  }
  else if (what >= 232 && !m.FaceLocations.empty())
  {
    m.FaceLocations[where % m.FaceLocations.size()] = static_cast<int8_t>(where);
  }
  if (m.Use32)
  {
    m.Offsets32.assign(m.Offsets.begin(), m.Offsets.end());
    for (long long id : m.Connectivity)
    {
      m.Connectivity32.push_back(static_cast<int>(id));
    }
  }
  m.PointsF.assign(m.Points.begin(), m.Points.end());
  return m;
}
}

#endif
