// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvBrickResources.h"
#include "hvOpenGL.h"

namespace hv
{
void TextureBuffer::Release(vtkWindow* window)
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

bool CornerBuffer::Upload(std::vector<unsigned int> corners)
{
  if (corners.empty())
  {
    corners.assign(3, 0u); // an empty buffer cannot be bound; nothing is drawn from it
  }
  if (!this->Buffer)
  {
    this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
  }
  this->Bytes = 0;
  if (!this->Buffer->Upload(corners, vtkOpenGLBufferObject::ElementArrayBuffer))
  {
    return false;
  }
  this->Bytes = corners.size() * sizeof(unsigned int);
  return true;
}

void CornerBuffer::Release()
{
  if (this->Buffer)
  {
    this->Buffer->ReleaseGraphicsResources();
  }
  this->Buffer = nullptr;
  this->Bytes = 0;
}

void BrickVolume::Release(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
  this->Bytes = 0;
}

namespace
{
// The texture buffers, listed once for Buffers() and its const twin.
constexpr TextureBuffer BrickResources::*AllBuffers[] = { &BrickResources::Points,
  &BrickResources::PointValues, &BrickResources::Triangles, &BrickResources::TriangleCells,
  &BrickResources::Cells, &BrickResources::CellValues, &BrickResources::Interior,
  &BrickResources::CellPoints, &BrickResources::CellPointIds, &BrickResources::CellEdges,
  &BrickResources::Boundary };
}

std::array<TextureBuffer*, 11> BrickResources::Buffers()
{
  std::array<TextureBuffer*, 11> buffers;
  for (std::size_t i = 0; i < buffers.size(); ++i)
  {
    buffers[i] = &(this->*AllBuffers[i]);
  }
  return buffers;
}

std::array<const TextureBuffer*, 11> BrickResources::Buffers() const
{
  std::array<const TextureBuffer*, 11> buffers;
  for (std::size_t i = 0; i < buffers.size(); ++i)
  {
    buffers[i] = &(this->*AllBuffers[i]);
  }
  return buffers;
}

std::array<TextureBuffer*, 7> BrickResources::CellSetBuffers()
{
  return { &this->Cells, &this->Interior, &this->CellPoints, &this->CellPointIds, &this->CellEdges,
    &this->PointValues, &this->CellValues };
}

std::size_t BrickResources::Bytes() const
{
  std::size_t bytes = this->Volume.Bytes + this->EntryCorners.Bytes + this->BoundaryCorners.Bytes;
  for (const TextureBuffer* t : this->Buffers())
  {
    bytes += t->Bytes;
  }
  return bytes;
}

void BrickResources::Release(vtkWindow* window)
{
  for (TextureBuffer* b : this->Buffers())
  {
    b->Release(window);
  }
  this->Volume.Release(window);
  this->EntryCorners.Release();
  this->BoundaryCorners.Release();
  this->BoundaryTriangleCount = this->OwnBoundaryTriangleCount = 0;
  this->Geometry = HeldGeometry::None;
  this->CellSets = false;
  this->ValuesKey = {};
}

bool BrickResources::UploadEntries(const BrickGeometry& g, vtkOpenGLRenderWindow* window,
  const std::vector<float>& points, const std::vector<int>& triangles,
  const std::vector<int>& entries, const int groupEnd[7])
{
  // Corners of every entry, and of the mesh boundary's (neighbour -1) alone: first
  // those whose centroid lies in the box, then the others.
  std::vector<unsigned int> corners, boundaryCorners, sharedCorners;
  corners.reserve(3 * entries.size());
  for (int t : entries)
  {
    const int* tr = &triangles[4 * static_cast<std::size_t>(t)];
    auto& boundary = tr[3] == -1 && !CentroidInBox(g, points, tr) ? sharedCorners : boundaryCorners;
    for (int k = 0; k < 3; ++k)
    {
      corners.push_back(static_cast<unsigned int>(tr[k]));
      if (tr[3] == -1)
      {
        boundary.push_back(static_cast<unsigned int>(tr[k]));
      }
    }
  }
  this->OwnBoundaryTriangleCount = static_cast<int>(boundaryCorners.size() / 3);
  boundaryCorners.insert(boundaryCorners.end(), sharedCorners.begin(), sharedCorners.end());
  this->BoundaryTriangleCount = static_cast<int>(boundaryCorners.size() / 3);
  if (!this->Boundary.Upload(window, entries, 1, VTK_INT, GL_R32I) ||
    !this->EntryCorners.Upload(std::move(corners)) ||
    !this->BoundaryCorners.Upload(std::move(boundaryCorners)))
  {
    return false;
  }
  for (int k = 0; k < 7; ++k)
  {
    this->EntryGroupEnd[k] = groupEnd ? groupEnd[k] : static_cast<int>(entries.size());
  }
  return true;
}
}
