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
  // Float RGBA for the image and the crossings (with depth for their extremes).
  auto make = [&](vtkSmartPointer<vtkTextureObject>& texture,
                vtkSmartPointer<vtkOpenGLFramebufferObject>& fbo, int tw, int th,
                vtkSmartPointer<vtkTextureObject>* depth)
  {
    texture = MakeScreenTexture(window, tw, th, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
    fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    fbo->SetContext(window);
    fbo->Bind();
    fbo->AddColorAttachment(0, texture);
    if (depth)
    {
      *depth = vtkSmartPointer<vtkTextureObject>::New();
      (*depth)->SetContext(window);
      (*depth)->AllocateDepth(tw, th, vtkTextureObject::Float32);
      fbo->AddDepthAttachment(*depth);
    }
    fbo->ActivateDrawBuffers(1);
    ok = ok && fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  };
  make(this->Image, this->ImageFBO, w, h, nullptr);
  make(this->Crossings, this->CrossingsFBO, w, h, &this->Depth);
  make(this->TexelCrossings, this->TexelCrossingsFBO, rw, rh, &this->TexelDepth);
  state->PopFramebufferBindings();
  const int size[4] = { w, h, rw, rh };
  std::copy(size, size + 4, this->Size);
  return ok;
}

void Magnifier::Release(vtkWindow* window)
{
  for (auto* t : { &this->Image, &this->Crossings, &this->TexelCrossings, &this->Depth,
         &this->TexelDepth })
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
  const std::string& vs, const std::string& fs, const std::vector<GPUBrick*>& bricks,
  const glm::dvec3& eye, vtkMatrix4x4* wcdc, Counting counting, std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  vtkShaderProgram* program = nullptr;
  if (counting != Everywhere)
  {
    program = window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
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
  auto drawBricks = [&](bool own)
  {
    for (GPUBrick* br : bricks)
    {
      const int count = own ? br->OwnBoundaryTriangleCount : br->BoundaryTriangleCount;
      if (!br->BoundaryCorners || !br->Points.Texture || count == 0)
      {
        continue;
      }
      const BrickView view = MakeBrickView(*br, eye, wcdc);
      br->Points.Texture->Activate();
      program->SetUniformi("in_points", br->Points.Texture->GetTextureUnit());
      program->SetUniformMatrix4x4("in_mcdc", const_cast<float*>(view.MCDC));
      program->SetUniform3f("in_eye", view.Eye);
      br->BoundaryCorners->Bind();
      glDrawElements(GL_TRIANGLES, 3 * count, GL_UNSIGNED_INT, nullptr);
      br->BoundaryCorners->Release();
      br->Points.Texture->Deactivate();
    }
  };
  // Level 0: the pixels (w x h), level 1: the texels (rw x rh).
  vtkOpenGLFramebufferObject* targets[2] = { this->CrossingsFBO, this->TexelCrossingsFBO };
  for (int level = 0; level < 2; ++level)
  {
    const bool draw = counting == Layers || (counting == Coverage && level == 0);
    targets[level]->Bind();
    targets[level]->ActivateDrawBuffers(1);
    state->vtkglViewport(0, 0, this->Size[2 * level], this->Size[2 * level + 1]);
    const GLfloat clear[4] = { draw ? 0.0f : 1.0f, 0.0f, 0.0f, 0.0f };
    glClearBufferfv(GL_COLOR, 0, clear);
    if (!draw)
    {
      continue;
    }
    // Counts and sums (red, green): Layers count each crossing once, so each brick
    // draws the triangles it owns. The coverage takes all a brick holds (its owner
    // may lie outside the view frustum).
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE);
    drawBricks(counting == Layers);
    if (counting == Layers)
    {
      // The |n.v| of the nearest crossing (blue) and of the farthest (alpha), by
      // depth tests over every triangle the bricks hold (one drawn twice has one depth).
      state->vtkglDisable(GL_BLEND);
      state->vtkglEnable(GL_DEPTH_TEST);
      state->vtkglDepthMask(GL_TRUE);
      for (int extreme = 0; extreme < 2; ++extreme)
      {
        const GLfloat depth = extreme == 0 ? 1.0f : 0.0f;
        glClearBufferfv(GL_DEPTH, 0, &depth);
        state->vtkglDepthFunc(extreme == 0 ? GL_LESS : GL_GREATER);
        state->vtkglColorMask(GL_FALSE, GL_FALSE, extreme == 0, extreme == 1);
        drawBricks(false);
      }
      state->vtkglDepthFunc(GL_LEQUAL);
      state->vtkglDisable(GL_DEPTH_TEST);
      state->vtkglEnable(GL_BLEND);
    }
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  vao->Release();
  glDisable(GL_DEPTH_CLAMP);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE);
  return true;
}

bool Magnifier::Magnify(vtkOpenGLRenderWindow* window, vtkOpenGLVertexArrayObject* vao,
  const std::string& vs, const std::string& fs, vtkTextureObject* accumulation, int scale,
  const BoundaryOptics& boundary, std::string& error)
{
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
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
  program->SetUniformi("in_image", accumulation->GetTextureUnit());
  program->SetUniformi("in_texelCrossings", this->TexelCrossings->GetTextureUnit());
  program->SetUniformi("in_crossings", this->Crossings->GetTextureUnit());
  program->SetUniformi("in_scale", scale);
  program->SetUniformi("in_matchCrossings", this->LastCounting == Layers ? 1 : 0);
  program->SetUniformi("in_boundary", this->LastCounting == Layers ? boundary.Mode : 0);
  program->SetUniformf("in_boundaryOpacity", boundary.Opacity);
  program->SetUniform3f("in_boundaryColor", boundary.Color);
  program->SetUniformi("in_lastComposited", boundary.LastComposited ? 1 : 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  this->Crossings->Deactivate();
  this->TexelCrossings->Deactivate();
  accumulation->Deactivate();
  vao->Release();
  return true;
}
}
