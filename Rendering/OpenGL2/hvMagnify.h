// The interactive preset's magnification: the subsampled accumulation (rw x rh
// texels, one ray through the centre of each scale x scale block of pixels) to the
// full w x h image. Bilinear filtering alone smears the background into the mesh at
// its silhouette and the volume out of it (the largest part of the preset's error
// with boundary surfaces), so the magnification knows which rays meet the mesh: it
// rasterizes the mesh boundary at both resolutions (coverage), interpolates
// among the texels whose rays meet it, and leaves the pixels whose own rays miss it
// empty. Private to HybridVolume::RenderingOpenGL2.
#ifndef hvMagnify_h
#define hvMagnify_h

#include "hvGPUBrick.h"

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
  /** Bytes of the targets of a w x h image from rw x rh texels. */
  static long long Bytes(int w, int h, int rw, int rh)
  {
    return static_cast<long long>(w) * h * (1 + 16) + static_cast<long long>(rw) * rh;
  }

  /**
   * Marks the pixels and texels whose rays meet the mesh: the resident `bricks'` mesh
   * boundary triangles that face the eye (where rays enter the mesh, as in the entry
   * pass), depth-clamped (a triangle across the near plane still counts).
   * everywhere: the eye lies inside the mesh, where every ray meets it. vs, fs: the
   * entry vertex shader (hvEntryVS.glsl) and hvCoverageFS.glsl, prepared. False with
   * `error` set if the shader fails.
   */
  bool DrawCoverage(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
    const std::string& vs, const std::string& fs, const std::vector<GPUBrick*>& bricks,
    const glm::dvec3& eye, vtkMatrix4x4* wcdc, bool everywhere, std::string& error);
  /**
   * Magnifies accumulation (rw x rh, premultiplied RGBA) into Image; vs, fs:
   * hvQuadVS.glsl and hvMagnifyFS.glsl, prepared. Call after DrawCoverage. False with
   * `error` set if the shader fails.
   */
  bool Magnify(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
    const std::string& vs, const std::string& fs, vtkTextureObject* accumulation, int scale,
    std::string& error);

  // The magnified image (float RGBA, premultiplied, w x h) and its framebuffer.
  vtkSmartPointer<vtkTextureObject> Image;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ImageFBO;

private:
  vtkSmartPointer<vtkTextureObject> Coverage, TexelCoverage;
  vtkSmartPointer<vtkOpenGLFramebufferObject> CoverageFBO, TexelCoverageFBO;
  int Size[4] = { 0, 0, 0, 0 }; // w, h, rw, rh
};
}

#endif
