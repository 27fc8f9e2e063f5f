// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The OpenGL passes that draw one brick into the frame's accumulation, front to
// back: depth peels (entry, exit, walk or march, peel test) or one box march. The
// mapper (vtkOpenGLHybridVolumeMapper) decides which bricks and in what order.
// Private to HybridVolume::RenderingOpenGL2.
#ifndef hvBrickPasses_h
#define hvBrickPasses_h

#include "hvBrickView.h"
#include "hvBrickClassify.h"
#include "hvBrickGeometry.h"
#include "hvBrickResources.h"
#include "hvProgramCache.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;

namespace hv
{
// The most cells an eye can lie in (on a shared vertex) that the walk tries.
constexpr std::size_t MaxEyeCells = 64;

// The screen-sized targets of the peels, recreated when the size changes. Entry:
// the nearest entry triangle per pixel (with depth); exit triangle; walk: the
// accumulation (float RGBA, premultiplied) and each ray's exit (t, entry triangle).
struct PeelTargets
{
  vtkSmartPointer<vtkOpenGLFramebufferObject> EntryFBO, WalkFBO, ExitFBO;
  vtkSmartPointer<vtkTextureObject> EntryTexture, DepthTexture, AccumTexture, ExitTexture,
    ExitTriTexture;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  unsigned int Query = 0;
  unsigned int StepCapQuery = 0; // read once a brick later (BrickPasses::Finish)
  int Size[2] = { 0, 0 };

  bool Ensure(vtkOpenGLRenderWindow* window, int w, int h);
  /** The screen-sized textures and framebuffers (Ensure recreates them). */
  void ReleaseScreenTargets(vtkWindow* window);
  /** Everything, the vertex array and the query included. */
  void Release(vtkWindow* window);
  /** Clears the bound walk target's exits: every ray starts at the brick's front. */
  static void ClearExits();
  /** Bytes of the targets of a w x h frame. */
  static long long Bytes(int w, int h) { return static_cast<long long>(w) * h * (4 + 4 + 8 + 16 + 4); }
};

/**
 * A w x h texture for a screen target: nearest filtering, clamped to its edges. The
 * formats as vtkTextureObject takes them (e.g. GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT).
 */
vtkSmartPointer<vtkTextureObject> MakeScreenTexture(vtkOpenGLRenderWindow* window, int w, int h,
  unsigned int internalFormat, unsigned int format, unsigned int type, int components, int vtkType);

// The programs of a frame's passes: the scene's variant of the shaders and the cache
// that composes and compiles each pass's program once per variant.
struct PassSources
{
  ProgramCache* Programs = nullptr;
  ShaderVariant Scene;
};

// The uniforms every brick of a frame shares.
struct FrameUniforms
{
  float Forward[3], Right[3], Up[3], Tan[2], Size[2]; // the pinhole camera, world units
  float MeanValueSpacing, LinearSpacing;              // ll, lc (world units)
  float Window[2];
  float FocusOpacity, ContextOpacity, ContextLuminance, UnitDistance;
  float BoundaryColor[3];
  int MaxSteps;
  int ColorMapNodes;
  int OpacityMapNodes; // the scalar opacity function as the DOI (HV_DOI_MODE 3)
  float Brushes[8][4];  // brushes on the rendered array (HV_DOI_MODE 4): low, high, smooth, not
  int BrushCount;
  int BrushAnd;
};

/**
 * Composites image (premultiplied RGBA, one texel per pixel) over the bound
 * framebuffer's viewport (x, y, w, h). False if the shader fails.
 */
bool CompositeImage(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
  vtkTextureObject* image, ProgramCache& programs, const int viewport[4]);

// A brick as a frame draws it: its geometry, what the GPU holds of it, and its class
// in this frame (the frame's plan: a brick walked in still frames may be marched in
// interactive ones).
struct DrawnBrick
{
  const BrickGeometry& Geometry;
  const BrickResources& GPU;
  BrickClass Class;
};

class BrickPasses
{
public:
  BrickPasses(vtkOpenGLRenderWindow* window, PeelTargets& targets, TextureBuffer& colorMap,
    TextureBuffer& opacityMap, const PassSources& sources, const FrameUniforms& uniforms)
    : Window(window)
    , Targets(targets)
    , ColorMap(colorMap)
    , OpacityMap(opacityMap)
    , Sources(sources)
    , Uniforms(uniforms)
  {
  }

  /**
   * Brick br (structured or empty, inside the mesh, eye outside its box) in one pass
   * from CellBox face to CellBox face. False with Error set if a shader fails.
   */
  bool BoxMarch(const DrawnBrick& br, const BrickView& view);
  /**
   * Brick br in depth peels until no ray of it goes on (occlusion queries), at most
   * maxPeels, or one peel without queries (onePeel); `peels` counts them. False with
   * Error set if a shader fails. eyeCells: the cells of the (unstructured) brick
   * around an eye inside it (GPUMesh::CellsAround), where the first peel starts
   * every ray.
   */
  bool Peel(const DrawnBrick& br, const BrickView& view, bool onePeel, int maxPeels, int& peels,
    const std::vector<int>& eyeCells = std::vector<int>());
  const std::string& GetError() const { return this->Error; }
  /** Reads the last walked brick's step-cap test and warns (once per render) if a walk
   *  stopped at its cap. Call after the frame's last brick. */
  void Finish();

private:
  /** The program of pass p (the frame's variant), bound; nullptr with Error set if it fails. */
  vtkShaderProgram* Ready(ShaderPass p, const char* what);
  void BindMesh(vtkShaderProgram* program, const DrawnBrick& br, const BrickView& view);
  void UnbindMesh(const DrawnBrick& br);
  /**
   * The brick's entry triangles (front faces; back faces: `exits`), indexed; the caps
   * only with `caps` (of the box faces the eye lies in front of).
   */
  void DrawEntries(
    vtkShaderProgram* program, const DrawnBrick& br, const BrickView& view, bool exits, bool caps);
  bool DrawRays(ShaderPass pass, bool fromEntries, const DrawnBrick& br, const BrickView& view,
    const std::vector<int>& eyeCells = std::vector<int>());
  /**
   * The peel test (hvPendingFS.glsl) under an occlusion query: whether a ray of the
   * brick goes on behind this peel (`any`), or (stepCap) whether a walk of the brick
   * stopped at its step cap (StepCapQuery, read by Finish). False with Error set if the
   * shader fails.
   */
  bool PeelTest(bool fromEye, bool stepCap, bool& any);

  vtkOpenGLRenderWindow* Window;
  PeelTargets& Targets;
  TextureBuffer& ColorMap;
  TextureBuffer& OpacityMap;
  const PassSources& Sources;
  const FrameUniforms& Uniforms;
  std::string Error;
  bool PeelCapWarned = false; // Peel warns once per render when a brick needs more peels
  bool StepCapWarned = false; // and when a walk reaches its step cap
  bool StepCapPending = false; // a step-cap test waits for Finish
};
}

#endif
