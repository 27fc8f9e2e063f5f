// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The mesh as the CPU reference renderer walks it: every cell prepared by the
// interpolation core, its faces split into the same triangles that interpolation
// uses, neighbours across shared triangles, and the boundary (triangles used by one
// cell). Plain C++ (no VTK types) so that it can be tested alone.
#ifndef hvRayMesh_h
#define hvRayMesh_h

#include "hvInterpolation.h"
#include "hvOptics.h"

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

namespace hv
{
/** A mesh given as flat arrays (what vtkUnstructuredGrid holds). */
struct MeshArrays
{
  std::vector<glm::dvec3> Points;
  std::vector<int> CellTypes;
  std::vector<long long> Offsets;      // size = cells + 1
  std::vector<long long> Connectivity; // point ids
  // For VTK_POLYHEDRON cells: faces as loops of global point ids (outward).
  std::vector<std::vector<std::vector<long long>>>
    PolyhedronFaces; // indexed like cells; empty otherwise
};

/** Counts of what the build met, for warnings. */
struct MeshReport
{
  long long Cells = 0;
  long long SkippedCells = 0;  // not a linear 3D cell
  long long InvertedCells = 0; // reoriented
  long long DegenerateCells = 0;
  long long NonClosedCells = 0; // polyhedra whose faces do not close: ignored
  long long NonManifoldTriangles = 0;
  long long BoundaryTriangles = 0;
  long long ForcedDiagonals = 0; // quads that took the diagonal of two neighbouring triangles
  double MaxCellDiameter = 0.0;
};

struct MeshTriangle
{
  int Cell;
  long long P[3];    // global point ids, outward order
  int Neighbour;     // index of the same triangle in the neighbouring cell, -1 on the boundary
  glm::dvec3 Normal; // unit, outward, world
};

class RayMesh
{
public:
  /** parts: what each cell keeps (PrepareCell); the GPU mesh needs no frames. */
  bool Build(const MeshArrays& mesh, MeshReport& report, std::string& error,
    CellParts parts = CellParts::TetraLean);

  int NumberOfCells() const { return static_cast<int>(this->Prepared.size()); }
  const PreparedCell<double>& Cell(int c) const { return this->Prepared[c]; }
  /** Global point id of local point k of cell c. */
  long long PointId(int c, int k) const { return this->CellPointIds[this->CellPointOffset[c] + k]; }
  int FirstTriangle(int c) const { return this->CellTriangleOffset[c]; }
  int TriangleCount(int c) const
  {
    return this->CellTriangleOffset[c + 1] - this->CellTriangleOffset[c];
  }
  const MeshTriangle& Triangle(int t) const { return this->Triangles[t]; }
  const std::vector<int>& BoundaryTriangles() const { return this->Boundary; }
  const glm::dvec3& Point(long long id) const { return this->Points[id]; }
  /** The original (input) index of compacted cell c. */
  long long InputCell(int c) const { return this->InputCellIds[c]; }

private:
  std::vector<glm::dvec3> Points;
  std::vector<PreparedCell<double>> Prepared;
  std::vector<long long> InputCellIds;
  std::vector<long long> CellPointIds;
  std::vector<long long> CellPointOffset;
  std::vector<int> CellTriangleOffset;
  std::vector<MeshTriangle> Triangles;
  std::vector<int> Boundary;
};

/** Watertight ray-triangle test (Woop, Benthin, Wald 2013) in double, world space. */
struct RayTriangleHit
{
  double T;
  double B[3]; // barycentrics of the triangle's three points
  // From the sign of the edge functions, not the stored normal: the two agree except
  // for rays (nearly) in the triangle's plane, where only this one is consistent with
  // the hit test (a cell then still has a face to leave by).
  bool Entering;
};
class WatertightRay
{
public:
  WatertightRay(const glm::dvec3& origin, const glm::dvec3& direction);
  bool Intersect(
    const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, RayTriangleHit& hit) const;
  const glm::dvec3& Origin() const { return this->O; }
  const glm::dvec3& Direction() const { return this->D; }

private:
  glm::dvec3 O, D;
  int Kx, Ky, Kz;
  double Sx, Sy, Sz;
};
}

#endif
