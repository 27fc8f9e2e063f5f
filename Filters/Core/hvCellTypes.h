// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvCellTypes.h
 * @brief Face tables of the linear 3D cells (VTK local point order) and the
 * one global rule that splits polygon faces into triangles.
 *
 * The tables equal VTK's vtkTetra/vtkVoxel/vtkHexahedron/vtkWedge/vtkPyramid/
 * vtkPentagonalPrism/vtkHexagonalPrism::GetFaceArray (checked with
 * vtkCell::GetFace in ParaView 5.11's VTK 9.2). Every loop is oriented outward by
 * the right-hand rule for a cell that vtkCellValidator accepts. Note that VTK's
 * "valid" wedge has the normal of (0,1,2) pointing away from (3,4,5), which is the
 * opposite of the wedge built from vtkWedge::GetParametricCoords (that one
 * reports as inverted here, as it does in vtkCellValidator).
 */
#ifndef hvCellTypes_h
#define hvCellTypes_h

#include <algorithm>
#include <vector>

namespace hv
{
/// VTK cell type ids (same numbers as vtkCellType.h).
enum CellType : int
{
  Tetra = 10,
  Voxel = 11,
  Hexahedron = 12,
  Wedge = 13,
  Pyramid = 14,
  PentagonalPrism = 15,
  HexagonalPrism = 16,
  Polyhedron = 42
};

/// A triangle of a cell's boundary: local point indices (outward orientation)
/// and the index of the polygon face it was cut from.
struct Triangle
{
  int v[3];
  int face;
};

/// Number of points of a fixed-shape cell type, 0 for polyhedra / unknown types.
inline int CellPointCount(int vtkCellType)
{
  switch (vtkCellType)
  {
    case Tetra:
      return 4;
    case Voxel:
    case Hexahedron:
      return 8;
    case Wedge:
      return 6;
    case Pyramid:
      return 5;
    case PentagonalPrism:
      return 10;
    case HexagonalPrism:
      return 12;
    default:
      return 0;
  }
}

/// Outward face loops of a fixed-shape cell type; an empty list for polyhedra
/// (their faces come with the cell) and unknown types.
inline const std::vector<std::vector<int>>& CellFaces(int vtkCellType)
{
  static const std::vector<std::vector<int>> tetra = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 },
    { 0, 2, 1 } };
  // VTK's voxel faces are pixels (point order 0,1,2,3 is not a loop): these are
  // the same faces as loops, outward.
  static const std::vector<std::vector<int>> voxel = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 },
    { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
  static const std::vector<std::vector<int>> hexahedron = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 },
    { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 }, { 4, 5, 6, 7 } };
  static const std::vector<std::vector<int>> wedge = { { 0, 1, 2 }, { 3, 5, 4 }, { 0, 3, 4, 1 },
    { 1, 4, 5, 2 }, { 2, 5, 3, 0 } };
  static const std::vector<std::vector<int>> pyramid = { { 0, 3, 2, 1 }, { 0, 1, 4 }, { 1, 2, 4 },
    { 2, 3, 4 }, { 3, 0, 4 } };
  static const std::vector<std::vector<int>> pentagonalPrism = { { 0, 4, 3, 2, 1 },
    { 5, 6, 7, 8, 9 }, { 0, 1, 6, 5 }, { 1, 2, 7, 6 }, { 2, 3, 8, 7 }, { 3, 4, 9, 8 },
    { 4, 0, 5, 9 } };
  static const std::vector<std::vector<int>> hexagonalPrism = { { 0, 5, 4, 3, 2, 1 },
    { 6, 7, 8, 9, 10, 11 }, { 0, 1, 7, 6 }, { 1, 2, 8, 7 }, { 2, 3, 9, 8 }, { 3, 4, 10, 9 },
    { 4, 5, 11, 10 }, { 5, 0, 6, 11 } };
  static const std::vector<std::vector<int>> none;
  switch (vtkCellType)
  {
    case Tetra:
      return tetra;
    case Voxel:
      return voxel;
    case Hexahedron:
      return hexahedron;
    case Wedge:
      return wedge;
    case Pyramid:
      return pyramid;
    case PentagonalPrism:
      return pentagonalPrism;
    case HexagonalPrism:
      return hexagonalPrism;
    default:
      return none;
  }
}

