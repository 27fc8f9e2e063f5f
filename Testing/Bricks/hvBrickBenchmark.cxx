// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the brick filters (not a test). Prints a table of times, memory and
// brick counts against the targets, with in-process baselines (a deep copy
// of the grid).
//
//   VTK_SMP_BACKEND_IN_USE=STDThread bin/hvBrickBenchmark [--demo data/demo.vtu] [--mesh big.vtu] [--skip-6m]
//
// Meshes: synthetic mixed meshes (jittered lattice, hexahedra / wedges / tetrahedra
// mixed by cube) of about 1M and 6.7M cells, built in process; --mesh replaces the
// 1M one with a file (e.g. make_demo_mesh.py --resolution 40 --no-vtk-check).
#include "hvBrickSetArrays.h"
#include "hvBrickTestMeshes.h"
#include "hvBrickTestUtil.h"

#include "vtkHybridVolumeBrickClassifier.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkHybridVolumeBrickResampler.h"
#include "vtkImageData.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace
{
long StatusKB(const char* key)
{
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0)
      return std::atol(line.c_str() + std::strlen(key));
  return -1;
}
void ResetPeak()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}
void Row(const char* what, double value, const char* unit, const char* target, const std::string& note)
{
  std::printf("| %-52s | %10.3f %-5s | %-10s | %s\n", what, value, unit, target, note.c_str());
}
vtkSmartPointer<vtkUnstructuredGrid> Read(const char* path)
{
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName(path);
  r->Update();
  vtkSmartPointer<vtkUnstructuredGrid> g = r->GetOutput();
  return g;
}

struct PartitionRun
{
  double seconds = 0, peakRatio = 0;
  int bricks = 0;
  double perMillion = 0;
};

PartitionRun RunPartition(vtkUnstructuredGrid* g, const char* label)
{
  PartitionRun r;
  const double inputMB = g->GetActualMemorySize() / 1024.0;
  vtkNew<vtkHybridVolumeBrickPartition> p;
  p->SetInputData(g);
  const long rss0 = StatusKB("VmRSS:");
  ResetPeak();
  double t = hvtest::Seconds();
  p->Update();
  r.seconds = hvtest::Seconds() - t;
  const long peak = StatusKB("VmHWM:");
  r.peakRatio = (peak - rss0) / 1024.0 / inputMB;
  r.bricks = p->GetNumberOfBricks();
  r.perMillion = 1e6 * r.bricks / g->GetNumberOfCells();
  std::printf("  %s: %lld cells, %lld points, input %.0f MB, %d bricks, duplication %.3f, output+temporaries peak %.0f MB\n",
    label, static_cast<long long>(g->GetNumberOfCells()), static_cast<long long>(g->GetNumberOfPoints()), inputMB,
    r.bricks, p->GetDuplicationFactor(), (peak - rss0) / 1024.0);
  return r;
}
}

