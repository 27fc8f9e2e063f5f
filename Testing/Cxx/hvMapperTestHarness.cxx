// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The harness of the mapper's image tests (hvMapperTestHarness.h).
#include "hvMapperTestHarness.h"

#include "hvTestDisplay.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkHybridVolumeReferenceRenderer.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace hvtest
{
std::string TF(const std::string& extra)
{
  const bool unit = extra.find("unit_distance") != std::string::npos;
  return std::string("{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], "
                     "[1.0, 0.71, 0.02, 0.15]], \"window\": [0.0, 1.0], "
                     "\"background\": [0.1, 0.1, 0.15]") +
    extra + (unit ? "" : ", \"unit_distance\": 1.0") + "}";
}

std::string Camera(const double eye[3], const double focal[3], const double up[3])
{
  char buf[512];
  std::snprintf(buf, sizeof(buf),
    "{\"position\": [%.17g, %.17g, %.17g], \"focal_point\": [%.17g, %.17g, %.17g], "
    "\"view_up\": [%g, %g, %g], \"view_angle\": 30.0, \"size\": [%d, %d]}",
    eye[0], eye[1], eye[2], focal[0], focal[1], focal[2], up[0], up[1], up[2], Size, Size);
  return buf;
}

void AddBox(vtkUnstructuredGrid* g, const double lo[3], const double hi[3], const int n[3],
  const CubeKind& kind)
{
  vtkPoints* pts = g->GetPoints();
  const vtkIdType base = pts->GetNumberOfPoints();
  for (int k = 0; k <= n[2]; ++k)
  {
    for (int j = 0; j <= n[1]; ++j)
    {
      for (int i = 0; i <= n[0]; ++i)
      {
        pts->InsertNextPoint(lo[0] + (hi[0] - lo[0]) * i / n[0], lo[1] + (hi[1] - lo[1]) * j / n[1],
          lo[2] + (hi[2] - lo[2]) * k / n[2]);
      }
    }
  }
  auto pid = [&](int i, int j, int k) { return base + i + (n[0] + 1) * (j + (n[1] + 1) * k); };
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        const vtkIdType c[8] = { pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k),
          pid(i, j + 1, k), pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1),
          pid(i, j + 1, k + 1) };
        const std::string what = kind(i, j, k);
        if (what == "hex")
        {
          g->InsertNextCell(VTK_HEXAHEDRON, 8, c);
        }
        else if (what == "tet")
        {
          const int path[6][2] = { { 1, 2 }, { 2, 3 }, { 3, 7 }, { 7, 4 }, { 4, 5 }, { 5, 1 } };
          for (const auto& p : path)
          {
            const vtkIdType t[4] = { c[0], c[p[0]], c[p[1]], c[6] };
            g->InsertNextCell(VTK_TETRA, 4, t);
          }
        }
        else if (what == "wedge")
        {
          const vtkIdType w0[6] = { c[0], c[2], c[1], c[4], c[6], c[5] };
          const vtkIdType w1[6] = { c[0], c[3], c[2], c[4], c[7], c[6] };
          g->InsertNextCell(VTK_WEDGE, 6, w0);
          g->InsertNextCell(VTK_WEDGE, 6, w1);
        }
      }
    }
  }
}

std::string MixedCubes(int i, int j, int k)
{
  const int c = (i + 2 * j + k) % 3;
  return c == 0 ? "hex" : (c == 1 ? "tet" : "wedge");
}

vtkSmartPointer<vtkUnstructuredGrid> NewGrid()
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  g->SetPoints(pts);
  g->Allocate(1000);
  return g;
}

void AddFields(vtkUnstructuredGrid* g, const double scale)
{
  vtkNew<vtkDoubleArray> s, d;
  s->SetName("s");
  d->SetName("doi");
  for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
  {
    double x[3];
    g->GetPoint(p, x);
    for (double& v : x)
    {
      v /= scale;
    }
    s->InsertNextValue(
      0.5 + 0.45 * std::sin(2.0 * x[0] + x[1]) * std::cos(1.5 * x[2] - 0.5 * x[0]));
    d->InsertNextValue(0.35 + 0.65 * std::fabs(std::sin(x[0] + 2.0 * x[2])));
  }
  g->GetPointData()->AddArray(s);
  g->GetPointData()->AddArray(d);
}

std::vector<float> CapturedImage(vtkHybridVolumeMapper* mapper)
{
  vtkDataArray* rgba = mapper->GetLastImage()->GetPointData()->GetScalars();
  std::vector<float> image(rgba ? static_cast<std::size_t>(rgba->GetNumberOfTuples()) * 4 : 0);
  for (vtkIdType i = 0; rgba && i < rgba->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      image[4 * i + c] = static_cast<float>(rgba->GetComponent(i, c));
    }
  }
  return image;
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double m = a.size() == b.size() ? 0.0 : 1e30;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    m = std::max(m, static_cast<double>(std::fabs(a[i] - b[i])));
  }
  return m;
}

