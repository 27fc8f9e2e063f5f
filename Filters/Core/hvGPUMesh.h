// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The mesh of one brick as the OpenGL mapper's shaders read it: flat arrays for
// texture buffers, built from the reference renderer's RayMesh (same cells, same
// face triangles, same neighbours), with points rebased in double to the brick's
// origin and rounded once to float (numerics.md). Plain C++ (no VTK, no GL).
//
// Interior data (what scheme samples inside a cell need: the cell's local frame,
// its local points, point ids, and its shared edges) exists only for cells that get
// interior samples, i.e. not for tetrahedra (every scheme is barycentric there):
// on tetrahedral meshes it costs nothing.
#ifndef hvGPUMesh_h
#define hvGPUMesh_h

#include "hvRayMesh.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace hv
{
/// A triangle's neighbour field (GPUMesh::Triangles, 4th entry) where it has no
/// neighbour triangle; the shaders get them as HV_NEIGHBOUR_* defines.
constexpr int kNeighbourMeshBoundary = -1; // on the mesh boundary
constexpr int kNeighbourBrickCut = -2;     // cut by the brick (the mesh goes on beyond)
constexpr int kNeighbourBoxCap = -4;       // a cap on the brick's box (AddCaps)

struct GPUMesh
{
  glm::dvec3 Origin{ 0.0 };        // brick origin (world, double)
  std::vector<float> Points;        // 4 per point: brick-local xyz, 0 (then cap points)
  std::size_t NumberOfPoints = 0;   // the grid's points (values exist for these)
  // 4 per triangle: point ids p0 p1 p2, neighbour triangle (-1 mesh boundary, -2 cut
  // by the brick, -4 a cap on the brick's box: see AddCaps in hvGPUBrick.h)
  std::vector<int> Triangles;
  std::vector<int> TriangleCells;   // 2 per triangle: cell, local corners (3 x 8 bits)
  // 4 per cell: first triangle, count, interior record (-1: none), type | npts << 8 | degenerate << 16
  std::vector<int> Cells;
  // 4 per interior cell: first texel in CellPoints, first entry in CellPointIds,
  // first entry in CellEdges, number of edges.
  std::vector<int> Interior;
  // Per interior cell, 4-float texels: origin (brick-local) and diameter, the 3 rows
  // of toLocal, then the cell's points in its local frame.
  std::vector<float> CellPoints;
  std::vector<int> CellPointIds;    // per interior cell: global point id of each cell point
  // Per interior cell: its edges (a | b << 8, local corners a < b), then per face
  // triangle the edges opposite its corners (10 bits each: index | reversed << 9).
  std::vector<int> CellEdges;
  std::vector<float> CellSizes;     // 1 per cell: world diameter
  std::vector<int> Boundary;        // boundary triangle indices (mesh boundary, brick cuts)
  // Where the walk of a kD brick's rays begins: Boundary plus the caps
  // (hvGPUBrick.h AddCaps); empty without a box (then Boundary). Entries are grouped:
  // Boundary first, then the caps on each box face (-x, +x, -y, +y, -z, +z), so
  // that the entry pass skips the faces the eye lies behind. EntryGroupEnd[0] is
  // where the boundary triangles end in EntryTriangles(), EntryGroupEnd[f + 1] where
  // the caps of face f end (without caps, all are its size).
  std::vector<int> Entries;
  int EntryGroupEnd[7] = { 0, 0, 0, 0, 0, 0, 0 };
  const std::vector<int>& EntryTriangles() const { return Entries.empty() ? Boundary : Entries; }
  std::vector<long long> InputCells; // input cell id per (compacted) cell
  int MaxCellPoints = 4;
  int MaxCellEdges = 6;
  bool HasNonTetrahedra = false;
  bool HasInterior = false;         // interior records filled
  double MaxCellDiameter = 0.0;

  /** Fill from a built RayMesh with numberOfPoints points; interior: the data for
   *  scheme samples inside cells (mean value / isoparametric). extraTriangles and
   *  extraPoints: room reserved for what will be appended (a kD brick's caps), so that
   *  appending copies nothing. */
  void Build(const RayMesh& mesh, std::size_t numberOfPoints, const glm::dvec3& origin, bool interior,
    std::size_t extraTriangles = 0, std::size_t extraPoints = 0);
  std::size_t Bytes() const;
  /** Releases the arrays' spare capacity (the mesh lives as long as its brick). */
  void ShrinkToFit();
  /**
   * The cells whose bounds hold world point x, the cell whose face triangles enclose
   * it first (by winding number: the walk's own faces, warped cells included), at
   * most maxCells: where rays from an eye inside the mesh may start (the walk tests
   * which one each ray starts in; several when x lies on a face, edge or vertex).
   * Empty when x lies in no cell.
   */
  std::vector<int> CellsAround(const glm::dvec3& x, std::size_t maxCells) const;
};

// What a brick drawn without its cells (structured, empty) keeps on the GPU: its
// boundary triangles (neighbour field kept: -1 mesh boundary, -2 brick cut) over
// just the points they use, with Boundary listing them all.
struct BoundaryShell
{
  std::vector<float> Points;
  std::vector<int> Triangles;
  std::vector<int> Boundary;
};
void ExtractBoundaryShell(const GPUMesh& mesh, BoundaryShell& shell);

// How a kD brick's box meets the mesh boundary (BoxContact).
struct BoxContact
{
  // No mesh boundary triangle (neighbour -1) meets the open box, and each box face
  // is either all mesh boundary (a wall) or none of it: a ray then meets the mesh's
  // part in the box exactly where it crosses the box, with boundary samples only at
  // walls.
  bool Inside = false;
  int WallFaces = 0; // bit 2k (2k + 1): the box's min (max) face along axis k is a wall
};
/**
 * The contact of the box (world: xmin xmax ymin ymax zmin zmax) with the mesh's
 * boundary, within a relative tolerance; conservative (a triangle near the box that
 * does not meet it may count as meeting it). Inside needs at least one cell meeting
 * the box interior, as a kD brick's cells do.
 */
BoxContact BoxMeetsBoundary(const GPUMesh& mesh, const double box[6]);
}

#endif
