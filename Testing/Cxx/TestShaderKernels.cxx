// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The GLSL kernels against the C++ core they mirror, on the GPU at hand (llvmpipe
// under Xvfb in the tests): the interpolation inside cells (mean value and
// isoparametric, hvCellFS / hvMeanValueFS / hvIsoparametricFS) on the cells of
// Testing/Numerics (hvTestUtil.h, plain and warped), and the per-segment
// emission-absorption compositing (hvOpticsFS Segment) for each optical model and
// DOI source. Each kernel runs in a full-screen triangle into a float framebuffer,
// one query per pixel, its inputs in texture buffers; the fragment mains below only
// call the libraries, which hv::ComposeFragment joins in as the passes' programs
// are composed (same tags, same generated defines). The C++ side runs the float
// path of Filters/Core (hv::Weights<float>), which does what the shader does
// operation for operation, and the double optics of hvOptics.h.
#include "hvGPUMesh.h"
#include "hvInterpolation.h"
#include "hvOpenGL.h"
#include "hvOptics.h"
#include "hvProgramCache.h"
#include "hvRayMesh.h"
#include "hvTestDisplay.h"
#include "hvTestUtil.h"

#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace
{
// The interpolation kernel: the (scalar, doi) of query q's cell at its brick-local
// point, through InteriorValues (LoadCell, then the scheme of HV_SCHEME).
const char* InterpolationMain = R"(//VTK::System::Dec
//HV::Extensions
//HV::Defines
uniform samplerBuffer in_queries; // (brick-local x, cell) per query
uniform int in_queryCount;
uniform int in_width;
layout(location = 0) out vec4 fragOutput0;
//HV::Ray::Dec
//HV::Optics::Dec
//HV::Interpolation::Dec
void main()
{
  int q = int(gl_FragCoord.y) * in_width + int(gl_FragCoord.x);
  if (q >= in_queryCount)
  {
    fragOutput0 = vec4(0.0);
    return;
  }
  vec4 query = texelFetch(in_queries, q);
  int cell = int(query.w);
  ivec4 header = texelFetch(in_cells, cell);
  LoadCell(header);
  fragOutput0 = vec4(InteriorValues(cell, header, query.xyz), 0.0, 1.0);
}
)";

// The optics kernel: three consecutive cell segments of one ray, composited front to
// back from a clear ray (Segment: sub-samples every in_lc, Optics, Composite).
const char* OpticsMain = R"(//VTK::System::Dec
//HV::Extensions
//HV::Defines
uniform samplerBuffer in_knots; // 4 knots (t, scalar, doi, 0) per query
uniform int in_queryCount;
uniform int in_width;
layout(location = 0) out vec4 fragOutput0;
//HV::Ray::Dec
//HV::Optics::Dec
void main()
{
  int q = int(gl_FragCoord.y) * in_width + int(gl_FragCoord.x);
  if (q >= in_queryCount)
  {
    fragOutput0 = vec4(0.0);
    return;
  }
  g_acc = vec4(0.0);
  for (int k = 0; k < 3; ++k)
  {
    vec4 a = texelFetch(in_knots, 4 * q + k), b = texelFetch(in_knots, 4 * q + k + 1);
    Segment(a.x, a.yz, b.x, b.yz);
  }
  fragOutput0 = g_acc;
}
)";

constexpr int Width = 64;

// A texture buffer from a flat array (what hvBrickUpload does for a brick).
struct Buffer
{
  vtkSmartPointer<vtkOpenGLBufferObject> Object = vtkSmartPointer<vtkOpenGLBufferObject>::New();
  vtkSmartPointer<vtkTextureObject> Texture = vtkSmartPointer<vtkTextureObject>::New();
  template <typename T>
  bool Upload(vtkOpenGLRenderWindow* window, std::vector<T> data, int components, int vtkType,
    unsigned int internalFormat)
  {
    if (data.empty())
    {
      data.assign(components, T(0)); // an empty buffer cannot back a texture
    }
    this->Texture->SetContext(window);
    this->Texture->SetInternalFormat(internalFormat);
    return this->Object->Upload(data, vtkOpenGLBufferObject::TextureBuffer) &&
      this->Texture->CreateTextureBuffer(
        static_cast<unsigned int>(data.size() / components), components, vtkType, this->Object);
  }
  void Release(vtkWindow* window)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Object->ReleaseGraphicsResources();
  }
};