std::vector<unsigned char> WindowPixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGBA();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkDataArray* px = grab->GetOutput()->GetPointData()->GetScalars();
  std::vector<unsigned char> pixels(static_cast<std::size_t>(px->GetNumberOfTuples()) * 4);
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      pixels[4 * i + c] = static_cast<unsigned char>(px->GetComponent(i, c));
    }
  }
  return pixels;
}

std::vector<float> ReferenceImage(
  vtkDataSet* grid, const char* array, vtkHybridVolumeScene* scene, int scheme, int preset)
{
  vtkNew<vtkHybridVolumeReferenceRenderer> reference;
  reference->SetScene(scene);
  reference->SetScalarArrayName(array);
  reference->SetInterpolationScheme(scheme);
  reference->SetMeanValueSpacing(preset == vtkHybridVolumeMapper::REFERENCE ? 1.0 / 16 : 0.25);
  reference->SetLinearSpacing(preset == vtkHybridVolumeMapper::REFERENCE
      ? 1.0 / 64
      : (preset == vtkHybridVolumeMapper::INTERACTIVE ? 1.0 / 8 : 1.0 / 16));
  reference->SetInputData(grid);
  reference->Update();
  vtkDataArray* ref = reference->GetOutput()->GetPointData()->GetScalars();
  std::vector<float> image(static_cast<std::size_t>(ref->GetNumberOfTuples()) * 4);
  for (vtkIdType i = 0; i < ref->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      image[4 * i + c] = static_cast<float>(ref->GetComponent(i, c));
    }
  }
  return image;
}

bool RenderBoth(vtkDataSet* grid, const char* array, const std::string& tf, const std::string& cam,
  int scheme, Images& out, int preset, vtkIdType cellsPerBrick, const MapperSettings& settings)
{
  vtkNew<vtkHybridVolumeScene> scene;
  if (!scene->ParseTransferFunction(tf.c_str()) || !scene->ParseCamera(cam.c_str()))
  {
    std::printf("bad scene\n");
    return false;
  }
  vtkNew<vtkHybridVolumeMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetScalarArrayName(array);
  mapper->SetInterpolationScheme(scheme);
  mapper->SetQualityPreset(preset);
  if (cellsPerBrick >= 0) // else the mapper's default
  {
    mapper->SetMaxCellsPerBrick(cellsPerBrick);
  }
  // The image tests hold the walk and the budget's classes to the reference; the
  // structured-form check (which keeps accurate bricks structured) is
  // TestMapperStructuredErrors's, which sets it.
  mapper->SetStructuredErrorTolerance(0.0);
  if (settings)
  {
    settings(mapper);
  }
  mapper->CaptureImageOn();
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  auto window = hvtest::NewWindow(Size, Size);
  window->AddRenderer(renderer);
  if (!mapper->ApplyScene(scene, property, renderer))
  {
    return false;
  }
  renderer->ResetCameraClippingRange();
  window->Render();
  out.Peels = mapper->GetLastRenderStatistics()->GetLastNumberOfPeels();
  out.Preset = mapper->GetLastRenderStatistics()->GetLastQualityPreset();
  out.Bricks = mapper->GetLastRenderStatistics()->GetLastNumberOfBricks();
  out.RenderedBricks = mapper->GetLastRenderStatistics()->GetLastNumberOfRenderedBricks();
  out.BoxMarched = mapper->GetLastRenderStatistics()->GetLastNumberOfBoxMarchedBricks();
  out.Resampled = mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks();
  out.Empty = mapper->GetLastRenderStatistics()->GetNumberOfEmptyBricks();
  out.Unstructured = mapper->GetLastRenderStatistics()->GetNumberOfUnstructuredBricks();
  out.Structured = mapper->GetLastRenderStatistics()->GetNumberOfStructuredBricks();
  out.Accurate = mapper->GetLastRenderStatistics()->GetNumberOfAccurateStructuredBricks();
  out.MaxStructuredError = mapper->GetLastRenderStatistics()->GetMaxStructuredError();
  out.StructuredSceneError = mapper->GetLastRenderStatistics()->GetStructuredSceneError();
  out.UnstructuredBytes = mapper->GetLastRenderStatistics()->GetUnstructuredTextureBytes();
  out.StructuredBytes = mapper->GetLastRenderStatistics()->GetStructuredTextureBytes();
  out.GLError = mapper->GetLastRenderStatistics()->GetLastOpenGLError();
  out.LinearCells = mapper->GetLastRenderStatistics()->GetNumberOfLinearCells();
  out.Mapper = CapturedImage(mapper);
  out.Mapper.resize(static_cast<std::size_t>(Size) * Size * 4, 0.0f);
  out.Window = WindowPixels(window);
  scene->GetBackground(out.Background);

  out.Reference = ReferenceImage(grid, array, scene, scheme, preset);
  out.Reference.resize(out.Mapper.size());
  return true;
}

