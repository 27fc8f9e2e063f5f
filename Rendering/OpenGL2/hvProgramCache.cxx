// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvProgramCache.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"

#include "hvCellFS.h"
#include "hvCellWalkFS.h"
#include "hvEntryFS.h"
#include "hvEntryVS.h"
#include "hvExitFS.h"
#include "hvFieldFS.h"
#include "hvIsoparametricFS.h"
#include "hvMarchFS.h"
#include "hvMeanValueFS.h"
#include "hvOpticsFS.h"
#include "hvPendingFS.h"
#include "hvQuadVS.h"
#include "hvRayFS.h"
#include "hvWalkFS.h"

#include <sstream>

namespace hv
{
namespace
{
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
    return v; // entry, exit and peel test: one program for every scene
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

std::string ShaderVariant::Defines() const
{
  std::ostringstream d;
  d << "#define HV_MODEL " << this->Model << "\n"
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
    this->DOIMode == o.DOIMode && this->Interior == o.Interior &&
    this->MaxPoints == o.MaxPoints && this->MaxEdges == o.MaxEdges;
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
    default:
      break;
  }
  std::string s = fragment;
  // Each library at its tag, a library's own tags after it; absent tags change
  // nothing. (Substitute replaces every occurrence: comments name tags without "//".)
  vtkShaderProgram::Substitute(s, "//HV::Ray::Dec", hvRayFS);
  vtkShaderProgram::Substitute(s, "//HV::Optics::Dec", hvOpticsFS);
  vtkShaderProgram::Substitute(s, "//HV::Interpolation::Dec", hvFieldFS);
  vtkShaderProgram::Substitute(s, "//HV::Cell::Dec", v.Interior ? hvCellFS : "");
  vtkShaderProgram::Substitute(s, "//HV::MeanValue::Dec", hvMeanValueFS);
  vtkShaderProgram::Substitute(
    s, "//HV::Isoparametric::Dec", v.Scheme == 1 ? hvIsoparametricFS : "");
  vtkShaderProgram::Substitute(s, "//HV::CellWalk::Dec", hvCellWalkFS);
  vs = PrepareSource(vertex);
  fs = PrepareSource(s.c_str(), v.Defines());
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
