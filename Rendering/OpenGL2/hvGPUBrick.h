// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// One brick of the OpenGL mapper on the GPU: its cells (a vtkUnstructuredGrid and
// the maps to the input's ids), its GPU mesh with its own local origin
// (hvGPUMesh.h), its clip box and its texture buffers. Without bricking, the whole
// input is one brick with an unbounded box. Private to HybridVolume::Rendering.
#ifndef hvGPUBrick_h
#define hvGPUBrick_h

#include "hvBrickClassify.h"
#include "hvGPUMesh.h"

#include "vtkIdTypeArray.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkType.h"
#include "vtkUnstructuredGrid.h"

#include <string>
#include <vector>

namespace hv
{
// A texture buffer: the data in a buffer object, read by texelFetch.
struct TextureBuffer
{
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkSmartPointer<vtkTextureObject> Texture;
  std::size_t Bytes = 0;

  template <typename T>
  bool Upload(vtkOpenGLRenderWindow* window, std::vector<T> data, int components, int vtkType,
    unsigned int internalFormat)
  {
    if (data.empty())
    {
      data.assign(components, T(0)); // an empty buffer cannot back a texture
    }
    if (!this->Buffer)
    {
      this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    }
    this->Texture->SetContext(window);
    if (!this->Buffer->Upload(data, vtkOpenGLBufferObject::TextureBuffer))
    {
      return false;
    }
    this->Texture->SetInternalFormat(internalFormat);
    this->Bytes = data.size() * sizeof(T);
    return this->Texture->CreateTextureBuffer(
      static_cast<unsigned int>(data.size() / components), components, vtkType, this->Buffer);
  }
  void Release(vtkWindow* window)
  {
    if (this->Texture)
    {
      this->Texture->ReleaseGraphicsResources(window);
    }
    if (this->Buffer)
    {
      this->Buffer->ReleaseGraphicsResources();
    }
    this->Texture = nullptr;
    this->Buffer = nullptr;
    this->Bytes = 0;
  }
};


// One brick: its cells as a grid, its GPU mesh (own local origin) and its texture
// buffers. Without bricking the whole input is one brick with an unbounded box.
struct GPUBrick
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  vtkIdTypeArray* PointIds = nullptr; // brick point -> input point (nullptr: the input itself)
  vtkIdTypeArray* CellIds = nullptr;  // brick cell -> input cell
  double Box[6] = { -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  bool Clip = false; // rays are clipped to Box (a kD brick)
  // A kD brick's box cut to its cells' bounds (the kD root's faces lie at +-1e299),
  // and how it meets the mesh boundary (hv::BoxMeetsBoundary): when Inside, rays
  // cross the brick's part of the mesh from CellBox face to CellBox face.
  double CellBox[6] = { 0, 0, 0, 0, 0, 0 };
  hv::BoxContact Contact;
  hv::GPUMesh Mesh;
  int Uploaded = 0; // geometry on the GPU: 0 none, 1 the walk mesh, 2 the boundary shell
  // The uploaded entries' groups (hvGPUMesh.h EntryGroupEnd): where the boundary
  // triangles (0) and the caps of box face f (f + 1) end (EntryGroupEnd[6]: all the
  // entries the peels raster); a shell has only group 0.
  int EntryGroupEnd[7] = { 0, 0, 0, 0, 0, 0, 0 };
  // The entries' corners (3 point ids per entry triangle, in the Boundary buffer's
  // order) as an element buffer: the entry pass draws them indexed, so that a corner
  // shared by several triangles is transformed once (vertex reuse).
  vtkSmartPointer<vtkOpenGLBufferObject> EntryCorners;
  // The same of the mesh boundary's triangles alone (neighbour -1), which the
  // interactive preset's crossing pass draws (hvMagnify.h): first the
  // OwnBoundaryTriangleCount whose centroid lies in the box (each boundary triangle is
  // one brick's own), then those of straddling cells that a neighbour owns.
  vtkSmartPointer<vtkOpenGLBufferObject> BoundaryCorners;
  int BoundaryTriangleCount = 0, OwnBoundaryTriangleCount = 0;
  std::size_t EntryCornerBytes = 0; // both element buffers
  vtkIdType ShellBytes = -1; // texture bytes of its boundary shell, once computed
  bool UploadedCells = false; // the walk's cell sets (unstructured bricks only)
  std::string FieldKey;
  int LinearCells = 0; // cells without scheme samples (hvBrickUpload.h BrickValues)
  // The texture memory manager's choice for this view (AssignResidency): whether the
  // GPU holds the brick. A brick that is not resident holds nothing there.
  bool Resident = false;
  // The range of its finite scalars, for the fields RangeKey (kept while evicted).
  std::string RangeKey;
  double ValueRange[2] = { 0.0, 0.0 };
  // Classification (vtkHybridVolumeBrickClassifier): 0 empty, 1 unstructured (walk),
  // 2 structured (ray-march of Volume, the resampled brick); the class of interactive
  // frames (an unstructured brick may be drawn structured there: then it holds both
  // forms); and the class the current frame draws it in.
  BrickClass Class = BrickClass::Unstructured;
  BrickClass InteractiveClass = BrickClass::Unstructured;
  BrickClass DrawClass = BrickClass::Unstructured;
  vtkSmartPointer<vtkTextureObject> Volume; // RGBA16 (scalar m, doi m, m, 0), normalized
  std::size_t VolumeBytes = 0;
  float VolumeOrigin[3] = { 0, 0, 0 }; // brick-local centre of voxel (0,0,0)
  float VolumeSpacing[3] = { 1, 1, 1 };
  float VolumeDims[3] = { 1, 1, 1 };
  float VolumeRange[2] = { 0, 1 }; // scalar = lo + span * the texture's unorm value
  TextureBuffer Points, PointValues, Triangles, TriangleCells, Cells, CellValues, Interior,
    CellPoints, CellPointIds, CellEdges, Boundary;

  std::vector<TextureBuffer*> Buffers()
  {
    return { &this->Points, &this->PointValues, &this->Triangles, &this->TriangleCells,
      &this->Cells, &this->CellValues, &this->Interior, &this->CellPoints, &this->CellPointIds,
      &this->CellEdges, &this->Boundary };
  }
  void Release(vtkWindow* window)
  {
    for (TextureBuffer* b : this->Buffers())
    {
      b->Release(window);
    }
    if (this->Volume)
    {
      this->Volume->ReleaseGraphicsResources(window);
    }
    this->Volume = nullptr;
    this->VolumeBytes = 0;
    for (auto* buffer : { &this->EntryCorners, &this->BoundaryCorners })
    {
      if (*buffer)
      {
        (*buffer)->ReleaseGraphicsResources();
      }
      *buffer = nullptr;
    }
    this->BoundaryTriangleCount = this->OwnBoundaryTriangleCount = 0;
    this->EntryCornerBytes = 0;
    this->Uploaded = 0;
    this->UploadedCells = false;
    this->FieldKey.clear();
  }
  vtkIdType InputPoint(vtkIdType p) const { return this->PointIds ? this->PointIds->GetValue(p) : p; }
  vtkIdType InputCell(vtkIdType c) const { return this->CellIds ? this->CellIds->GetValue(c) : c; }
};


/**
 * Prepares brick b (its Grid, ids and Box set): face triangles, neighbours and the
 * GPU mesh about the centre of its cells' bounds. For a clipped brick, boundary
 * triangles whose cell has a neighbour across them in `input` become cut faces
 * (neighbour -2: rays enter straddling cells there, but they are no boundary of
 * the mesh). False with `error` set when the mesh cannot be prepared; `report`
 * counts what was skipped.
 */
bool BuildBrickMesh(GPUBrick& b, vtkUnstructuredGrid* input, bool interior, std::string& error,
  MeshReport& report);
/**
 * A kD brick's entries (called by BuildBrickMesh): to its Boundary (the boundary
 * triangles of its cells: mesh boundary and cut faces) it adds the caps of the
 * partition (hvCap* field data; neighbour -4, corners welded, points appended after
 * the grid's). The entry pass ranks the triangles inside the box first
 * (hvEntryFS.glsl); the others catch the rays that miss every cap.
 */
void AddCaps(GPUBrick& b);
/**
 * Uploads the entries of b (indices into `triangles`, 4 ints per triangle: corners
 * and neighbour) with their groups: the Boundary texture buffer (the entry pass's
 * triangle per primitive) and the EntryCorners element buffer; groupEnd nullptr:
 * one group (a shell). False on failure.
 */
bool UploadEntries(GPUBrick& b, vtkOpenGLRenderWindow* window, const std::vector<float>& points,
  const std::vector<int>& triangles, const std::vector<int>& entries, const int groupEnd[7]);
/** The face (-x, +x, -y, +y, -z, +z: 0..5) of box (xmin, xmax, ...) nearest to x. */
int NearestBoxFace(const double box[6], const glm::dvec3& x);
/** The warning a report calls for (skipped cells, non-manifold triangles), or "". */
std::string MeshWarning(const MeshReport& report);
}

#endif