void Compare(const std::string& what, const Images& im, double floatBound, double windowBound)
{
  double sum = 0.0, maxError = 0.0, alpha = 0.0;
  for (std::size_t i = 0; i < im.Mapper.size(); ++i)
  {
    const double d = im.Mapper[i] - im.Reference[i];
    sum += d * d;
    maxError = std::max(maxError, std::fabs(d));
    alpha += (i % 4 == 3) ? im.Reference[i] : 0.0;
  }
  const double rmse = std::sqrt(sum / im.Mapper.size());
  // The window: the reference composited over the background, as 8-bit RGB.
  double wsum = 0.0;
  const std::size_t pixels = im.Mapper.size() / 4;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const double a = im.Reference[4 * p + 3];
    for (int c = 0; c < 3; ++c)
    {
      const double expected = std::min(1.0, im.Reference[4 * p + c] + (1.0 - a) * im.Background[c]);
      const double d = im.Window[4 * p + c] / 255.0 - expected;
      wsum += d * d;
    }
  }
  const double wrmse = std::sqrt(wsum / (3.0 * pixels));
  std::printf("%s: float RGBA RMSE %.3g (bound %.3g), max %.3g; window RGB RMSE %.3g (bound %.3g); "
              "%d peels; reference coverage %.1f pixels\n",
    what.c_str(), rmse, floatBound, maxError, wrmse, windowBound, im.Peels, alpha);
  hvtest::Check(alpha > 1.0, what + ": the scene is not empty");
  hvtest::Check(rmse <= floatBound, what + ": float image within the bound");
  hvtest::Check(wrmse <= windowBound, what + ": window image within the bound");
}

int DrawnOutside(const Images& im)
{
  int n = 0;
  for (std::size_t p = 3; p < im.Mapper.size(); p += 4)
  {
    n += im.Reference[p] == 0.0f && im.Mapper[p] > 0.05f ? 1 : 0;
  }
  return n;
}

int MissedInside(const Images& im)
{
  int n = 0;
  for (std::size_t p = 3; p < im.Mapper.size(); p += 4)
  {
    n += im.Reference[p] > 0.05f && im.Mapper[p] == 0.0f ? 1 : 0;
  }
  return n;
}

vtkSmartPointer<vtkUnstructuredGrid> ReadDemoMesh()
{
  const char* path = std::getenv("HYBRIDVOLUME_DEMO_MESH");
  if (!path)
  {
    hvtest::Check(false, "HYBRIDVOLUME_DEMO_MESH set");
    return nullptr;
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path);
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkUnstructuredGrid> NewUBlock()
{
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 3, 3, 1 };
  const int n[3] = { 3, 3, 1 };
  AddBox(g, lo, hi, n,
    [](int i, int j, int) -> std::string
    {
      if (i == 1 && j >= 1)
      {
        return ""; // the notch
      }
      return (i + j) % 3 == 0 ? "hex" : ((i + j) % 3 == 1 ? "tet" : "wedge");
    });
  AddFields(g, 3.0);
  return g;
}

std::string DemoTransferFunction()
{
  return "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, "
         "0.15]], \"window\": [300.0, 400.0], \"focus_opacity\": 0.8, \"context_opacity\": 0.3, "
         "\"boundary\": \"silhouette\", \"unit_distance\": 0.5, \"background\": [0.1, 0.1, "
         "0.15], \"doi\": \"DOI\"}";
}

bool KeptMapper::Setup(vtkUnstructuredGrid* grid, const std::string& tf, const std::string& camera,
  const std::string& what)
{
  this->Scene->ParseTransferFunction(tf.c_str());
  this->Scene->ParseCamera(camera.c_str());
  this->Mapper->SetInputData(grid);
  this->Mapper->SetScalarArrayName("Temperature");
  this->Mapper->SetMaxCellsPerBrick(4000);
  this->Mapper->SetStructuredErrorTolerance(0.0); // as RenderBoth
  this->Mapper->CaptureImageOn();
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Renderer->AddVolume(this->Volume);
  this->Window = hvtest::NewWindow(Size, Size);
  this->Window->AddRenderer(this->Renderer);
  const bool applied = this->Mapper->ApplyScene(this->Scene, this->Property, this->Renderer);
  hvtest::Check(applied, what + ": scene applied");
  this->Renderer->ResetCameraClippingRange();
  return applied;
}

double ResidentMiB()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmRSS:")
    {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 16, '\n');
  }
  return 0;
}

int EnvCount(const char* name, int fallback)
{
  const char* value = std::getenv(name);
  return value && std::atoi(value) > 0 ? std::atoi(value) : fallback;
}

int ExitStatus()
{
  std::printf("%d failures\n", hvtest::Failures());
  return hvtest::Failures() == 0 ? 0 : 1;
}
}