int main(int argc, char** argv)
{
  const char* demoPath = std::getenv("HYBRIDVOLUME_DEMO_MESH");
  const char* meshPath = nullptr;
  bool skip6 = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--demo") && i + 1 < argc)
      demoPath = argv[++i];
    else if (!std::strcmp(argv[i], "--mesh") && i + 1 < argc)
      meshPath = argv[++i];
    else if (!std::strcmp(argv[i], "--skip-6m"))
      skip6 = true;
  }
  std::printf("SMP backend %s, %d threads\n", vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads());

  // ---- 1M cells.
  double t = hvtest::Seconds();
  vtkSmartPointer<vtkUnstructuredGrid> m1 = meshPath ? Read(meshPath) : hvtest::MakeMixedMesh(100, 80, 50, 0.4, true, false);
  std::printf("  1M mesh %s in %.2f s\n", meshPath ? "read" : "built", hvtest::Seconds() - t);
  // Baseline: a deep copy of the grid.
  t = hvtest::Seconds();
  {
    vtkNew<vtkUnstructuredGrid> copy;
    copy->DeepCopy(m1);
  }
  const double copy1 = hvtest::Seconds() - t;
  PartitionRun p1 = RunPartition(m1, "1M");

  // ---- Re-classification of ~300 bricks after a DOI change.
  vtkNew<vtkHybridVolumeBrickPartition> p300;
  p300->SetInputData(m1);
  p300->SetMaxCellsPerBrick(4096);
  p300->Update();
  vtkNew<vtkHybridVolumeBrickClassifier> cls;
  cls->SetInputConnection(p300->GetOutputPort());
  cls->SetScalarArrayName(meshPath ? "Temperature" : "Smooth");
  cls->SetByteBudget(vtkIdType(16) << 20);
  cls->Update();
  vtkNew<vtkFloatArray> doi;
  doi->DeepCopy(m1->GetPointData()->GetArray(hv::BrickArrays::DOI));
  for (vtkIdType i = 0; i < doi->GetNumberOfTuples(); i += 3)
    doi->SetValue(i, 1.0f - doi->GetValue(i));
  vtkNew<vtkUnstructuredGrid> step;
  step->ShallowCopy(m1);
  step->GetPointData()->RemoveArray(hv::BrickArrays::DOI);
  step->GetPointData()->AddArray(doi);
  p300->SetInputData(step);
  t = hvtest::Seconds();
  p300->Update();
  const double refresh = hvtest::Seconds() - t;
  t = hvtest::Seconds();
  cls->Update();
  const double reclass = hvtest::Seconds() - t;
  const int nb300 = p300->GetNumberOfBricks();

  // ---- Splat resampling of the largest brick of the default 1M partition.
  vtkNew<vtkHybridVolumeBrickPartition> pd;
  pd->SetInputData(m1);
  pd->Update();
  int largest = 0;
  for (unsigned b = 0; b < pd->GetOutput()->GetNumberOfPartitions(); ++b)
    if (pd->GetOutput()->GetPartition(b)->GetNumberOfCells() > pd->GetOutput()->GetPartition(largest)->GetNumberOfCells())
      largest = static_cast<int>(b);
  vtkNew<vtkPartitionedDataSet> one;
  one->SetPartition(0, pd->GetOutput()->GetPartition(largest));
  const vtkIdType brickCells = one->GetPartition(0)->GetNumberOfCells();
  double splat = 0, exact = 0;
  int dims[3] = { 0, 0, 0 };
  for (int mode : { vtkHybridVolumeBrickResampler::SPLAT, vtkHybridVolumeBrickResampler::EXACT })
  {
    vtkNew<vtkHybridVolumeBrickResampler> rs;
    rs->SetInputData(one);
    rs->SetMode(mode);
    rs->SetScalarArrayName(meshPath ? "Temperature" : "Smooth");
    rs->SetOnDemand(true);
    rs->Update();
    t = hvtest::Seconds();
    vtkImageData* img = rs->GetBrickImage(0);
    (mode == vtkHybridVolumeBrickResampler::SPLAT ? splat : exact) = hvtest::Seconds() - t;
    img->GetDimensions(dims);
  }

  // ---- Demo mesh bricks per million cells.
  PartitionRun pdemo;
  if (demoPath)
  {
    auto demo = Read(demoPath);
    pdemo = RunPartition(demo, "demo");
  }

  // ---- 6.7M cells.
  PartitionRun p6;
  double copy6 = 0;
  if (!skip6)
  {
    m1 = nullptr;
    step->Initialize();
    p300->SetInputData(nullptr);
    pd->SetInputData(nullptr);
    t = hvtest::Seconds();
    auto m6 = hvtest::MakeMixedMesh(200, 134, 100, 0.4, true, false);
    std::printf("  6.7M mesh built in %.2f s\n", hvtest::Seconds() - t);
    t = hvtest::Seconds();
    {
      vtkNew<vtkUnstructuredGrid> copy;
      copy->DeepCopy(m6);
    }
    copy6 = hvtest::Seconds() - t;
    p6 = RunPartition(m6, "6.7M");
  }

  std::printf("\n| %-52s | %-16s | %-10s | %s\n", "measure", "value", "target", "notes");
  std::printf("|%s|%s|%s|%s\n", std::string(54, '-').c_str(), std::string(18, '-').c_str(), std::string(12, '-').c_str(),
    "---");
  Row("partition 1M mixed cells", p1.seconds, "s", "<= 2 s",
    "deep copy of the grid " + std::to_string(copy1) + " s (x" + std::to_string(p1.seconds / copy1) + ")");
  if (!skip6)
    Row("partition 6.7M mixed cells", p6.seconds, "s", "<= 15 s",
      "deep copy " + std::to_string(copy6) + " s (x" + std::to_string(p6.seconds / copy6) + ")");
  Row("peak extra memory / input grid, 1M", p1.peakRatio, "x", "<= 1.5x", "VmHWM after - VmRSS before, output included");
  if (!skip6)
    Row("peak extra memory / input grid, 6.7M", p6.peakRatio, "x", "<= 1.5x", "");
  Row(("re-classification after a DOI change, " + std::to_string(nb300) + " bricks").c_str(), 1e3 * reclass, "ms",
    "<= 50 ms", "partition field-only refresh before it: " + std::to_string(1e3 * refresh) + " ms");
  Row(("splat resampling of one " + std::to_string(brickCells) + "-cell brick").c_str(), 1e3 * splat, "ms", "<= 100 ms",
    std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " voxels; exact mode " +
      std::to_string(1e3 * exact) + " ms");
  if (demoPath)
    Row("bricks per million cells, demo mesh", pdemo.perMillion, "", "report", std::to_string(pdemo.bricks) + " bricks");
  Row("bricks per million cells, 1M mesh", p1.perMillion, "", "report", std::to_string(p1.bricks) + " bricks");
  if (!skip6)
    Row("bricks per million cells, 6.7M mesh", p6.perMillion, "", "report", std::to_string(p6.bricks) + " bricks");
  return 0;
}