// Draws fragment source fs (composed) over Width x rows pixels into a float target
// and returns its RGBA; textures are bound to the named samplers, ints set.
bool RunKernel(vtkOpenGLRenderWindow* window, const std::string& fs, int queries,
  const std::map<std::string, Buffer*>& buffers, const std::map<std::string, int>& ints,
  const std::map<std::string, float>& floats, std::vector<float>& rgba)
{
  const int rows = (queries + Width - 1) / Width;
  vtkOpenGLState* state = window->GetState();
  vtkNew<vtkTextureObject> target;
  target->SetContext(window);
  target->SetInternalFormat(GL_RGBA32F);
  target->SetFormat(GL_RGBA);
  target->SetDataType(GL_FLOAT);
  target->Allocate2D(Width, rows, 4, VTK_FLOAT);
  vtkNew<vtkOpenGLFramebufferObject> fbo;
  state->PushFramebufferBindings();
  fbo->SetContext(window);
  fbo->Bind();
  fbo->AddColorAttachment(0, target);
  fbo->ActivateDrawBuffers(1);
  bool ok = fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
  const std::string vs = hv::QuadVertexSource();
  vtkShaderProgram* program =
    ok ? window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "") : nullptr;
  if (program)
  {
    vtkNew<vtkOpenGLVertexArrayObject> vao;
    vao->Bind();
    for (const auto& b : buffers)
    {
      b.second->Texture->Activate();
      program->SetUniformi(b.first.c_str(), b.second->Texture->GetTextureUnit());
    }
    for (const auto& i : ints)
    {
      program->SetUniformi(i.first.c_str(), i.second);
    }
    for (const auto& f : floats)
    {
      program->SetUniformf(f.first.c_str(), f.second);
    }
    program->SetUniformi("in_queryCount", queries);
    program->SetUniformi("in_width", Width);
    program->SetUniformi("in_one", 1);
    state->vtkglViewport(0, 0, Width, rows);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    rgba.assign(static_cast<std::size_t>(Width) * rows * 4, 0.0f);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, Width, rows, GL_RGBA, GL_FLOAT, rgba.data());
    for (const auto& b : buffers)
    {
      b.second->Texture->Deactivate();
    }
    vao->Release();
  }
  else
  {
    std::printf("FAIL: the kernel program did not compile\n");
  }
  state->PopFramebufferBindings();
  target->ReleaseGraphicsResources(window);
  fbo->ReleaseGraphicsResources(window);
  return program != nullptr;
}

// Smooth, non-linear point fields (the scheme's weights all show in them).
double ScalarField(const glm::dvec3& p)
{
  return 0.5 + 0.3 * std::sin(2.0 * p.x + 0.5) + 0.4 * p.y * p.z * p.z;
}
double DOIField(const glm::dvec3& p)
{
  return 0.2 + 0.6 * p.x * p.y + 0.3 * std::cos(3.0 * p.z);
}

struct Query
{
  glm::dvec3 X;
  int Cell;
  int Input; // index into the test's cell list
  const char* Kind;
};