/**
 * Split one polygon face into triangles by the global rule: a fan from the loop
 * vertex with the smallest global point id (the first such vertex if ids repeat).
 * Two cells sharing the face see the same ids, so they cut it along the same
 * diagonals whatever the direction of their loops; for a quad that is the one
 * diagonal through the smallest id.
 *
 * loop: n local point indices; globalIds: indexed by local point index (nullptr:
 * the local indices serve as ids); forcedDiagonal: two positions in the loop (not
 * neighbours) whose diagonal must be used instead, e.g. where a quad meets two
 * triangles of tetrahedra; the fan then starts at forcedDiagonal[0]. Triangles keep
 * the loop's orientation.
 */
inline void TriangulateFace(const int* loop, int n, const long long* globalIds,
  std::vector<Triangle>& out, int face, const int* forcedDiagonal = nullptr)
{
  if (n < 3)
  {
    return;
  }
  int apex = 0;
  const bool forced = forcedDiagonal && forcedDiagonal[0] >= 0 && forcedDiagonal[0] < n &&
    forcedDiagonal[1] >= 0 && forcedDiagonal[1] < n &&
    (forcedDiagonal[1] - forcedDiagonal[0] + n) % n > 1 &&
    (forcedDiagonal[0] - forcedDiagonal[1] + n) % n > 1;
  if (forced)
  {
    apex = forcedDiagonal[0];
  }
  else
  {
    auto id = [&](int k)
    { return globalIds ? globalIds[loop[k]] : static_cast<long long>(loop[k]); };
    for (int k = 1; k < n; ++k)
    {
      if (id(k) < id(apex))
      {
        apex = k;
      }
    }
  }
  for (int i = 1; i + 1 < n; ++i)
  {
    out.push_back({ { loop[apex], loop[(apex + i) % n], loop[(apex + i + 1) % n] }, face });
  }
}

/**
 * Drop the pairs of triangles over the same three points in opposite orientations.
 *
 * A hanging point M on an edge a-b (a split-hex cell of snappyHexMesh, M off the
 * chord a-b once snapped) is a corner of both faces of the cell that meet at the
 * edge. Each face fanned from a or b has the triangle (a, M, b), the two in opposite
 * orientations: a fold of zero volume on the cell's surface, which the face
 * neighbours across both faces hold too (four cells, a non-manifold face, an inner
 * wall); the edge a-b is then used by four triangles, which breaks the chains of a
 * cross-section (a brick's caps). The two copies cancel in every integral over the
 * surface (volume, mean value weights, winding numbers), and the surface stays closed
 * without them: the cell is bounded by the chord there, and its two face neighbours
 * meet across the triangle. A triangle twice in the same orientation is left (the
 * mesh reports it).
 */
inline void DropFolds(std::vector<Triangle>& tris)
{
  const std::size_t n = tris.size();
  std::vector<char> dropped(n, 0);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i)
  {
    const int* a = tris[i].v;
    for (std::size_t j = i + 1; j < n && !dropped[i]; ++j)
    {
      const int* b = tris[j].v;
      // b is a reversed, (a0 a2 a1), up to a rotation.
      const bool reversed = !dropped[j] &&
        ((b[0] == a[0] && b[1] == a[2] && b[2] == a[1]) ||
          (b[0] == a[2] && b[1] == a[1] && b[2] == a[0]) ||
          (b[0] == a[1] && b[1] == a[0] && b[2] == a[2]));
      if (reversed)
      {
        dropped[i] = dropped[j] = 1;
        any = true;
      }
    }
  }
  if (!any)
  {
    return;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!dropped[i])
    {
      tris[kept++] = tris[i];
    }
  }
  tris.resize(kept);
}
}

#endif
