// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The state vtkOpenGLHybridVolumeMapper keeps between renders, shared by its two
// source files: vtkOpenGLHybridVolumeMapper.cxx (a render: frame, view, bricks drawn
// front to back) and vtkOpenGLHybridVolumeMapperBricks.cxx (the bricks: meshes,
// fields, classes, residency and uploads). Private to the module.
#ifndef vtkOpenGLHybridVolumeMapperInternals_h
#define vtkOpenGLHybridVolumeMapperInternals_h

#include "vtkOpenGLHybridVolumeMapper.h"

#include "hvBrickPasses.h"
#include "hvBrickUpload.h"
#include "hvCacheKeys.h"
#include "hvCamera.h"
#include "hvGPUBrick.h"
#include "hvMagnify.h"
#include "hvOptics.h"
#include "hvProgramCache.h"
#include "hvResidencyManager.h"

#include "hvBrickSet.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkHybridVolumeBrickResampler.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

using Brick = hv::GPUBrick;
using hv::TextureBuffer;

struct vtkOpenGLHybridVolumeMapper::vtkInternals
{
  // Mesh preparation, cached while points and cells (and the need for interior data) stay.
  std::vector<std::unique_ptr<Brick>> Bricks;
  vtkNew<vtkHybridVolumeBrickPartition> Partition;
  vtkSmartPointer<vtkPartitionedDataSet> Parts;
  hv::BrickSet Set; // the typed view of Parts (hvBrickSet.h), valid while Parts lives
  // The resampling of the structured bricks, from the input's fields (the classes come
  // from ClassifyBrickSet); redone when the fields, the budget or the resolution change
  // (ClassKey).
  vtkNew<vtkHybridVolumeBrickResampler> Resampler;
  hv::ClassKey ClassKey;
  // The DOI filter's point DOI and the fields it was computed for.
  vtkSmartPointer<vtkDataArray> FilterDOI;
  hv::FieldsKey FilterDOIKey;
  // The texture memory manager: the budget, each brick's class and residency for the
  // view, and every upload and eviction (hvResidencyManager.h).
  hv::ResidencyManager Residency;
  // The optics the bricks' structured-form errors were evaluated for (PromotableBricks).
  std::array<double, 8> OpticsKey{};
  // An eye inside the mesh: the brick and cell around it (-1: none), found for the
  // eye position EyeAt of mesh build EyeBuild.
  int EyeBrick = -1, EyeBuild = -1;
  std::vector<int> EyeCells; // GPUMesh::CellsAround (at most hv::MaxEyeCells)
  glm::dvec3 EyeAt{ 0.0 };
  double MaxCellDiameter = 0.0;
  double SamplingDiameter = 0.0; // MaxCellDiameter, or the mapper's GlobalMaxCellDiameter
  vtkOpenGLRenderWindow* BudgetWindow = nullptr; // the context ReportedGPUBytes is of
  long long ReportedGPUBytes = 0;                // GPU memory its driver reports (0: none)
  vtkIdType MeshCellsPerBrick = 0;
  std::array<double, 6> MeshRegion{ { 0, -1, 0, -1, 0, -1 } }; // (none: min > max)
  bool MeshValid = false;
  // Identity of the geometry the preparation was built from: the points and cells
  // objects (not the grid: a reader's new time step is a new grid that may share
  // them) and their modification times (global and increasing, so a new object at a
  // recycled address still differs).
  vtkMTimeType MeshTime = 0;
  const void* MeshPoints = nullptr;
  const void* MeshCells = nullptr;
  bool MeshInterior = false;
  bool ScalarOnCells = false;
  hv::DOISource DOIMode = hv::DOISource::Constant; // where the samples' DOI comes from
  double ScalarRange[2] = { 0.0, 0.0 };

  vtkOpenGLRenderWindow* Window = nullptr; // the context the resources live in
  TextureBuffer ColorMap;
  std::vector<float> ColorMapValues; // what ColorMap holds
  int ColorMapNodes = 0;
  TextureBuffer OpacityMap; // FieldArrays::DOIFunction: (x, d) nodes on the window axis
  std::vector<float> OpacityMapValues;
  int OpacityMapNodes = 0;
  hv::PeelTargets Targets;
  // The frame being rendered: what Render's steps (PrepareFrame, PrepareView,
  // DrawBricks) share.
  struct FrameState
  {
    int Size[2] = { 0, 0 }, Origin[2] = { 0, 0 }; // the renderer's tile
    int Preset = STILL, Scale = 1, RaySize[2] = { 0, 0 }; // rays: Size / Scale
    int Scheme = MEAN_VALUE;
    double MeanValueSpacing = 0.25, LinearSpacing = 1.0 / 16; // ll, lc (cell diameters)
    bool WantInterior = false; // the scheme samples in the walk
    int MaxBrickCells = 0;
    hv::FieldArrays Fields{ nullptr, false, nullptr, false, nullptr, nullptr, false };
    hv::FieldsKey FieldsKey; // the fields' identity (arrays, modification times)
    hv::PinholeCamera Pinhole; // the reference renderer's camera model (hvCamera.h)
    double Eye[3] = { 0, 0, 0 };
    vtkMatrix4x4* WCDC = nullptr; // the camera's world to clip (the camera owns it)
    vtkVolumeProperty* Property = nullptr;
    std::vector<int> Order; // the bricks front to back
    // The plan of the bricks a render draws, in order: each brick's class in this
    // frame and whether it is walked, marched through its box, or peeled.
    struct BrickDraw
    {
      int Brick;
      hv::BrickClass Class;
      bool MakeVolume; // its structured form is made first (on demand)
      bool BoxMarch;   // one pass from box face to box face
    };
    std::vector<BrickDraw> Plan;
    hv::PassSources Sources;
    hv::FrameUniforms Uniforms;
  } Frame;
  hv::Magnifier Magnifier; // the interactive preset's
  hv::ProgramCache Programs; // the brick passes' programs, one per variant
  vtkNew<vtkImageData> LastImage;

  // Progressive still rendering: the view and scene of the last render, and the
  // position in its front-to-back order where the next render goes on.
  hv::ProgressKey ProgressKey;
  std::size_t ProgressNext = 0;

  void ReleaseGL(vtkWindow* window)
  {
    this->ClassKey = {}; // the structured bricks' 3D textures go with the context
    this->ProgressKey = {}; // and the accumulation buffer
    this->Residency.Release(this->Bricks, window);
    this->ColorMap.Release(window);
    this->OpacityMap.Release(window);
    this->OpacityMapValues.clear();
    this->Targets.Release(window);
    this->Magnifier.Release(window);
    this->Programs.ReleaseGraphicsResources(window);
    this->Window = nullptr;
  }
};

#endif