// The cells, their mesh and queries; interpolation by scheme, GPU against CPU float.
int TestInterpolation(vtkOpenGLRenderWindow* window, hvtest::Report& report)
{
  hvtest::Rng rng(2026);
  std::vector<hvtest::Cell> cells;
  std::vector<std::string> names;
  for (const hvtest::Cell& c : hvtest::AllShapes())
  {
    if (c.type == hv::Tetra)
    {
      continue; // barycentric in every scheme: no interior samples on the GPU
    }
    cells.push_back(c);
    names.push_back(c.name);
    if (c.type != hv::Polyhedron)
    {
      for (int k = 0; k < 3; ++k)
      {
        cells.push_back(hvtest::Warp(c, 0.15, rng)); // non-planar faces: thin triangles
        names.push_back(c.name + " warped");
      }
    }
  }
  // One mesh of disjoint cells (own point ids), brick origin 0.
  hv::MeshArrays arrays;
  arrays.Offsets.push_back(0);
  std::vector<long long> base;
  for (const hvtest::Cell& c : cells)
  {
    const long long b = static_cast<long long>(arrays.Points.size());
    base.push_back(b);
    arrays.Points.insert(arrays.Points.end(), c.pts.begin(), c.pts.end());
    arrays.CellTypes.push_back(c.type);
    for (int i = 0; i < c.N(); ++i)
    {
      arrays.Connectivity.push_back(b + i);
    }
    arrays.Offsets.push_back(static_cast<long long>(arrays.Connectivity.size()));
    std::vector<std::vector<long long>> faces;
    if (c.type == hv::Polyhedron)
    {
      for (const std::vector<int>& f : c.faces)
      {
        faces.emplace_back();
        for (int k : f)
        {
          faces.back().push_back(b + k);
        }
      }
    }
    arrays.PolyhedronFaces.push_back(faces);
  }
  hv::RayMesh mesh;
  hv::MeshReport meshReport;
  std::string error;
  if (!mesh.Build(arrays, meshReport, error) || mesh.NumberOfCells() != int(cells.size()))
  {
    std::printf("FAIL: mesh of the test cells: %s\n", error.c_str());
    return 1;
  }
  hv::GPUMesh gpu;
  gpu.Build(mesh, arrays.Points.size(), glm::dvec3(0.0), true);

  std::vector<float> pointValues;
  for (const glm::dvec3& p : arrays.Points)
  {
    pointValues.push_back(static_cast<float>(ScalarField(p)));
    pointValues.push_back(static_cast<float>(DOIField(p)));
  }
  // Queries: interior points, and points at 1e-1, 1e-2, 1e-3 of the cell size inside
  // a face triangle (beyond the GLSL's edge snap distance, where both sides evaluate
  // the same formula rather than their own snap rules).
  std::vector<Query> queries;
  for (int c = 0; c < mesh.NumberOfCells(); ++c)
  {
    const int input = static_cast<int>(mesh.InputCell(c));
    const hvtest::Cell& cell = cells[input];
    for (int k = 0; k < 24; ++k)
    {
      queries.push_back({ hvtest::InteriorPoint(cell, rng), c, input, "interior" });
    }
    hv::PreparedCell<double> pd;
    cell.Prepare(pd);
    const char* kinds[3] = { "1e-1 from a face", "1e-2 from a face", "1e-3 from a face" };
    const double distances[3] = { 1e-1, 1e-2, 1e-3 };
    for (int d = 0; d < 3; ++d)
    {
      for (int k = 0; k < 8; ++k)
      {
        const int tri = static_cast<int>(rng.Next() % pd.triangles.size());
        queries.push_back({ hvtest::NearFacePoint(cell, pd, tri, distances[d] * cell.Size(), rng),
          c, input, kinds[d] });
      }
    }
  }
  std::vector<float> queryTexels;
  for (const Query& q : queries)
  {
    queryTexels.insert(queryTexels.end(),
      { static_cast<float>(q.X.x), static_cast<float>(q.X.y), static_cast<float>(q.X.z),
        static_cast<float>(q.Cell) });
  }
  std::vector<float> cellValues(4 * static_cast<std::size_t>(mesh.NumberOfCells()), 0.0f);
  for (int c = 0; c < mesh.NumberOfCells(); ++c)
  {
    cellValues[4 * c + 2] = gpu.CellSizes[c];
  }

  Buffer triangles, triangleCells, cellHeaders, interior, cellPoints, cellPointIds, cellEdges,
    values, perCell, points, queryBuffer;
  bool ok = triangles.Upload(window, gpu.Triangles, 4, VTK_INT, GL_RGBA32I);
  ok = ok && triangleCells.Upload(window, gpu.TriangleCells, 2, VTK_INT, GL_RG32I);
  ok = ok && cellHeaders.Upload(window, gpu.Cells, 4, VTK_INT, GL_RGBA32I);
  ok = ok && interior.Upload(window, gpu.Interior, 4, VTK_INT, GL_RGBA32I);
  ok = ok && cellPoints.Upload(window, gpu.CellPoints, 4, VTK_FLOAT, GL_RGBA32F);
  ok = ok && cellPointIds.Upload(window, gpu.CellPointIds, 1, VTK_INT, GL_R32I);
  ok = ok && cellEdges.Upload(window, gpu.CellEdges, 1, VTK_INT, GL_R32I);
  ok = ok && values.Upload(window, pointValues, 2, VTK_FLOAT, GL_RG32F);
  ok = ok && perCell.Upload(window, cellValues, 4, VTK_FLOAT, GL_RGBA32F);
  ok = ok && points.Upload(window, gpu.Points, 4, VTK_FLOAT, GL_RGBA32F);
  ok = ok && queryBuffer.Upload(window, queryTexels, 4, VTK_FLOAT, GL_RGBA32F);
  if (!ok)
  {
    std::printf("FAIL: texture buffer upload\n");
    return 1;
  }
  const std::map<std::string, Buffer*> buffers = { { "in_triangles", &triangles },
    { "in_triangleCell", &triangleCells }, { "in_cells", &cellHeaders },
    { "in_interior", &interior }, { "in_cellPoints", &cellPoints },
    { "in_cellPointIds", &cellPointIds }, { "in_cellEdges", &cellEdges },
    { "in_pointValues", &values }, { "in_cellValues", &perCell }, { "in_points", &points },
    { "in_queries", &queryBuffer } };

  int failures = 0;
  for (hv::Scheme scheme : { hv::Scheme::MeanValue, hv::Scheme::Isoparametric })
  {
    hv::ShaderVariant v;
    v.Pass = hv::ShaderPass::Walk;
    v.Scheme = static_cast<int>(scheme);
    v.DOIMode = static_cast<int>(hv::DOISource::Points); // both values interpolated
    v.Interior = true;
    v.MaxPoints = gpu.MaxCellPoints;
    v.MaxEdges = gpu.MaxCellEdges;
    std::vector<float> rgba;
    if (!RunKernel(window, hv::ComposeFragment(v, InterpolationMain),
          static_cast<int>(queries.size()), buffers, {}, {}, rgba))
    {
      ++failures;
      continue;
    }
    const char* schemeName = scheme == hv::Scheme::MeanValue ? "mean value" : "isoparametric";
    // Float against float: round-off of the weights (the GPU's atan, sin, asin and
    // sqrt are not the CPU's, ~1e-7 relative) times the values' range (~1). Measured
    // on llvmpipe: at most 7.4e-7; with the GLSL's former thin-triangle switch (1e-3
    // against the core's 0.3) 8.4e-6, which this bound catches.
    const double bound = 3e-6;
    std::map<std::string, hvtest::Measure> measures;
    std::vector<float> w(32);
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
      const Query& q = queries[i];
      const hvtest::Cell& cell = cells[q.Input];
      hv::PreparedCell<float> pf;
      cell.Prepare(pf);
      w.assign(cell.N(), 0.0f);
      hv::Weights<float>(scheme, pf, hv::ToLocal(pf, q.X), w.data());
      double s = 0.0, d = 0.0;
      for (int k = 0; k < cell.N(); ++k)
      {
        s += double(w[k]) * double(pointValues[2 * (base[q.Input] + k)]);
        d += double(w[k]) * double(pointValues[2 * (base[q.Input] + k) + 1]);
      }
      const double e = std::max(std::abs(rgba[4 * i] - s), std::abs(rgba[4 * i + 1] - d));
      const std::string name = std::string("GLSL ") + schemeName + " vs hv::Weights<float>, " +
        names[q.Input] + ", " + q.Kind;
      auto it = measures.find(name);
      if (it == measures.end())
      {
        it = measures.emplace(name, hvtest::Measure{ name, bound }).first;
      }
      it->second.Add(e);
    }
    for (const auto& m : measures)
    {
      report.Print(m.second);
    }
  }
  for (Buffer* b : { &triangles, &triangleCells, &cellHeaders, &interior, &cellPoints,
         &cellPointIds, &cellEdges, &values, &perCell, &points, &queryBuffer })
  {
    b->Release(window);
  }
  return failures;
}

