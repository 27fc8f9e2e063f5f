// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: frame time of vtkHybridVolumeMapper (each preset) against
// vtkProjectedTetrahedraMapper (after vtkDataSetTriangleFilter, timed separately) on
// one mesh, in one process with the same scene, and the error of each against the
// CPU reference renderer (vtkHybridVolumeReferenceRenderer, still settings).
//
//   BenchmarkHybridVolumeMapper MESH.vtu ARRAY TF.json CAMERA.json [SIZE] [FRAMES]
//
// The scene is the given one with "doi" removed (DOI = 1) and boundary none, so that
// vtkProjectedTetrahedraMapper can render the same continuous image
// (optical-model.md): colour tf_w(s), scalar opacity -ln(1 - f_alpha) (it treats
// opacity as extinction a / u), unit distance u. Errors are RMSE over RGB of the
// 8-bit window against the reference composited over the background. Frame times
// are medians of FRAMES renders after a first (upload / compile) frame; the camera
// alternates +-5 degrees in azimuth between frames, errors use the scene camera.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumeReferenceRenderer.h"
#include "vtkHybridVolumeScene.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
double Now()
{
  return vtkTimerLog::GetUniversalTime();
}

std::vector<unsigned char> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkDataArray* px = grab->GetOutput()->GetPointData()->GetScalars();
  std::vector<unsigned char> out(static_cast<std::size_t>(px->GetNumberOfTuples()) * 3);
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * i + c] = static_cast<unsigned char>(px->GetComponent(i, c));
    }
  }
  return out;
}

double RMSE(const std::vector<unsigned char>& image, const std::vector<double>& reference)
{
  if (image.size() != reference.size())
  {
    return std::nan("");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < image.size(); ++i)
  {
    const double d = image[i] / 255.0 - reference[i];
    sum += d * d;
  }
  return std::sqrt(sum / image.size());
}

// Process CPU seconds per frame of the last TimeFrames (all threads: llvmpipe's
// rasterizer threads included). On a shared machine it varies less than wall time.
double LastCPUSeconds = 0.0;

// Median frame time with the camera swinging +-5 degrees; restores the camera.
double TimeFrames(vtkRenderWindow* window, vtkRenderer* renderer, int frames)
{
  const std::clock_t c0 = std::clock();
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(renderer->GetActiveCamera());
  std::vector<double> times;
  for (int f = 0; f < frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(f % 2 ? -5.0 : 5.0);
    const double t0 = Now();
    window->Render();
    times.push_back(Now() - t0);
  }
  LastCPUSeconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / frames;
  renderer->GetActiveCamera()->DeepCopy(saved);
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// Renders until no brick is resampled any more (interactive frames resample
// InteractiveResampleLimit bricks each), so that timed frames are steady ones.
void WarmUp(vtkRenderWindow* window, vtkHybridVolumeMapper* mapper)
{
  for (int k = 0; k < 64; ++k)
  {
    const int resampled = mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks();
    window->Render();
    if (mapper->GetLastRenderStatistics()->GetNumberOfResampledBricks() == resampled)
    {
      break;
    }
  }
}

// One row of the mapper's table: the first frame, then (after the warm-up) the RMSE
// against `expected` and the median frame.
struct Row
{
  double First, Frame, Error;
};
Row MeasureMapper(vtkRenderWindow* window, vtkRenderer* renderer, vtkHybridVolumeMapper* mapper,
  const std::vector<double>& expected, int frames)
{
  Row row;
  const double t0 = Now();
  window->Render();
  row.First = Now() - t0;
  WarmUp(window, mapper);
  row.Error = RMSE(Grab(window), expected);
  row.Frame = TimeFrames(window, renderer, frames);
  return row;
}
}

