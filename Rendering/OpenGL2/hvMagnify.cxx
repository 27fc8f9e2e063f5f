// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMagnify.h"
#include "hvBrickPasses.h"
#include "hvBrickView.h"
#include "hvOpenGL.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <cstddef>

namespace hv
{
bool Magnifier::Ensure(vtkOpenGLRenderWindow* window, int w, int h, int rw, int rh)
{
  if (this->ImageFBO && this->Size[0] == w && this->Size[1] == h && this->Size[2] == rw &&
    this->Size[3] == rh)
  {
    return true;
  }
  this->Release(window);
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  bool ok = true;
  // Float RGBA for the image, RG for the crossings and their extremes.
  auto make = [&](vtkSmartPointer<vtkTextureObject>& texture,
                vtkSmartPointer<vtkOpenGLFramebufferObject>& fbo, int tw, int th,
                vtkSmartPointer<vtkTextureObject>* extremes)
  {
    texture = extremes
      ? MakeScreenTexture(window, tw, th, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT)
      : MakeScreenTexture(window, tw, th, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
    fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    fbo->SetContext(window);
    fbo->Bind();
    fbo->AddColorAttachment(0, texture);
    if (extremes)
    {
      *extremes = MakeScreenTexture(window, tw, th, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT);
      fbo->AddColorAttachment(1, *extremes);
    }
    fbo->ActivateDrawBuffers(extremes ? 2 : 1);
    ok = ok && fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  };
  make(this->Image, this->ImageFBO, w, h, nullptr);
  make(this->Crossings, this->CrossingsFBO, w, h, &this->Extremes);
  make(this->TexelCrossings, this->TexelCrossingsFBO, rw, rh, &this->TexelExtremes);
  state->PopFramebufferBindings();
  const int size[4] = { w, h, rw, rh };
  std::copy(size, size + 4, this->Size);
  return ok;
}

void Magnifier::Release(vtkWindow* window)
{
  for (auto* t : { &this->Image, &this->Crossings, &this->TexelCrossings, &this->Extremes,
         &this->TexelExtremes })
  {
    if (*t)
    {
      (*t)->ReleaseGraphicsResources(window);
    }
    *t = nullptr;
  }
  for (auto* f : { &this->ImageFBO, &this->CrossingsFBO, &this->TexelCrossingsFBO })
  {
    if (*f)
    {
      (*f)->ReleaseGraphicsResources(window);
    }
    *f = nullptr;
  }
  std::fill(this->Size, this->Size + 4, 0);
}

bool Magnifier::CountCrossings(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
  ProgramCache& programs, const std::vector<const GPUBrick*>& bricks, const glm::dvec3& eye,
  vtkMatrix4x4* wcdc, Counting counting, std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  vtkShaderProgram* program = nullptr;
  if (counting != Everywhere)
  {
    program = programs.Ready(window, ShaderVariant(), ShaderPass::Crossing);
    if (!program)
    {
      error = "the crossing shader did not compile";
      return false;
    }
  }
  // Each fragment adds one crossing. For the coverage alone the triangles facing the
  // eye suffice (every ray into the mesh enters by one), at full resolution.
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  state->vtkglDisable(GL_SCISSOR_TEST);
  if (counting == Coverage)
  {
    state->vtkglEnable(GL_CULL_FACE);
    state->vtkglCullFace(GL_BACK);
  }
  else
  {
    state->vtkglDisable(GL_CULL_FACE);
  }
  glEnable(GL_DEPTH_CLAMP);
  vao->Bind();
  this->LastCounting = counting;
  // Each brick's boundary triangles: those it owns come first (hvBrickResources.h
  // BoundaryCorners), then those a neighbour owns.
  enum Triangles
  {
    Own,
    Shared,
    All
  };
  auto drawBricks = [&](Triangles which)
  {
    for (const GPUBrick* brick : bricks)
    {
      const BrickResources* br = &brick->GPU;
      const int first = which == Shared ? br->OwnBoundaryTriangleCount : 0;
      const int count =
        (which == Own ? br->OwnBoundaryTriangleCount : br->BoundaryTriangleCount) - first;
      if (!br->BoundaryCorners.Buffer || !br->Points.Texture || count <= 0)
      {
        continue;
      }
      const BrickView view = MakeBrickView(*brick->Geometry, eye, wcdc);
      br->Points.Texture->Activate();
      program->SetUniformi("in_points", br->Points.Texture->GetTextureUnit());
      program->SetUniformMatrix4x4("in_mcdc", const_cast<float*>(view.MCDC));
      program->SetUniform3f("in_eye", view.Eye);
      br->BoundaryCorners.Buffer->Bind();
      glDrawElements(GL_TRIANGLES, 3 * count, GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(3 * sizeof(unsigned int) * static_cast<std::size_t>(first)));
      br->BoundaryCorners.Buffer->Release();
      br->Points.Texture->Deactivate();
    }
  };
  // Level 0: the pixels (w x h), level 1: the texels (rw x rh). Attachment 0 adds
  // the crossings and their |n.v|, attachment 1 keeps the minimum of each channel:
  // one pass where each draw buffer has its own blend equation (OpenGL 4.0), else
  // one pass per attachment.
  int major = 0, minor = 0;
  window->GetOpenGLVersion(major, minor);
  const bool blendPerBuffer = major >= 4;
  const bool extremes = counting == Layers;
  // A draw that feeds one attachment gives the other its blend's identity (0 under
  // ADD, 3e38 under MIN), so that no colour mask or draw buffer changes per
  // attachment (vtkOpenGLState's cache checks those of attachment 0).
  auto outputs = [&](int which, float idleCounts, float idleExtremes)
  {
    program->SetUniformi("in_outputs", which);
    program->SetUniformf("in_idleCounts", idleCounts);
    program->SetUniformf("in_idleExtremes", idleExtremes);
  };
  vtkOpenGLFramebufferObject* targets[2] = { this->CrossingsFBO, this->TexelCrossingsFBO };
  for (int level = 0; level < 2; ++level)
  {
    const bool draw = counting == Layers || (counting == Coverage && level == 0);
    targets[level]->Bind();
    // Both attachments, set directly: ActivateDrawBuffers goes through VTK's state
    // cache, which left the texels' second draw buffer at GL_NONE here.
    const GLenum buffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
    glDrawBuffers(2, buffers);
    state->vtkglViewport(0, 0, this->Size[2 * level], this->Size[2 * level + 1]);
    const GLfloat clear[4] = { draw ? 0.0f : 1.0f, 0.0f, 0.0f, 0.0f };
    const GLfloat none[4] = { 3.0e38f, 3.0e38f, 0.0f, 0.0f };
    glClearBufferfv(GL_COLOR, 0, clear);
    glClearBufferfv(GL_COLOR, 1, none);
    if (!draw)
    {
      continue;
    }
    // Layers count each crossing once, so each brick draws the triangles it owns. The
    // coverage, which needs no extremes, takes all a brick holds (the owner may lie
    // outside the view frustum), and so do the extremes (MIN keeps one of a triangle
    // drawn twice).
    if (extremes && blendPerBuffer)
    {
      glBlendEquationi(1, GL_MIN);
      outputs(3, 0.0f, 0.0f);
      drawBricks(Own);
      outputs(2, 0.0f, 0.0f);
      drawBricks(Shared);
    }
    else
    {
      outputs(1, 0.0f, 0.0f);
      drawBricks(extremes ? Own : All);
      if (extremes)
      {
        glBlendEquation(GL_MIN);
        outputs(2, 3.0e38f, 0.0f);
        drawBricks(All);
      }
    }
    // One equation for all draw buffers again, as vtkOpenGLState tracks it.
    glBlendEquation(GL_FUNC_ADD);
    state->ResetGLBlendEquationState();
  }
  vao->Release();
  glDisable(GL_DEPTH_CLAMP);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE);
  return true;
}

bool Magnifier::Magnify(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
  ProgramCache& programs, vtkTextureObject* accumulation, int scale, const BoundaryOptics& boundary,
  std::string& error)
{
  vtkShaderProgram* program = programs.Ready(window, ShaderVariant(), ShaderPass::Magnify);
  if (!program)
  {
    error = "the magnification shader did not compile";
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  this->ImageFBO->Bind();
  this->ImageFBO->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
  vao->Bind();
  accumulation->Activate();
  this->TexelCrossings->Activate();
  this->Crossings->Activate();
  this->TexelExtremes->Activate();
  this->Extremes->Activate();
  program->SetUniformi("in_image", accumulation->GetTextureUnit());
  program->SetUniformi("in_texelCrossings", this->TexelCrossings->GetTextureUnit());
  program->SetUniformi("in_crossings", this->Crossings->GetTextureUnit());
  program->SetUniformi("in_texelExtremes", this->TexelExtremes->GetTextureUnit());
  program->SetUniformi("in_extremes", this->Extremes->GetTextureUnit());
  program->SetUniformi("in_scale", scale);
  program->SetUniformi("in_matchCrossings", this->LastCounting == Layers ? 1 : 0);
  program->SetUniformi("in_boundary", this->LastCounting == Layers ? boundary.Mode : 0);
  program->SetUniformf("in_boundaryOpacity", boundary.Opacity);
  program->SetUniform3f("in_boundaryColor", boundary.Color);
  program->SetUniformi("in_lastComposited", boundary.LastComposited ? 1 : 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  this->Extremes->Deactivate();
  this->TexelExtremes->Deactivate();
  this->Crossings->Deactivate();
  this->TexelCrossings->Deactivate();
  accumulation->Deactivate();
  vao->Release();
  return true;
}
}
