// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The interactive preset's magnification: the subsampled accumulation (rw x rh
// texels, one ray through the centre of each scale x scale block of pixels) to the
// full w x h image. With boundary samples (silhouettes, surfaces) bilinear filtering
// blurs every edge they make: at the mesh's silhouette it smears the background into
// the mesh and the boundary out of it, inside it blurs the edges of each boundary
// layer (a far wall seen through a near one, an obstacle inside, two faces of
// different shading). Those are the largest part of the preset's error. So the
// magnification rasterizes the mesh boundary at both resolutions, additively, and
// gets for every pixel and texel how many boundary triangles its ray crosses and the
// sum of their |n.v| (the term the boundary samples' colour and opacity depend on).
// A pixel whose ray misses the mesh stays empty; the others interpolate among the
// texels whose rays cross the same layers (the same count, the same sum within a
// tolerance: a joint bilateral filter). Without boundary samples the image of the
// volume is continuous across every layer's edge, the silhouette included (a ray
// grazing one misses little of the volume): the pixels whose rays meet the mesh are
// then plainly bilinear (the texels outside hold the volume's fall to zero).
//
// The boundary samples themselves are thin where they matter most: a silhouette
// line, a grazing wall, is often narrower than the texel spacing, so no texel's ray
// samples it as the pixel's would. The first and the last crossing of a ray (the
// nearest and farthest boundary triangle, kept by a MIN blend of depth and |n.v| in
// one float, at both resolutions) are its first and last events: nothing composites
// before or after
// them. So the magnification takes them out of each texel's accumulation
// (un-compositing, exact up to the float |n.v|), interpolates what lies between, and
// composites the pixel's own first and last samples around it. A convex mesh's
// boundary is then exact at full resolution.
// Private to HybridVolume::RenderingOpenGL2.
#ifndef hvMagnify_h
#define hvMagnify_h

#include "hvGPUBrick.h"
#include "hvProgramCache.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;

namespace hv
{
class Magnifier
{
public:
  /** The targets of a w x h image magnified from rw x rh texels. False on failure. */
  bool Ensure(vtkOpenGLRenderWindow* window, int w, int h, int rw, int rh);
  void Release(vtkWindow* window);
  /** Bytes of the targets of a w x h image magnified from rw x rh texels: the image
   *  (RGBA32F) and at both resolutions the crossings and their extremes (RG32F each). */
  static long long Bytes(int w, int h, int rw, int rh)
  {
    return static_cast<long long>(w) * h * (16 + 8 + 8) + static_cast<long long>(rw) * rh * 16;
  }

  /** What CountCrossings counts. */
  enum Counting
  {
    Layers,     // each pixel's and texel's boundary crossings and their |n.v| (matching)
    Coverage,   // whether each pixel's ray meets the mesh (its entries; texels: 1)
    Everywhere, // every ray meets the mesh (an eye inside it): 1 everywhere
  };
  /**
   * Counts for each pixel and texel the mesh boundary triangles its ray crosses and
   * sums their |n.v|: the resident `bricks'` mesh boundary triangles, depth-clamped
   * (a triangle across the near plane still counts), both facings for Layers, the
   * ones facing the eye for Coverage. For Layers also the |n.v| of the nearest and
   * of the farthest crossing. vs, fs: hvCrossingVS.glsl and hvCrossingFS.glsl,
   * prepared. False with `error` set if the shader fails.
   */
  bool CountCrossings(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
    ProgramCache& programs, const std::vector<const GPUBrick*>& bricks,
    const glm::dvec3& eye, vtkMatrix4x4* wcdc, Counting counting, std::string& error);
  /** The boundary samples as the walk composites them (optical-model.md). */
  struct BoundaryOptics
  {
    int Mode = 0; // 1 silhouette, 2 surface
    float Opacity = 0.0f;
    float Color[3] = { 1.0f, 1.0f, 1.0f };
    // The last crossing is the accumulation's last sample (not with a single peel per
    // brick, which stops at a brick's first exit).
    bool LastComposited = true;
  };
  /**
   * Magnifies accumulation (rw x rh, premultiplied RGBA) into Image; vs, fs:
   * hvQuadVS.glsl and hvMagnifyFS.glsl, prepared. After CountCrossings: with Layers a
   * pixel interpolates, among the texels whose rays cross the same boundary layers as
   * its own, what lies between their first and last crossings, and composites its own
   * first and last boundary samples (`boundary`) around that. False with `error` set if
   * the shader fails.
   */
  bool Magnify(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
    ProgramCache& programs, vtkTextureObject* accumulation, int scale,
    const BoundaryOptics& boundary, std::string& error);

  // The magnified image (float RGBA, premultiplied, w x h) and its framebuffer.
  vtkSmartPointer<vtkTextureObject> Image;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ImageFBO;

private:
  // Per pixel and per texel: crossings and the sum of their |n.v|; the extremes, the
  // nearest and (negated) the farthest crossing's depth and |n.v| (hvCrossingFS.glsl).
  vtkSmartPointer<vtkTextureObject> Crossings, TexelCrossings, Extremes, TexelExtremes;
  vtkSmartPointer<vtkOpenGLFramebufferObject> CrossingsFBO, TexelCrossingsFBO;
  int Size[4] = { 0, 0, 0, 0 }; // w, h, rw, rh
  Counting LastCounting = Coverage;
};
}

#endif
