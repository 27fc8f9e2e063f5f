// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvBrickPasses.h"
#include "hvOpenGL.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkSetGet.h"
#include "vtkShaderProgram.h"

#include <cstring>
#include <utility>

namespace hv
{
vtkSmartPointer<vtkTextureObject> MakeScreenTexture(vtkOpenGLRenderWindow* window, int w, int h,
  unsigned int internalFormat, unsigned int format, unsigned int type, int components, int vtkType)
{
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(window);
  t->SetInternalFormat(internalFormat);
  t->SetFormat(format);
  t->SetDataType(type);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->Allocate2D(w, h, components, vtkType);
  return t;
}

bool PeelTargets::Ensure(vtkOpenGLRenderWindow* window, int w, int h)
{
  if (!this->VAO)
  {
    this->VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  if (!this->Query)
  {
    glGenQueries(1, &this->Query);
  }
  if (!this->StepCapQuery)
  {
    glGenQueries(1, &this->StepCapQuery);
  }
  if (this->EntryFBO && this->Size[0] == w && this->Size[1] == h)
  {
    return true;
  }
  this->ReleaseScreenTargets(window);
  this->EntryTexture = MakeScreenTexture(window, w, h, GL_R32I, GL_RED_INTEGER, GL_INT, 1, VTK_INT);
  this->ExitTriTexture = MakeScreenTexture(window, w, h, GL_R32I, GL_RED_INTEGER, GL_INT, 1, VTK_INT);
  this->ExitTexture = MakeScreenTexture(window, w, h, GL_RG32I, GL_RG_INTEGER, GL_INT, 2, VTK_INT);
  this->AccumTexture = MakeScreenTexture(window, w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
  this->DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
  this->DepthTexture->SetContext(window);
  this->DepthTexture->AllocateDepth(w, h, vtkTextureObject::Float32);

  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  auto makeFBO = [&](std::initializer_list<vtkTextureObject*> colors, vtkTextureObject* depth)
  {
    auto fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    fbo->SetContext(window);
    fbo->Bind();
    unsigned int index = 0;
    for (vtkTextureObject* c : colors)
    {
      fbo->AddColorAttachment(index++, c);
    }
    if (depth)
    {
      fbo->AddDepthAttachment(depth);
    }
    fbo->ActivateDrawBuffers(index);
    return fbo;
  };
  this->EntryFBO = makeFBO({ this->EntryTexture }, this->DepthTexture);
  const bool entryOk = this->EntryFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  this->WalkFBO = makeFBO({ this->AccumTexture, this->ExitTexture }, nullptr);
  const bool walkOk = this->WalkFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  this->ExitFBO = makeFBO({ this->ExitTriTexture }, this->DepthTexture);
  const bool exitOk = this->ExitFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  state->PopFramebufferBindings();
  this->Size[0] = w;
  this->Size[1] = h;
  return entryOk && walkOk && exitOk;
}

void PeelTargets::ReleaseScreenTargets(vtkWindow* window)
{
  for (auto* t : { &this->EntryTexture, &this->DepthTexture, &this->AccumTexture,
         &this->ExitTexture, &this->ExitTriTexture })
  {
    if (*t)
    {
      (*t)->ReleaseGraphicsResources(window);
    }
    *t = nullptr;
  }
  for (auto* f : { &this->EntryFBO, &this->WalkFBO, &this->ExitFBO })
  {
    if (*f)
    {
      (*f)->ReleaseGraphicsResources(window);
    }
    *f = nullptr;
  }
  this->Size[0] = this->Size[1] = 0;
}

void PeelTargets::Release(vtkWindow* window)
{
  this->ReleaseScreenTargets(window);
  if (this->VAO)
  {
    this->VAO->ReleaseGraphicsResources();
  }
  this->VAO = nullptr;
  if (this->Query && window)
  {
    glDeleteQueries(1, &this->Query);
  }
  if (this->StepCapQuery && window)
  {
    glDeleteQueries(1, &this->StepCapQuery);
  }
  this->Query = this->StepCapQuery = 0;
}

void PeelTargets::ClearExits()
{
  float far = -3.0e38f;
  GLint exitClear[4] = { 0, -1, 0, 0 };
  std::memcpy(&exitClear[0], &far, sizeof(float));
  glClearBufferiv(GL_COLOR, 1, exitClear);
}

bool CompositeImage(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
  vtkTextureObject* image, ProgramCache& programs, const int viewport[4])
{
  vtkOpenGLState* state = window->GetState();
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  vtkShaderProgram* composite = programs.Ready(window, ShaderVariant(), ShaderPass::Composite);
  if (!composite)
  {
    return false;
  }
  vao->Bind();
  image->Activate();
  composite->SetUniformi("in_image", image->GetTextureUnit());
  const float origin[2] = { static_cast<float>(viewport[0]), static_cast<float>(viewport[1]) };
  composite->SetUniform2f("in_origin", origin);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  image->Deactivate();
  vao->Release();
  return true;
}

vtkShaderProgram* BrickPasses::Ready(ShaderPass p, const char* what)
{
  vtkShaderProgram* program = this->Sources.Programs->Ready(this->Window, this->Sources.Scene, p);
  if (!program)
  {
    this->Error = std::string("the ") + what + " shader did not compile";
  }
  return program;
}

void BrickPasses::BindMesh(vtkShaderProgram* program, const DrawnBrick& br, const BrickView& view)
{
  std::pair<const char*, const TextureBuffer*> buffers[] = { { "in_points", &br.GPU.Points },
    { "in_triangles", &br.GPU.Triangles }, { "in_triangleCell", &br.GPU.TriangleCells },
    { "in_cells", &br.GPU.Cells }, { "in_pointValues", &br.GPU.PointValues },
    { "in_cellValues", &br.GPU.CellValues }, { "in_interior", &br.GPU.Interior },
    { "in_cellPoints", &br.GPU.CellPoints }, { "in_cellPointIds", &br.GPU.CellPointIds },
    { "in_cellEdges", &br.GPU.CellEdges }, { "in_colorMap", &this->ColorMap },
    { "in_opacityMap", &this->OpacityMap }, { "in_boundary", &br.GPU.Boundary } };
  for (auto& b : buffers)
  {
    if (b.second->Texture && program->IsUniformUsed(b.first))
    {
      b.second->Texture->Activate();
      program->SetUniformi(b.first, b.second->Texture->GetTextureUnit());
    }
  }
  const FrameUniforms& u = this->Uniforms;
  program->SetUniform3f("in_eye", view.Eye);
  program->SetUniform3f("in_boxMin", view.BoxMin);
  program->SetUniform3f("in_boxMax", view.BoxMax);
  program->SetUniformf("in_boxSlack", view.BoxSlack);
  program->SetUniform3f("in_forward", u.Forward);
  program->SetUniform3f("in_right", u.Right);
  program->SetUniform3f("in_up", u.Up);
  program->SetUniform2f("in_tan", u.Tan);
  program->SetUniform2f("in_size", u.Size);
}

void BrickPasses::UnbindMesh(const DrawnBrick& br)
{
  for (const TextureBuffer* b : br.GPU.Buffers())
  {
    if (b->Texture)
    {
      b->Texture->Deactivate();
    }
  }
  this->ColorMap.Texture->Deactivate();
  if (this->OpacityMap.Texture)
  {
    this->OpacityMap.Texture->Deactivate();
  }
}

void BrickPasses::DrawEntries(
  vtkShaderProgram* program, const DrawnBrick& br, const BrickView& view, bool exits, bool caps)
{
  // Rays enter through triangles facing the eye (outward normal against the ray) and
  // leave through the others: the rasterizer culls the rest, as the shaders would.
  vtkOpenGLState* state = this->Window->GetState();
  state->vtkglEnable(GL_CULL_FACE);
  state->vtkglCullFace(exits ? GL_FRONT : GL_BACK);
  br.GPU.EntryCorners.Buffer->Bind();
  // Group 0 (the boundary triangles) always, the caps of box face f (group f + 1,
  // [end[f], end[f + 1])) only where the eye lies in front of it; each run of drawn
  // groups in one draw. Exits are boundary triangles only (a shell has group 0 only;
  // a walk mesh drawn structured has caps too).
  const int* end = br.GPU.EntryGroupEnd;
  if (exits)
  {
    caps = false;
  }
  auto draw = [&](int first, int last)
  {
    if (last > first)
    {
      program->SetUniformi("in_firstEntry", first);
      glDrawElements(GL_TRIANGLES, 3 * (last - first), GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(3 * sizeof(unsigned int) * static_cast<std::size_t>(first)));
    }
  };
  int runBegin = 0;
  for (int f = 0; f < 6; ++f)
  {
    if (!(caps && (view.CapFaces >> f & 1)))
    {
      draw(runBegin, end[f]);
      runBegin = end[f + 1];
    }
  }
  draw(runBegin, end[6]);
  br.GPU.EntryCorners.Buffer->Release();
  state->vtkglDisable(GL_CULL_FACE);
}

// The ray pass: one full-screen triangle (scissored), the walk or the march from
// this peel's entries, or the box march from the brick's CellBox.
bool BrickPasses::DrawRays(ShaderPass pass, bool fromEntries, const DrawnBrick& br,
  const BrickView& view, const std::vector<int>& eyeCells)
{
  PeelTargets& t = this->Targets;
  vtkOpenGLState* state = this->Window->GetState();
  t.WalkFBO->Bind();
  t.WalkFBO->ActivateDrawBuffers(2);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  // Under: each pass adds what the rays see behind the accumulation so far.
  state->vtkglBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
  vtkShaderProgram* walk = this->Ready(pass, "walk");
  if (!walk)
  {
    return false;
  }
  this->BindMesh(walk, br, view);
  if (!fromEntries)
  {
    walk->SetUniform3f("in_boxMin", view.CellBoxMin);
    walk->SetUniform3f("in_boxMax", view.CellBoxMax);
    walk->SetUniformi("in_wallFaces", br.Geometry.Contact.WallFaces);
  }
  if (fromEntries)
  {
    t.EntryTexture->Activate();
    walk->SetUniformi("in_entry", t.EntryTexture->GetTextureUnit());
  }
  if (fromEntries && br.Class != hv::BrickClass::Unstructured)
  {
    t.ExitTriTexture->Activate();
    walk->SetUniformi("in_exitTri", t.ExitTriTexture->GetTextureUnit());
  }
  if (br.Class == hv::BrickClass::Structured && br.GPU.Volume.Texture)
  {
    br.GPU.Volume.Texture->Activate();
    walk->SetUniformi("in_volume", br.GPU.Volume.Texture->GetTextureUnit());
    walk->SetUniform3f("in_volumeOrigin", br.GPU.Volume.Origin);
    walk->SetUniform3f("in_volumeSpacing", br.GPU.Volume.Spacing);
    walk->SetUniform3f("in_volumeDims", br.GPU.Volume.Dims);
    walk->SetUniform2f("in_volumeRange", br.GPU.Volume.Range);
  }
  const FrameUniforms& u = this->Uniforms;
  walk->SetUniformi("in_colorMapSize", u.ColorMapNodes);
  walk->SetUniformi("in_opacityMapSize", u.OpacityMapNodes);
  if (u.BrushCount > 0)
  {
    walk->SetUniform4fv("in_brushes", u.BrushCount, u.Brushes);
  }
  walk->SetUniformi("in_brushCount", u.BrushCount);
  walk->SetUniformi("in_brushAnd", u.BrushAnd);
  walk->SetUniformf("in_ll", u.MeanValueSpacing);
  walk->SetUniformf("in_lc", u.LinearSpacing);
  walk->SetUniform2f("in_window", u.Window);
  walk->SetUniformf("in_focusOpacity", u.FocusOpacity);
  walk->SetUniformf("in_contextOpacity", u.ContextOpacity);
  walk->SetUniformf("in_contextLuminance", u.ContextLuminance);
  walk->SetUniform3f("in_boundaryColor", u.BoundaryColor);
  walk->SetUniformf("in_unitDistance", u.UnitDistance);
  walk->SetUniformi("in_maxSteps", u.MaxSteps);
  walk->SetUniformi("in_one", 1);
  walk->SetUniformi("in_insideMesh", br.Geometry.Clip && br.Geometry.Contact.Inside ? 1 : 0);
  walk->SetUniformi("in_eyeCellCount", static_cast<int>(eyeCells.size()));
  if (!eyeCells.empty())
  {
    walk->SetUniform1iv("in_eyeCells", static_cast<int>(eyeCells.size()), eyeCells.data());
  }
  glDrawArrays(GL_TRIANGLES, 0, 3);
  if (fromEntries)
  {
    t.EntryTexture->Deactivate();
  }
  if (fromEntries && br.Class != hv::BrickClass::Unstructured)
  {
    t.ExitTriTexture->Deactivate();
  }
  if (br.Class == hv::BrickClass::Structured && br.GPU.Volume.Texture)
  {
    br.GPU.Volume.Texture->Deactivate();
  }
  this->UnbindMesh(br);
  return true;
}

bool BrickPasses::BoxMarch(const DrawnBrick& br, const BrickView& view)
{
  const ShaderPass pass =
    br.Class == hv::BrickClass::Structured && br.GPU.Volume.Texture ? ShaderPass::BoxMarch : ShaderPass::EmptyBox;
  return this->DrawRays(pass, false, br, view);
}

bool BrickPasses::Peel(const DrawnBrick& br, const BrickView& view, bool onePeel, int maxPeels,
  int& peels, const std::vector<int>& eyeCells)
{
  PeelTargets& t = this->Targets;
  vtkOpenGLState* state = this->Window->GetState();
  // Each brick peels from its own front: reset the previous exits.
  t.WalkFBO->Bind();
  t.WalkFBO->ActivateDrawBuffers(2);
  PeelTargets::ClearExits();
  // Unstructured kD bricks enter at their caps first (hvEntryFS.glsl HV_RANK_BY_BOX);
  // structured and empty bricks peel through the boundary of their cells.
  const ShaderPass entryPass =
    br.Class == hv::BrickClass::Unstructured && br.Geometry.Clip ? ShaderPass::RankedEntry : ShaderPass::Entry;
  const ShaderPass raysPass = br.Class == hv::BrickClass::Unstructured
    ? ShaderPass::Walk
    : (br.Class == hv::BrickClass::Structured && br.GPU.Volume.Texture ? ShaderPass::March : ShaderPass::Empty);
  const GLint none[4] = { -1, 0, 0, 0 };
  const GLfloat one = 1.0f;
  for (int peel = 0; peel < maxPeels; ++peel)
  {
    // Entry: the nearest entering boundary triangle behind the previous exit; none
    // in the first peel from the eye (every ray starts in the eye's cell).
    const bool fromEye = peel == 0 && !eyeCells.empty();
    if (fromEye)
    {
      t.EntryFBO->Bind();
      t.EntryFBO->ActivateDrawBuffers(1);
      glClearBufferiv(GL_COLOR, 0, none);
    }
    else
    {
      t.EntryFBO->Bind();
      t.EntryFBO->ActivateDrawBuffers(1);
      state->vtkglDepthMask(GL_TRUE);
      glClearBufferiv(GL_COLOR, 0, none);
      glClearBufferfv(GL_DEPTH, 0, &one);
      state->vtkglEnable(GL_DEPTH_TEST);
      state->vtkglDepthFunc(GL_LESS);
      state->vtkglDisable(GL_BLEND);
      vtkShaderProgram* entry = this->Ready(entryPass, "entry");
      if (!entry)
      {
        return false;
      }
      this->BindMesh(entry, br, view);
      entry->SetUniformMatrix4x4("in_mcdc", const_cast<float*>(view.MCDC));
      t.ExitTexture->Activate();
      entry->SetUniformi("in_exit", t.ExitTexture->GetTextureUnit());
      // One peel (the interactive preset, the paper's): no query, no wait; the parts of
      // a brick behind its first mesh exit are skipped. The first peel needs no query
      // either: a brick in view with no entry costs a walk pass that discards.
      const bool query = !onePeel && peel > 0;
      if (query)
      {
        glBeginQuery(GL_ANY_SAMPLES_PASSED, t.Query);
      }
      // Rays enter the box once: at the caps only in the first peel. Later peels go on
      // inside the box (caps lie behind them or face away); a ray that left the mesh
      // before reaching the box re-enters at the boundary of a straddling cell (in
      // group 0), from where the walk is clipped to the box as from a cap.
      this->DrawEntries(entry, br, view, false, peel == 0 && br.Class == hv::BrickClass::Unstructured);
      t.ExitTexture->Deactivate();
      this->UnbindMesh(br);
      if (query)
      {
        glEndQuery(GL_ANY_SAMPLES_PASSED);
        GLuint any = 0;
        glGetQueryObjectuiv(t.Query, GL_QUERY_RESULT, &any);
        if (!any)
        {
          break;
        }
      }
    }

    if (br.Class != hv::BrickClass::Unstructured)
    {
      // Structured and empty bricks: the exit, the nearest leaving boundary triangle
      // behind this peel's entry.
      t.ExitFBO->Bind();
      t.ExitFBO->ActivateDrawBuffers(1);
      glClearBufferiv(GL_COLOR, 0, none);
      glClearBufferfv(GL_DEPTH, 0, &one);
      vtkShaderProgram* exitProgram = this->Ready(ShaderPass::Exit, "exit");
      if (!exitProgram)
      {
        return false;
      }
      this->BindMesh(exitProgram, br, view);
      exitProgram->SetUniformMatrix4x4("in_mcdc", const_cast<float*>(view.MCDC));
      t.EntryTexture->Activate();
      exitProgram->SetUniformi("in_entry", t.EntryTexture->GetTextureUnit());
      this->DrawEntries(exitProgram, br, view, true, false);
      t.EntryTexture->Deactivate();
      this->UnbindMesh(br);
    }

    // Walk (or march): one ray per pixel from its entry triangle, blended under the
    // peels before.
    if (!this->DrawRays(raysPass, true, br, view, fromEye ? eyeCells : std::vector<int>()))
    {
      return false;
    }
    ++peels;
    if (onePeel)
    {
      break;
    }
    // Another peel only if some ray of this brick goes on (hvPendingFS.glsl).
    bool goesOn = false;
    if (!this->PeelTest(fromEye, false, goesOn))
    {
      return false;
    }
    if (!goesOn)
    {
      break;
    }
    if (peel + 1 == maxPeels && !this->PeelCapWarned)
    {
      // The cap bounds a render of a mesh that folds back on itself along rays more
      // often than that (or a walk that never ends): its rays stop here. Once per
      // render (the passes of one render), not per brick.
      this->PeelCapWarned = true;
      vtkGenericWarningMacro("HybridVolume: rays still go on after "
        << maxPeels
        << " depth peels of a brick (MaximumNumberOfPeels): the image misses "
           "what lies behind");
    }
  }
  // A walk that reached its step cap marks its ray's exit record, which stays until
  // the next brick. One more peel test finds it: an occlusion query over the brick's
  // scissor rectangle, one texel read per pixel, where GL 3.3 core has no atomic
  // counters or storage buffers and a readback of the exits would copy them all. Its
  // result is read when the next brick asks again or when the frame ends (Finish),
  // so that it adds no wait to single-peel frames, which have no other query. None
  // once the render has warned.
  if (raysPass == ShaderPass::Walk)
  {
    this->Finish(); // the brick before's
    bool ignored = false;
    if (!this->StepCapWarned && !this->PeelTest(false, true, ignored))
    {
      return false;
    }
    this->StepCapPending = !this->StepCapWarned;
  }
  return true;
}

void BrickPasses::Finish()
{
  if (!this->StepCapPending)
  {
    return;
  }
  this->StepCapPending = false;
  GLuint capped = 0;
  glGetQueryObjectuiv(this->Targets.StepCapQuery, GL_QUERY_RESULT, &capped);
  if (capped && !this->StepCapWarned)
  {
    this->StepCapWarned = true;
    vtkGenericWarningMacro("HybridVolume: ray walks reached their cap of "
      << this->Uniforms.MaxSteps
      << " cell steps in a brick (8 per cell of the largest brick, plus 16): the mesh's "
         "neighbour links lead round a cycle of cells (overlapping or folded cells); "
         "those rays end there");
  }
}

bool BrickPasses::PeelTest(bool fromEye, bool stepCap, bool& any)
{
  PeelTargets& t = this->Targets;
  vtkOpenGLState* state = this->Window->GetState();
  vtkShaderProgram* pending = this->Ready(ShaderPass::PeelTest, "peel test");
  if (!pending)
  {
    return false;
  }
  t.ExitFBO->Bind();
  t.ExitFBO->ActivateDrawBuffers(1);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  t.EntryTexture->Activate();
  t.ExitTexture->Activate();
  pending->SetUniformi("in_entry", t.EntryTexture->GetTextureUnit());
  pending->SetUniformi("in_exit", t.ExitTexture->GetTextureUnit());
  pending->SetUniformi("in_fromEye", fromEye ? 1 : 0);
  pending->SetUniformi("in_stepCapTest", stepCap ? 1 : 0);
  glBeginQuery(GL_ANY_SAMPLES_PASSED, stepCap ? t.StepCapQuery : t.Query);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEndQuery(GL_ANY_SAMPLES_PASSED);
  t.EntryTexture->Deactivate();
  t.ExitTexture->Deactivate();
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  any = false;
  if (!stepCap) // Finish reads the step cap's
  {
    GLuint result = 0;
    glGetQueryObjectuiv(t.Query, GL_QUERY_RESULT, &result);
    any = result != 0;
  }
  return true;
}
}