// The per-segment compositing of hvOpticsFS (Segment) against hvOptics.h in double:
// the midpoint rule of RayCaster::Integrate with EvaluateOptics and Accumulator.
int TestOptics(vtkOpenGLRenderWindow* window, hvtest::Report& report)
{
  hvtest::Rng rng(21);
  hv::OpticalParameters p;
  p.FocusOpacity = 0.7;
  p.ContextLuminance = 0.15;
  p.UnitDistance = 0.8;
  p.WindowMin = -0.2;
  p.WindowMax = 1.3;
  p.ColorMap = { { 0.0, 0.1, 0.2, 0.9 }, { 0.4, 0.2, 0.9, 0.3 }, { 1.0, 0.95, 0.3, 0.1 } };
  p.OpacityMap = { { 0.1, 0.0 }, { 0.5, 0.9 }, { 0.7, 0.4 }, { 0.95, 1.0 } };
  p.Brushes = { { 0.1, 0.3, 0.1, false }, { 0.6, 0.8, 0.0, false }, { 0.2, 0.9, 0.3, true } };
  const double lc = 0.05;
  const int n = 1024;
  std::vector<float> knots;
  std::vector<std::array<double, 3>> knotValues;
  for (int q = 0; q < n; ++q)
  {
    double t = rng.Uniform(0.0, 2.0);
    for (int k = 0; k < 4; ++k)
    {
      // Lengths from well below lc to several lc; NaN scalars now and then (transparent).
      const double s = (q % 97 == 5 && k == 2) ? std::nan("") : rng.Uniform(-0.4, 1.5);
      const double d = rng.Uniform(-0.1, 1.1);
      knotValues.push_back({ t, s, d });
      knots.insert(
        knots.end(), { static_cast<float>(t), static_cast<float>(s), static_cast<float>(d), 0.0f });
      t += k == 0 && q % 3 == 0 ? rng.Uniform(0.0, 0.2 * lc) : rng.Uniform(0.0, 6.0 * lc);
    }
  }
  // The knots as the shader reads them (float), so both sides integrate the same ray.
  for (std::size_t i = 0; i < knotValues.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      knotValues[i][c] = double(knots[4 * i + c]);
    }
  }
  // (push_back, not insert of a list: GCC 12 warns falsely on the latter, -Wstringop-overflow)
  std::vector<float> colorMap, opacityMap;
  for (const auto& r : p.ColorMap)
  {
    for (int k = 0; k < 4; ++k)
    {
      colorMap.push_back(float(r[k]));
    }
  }
  for (const auto& r : p.OpacityMap)
  {
    opacityMap.push_back(float(r[0]));
    opacityMap.push_back(float(r[1]));
    opacityMap.push_back(0.0f);
    opacityMap.push_back(0.0f);
  }
  Buffer knotBuffer, colorBuffer, opacityBuffer;
  if (!knotBuffer.Upload(window, knots, 4, VTK_FLOAT, GL_RGBA32F) ||
    !colorBuffer.Upload(window, colorMap, 4, VTK_FLOAT, GL_RGBA32F) ||
    !opacityBuffer.Upload(window, opacityMap, 4, VTK_FLOAT, GL_RGBA32F))
  {
    std::printf("FAIL: texture buffer upload\n");
    return 1;
  }
  const std::map<std::string, Buffer*> buffers = { { "in_knots", &knotBuffer },
    { "in_colorMap", &colorBuffer }, { "in_opacityMap", &opacityBuffer } };
  const std::map<std::string, float> floats = { { "in_lc", float(lc) },
    { "in_focusOpacity", float(p.FocusOpacity) },
    { "in_contextLuminance", float(p.ContextLuminance) },
    { "in_unitDistance", float(p.UnitDistance) } };
  const std::map<std::string, int> ints = { { "in_colorMapSize", int(p.ColorMap.size()) },
    { "in_opacityMapSize", int(p.OpacityMap.size()) }, { "in_brushCount", int(p.Brushes.size()) },
    { "in_brushAnd", 0 } };

  int failures = 0;
  for (auto model : { hv::OpticalParameters::EmissionAbsorption, hv::OpticalParameters::Iso })
  {
    for (hv::DOISource doi :
      { hv::DOISource::Points, hv::DOISource::OpacityMap, hv::DOISource::Brushes })
    {
      hv::ShaderVariant v;
      v.Pass = hv::ShaderPass::Walk;
      v.Model = static_cast<int>(model);
      v.DOIMode = static_cast<int>(doi);
      hv::OpticalParameters cp = p;
      cp.OpticalModel = model;
      cp.OpacityDOI = doi == hv::DOISource::OpacityMap;
      cp.BrushDOI = doi == hv::DOISource::Brushes;
      if (cp.BrushDOI)
      {
        // The shader's brushes are on the window axis (as the mapper uploads them).
        for (hv::Brush& b : cp.Brushes)
        {
          const double span = p.WindowMax - p.WindowMin;
          b = { p.WindowMin + b.Low * span, p.WindowMin + b.High * span, b.Smooth * span,
            b.Negate };
        }
      }
      // The window and brushes go in as uniforms of the program once it is bound.
      std::string fs = hv::ComposeFragment(v, OpticsMain);
      std::vector<float> rgba;
      vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
        hv::QuadVertexSource().c_str(), fs.c_str(), "");
      if (program)
      {
        const float win[2] = { float(p.WindowMin), float(p.WindowMax) };
        program->SetUniform2f("in_window", win);
        float brushes[hv::MaxSampleBrushes][4] = {};
        for (std::size_t i = 0; i < p.Brushes.size(); ++i)
        {
          const hv::Brush& b = p.Brushes[i];
          brushes[i][0] = float(b.Low), brushes[i][1] = float(b.High);
          brushes[i][2] = float(b.Smooth), brushes[i][3] = b.Negate ? 1.0f : 0.0f;
        }
        program->SetUniform4fv("in_brushes", int(hv::MaxSampleBrushes), brushes);
      }
      if (!RunKernel(window, fs, n, buffers, ints, floats, rgba))
      {
        ++failures;
        continue;
      }
      const char* modelName = model == hv::OpticalParameters::Iso ? "iso" : "emission-absorption";
      const char* doiName = doi == hv::DOISource::Points
        ? "DOI interpolated"
        : (doi == hv::DOISource::OpacityMap ? "DOI opacity map" : "DOI brushes");
      // Float against double over up to about 20 sub-samples: a few ulps per step
      // (measured on llvmpipe: at most 1.1e-6).
      hvtest::Measure m{
        std::string("GLSL Segment x3 vs hvOptics.h, ") + modelName + ", " + doiName, 5e-6
      };
      for (int q = 0; q < n; ++q)
      {
        hv::Accumulator acc;
        for (int k = 0; k < 3; ++k)
        {
          const auto& a = knotValues[4 * q + k];
          const auto& b = knotValues[4 * q + k + 1];
          const double length = b[0] - a[0];
          if (!(length > 0.0))
          {
            continue;
          }
          const int steps = std::max(1, static_cast<int>(std::ceil(length / lc)));
          const double dt = length / steps;
          for (int s = 0; s < steps; ++s)
          {
            const double f = (s + 0.5) / steps;
            double sigma;
            glm::dvec3 c;
            hv::EvaluateOptics(cp, a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), sigma, c);
            if (sigma > 0.0)
            {
              acc.Add(-std::expm1(-sigma * dt), c);
            }
          }
        }
        const double cpu[4] = { acc.C.r, acc.C.g, acc.C.b, acc.A };
        double e = 0.0;
        for (int c = 0; c < 4; ++c)
        {
          e = std::max(e, std::abs(double(rgba[4 * q + c]) - cpu[c]));
        }
        m.Add(e);
      }
      report.Print(m);
    }
  }
  knotBuffer.Release(window);
  colorBuffer.Release(window);
  opacityBuffer.Release(window);
  return failures;
}
}

int main()
{
  vtkSmartPointer<vtkRenderWindow> window = hvtest::NewWindow(Width, Width);
  window->Render(); // creates the context
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    std::printf("FAIL: no OpenGL render window\n");
    return 1;
  }
  gl->MakeCurrent();
  hvtest::Report report;
  report.failures += TestInterpolation(gl, report);
  report.failures += TestOptics(gl, report);
  return report.Exit();
}
