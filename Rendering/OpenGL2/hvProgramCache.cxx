// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvProgramCache.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"

#include "hvCellTypes.h"
#include "hvGPUMesh.h"
#include "hvInterpolation.h"
#include "hvOptics.h"
#include "hvTolerances.h"
#include "vtkHybridVolumeMapper.h"

#include "hvCellFS.h"
#include "hvCellWalkFS.h"
#include "hvCompositeFS.h"
#include "hvCrossingFS.h"
#include "hvCrossingVS.h"
#include "hvEntryFS.h"
#include "hvEntryVS.h"
#include "hvExitFS.h"
#include "hvFieldFS.h"
#include "hvIsoparametricFS.h"
#include "hvMagnifyFS.h"
#include "hvMarchFS.h"
#include "hvMeanValueFS.h"
#include "hvOpticsFS.h"
#include "hvPendingFS.h"
#include "hvQuadVS.h"
#include "hvRayFS.h"
#include "hvWalkFS.h"

#include <iomanip>
#include <limits>
#include <sstream>

namespace hv
{
// The mapper's public enums are the core's, number for number (the shaders get the
// core's names; the mapper passes its own values through ShaderVariant).
static_assert(vtkHybridVolumeMapper::MEAN_VALUE == static_cast<int>(Scheme::MeanValue) &&
    vtkHybridVolumeMapper::ISOPARAMETRIC == static_cast<int>(Scheme::Isoparametric) &&
    vtkHybridVolumeMapper::LINEAR == static_cast<int>(Scheme::Linear),
  "vtkHybridVolumeMapper::InterpolationSchemes must equal hv::Scheme");
static_assert(static_cast<int>(vtkHybridVolumeMapper::EMISSION_ABSORPTION) ==
      static_cast<int>(OpticalParameters::EmissionAbsorption) &&
    static_cast<int>(vtkHybridVolumeMapper::ISO) == static_cast<int>(OpticalParameters::Iso),
  "vtkHybridVolumeMapper::OpticalModels must equal hv::OpticalParameters::Model");
static_assert(static_cast<int>(vtkHybridVolumeMapper::BOUNDARY_NONE) ==
      static_cast<int>(OpticalParameters::None) &&
    static_cast<int>(vtkHybridVolumeMapper::BOUNDARY_SILHOUETTE) ==
      static_cast<int>(OpticalParameters::Silhouette) &&
    static_cast<int>(vtkHybridVolumeMapper::BOUNDARY_SURFACE) ==
      static_cast<int>(OpticalParameters::Surface),
  "vtkHybridVolumeMapper::BoundaryModes must equal hv::OpticalParameters::Boundary");

namespace
{
// A float literal that GLSL reads back as the C++ float (9 significant digits).
std::string FloatLiteral(double x)
{
  std::ostringstream s;
  s << std::setprecision(std::numeric_limits<float>::max_digits10) << std::scientific
    << static_cast<float>(x);
  return s.str();
}

bool ReadsScene(ShaderPass p)
{
  return p == ShaderPass::Walk || p == ShaderPass::March || p == ShaderPass::Empty ||
    p == ShaderPass::BoxMarch || p == ShaderPass::EmptyBox;
}
}

ShaderVariant ShaderVariant::ForPass(ShaderPass p) const
{
  ShaderVariant v;
  v.Pass = p;
  if (!ReadsScene(p))
  {
    return v; // entry, exit, peel test and the image passes: one program for every scene
  }
  v.Model = this->Model;
  v.Boundary = this->Boundary;
  v.DOIMode = this->DOIMode;
  if (p == ShaderPass::Walk)
  {
    // Only the walk interpolates (the marches read their resampled texture), and
    // the scheme and the largest cell only count inside cells.
    v.ScalarOnCells = this->ScalarOnCells;
    v.Interior = this->Interior;
    if (v.Interior)
    {
      v.Scheme = this->Scheme;
      v.MaxPoints = this->MaxPoints;
      v.MaxEdges = this->MaxEdges;
    }
  }
  return v;
}

int ShaderVariant::Structured() const
{
  switch (this->Pass)
  {
    case ShaderPass::March:
    case ShaderPass::BoxMarch:
      return 1;
    case ShaderPass::Empty:
    case ShaderPass::EmptyBox:
      return 2;
    default:
      return 0;
  }
}

bool ShaderVariant::BoxMarch() const
{
  return this->Pass == ShaderPass::BoxMarch || this->Pass == ShaderPass::EmptyBox;
}

bool ShaderVariant::RankByBox() const
{
  return this->Pass == ShaderPass::RankedEntry;
}

std::string SharedDefines()
{
  std::ostringstream d;
  auto real = [&d](const char* name, double value)
  { d << "#define " << name << " " << FloatLiteral(value) << "\n"; };
  auto integer = [&d](const char* name, int value)
  { d << "#define " << name << " " << value << "\n"; };
  // Mean value coordinates (hvMeanValue.h, hvTolerances.h).
  real("HV_THIN_SPHERICAL", kThinSpherical);
  real("HV_FACE_SNAP", ShaderTolerances::FaceSnap);
  real("HV_EDGE_SNAP", ShaderTolerances::EdgeSnap);
  real("HV_VERTEX_SNAP", ShaderTolerances::VertexSnap);
  // Isoparametric Newton (hvIsoparametric.h).
  integer("HV_NEWTON_MAX_STEPS", kNewtonMaxSteps);
  real("HV_NEWTON_STEP", kNewtonStep);
  real("HV_NEWTON_DIVERGENCE", kNewtonDivergence);
  real("HV_NEWTON_SINGULAR", kNewtonSingular);
  real("HV_PYRAMID_START", kPyramidStart);
  real("HV_APEX_SNAP2", kApexSnap2);
  // Cell types (hvCellTypes.h, VTK's numbers).
  integer("HV_TETRA", Tetra);
  integer("HV_VOXEL", Voxel);
  integer("HV_HEXAHEDRON", Hexahedron);
  integer("HV_WEDGE", Wedge);
  integer("HV_PYRAMID", Pyramid);
  // Enums of HV_SCHEME, HV_MODEL, HV_BOUNDARY, HV_DOI_MODE.
  integer("HV_SCHEME_MEAN_VALUE", static_cast<int>(Scheme::MeanValue));
  integer("HV_SCHEME_ISOPARAMETRIC", static_cast<int>(Scheme::Isoparametric));
  integer("HV_SCHEME_LINEAR", static_cast<int>(Scheme::Linear));
  integer("HV_MODEL_EMISSION_ABSORPTION", OpticalParameters::EmissionAbsorption);
  integer("HV_MODEL_ISO", OpticalParameters::Iso);
  integer("HV_BOUNDARY_NONE", OpticalParameters::None);
  integer("HV_BOUNDARY_SILHOUETTE", OpticalParameters::Silhouette);
  integer("HV_BOUNDARY_SURFACE", OpticalParameters::Surface);
  integer("HV_DOI_CONSTANT", static_cast<int>(DOISource::Constant));
  integer("HV_DOI_POINTS", static_cast<int>(DOISource::Points));
  integer("HV_DOI_CELLS", static_cast<int>(DOISource::Cells));
  integer("HV_DOI_OPACITY_MAP", static_cast<int>(DOISource::OpacityMap));
  integer("HV_DOI_BRUSHES", static_cast<int>(DOISource::Brushes));
  // Optics (hvOptics.h).
  integer("HV_MAX_SAMPLE_BRUSHES", static_cast<int>(MaxSampleBrushes));
  real("HV_MAX_SAMPLE_OPACITY_GAP", MaxSampleOpacityGap);
  // Neighbour codes of the GPU mesh's triangles (hvGPUMesh.h).
  integer("HV_NEIGHBOUR_MESH_BOUNDARY", kNeighbourMeshBoundary);
  integer("HV_NEIGHBOUR_BRICK_CUT", kNeighbourBrickCut);
  integer("HV_NEIGHBOUR_BOX_CAP", kNeighbourBoxCap);
  // The entry of a done ray's exit record when its walk stopped at the step cap
  // (hvWalkFS.glsl, hvPendingFS.glsl): no triangle, no resume code (>= -2 - triangles).
  integer("HV_EXIT_STEP_CAPPED", -2147483647);
  return d.str();
}

std::string ShaderVariant::Defines() const
{
  std::ostringstream d;
  d << SharedDefines() << "#define HV_MODEL " << this->Model << "\n"
    << "#define HV_BOUNDARY " << this->Boundary << "\n"
    << "#define HV_SCHEME " << this->Scheme << "\n"
    << "#define HV_SCALAR_ON_CELLS " << (this->ScalarOnCells ? 1 : 0) << "\n"
    << "#define HV_DOI_MODE " << this->DOIMode << "\n"
    << "#define HV_INTERIOR " << (this->Interior ? 1 : 0) << "\n"
    << "#define HV_MAX_POINTS " << this->MaxPoints << "\n"
    << "#define HV_MAX_EDGES " << this->MaxEdges << "\n"
    << "#define HV_STRUCTURED " << this->Structured() << "\n"
    << "#define HV_BOX_MARCH " << (this->BoxMarch() ? 1 : 0) << "\n"
    << "#define HV_RANK_BY_BOX " << (this->RankByBox() ? 1 : 0) << "\n";
  return d.str();
}

bool ShaderVariant::operator==(const ShaderVariant& o) const
{
  return this->Pass == o.Pass && this->Model == o.Model && this->Boundary == o.Boundary &&
    this->Scheme == o.Scheme && this->ScalarOnCells == o.ScalarOnCells &&
    this->DOIMode == o.DOIMode && this->Interior == o.Interior && this->MaxPoints == o.MaxPoints &&
    this->MaxEdges == o.MaxEdges;
}

std::size_t ShaderVariantHash::operator()(const ShaderVariant& v) const
{
  std::size_t h = static_cast<std::size_t>(v.Pass);
  for (int x : { v.Model, v.Boundary, v.Scheme, v.ScalarOnCells ? 1 : 0, v.DOIMode,
         v.Interior ? 1 : 0, v.MaxPoints, v.MaxEdges })
  {
    h = h * 31 + static_cast<std::size_t>(x);
  }
  return h;
}

std::string PrepareSource(const char* source, const std::string& defines)
{
  std::string s = source;
  vtkShaderProgram::Substitute(s, "//VTK::System::Dec", "#version 330 core\n");
  vtkShaderProgram::Substitute(s, "//HV::Defines", defines);
  // Group votes let the walk evaluate scheme samples for a whole SIMD group at once
  // (hvWalkFS.glsl, GroupReady); without the extension each ray evaluates its own.
  vtkShaderProgram::Substitute(s, "//HV::Extensions",
    "#ifdef GL_ARB_shader_group_vote\n#extension GL_ARB_shader_group_vote : enable\n#endif\n");
  return s;
}

std::string ComposeFragment(const ShaderVariant& v, const char* main)
{
  std::string s = main;
  // Each library at its tag, a library's own tags after it; absent tags change
  // nothing. (Substitute replaces every occurrence: comments name tags without "//".)
  vtkShaderProgram::Substitute(s, "//HV::Ray::Dec", hvRayFS);
  vtkShaderProgram::Substitute(s, "//HV::Optics::Dec", hvOpticsFS);
  vtkShaderProgram::Substitute(s, "//HV::Interpolation::Dec", hvFieldFS);
  vtkShaderProgram::Substitute(s, "//HV::Cell::Dec", v.Interior ? hvCellFS : "");
  vtkShaderProgram::Substitute(s, "//HV::MeanValue::Dec", hvMeanValueFS);
  vtkShaderProgram::Substitute(s, "//HV::Isoparametric::Dec",
    v.Scheme == static_cast<int>(Scheme::Isoparametric) ? hvIsoparametricFS : "");
  vtkShaderProgram::Substitute(s, "//HV::CellWalk::Dec", hvCellWalkFS);
  return PrepareSource(s.c_str(), v.Defines());
}

std::string QuadVertexSource()
{
  return PrepareSource(hvQuadVS);
}

void ComposeSources(const ShaderVariant& v, std::string& vs, std::string& fs)
{
  const char* vertex = hvQuadVS;
  const char* fragment = hvMarchFS;
  switch (v.Pass)
  {
    case ShaderPass::Entry:
    case ShaderPass::RankedEntry:
      vertex = hvEntryVS;
      fragment = hvEntryFS;
      break;
    case ShaderPass::Exit:
      vertex = hvEntryVS;
      fragment = hvExitFS;
      break;
    case ShaderPass::PeelTest:
      fragment = hvPendingFS;
      break;
    case ShaderPass::Walk:
      fragment = hvWalkFS;
      break;
    case ShaderPass::Composite:
      fragment = hvCompositeFS;
      break;
    case ShaderPass::Crossing:
      vertex = hvCrossingVS;
      fragment = hvCrossingFS;
      break;
    case ShaderPass::Magnify:
      fragment = hvMagnifyFS;
      break;
    default:
      break;
  }
  vs = PrepareSource(vertex);
  fs = ComposeFragment(v, fragment);
}

vtkShaderProgram* ProgramCache::Ready(
  vtkOpenGLRenderWindow* window, const ShaderVariant& scene, ShaderPass p)
{
  if (window != this->Window)
  {
    this->Programs.clear(); // another window's cache holds those
    this->Window = window;
  }
  vtkOpenGLShaderCache* shaders = window->GetShaderCache();
  const ShaderVariant v = scene.ForPass(p);
  auto it = this->Programs.find(v);
  if (it != this->Programs.end())
  {
    // Compiled again if the context was lost; bound. No sources, no hashing.
    return shaders->ReadyShaderProgram(it->second.Get());
  }
  std::string vs, fs;
  ComposeSources(v, vs, fs);
  vtkShaderProgram* program = shaders->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (program)
  {
    this->Programs.emplace(v, program);
  }
  return program;
}

void ProgramCache::ReleaseGraphicsResources(vtkWindow*)
{
  // The window's shader cache releases the programs' GL objects with its context
  // (VTK's convention, as vtkOpenGLHelper's); here they are only forgotten.
  this->Programs.clear();
  this->Window = nullptr;
}
}
