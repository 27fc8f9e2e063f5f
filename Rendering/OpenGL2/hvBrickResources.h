// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// What the GPU holds of one brick: texture buffers, element buffers and the
// structured form's 3D texture, each with the bytes its allocation took. The holder
// owns them (not copyable; released with the context in ReleaseGraphicsResources, or
// with the holder); its byte count is the sum of what was allocated, and the
// budget's estimates (hvBrickUpload.h) come from the same layout (BrickLayout).
// Only the residency manager (hvResidencyManager.h) changes a brick's resources; the
// passes read them. Private to HybridVolume::RenderingOpenGL2.
#ifndef hvBrickResources_h
#define hvBrickResources_h

#include "hvBrickGeometry.h"
#include "hvCacheKeys.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace hv
{
/** Bytes of a buffer of `values` values of valueBytes each, in tuples of `components`:
 *  an empty buffer holds one tuple (it cannot back a texture otherwise). */
inline std::size_t BufferBytes(std::size_t values, std::size_t components, std::size_t valueBytes)
{
  return std::max(values, components) * valueBytes;
}

// A texture buffer: the data in a buffer object, read by texelFetch.
struct TextureBuffer
{
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkSmartPointer<vtkTextureObject> Texture;
  std::size_t Bytes = 0; // what its allocation took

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
    this->Bytes = 0;
    if (!this->Buffer->Upload(data, vtkOpenGLBufferObject::TextureBuffer))
    {
      return false;
    }
    this->Texture->SetInternalFormat(internalFormat);
    this->Bytes = data.size() * sizeof(T);
    return this->Texture->CreateTextureBuffer(
      static_cast<unsigned int>(data.size() / components), components, vtkType, this->Buffer);
  }
  void Release(vtkWindow* window);
};

// An element buffer of triangle corners (3 point ids each).
struct CornerBuffer
{
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  std::size_t Bytes = 0;
  /** Uploads corners (at least one triangle: an empty buffer cannot be bound). */
  bool Upload(std::vector<unsigned int> corners);
  void Release();
};

// A structured brick's resampled form: an RGBA16 3D texture (scalar m, doi m, m, 0;
// normalized) and where it lies in the brick's local frame.
struct BrickVolume
{
  vtkSmartPointer<vtkTextureObject> Texture;
  std::size_t Bytes = 0;
  float Origin[3] = { 0, 0, 0 }; // brick-local centre of voxel (0,0,0)
  float Spacing[3] = { 1, 1, 1 };
  float Dims[3] = { 1, 1, 1 };
  float Range[2] = { 0, 1 }; // scalar = lo + span * the texture's unorm value
  void Release(vtkWindow* window);
};

// Which geometry a brick holds.
enum class HeldGeometry
{
  None,
  WalkMesh,      // every face triangle (unstructured)
  BoundaryShell, // only the boundary (structured, empty)
};

class BrickResources
{
public:
  BrickResources() = default;
  BrickResources(const BrickResources&) = delete;
  BrickResources& operator=(const BrickResources&) = delete;

  TextureBuffer Points, PointValues, Triangles, TriangleCells, Cells, CellValues, Interior,
    CellPoints, CellPointIds, CellEdges, Boundary;
  // The entries' corners (3 point ids per entry triangle, in the Boundary buffer's
  // order): the entry pass draws them indexed, so that a corner shared by several
  // triangles is transformed once (vertex reuse).
  CornerBuffer EntryCorners;
  // The same of the mesh boundary's triangles alone (neighbour -1), which the
  // interactive preset's crossing pass draws (hvMagnify.h): first the
  // OwnBoundaryTriangleCount whose centroid lies in the box (each boundary triangle is
  // one brick's own), then those of straddling cells that a neighbour owns.
  CornerBuffer BoundaryCorners;
  int BoundaryTriangleCount = 0, OwnBoundaryTriangleCount = 0;
  // The uploaded entries' groups (hvGPUMesh.h EntryGroupEnd): where the boundary
  // triangles (0) and the caps of box face f (f + 1) end (EntryGroupEnd[6]: all the
  // entries the peels raster); a shell has only group 0.
  int EntryGroupEnd[7] = { 0, 0, 0, 0, 0, 0, 0 };
  HeldGeometry Geometry = HeldGeometry::None;
  bool CellSets = false; // the walk's cell sets (unstructured bricks only)
  BrickVolume Volume;
  // The field values held (unstructured bricks), and the scalar range they span
  // (kept while evicted: the frame's colour window covers every brick).
  BrickValuesKey ValuesKey;
  int LinearCells = 0; // cells without scheme samples (hvBrickUpload.h BrickValues)
  FieldsKey RangeKey;
  double ValueRange[2] = { 0.0, 0.0 };

  /** The texture buffers, for binding and release (no allocation: per-frame use). */
  std::array<TextureBuffer*, 11> Buffers();
  std::array<const TextureBuffer*, 11> Buffers() const;
  /** The walk's cell sets and field values (what only an unstructured brick holds). */
  std::array<TextureBuffer*, 7> CellSetBuffers();
  /** Bytes the allocations took: buffers, element buffers and 3D texture. */
  std::size_t Bytes() const;
  /** Whether it holds anything on the GPU. */
  bool Holds() const { return this->Geometry != HeldGeometry::None || this->Volume.Texture; }
  /** Releases everything (the scalar range is kept). */
  void Release(vtkWindow* window);

  /**
   * Uploads the entries (indices into `triangles`, 4 ints per triangle: corners and
   * neighbour) with their groups: the Boundary texture buffer (the entry pass's
   * triangle per primitive) and the two corner element buffers; groupEnd nullptr: one
   * group (a shell). False on failure.
   */
  bool UploadEntries(const BrickGeometry& g, vtkOpenGLRenderWindow* window,
    const std::vector<float>& points, const std::vector<int>& triangles,
    const std::vector<int>& entries, const int groupEnd[7]);
};
}

#endif
