// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// A brick's geometry, built once per mesh and never changed after: its cells (a
// vtkUnstructuredGrid and the maps to the input's ids), its box, and its GPU mesh
// with its own local origin (Filters/Core/hvGPUMesh.h). What the GPU holds of it is
// hvBrickResources.h; in which class it is drawn, hvResidencyManager.h. Without
// bricking the whole input is one brick with an unbounded box. Private to
// HybridVolume::RenderingOpenGL2.
#ifndef hvBrickGeometry_h
#define hvBrickGeometry_h

#include "hvBrickSet.h"
#include "hvGPUMesh.h"

#include "vtkIdTypeArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnstructuredGrid.h"

#include <string>
#include <vector>

namespace hv
{
struct BrickGeometry
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  vtkIdTypeArray* PointIds = nullptr; // brick point -> input point (nullptr: the input itself)
  vtkIdTypeArray* CellIds = nullptr;  // brick cell -> input cell
  double Box[6] = { -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  bool Clip = false; // rays are clipped to Box (a kD brick)
  // The partition's box of the brick (hvBrickBounds, the kD root's faces included):
  // what the resampler samples for its structured form.
  double PartitionBox[6] = { 0, 0, 0, 0, 0, 0 };
  // The partition's caps of its straddling cells (views of the partition's output,
  // which the mapper holds while the brick lives).
  hv::BrickCapsView Caps;
  // A kD brick's box cut to its cells' bounds (the kD root's faces lie at +-1e299),
  // and how it meets the mesh boundary (hv::BoxMeetsBoundary): when Inside, rays
  // cross the brick's part of the mesh from CellBox face to CellBox face.
  double CellBox[6] = { 0, 0, 0, 0, 0, 0 };
  hv::BoxContact Contact;
  hv::GPUMesh Mesh;
  // The boundary shell that a structured or empty kD brick uploads instead of its walk
  // mesh (extracted once; empty for a brick that is never classified).
  hv::BoundaryShell Shell;

  vtkIdType InputPoint(vtkIdType p) const
  {
    return this->PointIds ? this->PointIds->GetValue(p) : p;
  }
  vtkIdType InputCell(vtkIdType c) const { return this->CellIds ? this->CellIds->GetValue(c) : c; }
};

/**
 * Prepares brick geometry g (its Grid, ids and Box set): face triangles, neighbours
 * and the GPU mesh about the centre of its cells' bounds; for a kD brick also its
 * caps and boundary shell. For a clipped brick, boundary triangles whose cell has a
 * neighbour across them in `input` become cut faces (neighbour -2: rays enter
 * straddling cells there, but they are no boundary of the mesh). False with `error`
 * set when the mesh cannot be prepared; `report` counts what was skipped. Only reads
 * `input` (bricks are built in parallel).
 */
bool BuildBrickGeometry(BrickGeometry& g, vtkUnstructuredGrid* input, bool interior,
  std::string& error, MeshReport& report);
/**
 * A kD brick's entries (called by BuildBrickGeometry): to its Boundary (the boundary
 * triangles of its cells: mesh boundary and cut faces) it adds the caps of the
 * partition (g.Caps; neighbour -4, corners welded, points appended after
 * the grid's). The entry pass ranks the triangles inside the box first
 * (hvEntryFS.glsl); the others catch the rays that miss every cap.
 */
void AddCaps(BrickGeometry& g);
/**
 * Whether the centroid of triangle tr (brick-local points) lies in g's box, within a
 * slack of the brick's size for rounding. A kD brick holds the boundary triangles of
 * its straddling cells, which its neighbours hold too: the brick whose box holds the
 * centroid counts the triangle's crossings (hvMagnify.h), so that each counts once (a
 * triangle on a box face: in both).
 */
bool CentroidInBox(const BrickGeometry& g, const std::vector<float>& points, const int* tr);
/** The face (-x, +x, -y, +y, -z, +z: 0..5) of box (xmin, xmax, ...) nearest to x. */
int NearestBoxFace(const double box[6], const glm::dvec3& x);
/** The warning a report calls for (skipped cells, non-manifold triangles), or "". */
std::string MeshWarning(const MeshReport& report);
}

#endif
