// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The shader programs of the brick passes (hvBrickPasses.h): composed from the
// libraries of shaders/*.glsl, joined at //HV::...::Dec tags with
// vtkShaderProgram::Substitute (as vtkVolumeShaderComposer composes
// raycasterfs.glsl), for the variant of the scene a pass draws, and compiled once
// per variant. Private to HybridVolume::RenderingOpenGL2.
#ifndef hvProgramCache_h
#define hvProgramCache_h

#include "HybridVolumeRenderingOpenGL2Module.h" // for the export macro
#include "vtkSmartPointer.h"

#include <cstddef>
#include <string>
#include <unordered_map>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;

namespace hv
{
// The programs of a brick's passes.
enum class ShaderPass : unsigned char
{
  Entry,       // hvEntryFS.glsl
  RankedEntry, // hvEntryFS.glsl, HV_RANK_BY_BOX: unstructured kD bricks (caps first)
  Exit,        // hvExitFS.glsl
  PeelTest,    // hvPendingFS.glsl
  Walk,        // hvWalkFS.glsl: unstructured bricks
  March,       // hvMarchFS.glsl, HV_STRUCTURED 1: structured bricks' peels
  Empty,       // hvMarchFS.glsl, HV_STRUCTURED 2: empty bricks' peels
  BoxMarch,    // hvMarchFS.glsl, HV_STRUCTURED 1, HV_BOX_MARCH: structured, box to box
  EmptyBox,    // hvMarchFS.glsl, HV_STRUCTURED 2, HV_BOX_MARCH
  // The frame's image passes (one program each, for every scene):
  Composite, // hvQuadVS + hvCompositeFS: the accumulated image over the scene
  Crossing,  // hvCrossingVS + hvCrossingFS: the interactive preset's boundary crossings
  Magnify    // hvQuadVS + hvMagnifyFS: the interactive preset's magnification
};

// What selects a program: the pass and the code paths of the scene it draws (the
// shaders' HV_* defines). ForPass keeps a scene field only for the passes that read
// it, so a change the pass does not see compiles nothing new.
struct ShaderVariant
{
  ShaderPass Pass = ShaderPass::Walk;
  int Model = 0;    // HV_MODEL: vtkHybridVolumeMapper's optical model
  int Boundary = 0; // HV_BOUNDARY: its boundary mode
  int Scheme = 0;   // HV_SCHEME: hv::Scheme (HV_SCHEME_MEAN_VALUE, ...)
  bool ScalarOnCells = false;
  int DOIMode = 0;       // HV_DOI_MODE: hv::DOISource (HV_DOI_CONSTANT, ...)
  bool Interior = false; // HV_INTERIOR: scheme samples inside cells
  int MaxPoints = 0;     // HV_MAX_POINTS, HV_MAX_EDGES: the largest cell (with Interior)
  int MaxEdges = 0;

  /** The variant of pass p's program for this scene. */
  ShaderVariant ForPass(ShaderPass p) const;
  /** HV_STRUCTURED: 0 walk, 1 march (resampled 3D texture), 2 empty. */
  int Structured() const;
  bool BoxMarch() const;
  bool RankByBox() const;
  /** The HV_* defines of this variant (the one place they are written), after
   *  SharedDefines(). */
  std::string Defines() const;
  bool operator==(const ShaderVariant& o) const;
  bool operator!=(const ShaderVariant& o) const { return !(*this == o); }
};

struct ShaderVariantHash
{
  std::size_t operator()(const ShaderVariant& v) const;
};

/**
 * The constants and enums the shaders share with the C++ core (Filters/Core), as
 * "#define HV_... value" lines written from the core's constexprs: tolerances, the
 * thin-triangle switch of mean value coordinates, Newton's limits, cell types, the
 * scheme, optical model, boundary and DOI enums, neighbour codes. The .glsl files
 * use these names instead of literals, so the two sides cannot drift apart.
 */
HYBRIDVOLUMERENDERINGOPENGL2_EXPORT std::string SharedDefines();

/**
 * source with our #version (the shaders are GLSL 3.30: layout locations,
 * floatBitsToInt, instead of the shader cache's 1.50), the optional extensions and
 * the defines substituted.
 */
std::string PrepareSource(const char* source, const std::string& defines = std::string());

/** The vertex and fragment sources of variant v, its libraries joined in. */
void ComposeSources(const ShaderVariant& v, std::string& vs, std::string& fs);

/**
 * Fragment main `main` (with the //VTK::System::Dec, //HV::Defines and //HV::...::Dec
 * tags of the passes' mains) with the libraries that variant v selects joined in and
 * v's defines: what ComposeSources does for the passes' own mains. For kernel tests
 * that run the libraries alone (Testing/Cxx/TestShaderKernels.cxx).
 */
HYBRIDVOLUMERENDERINGOPENGL2_EXPORT std::string ComposeFragment(
  const ShaderVariant& v, const char* main);

/** The vertex shader of the full-screen triangle (hvQuadVS.glsl), prepared. */
HYBRIDVOLUMERENDERINGOPENGL2_EXPORT std::string QuadVertexSource();

// The brick passes' programs, one per variant, composed and compiled on first use.
// The window's vtkOpenGLShaderCache owns them (and releases them with the context);
// later uses skip the source assembly and the cache's hashing of the sources.
class ProgramCache
{
public:
  /**
   * The program of pass p for a scene, bound in window; nullptr if it does not
   * compile (the shader cache reports why).
   */
  vtkShaderProgram* Ready(vtkOpenGLRenderWindow* window, const ShaderVariant& scene, ShaderPass p);
  /** Forgets the programs: they go with the window's context. */
  void ReleaseGraphicsResources(vtkWindow* window);
  std::size_t GetNumberOfPrograms() const { return this->Programs.size(); }

private:
  vtkOpenGLRenderWindow* Window = nullptr;
  std::unordered_map<ShaderVariant, vtkSmartPointer<vtkShaderProgram>, ShaderVariantHash> Programs;
};
}

#endif