int main(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::printf("usage: %s MESH.vtu ARRAY TF.json CAMERA.json [SIZE] [FRAMES]\n", argv[0]);
    return 2;
  }
  const int size = argc > 5 ? std::atoi(argv[5]) : 512;
  const int frames = argc > 6 ? std::atoi(argv[6]) : 5;
  const char* array = argv[2];

  double t0 = Now();
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  std::printf("mesh %s: %lld cells, %lld points (read %.2f s)\n", argv[1],
    static_cast<long long>(grid->GetNumberOfCells()), static_cast<long long>(grid->GetNumberOfPoints()),
    Now() - t0);

  // The scene without DOI and boundary, so that the VTK mapper renders the same image.
  vtkNew<vtkHybridVolumeScene> scene;
  std::ifstream tfFile(argv[3]);
  std::stringstream tfText;
  tfText << tfFile.rdbuf();
  std::string tf = tfText.str();
  if (!scene->ParseTransferFunction(tf.c_str()) || !scene->LoadCamera(argv[4]))
  {
    std::printf("cannot read the scene files\n");
    return 1;
  }
  scene->SetDOIJSON("");
  scene->SetBoundaryMode(vtkHybridVolumeScene::BOUNDARY_NONE);
  scene->SetSize(size, size);

  // HV_BENCH_QUICK=1: the still preset only, no reference image and no VTK mapper (for
  // profiling runs; errors then print as nan).
  const bool quick = std::getenv("HV_BENCH_QUICK") != nullptr;
  t0 = Now();
  vtkNew<vtkHybridVolumeReferenceRenderer> reference;
  reference->SetScene(scene);
  reference->SetScalarArrayName(array);
  reference->SetInputData(grid);
  if (quick)
  {
    scene->SetSize(1, 1);
    reference->SetScene(scene);
  }
  reference->Update();
  scene->SetSize(size, size);
  const double referenceSeconds = Now() - t0;
  vtkDataArray* ref = reference->GetOutput()->GetPointData()->GetScalars();
  const double* bg = scene->GetBackground();
  std::vector<double> expected(static_cast<std::size_t>(ref->GetNumberOfTuples()) * 3);
  for (vtkIdType i = 0; i < ref->GetNumberOfTuples(); ++i)
  {
    const double a = ref->GetComponent(i, 3);
    for (int c = 0; c < 3; ++c)
    {
      // 8-bit quantisation as the window's.
      expected[3 * i + c] =
        std::round(std::min(1.0, ref->GetComponent(i, c) + (1.0 - a) * bg[c]) * 255.0) / 255.0;
    }
  }
  std::printf("reference renderer (CPU, double, still settings): %.2f s\n", referenceSeconds);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  std::printf("\n%-34s %10s %10s %12s\n", "renderer", "first [s]", "frame [s]", "RMSE vs ref");
  double stillFrame = 0.0, stillCPU = 0.0;
  // vtkHybridVolumeMapper at each preset.
  {
    vtkNew<vtkHybridVolumeMapper> mapper;
    mapper->SetInputData(grid);
    mapper->SetScalarArrayName(array);
    // HV_BENCH_CELLS_PER_BRICK=N: brick the mesh (vtkHybridVolumeMapper::MaxCellsPerBrick).
    if (const char* bricks = std::getenv("HV_BENCH_CELLS_PER_BRICK"))
    {
      mapper->SetMaxCellsPerBrick(std::atoll(bricks));
    }
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    mapper->ApplyScene(scene, property, renderer);
    renderer->ResetCameraClippingRange();
    const int presets[] = { vtkHybridVolumeMapper::STILL, vtkHybridVolumeMapper::INTERACTIVE,
      vtkHybridVolumeMapper::PRESENTATION };
    const char* names[] = { "hybrid mapper, still", "hybrid mapper, interactive",
      "hybrid mapper, presentation" };
    for (int p = 0; p < (quick ? 1 : 3); ++p)
    {
      mapper->SetQualityPreset(presets[p]);
      const Row row = MeasureMapper(window, renderer, mapper, expected, frames);
      const double first = row.First, frame = row.Frame, error = row.Error;
      if (presets[p] == vtkHybridVolumeMapper::STILL)
      {
        stillFrame = frame;
        stillCPU = LastCPUSeconds;
      }
      std::printf("%-34s %10.3f %10.3f %12.5f   (%d bricks, %d walked, %d peels, %.1f MB textures, "
                  "cpu %.3f s)\n",
        names[p], first, frame, error, mapper->GetLastRenderStatistics()->GetLastNumberOfBricks(),
        mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks(), mapper->GetLastRenderStatistics()->GetLastNumberOfPeels(),
        mapper->GetLastRenderStatistics()->GetTextureBytes() / 1048576.0, LastCPUSeconds);
    }
    // HV_BENCH_INTERACTIVE_SHARES=S,S,...: the interactive preset again under each
    // InteractiveUnstructuredShare (1: the still frames' classes), after its structured
    // forms are made; the frame time as a ratio to the first share's.
    if (const char* shares = std::getenv("HV_BENCH_INTERACTIVE_SHARES"))
    {
      mapper->SetQualityPreset(vtkHybridVolumeMapper::INTERACTIVE);
      std::stringstream list(shares);
      std::string item;
      double baseline = 0.0;
      while (std::getline(list, item, ','))
      {
        const double share = std::atof(item.c_str());
        mapper->SetInteractiveUnstructuredShare(share);
        const Row row = MeasureMapper(window, renderer, mapper, expected, frames);
        const double first = row.First, frame = row.Frame, error = row.Error;
        baseline = baseline > 0.0 ? baseline : frame;
        char name[64];
        std::snprintf(name, sizeof(name), "hybrid mapper, interactive, share %g", share);
        std::printf("%-34s %10.3f %10.3f %12.5f   (x%.2f; %d walked of %d; %.1f MB textures, "
                    "cpu %.3f s)\n",
          name, first, frame, error, frame / baseline, mapper->GetLastRenderStatistics()->GetLastNumberOfWalkedBricks(),
          mapper->GetLastRenderStatistics()->GetLastNumberOfRenderedBricks(), mapper->GetLastRenderStatistics()->GetTextureBytes() / 1048576.0,
          LastCPUSeconds);
      }
      mapper->SetInteractiveUnstructuredShare(0.25);
    }
    // HV_BENCH_BUDGETS=MiB,MiB,...: the still preset again, bricked (64K cells per
    // brick unless HV_BENCH_CELLS_PER_BRICK says otherwise) and classified under each
    // texture budget (the rest of the bricks structured).
    if (const char* budgets = std::getenv("HV_BENCH_BUDGETS"))
    {
      if (!std::getenv("HV_BENCH_CELLS_PER_BRICK"))
      {
        mapper->SetMaxCellsPerBrick(65536);
      }
      mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
      std::stringstream list(budgets);
      std::string item;
      while (std::getline(list, item, ','))
      {
        const double mib = std::atof(item.c_str());
        mapper->SetTextureBudget(static_cast<vtkIdType>(mib * 1048576.0));
        const Row row = MeasureMapper(window, renderer, mapper, expected, frames);
        const double first = row.First, frame = row.Frame, error = row.Error;
        char name[64];
        std::snprintf(name, sizeof(name), "hybrid mapper, still, %g MiB", mib);
        std::printf("%-34s %10.3f %10.3f %12.5f   (%d bricks: %d unstructured, %d structured; "
                    "%d peels, %.1f MB textures, cpu %.3f s)\n",
          name, first, frame, error, mapper->GetLastRenderStatistics()->GetLastNumberOfBricks(),
          mapper->GetLastRenderStatistics()->GetNumberOfUnstructuredBricks(), mapper->GetLastRenderStatistics()->GetNumberOfStructuredBricks(),
          mapper->GetLastRenderStatistics()->GetLastNumberOfPeels(), mapper->GetLastRenderStatistics()->GetTextureBytes() / 1048576.0, LastCPUSeconds);
      }
    }
    renderer->RemoveVolume(volume);
    mapper->ReleaseGraphicsResources(window);
  }

  // vtkProjectedTetrahedraMapper after tetrahedralization (HV_BENCH_NO_VTK=1: skipped).
  if (!quick && !std::getenv("HV_BENCH_NO_VTK"))
  {
    t0 = Now();
    vtkNew<vtkDataSetTriangleFilter> tetra;
    tetra->SetInputData(grid);
    tetra->Update();
    const double tetraSeconds = Now() - t0;
    vtkUnstructuredGrid* tets = tetra->GetOutput();
    tets->GetPointData()->SetActiveScalars(array);
    vtkNew<vtkProjectedTetrahedraMapper> mapper;
    mapper->SetInputData(tets);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectScalarArray(array);
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkHybridVolumeMapper> helper; // builds the colour function from the scene
    helper->SetInputData(grid);
    helper->SetScalarArrayName(array);
    helper->ApplyScene(scene, property, nullptr);
    vtkNew<vtkPiecewiseFunction> opacity;
    const double* range = property->GetRGBTransferFunction()->GetRange();
    const double a = -std::log(1.0 - std::min(scene->GetFocusOpacity(), 1.0 - 1e-6));
    opacity->AddPoint(range[0], a);
    opacity->AddPoint(range[1], a);
    property->SetScalarOpacity(opacity); // the unit distance stays ApplyScene's
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    renderer->ResetCameraClippingRange();
    t0 = Now();
    window->Render();
    const double first = Now() - t0;
    const double error = RMSE(Grab(window), expected);
    const double frame = TimeFrames(window, renderer, frames);
    std::printf("%-34s %10.3f %10.3f %12.5f   (%lld tetrahedra; tetrahedralization %.2f s, cpu %.3f s)\n",
      "vtkProjectedTetrahedraMapper", first, frame, error,
      static_cast<long long>(tets->GetNumberOfCells()), tetraSeconds, LastCPUSeconds);
    std::printf("\nratio hybrid still / projected tetra frame time: %.3f (cpu time: %.3f)\n",
      stillFrame / frame, stillCPU / LastCPUSeconds);
    renderer->RemoveVolume(volume);
  }
  return 0;
}
