// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOpenGLHybridVolumeMapper.h"

#include "hvBrickBudget.h"
#include "hvBrickPasses.h"
#include "hvBrickUpload.h"
#include "hvBrickView.h"
#include "hvBrush.h"
#include "hvCamera.h"
#include "hvGPUBrick.h"
#include "hvMagnify.h"
#include "hvOptics.h"
#include "hvQualityPresets.h"
#include "hvRGBAImage.h"
#include "hvOpenGL.h"
#include "hvProgramCache.h"
#include "hvVTKArrays.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeBrickClassifier.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkHybridVolumeBrickResampler.h"
#include "vtkHybridVolumeDOIFilter.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "hvCompositeFS.h"
#include "hvCrossingFS.h"
#include "hvCrossingVS.h"
#include "hvMagnifyFS.h"
#include "hvQuadVS.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkOpenGLHybridVolumeMapper);

using Brick = hv::GPUBrick;
using hv::TextureBuffer;

namespace
{
// The composite and magnification shaders, prepared as the brick passes' are
// (hvProgramCache.h).
std::string PrepareSource(const char* source)
{
  return hv::PrepareSource(source);
}

// The frame's programs: the variant of the paths the scene needs (optical model,
// boundary mode, scheme, where the fields live, interior samples, the largest cell),
// compiled per pass by the mapper's program cache.
hv::PassSources MakeSources(hv::ProgramCache& programs, int model, int boundary, int scheme,
  bool scalarOnCells, int doiMode, bool interior, int maxCellPoints, int maxCellEdges)
{
  hv::PassSources sources;
  sources.Programs = &programs;
  hv::ShaderVariant& v = sources.Scene;
  v.Model = model;
  v.Boundary = boundary;
  v.Scheme = scheme;
  v.ScalarOnCells = scalarOnCells;
  v.DOIMode = doiMode;
  v.Interior = interior;
  v.MaxPoints = maxCellPoints;
  v.MaxEdges = maxCellEdges;
  sources.QuadVS = PrepareSource(hvQuadVS);
  return sources;
}

// The scheme and the spacings ll, lc (in units of the largest cell diameter) of a
// quality preset; CUSTOM keeps the mapper's.
void PresetSettings(int preset, int& scheme, double& ll, double& lc)
{
  hv::QualityPreset p;
  if (hv::GetQualityPreset(preset, p))
  {
    scheme = p.LinearScheme ? vtkHybridVolumeMapper::LINEAR : scheme;
    ll = p.MeanValueSpacing;
    lc = p.LinearSpacing;
  }
}

// Reads the bound framebuffer's image (w x h, premultiplied RGBA) into rgba.
void ReadImage(vtkFloatArray* rgba, int w, int h)
{
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
}
}

struct vtkOpenGLHybridVolumeMapper::vtkInternals
{
  // Mesh preparation, cached while points and cells (and the need for interior data) stay.
  std::vector<std::unique_ptr<Brick>> Bricks;
  vtkNew<vtkHybridVolumeBrickPartition> Partition;
  vtkSmartPointer<vtkPartitionedDataSet> Parts;
  // Classification of the bricks and resampling of the structured ones, redone when
  // the fields, the budget or the resolution change (ClassKey).
  vtkNew<vtkHybridVolumeBrickClassifier> Classifier;
  vtkNew<vtkHybridVolumeBrickResampler> Resampler;
  std::string ClassKey;
  // The texture memory manager (hvBrickBudget.h): the bricks' bytes and importance
  // order from the classification (Budgeted: the budget applies), and the view and
  // classification the current residency was assigned for.
  hv::BrickBudget Budget;
  bool Budgeted = false;
  vtkIdType BudgetBytes = 0;
  std::string ResidencyKey;
  // An eye inside the mesh: the brick and cell around it (-1: none), found for the
  // eye position EyeAt of mesh build EyeBuild.
  int EyeBrick = -1, EyeBuild = -1;
  std::vector<int> EyeCells; // GPUMesh::CellsAround (at most hv::MaxEyeCells)
  glm::dvec3 EyeAt{ 0.0 };
  double MaxCellDiameter = 0.0;
  vtkIdType MeshCellsPerBrick = 0;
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
  int DOIMode = 0; // 0 constant 1, 1 points, 2 cells, 3 the scalar opacity function of s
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
    std::string FieldKey; // the fields' identity (names, arrays, modification times)
    hv::PinholeCamera Pinhole; // the reference renderer's camera model (hvCamera.h)
    double Eye[3] = { 0, 0, 0 };
    vtkMatrix4x4* WCDC = nullptr; // the camera's world to clip (the camera owns it)
    vtkVolumeProperty* Property = nullptr;
    std::vector<int> Order; // the bricks front to back
    hv::PassSources Sources;
    hv::FrameUniforms Uniforms;
  } Frame;
  hv::Magnifier Magnifier; // the interactive preset's
  hv::ProgramCache Programs; // the brick passes' programs, one per variant
  vtkNew<vtkImageData> LastImage;

  // Progressive still rendering: the view and scene of the last render, and the
  // position in its front-to-back order where the next render goes on.
  std::string ProgressKey;
  std::size_t ProgressNext = 0;

  void ReleaseGL(vtkWindow* window)
  {
    this->ClassKey.clear(); // the structured bricks' 3D textures go with the context
    this->ResidencyKey.clear();
    this->ProgressKey.clear(); // and the accumulation buffer
    for (auto& b : this->Bricks)
    {
      b->Release(window);
    }
    this->ColorMap.Release(window);
    this->OpacityMap.Release(window);
    this->OpacityMapValues.clear();
    this->Targets.Release(window);
    this->Magnifier.Release(window);
    this->Programs.ReleaseGraphicsResources(window);
    this->Window = nullptr;
  }
};

vtkOpenGLHybridVolumeMapper::vtkOpenGLHybridVolumeMapper()
  : Internals(new vtkInternals)
{
}

vtkOpenGLHybridVolumeMapper::~vtkOpenGLHybridVolumeMapper() = default;

void vtkOpenGLHybridVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Internals->Window)
  {
    this->Internals->ReleaseGL(window);
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

bool vtkOpenGLHybridVolumeMapper::IsSupported(vtkRenderWindow* window)
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    this->SupportMessage = window ? std::string("the render window is a ") +
        window->GetClassName() + ", not an OpenGL render window"
                                  : std::string("no render window");
    return false;
  }
  int major = 0, minor = 0;
  gl->GetOpenGLVersion(major, minor);
  if (major * 10 + minor < 33)
  {
    this->SupportMessage = "vtkHybridVolumeMapper needs OpenGL 3.3 core or newer; the context "
                           "reports " +
      std::to_string(major) + "." + std::to_string(minor) +
      " (or the window has not been rendered yet)";
    return false;
  }
  this->SupportMessage =
    "OpenGL " + std::to_string(major) + "." + std::to_string(minor) + ": supported";
  return true;
}

vtkImageData* vtkOpenGLHybridVolumeMapper::GetLastImage()
{
  return this->Internals->LastImage;
}


bool vtkOpenGLHybridVolumeMapper::PrepareBricks(vtkUnstructuredGrid* input, bool interior)
{
  vtkInternals& in = *this->Internals;
  in.Parts = nullptr;
  in.MaxCellDiameter = 0.0;
  double root[6];
  input->GetBounds(root);
  if (this->MaxCellsPerBrick > 0 && input->GetNumberOfCells() > this->MaxCellsPerBrick)
  {
    in.Partition->SetInputData(input);
    in.Partition->SetMaxCellsPerBrick(this->MaxCellsPerBrick);
    in.Partition->SetComputeCaps(true); // the brick entries (hvGPUBrick.h AddCaps)
    in.Partition->Update();
    in.Parts = in.Partition->GetOutput();
    for (unsigned int p = 0; p < in.Parts->GetNumberOfPartitions(); ++p)
    {
      auto brick = std::make_unique<Brick>();
      brick->Grid = vtkUnstructuredGrid::SafeDownCast(in.Parts->GetPartition(p));
      if (!brick->Grid)
      {
        brick->Grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
      }
      brick->PointIds =
        vtkIdTypeArray::SafeDownCast(brick->Grid->GetPointData()->GetArray("vtkOriginalPointIds"));
      brick->CellIds =
        vtkIdTypeArray::SafeDownCast(brick->Grid->GetCellData()->GetArray("vtkOriginalCellIds"));
      vtkDataArray* box = brick->Grid->GetFieldData()->GetArray("hvBrickBounds");
      if (!box || box->GetNumberOfValues() < 6 ||
        (brick->Grid->GetNumberOfCells() > 0 && (!brick->PointIds || !brick->CellIds)))
      {
        vtkErrorMacro("brick " << p << " of the partition lacks its bounds or original ids");
        return false;
      }
      brick->Clip = true;
      for (int k = 0; k < 6; ++k)
      {
        // Faces on the grid's bounds are not shared with another brick: unbounded, so
        // boundary samples there are never clipped away.
        const double v =
          box->GetComponent(k / box->GetNumberOfComponents(), k % box->GetNumberOfComponents());
        brick->Box[k] = v == root[k] ? (k % 2 ? VTK_DOUBLE_MAX : -VTK_DOUBLE_MAX) : v;
      }
      in.Bricks.push_back(std::move(brick));
    }
    input->BuildLinks(); // for the cut faces below
  }
  else
  {
    auto brick = std::make_unique<Brick>();
    brick->Grid = input;
    in.Bricks.push_back(std::move(brick));
  }

  // The bricks' GPU meshes are independent: built in parallel (vtkSMPTools; the
  // input is only read, its links were built above). Messages are reported after.
  const vtkIdType nb = static_cast<vtkIdType>(in.Bricks.size());
  std::vector<std::string> errors(nb);
  std::vector<hv::MeshReport> reports(nb);
  vtkSMPTools::For(0, nb, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        Brick& b = *in.Bricks[p];
        if (b.Grid->GetNumberOfCells() > 0 &&
          !hv::BuildBrickMesh(b, input, interior, errors[p], reports[p]) && errors[p].empty())
        {
          errors[p] = "cannot prepare brick " + std::to_string(p);
        }
      }
    });
  hv::MeshReport total;
  for (vtkIdType p = 0; p < nb; ++p)
  {
    if (!errors[p].empty())
    {
      vtkErrorMacro(<< errors[p]);
      return false;
    }
    // (A cell straddling several bricks counts in each.)
    total.SkippedCells += reports[p].SkippedCells;
    total.InvertedCells += reports[p].InvertedCells;
    total.DegenerateCells += reports[p].DegenerateCells;
    total.NonClosedCells += reports[p].NonClosedCells;
    total.NonManifoldTriangles += reports[p].NonManifoldTriangles;
    in.MaxCellDiameter = std::max(in.MaxCellDiameter, in.Bricks[p]->Mesh.MaxCellDiameter);
  }
  const std::string warning = hv::MeshWarning(total);
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  return true;
}

bool vtkOpenGLHybridVolumeMapper::ClassifyBricks(
  vtkDataArray* scalars, vtkDataArray* pointDOI, bool classify, int scheme, vtkIdType budget)
{
  vtkInternals& in = *this->Internals;
  const double classifyStart = vtkTimerLog::GetUniversalTime();
  double resampleStart = classifyStart;
  const int nb = static_cast<int>(in.Bricks.size());
  for (auto& b : in.Bricks)
  {
    b->Class = hv::BrickClass::Unstructured;
  }
  if (classify)
  {
    // The bricks with the two point fields the classifier and resampler read.
    vtkNew<vtkPartitionedDataSet> parts;
    parts->SetNumberOfPartitions(nb);
    for (int p = 0; p < nb; ++p)
    {
      Brick& b = *in.Bricks[p];
      auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
      g->ShallowCopy(b.Grid);
      const vtkIdType np = g->GetNumberOfPoints();
      vtkNew<vtkFloatArray> s, d;
      s->SetName("hvScalar");
      d->SetName("hvDOI");
      s->SetNumberOfTuples(np);
      d->SetNumberOfTuples(np);
      for (vtkIdType i = 0; i < np; ++i)
      {
        const vtkIdType ip = b.InputPoint(i);
        s->SetValue(i, static_cast<float>(hv::TupleValue(scalars, ip, this->ScalarComponent)));
        d->SetValue(i, pointDOI ? hv::ClampedDOI(pointDOI->GetComponent(ip, 0)) : 1.0f);
      }
      g->GetPointData()->AddArray(s);
      g->GetPointData()->AddArray(d);
      parts->SetPartition(p, g);
    }
    in.Classifier->SetInputData(parts);
    in.Classifier->SetScalarArrayName("hvScalar");
    in.Classifier->SetDOIArrayName("hvDOI");
    in.Classifier->SetByteBudget(budget);
    in.Classifier->Update();
    resampleStart = vtkTimerLog::GetUniversalTime();
    this->LastClassifySeconds = resampleStart - classifyStart;
    in.Resampler->SetInputConnection(in.Classifier->GetOutputPort());
    in.Resampler->SetMode(vtkHybridVolumeBrickResampler::EXACT);
    in.Resampler->SetInterpolationScheme(scheme == ISOPARAMETRIC
        ? vtkHybridVolumeBrickResampler::ISOPARAMETRIC
        : vtkHybridVolumeBrickResampler::MEAN_VALUE);
    in.Resampler->SetScalarArrayName("hvScalar");
    in.Resampler->SetDOIArrayName("hvDOI");
    in.Resampler->SetResolutionScale(this->ResampleResolutionScale);
    in.Resampler->OnDemandOn();
    in.Resampler->Update();
    for (int p = 0; p < nb && p < in.Classifier->GetNumberOfBricks(); ++p)
    {
      in.Bricks[p]->Class = static_cast<hv::BrickClass>(in.Classifier->GetBrickClass(p));
    }
    // The budget covers every texture the bricks hold (AssignResidency, per view:
    // hvBrickBudget.h). Each visible non-empty brick holds at least its structured
    // form; the most important ones, in the classifier's order, are promoted to cell
    // by cell while the difference fits. (The classifier's own choice sizes texture
    // sets from topology counts, about half of what this mapper uploads, and leaves
    // the structured bricks out: it decides which bricks are empty, the budget the
    // rest.)
    hv::BrickBudget& bb = in.Budget;
    bb.BaseClass.assign(nb, hv::BrickClass::Empty);
    bb.StructuredBytes.assign(nb, 0);
    bb.UnstructuredBytes.assign(nb, 0);
    bb.ByImportance.clear();
    for (int p = 0; p < nb; ++p)
    {
      Brick& b = *in.Bricks[p];
      bb.BaseClass[p] = b.Class;
      if (b.Class != hv::BrickClass::Empty)
      {
        bb.ByImportance.push_back(p);
        bb.StructuredBytes[p] = hv::StructuredBrickBytes(b, this->ResampleResolutionScale);
        bb.UnstructuredBytes[p] = hv::UnstructuredBrickBytes(b.Mesh);
      }
    }
    std::stable_sort(bb.ByImportance.begin(), bb.ByImportance.end(),
      [&](int x, int y)
      { return in.Classifier->GetBrickImportance(x) > in.Classifier->GetBrickImportance(y); });
  }
  in.Budgeted = classify;
  in.BudgetBytes = budget;
  in.ResidencyKey.clear();
  for (int p = 0; p < nb; ++p)
  {
    Brick& b = *in.Bricks[p];
    if (b.Volume)
    {
      b.Volume->ReleaseGraphicsResources(in.Window);
      b.Volume = nullptr;
      b.VolumeBytes = 0;
    }
  }
  this->NumberOfResampledBricks = 0;
  // Structured bricks are resampled when first drawn (UploadBrickVolume).
  this->LastResampleSeconds = vtkTimerLog::GetUniversalTime() - resampleStart;
  return true;
}

// An eye inside the mesh: the cells around it (GPUMesh::CellsAround) in the brick
// whose box holds it; searched again when the eye or the mesh changes.
void vtkOpenGLHybridVolumeMapper::FindEye(const double eye[3])
{
  vtkInternals& in = *this->Internals;
  const glm::dvec3 E(eye[0], eye[1], eye[2]);
  if (in.EyeBuild != this->NumberOfMeshBuilds || in.EyeAt != E)
  {
    in.EyeBuild = this->NumberOfMeshBuilds;
    in.EyeAt = E;
    in.EyeBrick = -1;
    in.EyeCells.clear();
    for (std::size_t p = 0; p < in.Bricks.size() && in.EyeBrick < 0; ++p)
    {
      const Brick& b = *in.Bricks[p];
      bool inBox = true;
      for (int k = 0; k < 3; ++k)
      {
        inBox = inBox && E[k] >= b.CellBox[2 * k] && E[k] <= b.CellBox[2 * k + 1] &&
          (!b.Clip || (E[k] >= b.Box[2 * k] && E[k] < b.Box[2 * k + 1]));
      }
      if (inBox)
      {
        in.EyeCells = b.Mesh.CellsAround(E, hv::MaxEyeCells);
        in.EyeBrick = in.EyeCells.empty() ? -1 : static_cast<int>(p);
      }
    }
  }
}

// The texture bytes the GPU holds: each brick's buffers and 3D texture (by class),
// the colour map and the rw x rh screen targets.
void vtkOpenGLHybridVolumeMapper::CountTextureBytes(int w, int h, int rw, int rh, int scale)
{
  vtkInternals& in = *this->Internals;
  this->TextureBytes = static_cast<vtkIdType>(in.ColorMap.Bytes + in.OpacityMap.Bytes);
  this->UnstructuredTextureBytes = 0;
  this->StructuredTextureBytes = 0;
  for (auto& b : in.Bricks)
  {
    const vtkIdType bytes = hv::HeldBytes(*b);
    (b->Class == hv::BrickClass::Unstructured ? this->UnstructuredTextureBytes : this->StructuredTextureBytes) += bytes;
    this->TextureBytes += bytes;
  }
  this->TextureBytes += static_cast<vtkIdType>(hv::PeelTargets::Bytes(rw, rh));
  if (scale > 1)
  {
    this->TextureBytes += static_cast<vtkIdType>(hv::Magnifier::Bytes(w, h, rw, rh));
  }
}

// The texture memory manager: which bricks the GPU holds for this view, in which
// form (hvBrickBudget.h), reassigned when the visible bricks or the classification
// change. Without classification every visible brick is cell by cell.
void vtkOpenGLHybridVolumeMapper::AssignResidency(const std::vector<char>& visible)
{
  vtkInternals& in = *this->Internals;
  std::string key(visible.begin(), visible.end());
  key += in.ClassKey + ':' + std::to_string(in.EyeBrick) + ':' +
    std::to_string(this->InteractiveUnstructuredShare);
  if (key == in.ResidencyKey)
  {
    return;
  }
  in.ResidencyKey = key;
  const int nb = static_cast<int>(in.Bricks.size());
  hv::Residency r;
  if (in.Budgeted)
  {
    r = hv::AssignResidency(in.Budget, visible, in.BudgetBytes, this->InteractiveUnstructuredShare);
  }
  else
  {
    r.Class.assign(nb, hv::BrickClass::Unstructured);
    r.InteractiveClass = r.Class;
    r.Resident = visible;
  }
  if (in.EyeBrick >= 0)
  {
    // Rays from an eye inside the mesh start in its cell: only the walk can (its
    // brick is cell by cell whatever the budget; the budget may be exceeded by it).
    r.Class[in.EyeBrick] = r.InteractiveClass[in.EyeBrick] = hv::BrickClass::Unstructured;
    r.Resident[in.EyeBrick] = 1;
  }
  this->TextureBudgetExceeded = r.Exceeded;
  if (r.Exceeded)
  {
    vtkWarningMacro("the texture budget (" << in.BudgetBytes / 1048576.0
                                           << " MiB) is below what the visible structured bricks "
                                              "need ("
                                           << r.StructuredBytes / 1048576.0
                                           << " MiB): every brick is structured; lower "
                                              "ResampleResolutionScale to fit it");
  }
  this->NumberOfEmptyBricks = this->NumberOfUnstructuredBricks = this->NumberOfStructuredBricks = 0;
  this->NumberOfResidentBricks = 0;
  for (int p = 0; p < nb; ++p)
  {
    Brick& b = *in.Bricks[p];
    b.Class = r.Class[p];
    b.InteractiveClass = r.InteractiveClass[p];
    b.Resident = r.Resident[p] != 0;
    this->NumberOfResidentBricks += b.Resident ? 1 : 0;
    if (b.Grid->GetNumberOfCells() > 0)
    {
      ++(b.Class == hv::BrickClass::Empty
          ? this->NumberOfEmptyBricks
          : (b.Class == hv::BrickClass::Unstructured ? this->NumberOfUnstructuredBricks : this->NumberOfStructuredBricks));
    }
  }
}

// On demand: the resampled 3D texture of structured brick p, made the first time
// the brick is drawn after its classification (a brick outside the view is never
// resampled).
bool vtkOpenGLHybridVolumeMapper::UploadBrickVolume(int p)
{
  vtkInternals& in = *this->Internals;
  const double start = vtkTimerLog::GetUniversalTime();
  std::string error;
  if (!hv::UploadBrickVolume(*in.Bricks[p], in.Resampler->GetBrickImage(p), in.Window, error))
  {
    vtkErrorMacro("brick " << p << ": " << error);
    return false;
  }
  this->LastResampleSeconds += vtkTimerLog::GetUniversalTime() - start;
  ++this->NumberOfResampledBricks;
  return true;
}

// Uploads what each resident brick's class needs: geometry (walk mesh or boundary
// shell), the walk's cell sets, and the field values (cached by the fields' key);
// evicts the bricks that are not resident (AssignResidency). The scalar range covers
// every brick, resident or not.
bool vtkOpenGLHybridVolumeMapper::UploadBricks(
  vtkOpenGLRenderWindow* window, const std::string& key)
{
  vtkInternals& in = *this->Internals;
  const hv::FieldArrays& fields = in.Frame.Fields;
  // Linear cells (LinearCellTolerance): relative to the scalars' finite range; the
  // values are uploaded again when the tolerance changes. Not in the REFERENCE preset,
  // which converges to the continuous image.
  double linearTolerance[2] = { 0.0, 0.0 };
  if (this->LinearCellTolerance > 0.0 && fields.Scalars && !fields.ScalarsOnCells &&
    in.Frame.Preset != REFERENCE)
  {
    double range[2] = { 0.0, 0.0 };
    fields.Scalars->GetFiniteRange(range, this->ScalarComponent);
    linearTolerance[0] = this->LinearCellTolerance * std::max(range[1] - range[0], 0.0);
    linearTolerance[1] = this->LinearCellTolerance;
  }
  std::ostringstream valuesKey;
  valuesKey.precision(17);
  valuesKey << key << ":linear " << linearTolerance[0] << ' ' << linearTolerance[1];
  this->NumberOfLinearCells = 0;
  for (auto& brick : in.Bricks)
  {
    std::string error;
    if (!brick->Resident)
    {
      // Out of view: the GPU holds nothing of it.
      this->NumberOfEvictedBricks +=
        hv::EvictBrick(*brick, window, fields, this->ScalarComponent, valuesKey.str()) ? 1 : 0;
    }
    else if (!hv::UploadBrick(*brick, window, fields, this->ScalarComponent, valuesKey.str(),
               linearTolerance, error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
    this->NumberOfLinearCells += brick->Resident && brick->Class == hv::BrickClass::Unstructured ? brick->LinearCells : 0;
  }
  in.ScalarRange[0] = VTK_DOUBLE_MAX;
  in.ScalarRange[1] = -VTK_DOUBLE_MAX;
  for (auto& b : in.Bricks)
  {
    in.ScalarRange[0] = std::min(in.ScalarRange[0], b->ValueRange[0]);
    in.ScalarRange[1] = std::max(in.ScalarRange[1], b->ValueRange[1]);
  }
  if (!(in.ScalarRange[0] <= in.ScalarRange[1]))
  {
    in.ScalarRange[0] = in.ScalarRange[1] = 0.0;
  }
  in.ScalarOnCells = fields.ScalarsOnCells;
  in.DOIMode = fields.DOIOnCells
    ? 2
    : (fields.DOIFunction ? 3 : (fields.BrushDOI ? 4 : ((fields.DOI || this->DOIFilter) ? 1 : 0)));

  return true;
}

// The colour transfer function's nodes, normalized to its node range, which is the
// window (the scalar range when it has no nodes).
bool vtkOpenGLHybridVolumeMapper::UploadColorMap(
  vtkOpenGLRenderWindow* window, vtkVolumeProperty* property, double scalarWindow[2])
{
  vtkInternals& in = *this->Internals;
  vtkColorTransferFunction* ctf = property ? property->GetRGBTransferFunction(0) : nullptr;
  scalarWindow[0] = in.ScalarRange[0];
  scalarWindow[1] = in.ScalarRange[1];
  std::vector<float> nodes;
  if (ctf && ctf->GetSize() > 0)
  {
    const double* r = ctf->GetRange();
    scalarWindow[0] = r[0];
    scalarWindow[1] = r[1];
    const double span = r[1] > r[0] ? r[1] - r[0] : 1.0;
    for (int i = 0; i < ctf->GetSize(); ++i)
    {
      double node[6];
      ctf->GetNodeValue(i, node);
      nodes.push_back(static_cast<float>((node[0] - r[0]) / span));
      nodes.push_back(static_cast<float>(node[1]));
      nodes.push_back(static_cast<float>(node[2]));
      nodes.push_back(static_cast<float>(node[3]));
    }
  }
  if (!(scalarWindow[1] > scalarWindow[0]))
  {
    scalarWindow[1] = scalarWindow[0] + 1.0;
  }
  // Uploaded again only when the nodes change, not every frame.
  if (in.ColorMap.Texture && nodes == in.ColorMapValues)
  {
    return true;
  }
  in.ColorMapNodes = static_cast<int>(nodes.size() / 4);
  if (!in.ColorMap.Upload(window, nodes, 4, VTK_FLOAT, GL_RGBA32F))
  {
    vtkErrorMacro("cannot upload the colour map");
    return false;
  }
  in.ColorMapValues.swap(nodes);
  return true;
}

// The DOI function's nodes (FieldArrays::DOIFunction) on the colour map's window axis
// (the shader evaluates it at each sample's unclamped window position).
bool vtkOpenGLHybridVolumeMapper::UploadOpacityMap(
  vtkOpenGLRenderWindow* window, const double scalarWindow[2])
{
  vtkInternals& in = *this->Internals;
  std::vector<float> nodes;
  vtkPiecewiseFunction* pwf = in.DOIMode == 3 ? in.Frame.Fields.DOIFunction : nullptr;
  if (!pwf)
  {
    in.OpacityMapNodes = 0;
    return true;
  }
  const double span = scalarWindow[1] - scalarWindow[0];
  for (int i = 0; i < pwf->GetSize(); ++i)
  {
    double node[4];
    pwf->GetNodeValue(i, node);
    nodes.push_back(static_cast<float>((node[0] - scalarWindow[0]) / span));
    nodes.push_back(static_cast<float>(std::min(1.0, std::max(0.0, node[1]))));
    nodes.push_back(0.0f);
    nodes.push_back(0.0f);
  }
  if (nodes.empty())
  {
    nodes = { 0.0f, 1.0f, 0.0f, 0.0f }; // no nodes: DOI 1
  }
  in.OpacityMapNodes = static_cast<int>(nodes.size() / 4);
  if (in.OpacityMap.Texture && nodes == in.OpacityMapValues)
  {
    return true;
  }
  if (!in.OpacityMap.Upload(window, nodes, 4, VTK_FLOAT, GL_RGBA32F))
  {
    vtkErrorMacro("cannot upload the scalar opacity function");
    return false;
  }
  in.OpacityMapValues.swap(nodes);
  return true;
}

// The arrays a frame renders, by the mapper's names; false (with an error) if missing.
bool vtkOpenGLHybridVolumeMapper::FindFields(vtkUnstructuredGrid* input)
{
  hv::FieldArrays& fields = this->Internals->Frame.Fields;
  bool scalarsOnCells = false;
  vtkDataArray* scalars = this->FindScalarArray(input, &scalarsOnCells);
  const char* name = scalars ? scalars->GetName() : this->ScalarArrayName;
  if (!scalars)
  {
    vtkErrorMacro("scalar array '"
      << (name ? name : "(none: no active scalars; call SetScalarArrayName)") << "' not found ("
      << hv::ListArrays(input) << ")");
    return false;
  }
  if (this->ScalarComponent >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("scalar array '" << name << "' has " << scalars->GetNumberOfComponents()
                                   << " components; component " << this->ScalarComponent
                                   << " does not exist");
    return false;
  }
  bool doiOnCells = false;
  vtkDataArray* doiArray = hv::FindArray(input, this->DOIArrayName, &doiOnCells);
  if (this->DOIArrayName && !doiArray)
  {
    vtkErrorMacro(
      "DOI array '" << this->DOIArrayName << "' not found (" << hv::ListArrays(input) << ")");
    return false;
  }
  fields.Scalars = scalars;
  fields.ScalarsOnCells = scalarsOnCells;
  fields.DOI = doiArray;
  fields.DOIOnCells = doiOnCells;
  // The DOI as a function of the rendered scalar, evaluated at every sample (as the
  // continuous image defines it, not interpolated from the points): brushes on the
  // rendered array (the filter reads a vector's magnitude), or the scalar opacity function.
  vtkInternals& in = *this->Internals;
  fields.DOIFunction = nullptr;
  fields.BrushDOI = !doiArray && this->DOIFilter &&
    this->DOIFilter->IsFunctionOfArray(scalars->GetName()) &&
    (this->ScalarComponent < 0 || scalars->GetNumberOfComponents() == 1) &&
    this->DOIFilter->GetNumberOfBrushes() <= static_cast<int>(hv::MaxSampleBrushes);
  if (!doiArray && !this->DOIFilter && this->UsesOpacityDOI() && in.Frame.Property)
  {
    fields.DOIFunction = in.Frame.Property->GetScalarOpacity(0);
  }
  return true;
}

// The bricks and their GPU meshes, rebuilt only when the points, cells, bricking or
// the need for interior data change (meshTime: the geometry's modification time).
bool vtkOpenGLHybridVolumeMapper::EnsureMesh(
  vtkUnstructuredGrid* input, bool prepareInterior, vtkMTimeType& meshTime)
{
  vtkInternals& in = *this->Internals;
  meshTime = input->GetCells() ? input->GetCells()->GetMTime() : 0;
  meshTime = std::max(meshTime, input->GetPoints()->GetMTime());
  meshTime =
    std::max(meshTime, input->GetCellTypesArray() ? input->GetCellTypesArray()->GetMTime() : 0);
  meshTime = std::max(meshTime, input->GetFaces() ? input->GetFaces()->GetMTime() : 0);
  if (!in.MeshValid || in.MeshTime != meshTime || in.MeshPoints != input->GetPoints() ||
    in.MeshCells != input->GetCells() || in.MeshCellsPerBrick != this->MaxCellsPerBrick ||
    (prepareInterior && !in.MeshInterior))
  {
    in.MeshValid = false;
    if (in.Window)
    {
      for (auto& b : in.Bricks)
      {
        b->Release(in.Window);
      }
    }
    in.Bricks.clear();
    in.ClassKey.clear();
    const double t0 = vtkTimerLog::GetUniversalTime();
    const bool prepared = this->PrepareBricks(input, prepareInterior);
    this->LastPartitionSeconds = vtkTimerLog::GetUniversalTime() - t0;
    if (!prepared)
    {
      return false;
    }
    in.MeshValid = true;
    in.MeshTime = meshTime;
    in.MeshPoints = input->GetPoints();
    in.MeshCells = input->GetCells();
    in.MeshCellsPerBrick = this->MaxCellsPerBrick;
    ++this->NumberOfMeshBuilds;
    in.MeshInterior = prepareInterior;
  }
  return true;
}

// The fields on the bricks: classification (and resampling) when the fields, the
// budget or the scheme change, the DOI of brushes, and the value uploads; `key` gets
// the fields' identity. False on error.
bool vtkOpenGLHybridVolumeMapper::EnsureFields(
  vtkUnstructuredGrid* input, int preset, int scheme, vtkMTimeType meshTime, std::string& key)
{
  vtkInternals& in = *this->Internals;
  hv::FieldArrays& fields = in.Frame.Fields;
  vtkDataArray* scalars = fields.Scalars;
  const bool scalarsOnCells = fields.ScalarsOnCells;
  vtkDataArray* doiArray = fields.DOI;
  const bool doiOnCells = fields.DOIOnCells;
  std::ostringstream fieldKey;
  // The DOI as a function of the scalar: the classes weigh its values.
  vtkPiecewiseFunction* opacityDOI = fields.DOIFunction;
  fieldKey << scalars << ':' << scalars->GetMTime() << ':' << this->ScalarComponent << ':' << doiArray
      << ':' << (doiArray ? doiArray->GetMTime() : 0) << ':' << this->DOIGeneration << ':'
      << meshTime << ':' << input->GetMTime() << ':' << opacityDOI << ':'
      << (opacityDOI ? opacityDOI->GetMTime() : 0);
  // Classification needs point fields and bricks.
  // PRESENTATION and REFERENCE resample nothing: every non-empty brick cell by cell.
  const bool classify = in.Parts && in.Bricks.size() > 1 && !scalarsOnCells && !doiOnCells;
  const vtkIdType budget =
    (preset == PRESENTATION || preset == REFERENCE) ? VTK_ID_MAX : this->TextureBudget;
  std::ostringstream classKey;
  classKey << fieldKey.str() << ':' << classify << ':' << budget << ':'
           << this->ResampleResolutionScale << ':' << (scheme == ISOPARAMETRIC);
  const bool reclassify = classKey.str() != in.ClassKey;
  vtkSmartPointer<vtkDataArray> pointDOI;
  if (doiArray && !doiOnCells)
  {
    pointDOI = doiArray;
  }
  else if (!doiArray && this->DOIFilter)
  {
    bool stale = reclassify && classify;
    for (auto& b : in.Bricks)
    {
      stale = stale || b->FieldKey != hv::FieldKey(fieldKey.str(), *b);
    }
    if (stale)
    {
      vtkNew<vtkUnstructuredGrid> shallow;
      shallow->ShallowCopy(input);
      this->DOIFilter->SetInputData(shallow);
      this->DOIFilter->Update();
      pointDOI = this->DOIFilter->GetOutput()
        ? this->DOIFilter->GetOutput()->GetPointData()->GetArray(
            this->DOIFilter->GetOutputArrayName())
        : nullptr;
      this->DOIFilter->SetInputData(static_cast<vtkDataObject*>(nullptr));
      if (!pointDOI)
      {
        vtkErrorMacro(
          "the degree of interest could not be computed (" << hv::ListArrays(input) << ")");
        return false;
      }
    }
  }
  vtkSmartPointer<vtkDataArray> classDOI = pointDOI;
  if (opacityDOI && !pointDOI && reclassify && classify)
  {
    // Only the classification reads it at the points: the samples evaluate the function
    // of their own scalar (HV_DOI_MODE 3), so the uploads carry no DOI.
    vtkNew<vtkFloatArray> d;
    d->SetNumberOfTuples(scalars->GetNumberOfTuples());
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      const double s = hv::TupleValue(scalars, i, this->ScalarComponent);
      d->SetValue(i, std::isnan(s) ? 0.0f : static_cast<float>(opacityDOI->GetValue(s)));
    }
    classDOI = d;
  }
  if (reclassify && !this->ClassifyBricks(scalars, classDOI, classify, scheme, budget))
  {
    return false;
  }
  in.ClassKey = classKey.str();
  fields.PointDOI = fields.DOIFunction || fields.BrushDOI ? nullptr : pointDOI.GetPointer();
  key = fieldKey.str();
  return true;
}

std::vector<int> vtkOpenGLHybridVolumeMapper::FrontToBackOrder(const double eye[3])
{
  vtkInternals& in = *this->Internals;
  std::vector<int> order;
  if (in.Bricks.size() > 1 && in.Parts)
  {
    vtkNew<vtkIdList> ids;
    vtkHybridVolumeBrickPartition::GetFrontToBackOrder(in.Parts, eye, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      order.push_back(static_cast<int>(ids->GetId(i)));
    }
  }
  else
  {
    order.push_back(0);
  }
  return order;
}

std::string vtkOpenGLHybridVolumeMapper::ProgressKey(vtkMatrix4x4* wcdc, int rw, int rh,
  int preset, vtkVolumeProperty* property, vtkUnstructuredGrid* input, const std::string& fields)
{
  std::ostringstream progressKey;
  progressKey.precision(17);
  for (int k = 0; k < 16; ++k)
  {
    progressKey << wcdc->GetElement(k / 4, k % 4) << ' ';
  }
  progressKey << rw << ' ' << rh << ' ' << preset << ' ' << this->GetMTime() << ' '
              << (property ? property->GetMTime() : 0) << ' ' << input->GetMTime() << ' '
              << this->Internals->ClassKey << ' ' << fields;
  return progressKey.str();
}

// The interactive preset's image, magnified to full resolution (hvMagnify.h) among
// the rays that meet the mesh: the resident bricks' triangles tell which.
bool vtkOpenGLHybridVolumeMapper::Magnify(
  vtkOpenGLRenderWindow* window, const std::string& quadVS, const double eye[3], vtkMatrix4x4* wcdc)
{
  vtkInternals& in = *this->Internals;
  std::vector<Brick*> resident;
  for (auto& b : in.Bricks)
  {
    if (b->Resident)
    {
      resident.push_back(b.get());
    }
  }
  std::string error;
  const glm::dvec3 E(eye[0], eye[1], eye[2]);
  // From an eye inside the mesh every ray meets it. Without boundary samples the
  // volume fades to nothing at every edge (the rays' paths through the mesh shorten to
  // zero): only the silhouette's coverage is kept.
  const hv::Magnifier::Counting counting = in.EyeBrick >= 0
    ? hv::Magnifier::Everywhere
    : (this->BoundaryMode != BOUNDARY_NONE ? hv::Magnifier::Layers : hv::Magnifier::Coverage);
  hv::Magnifier::BoundaryOptics boundary;
  boundary.Mode = this->BoundaryMode;
  boundary.Opacity = static_cast<float>(this->ContextOpacity);
  for (int k = 0; k < 3; ++k)
  {
    boundary.Color[k] = static_cast<float>(this->BoundaryColor[k]);
  }
  boundary.LastComposited = !this->InteractiveSinglePeel;
  const bool ok = in.Magnifier.CountCrossings(window, in.Targets.VAO, PrepareSource(hvCrossingVS),
                    PrepareSource(hvCrossingFS), resident, E, wcdc, counting, error) &&
    in.Magnifier.Magnify(window, in.Targets.VAO, quadVS, PrepareSource(hvMagnifyFS),
      in.Targets.AccumTexture, this->InteractiveSubsampling, boundary, error);
  if (!ok)
  {
    vtkErrorMacro(<< error);
  }
  return ok;
}

// Render's first step: the fields, the quality preset, the bricks and their classes.
// False (with any error reported) when there is nothing to draw.
bool vtkOpenGLHybridVolumeMapper::PrepareFrame(
  vtkOpenGLRenderWindow* window, vtkUnstructuredGrid* input)
{
  vtkInternals& in = *this->Internals;
  vtkInternals::FrameState& f = in.Frame;
  f.Fields = hv::FieldArrays{ nullptr, false, nullptr, false, nullptr, nullptr, false };
  if (!this->FindFields(input))
  {
    return false;
  }
  const hv::FieldArrays& fields = f.Fields;

  // Quality. An interactive render: the window asks for more frames per second than
  // InteractiveUpdateRate. (Not the interactor's StillUpdateRate: ParaView's views
  // set DesiredUpdateRate for still renders above it.)
  f.Preset = this->QualityPreset;
  if (this->AutoInteractive && window->GetDesiredUpdateRate() > this->InteractiveUpdateRate)
  {
    f.Preset = INTERACTIVE;
  }
  this->LastQualityPreset = f.Preset;
  // The interactive preset casts one ray per scale x scale pixels and magnifies the
  // image (hvMagnify.h): on a software rasterizer the frame rate scales with the rays.
  f.Scale = f.Preset == INTERACTIVE ? this->InteractiveSubsampling : 1;
  f.RaySize[0] = std::max(1, (f.Size[0] + f.Scale - 1) / f.Scale);
  f.RaySize[1] = std::max(1, (f.Size[1] + f.Scale - 1) / f.Scale);
  f.Scheme = this->InterpolationScheme;
  f.MeanValueSpacing = this->MeanValueSpacing;
  f.LinearSpacing = this->LinearSpacing;
  PresetSettings(f.Preset, f.Scheme, f.MeanValueSpacing, f.LinearSpacing);
  const bool pointFields = !fields.ScalarsOnCells || (fields.DOI && !fields.DOIOnCells) ||
    (!fields.DOI && this->DOIFilter);
  f.WantInterior = f.Scheme != LINEAR && pointFields; // scheme samples in the walk
  // The mesh gets interior data also for an interactive frame whose still frames use
  // a scheme: it is prepared once, and both presets classify the bricks alike (the
  // interior records count against the budget).
  const bool prepareInterior = f.WantInterior ||
    (f.Preset == INTERACTIVE && this->InterpolationScheme != LINEAR && pointFields);

  vtkMTimeType meshTime = 0;
  if (!this->EnsureMesh(input, prepareInterior, meshTime))
  {
    return false;
  }
  this->MaximumCellDiameter = in.MaxCellDiameter;
  this->LastNumberOfBricks = static_cast<int>(in.Bricks.size());
  f.MaxBrickCells = 0;
  for (auto& b : in.Bricks)
  {
    f.MaxBrickCells = std::max(f.MaxBrickCells, static_cast<int>(b->Mesh.CellSizes.size()));
  }
  if (f.MaxBrickCells == 0)
  {
    return false;
  }
  in.Window = window;
  return this->EnsureFields(input, f.Preset, f.Scheme, meshTime, f.FieldKey);
}

// Render's second step: the camera, the bricks the GPU holds for this view, the
// colour map, the frame's uniforms and shaders and the targets. False on error.
bool vtkOpenGLHybridVolumeMapper::PrepareView(
  vtkRenderer* ren, vtkVolume* vol, vtkOpenGLRenderWindow* window)
{
  vtkInternals& in = *this->Internals;
  vtkInternals::FrameState& f = in.Frame;
  // Camera: the reference renderer's pinhole model, brick-local.
  vtkCamera* camera = ren->GetActiveCamera();
  if (camera->GetParallelProjection())
  {
    vtkWarningMacro("parallel projection is not supported; rendering as perspective");
  }
  const double aspect = static_cast<double>(f.Size[0]) / f.Size[1];
  f.Pinhole = hv::MakePinholeCamera(camera->GetPosition(), camera->GetFocalPoint(),
    camera->GetViewUp(), camera->GetViewAngle(), camera->GetUseHorizontalViewAngle(), f.Size[0],
    f.Size[1]);
  std::copy(camera->GetPosition(), camera->GetPosition() + 3, f.Eye);
  f.WCDC = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  this->FindEye(f.Eye);

  // Residency for this view: bricks outside the view frustum (or without boundary)
  // hold nothing on the GPU; the budget goes to the visible ones.
  std::vector<char> visible(in.Bricks.size(), 0);
  for (std::size_t p = 0; p < in.Bricks.size(); ++p)
  {
    const Brick& b = *in.Bricks[p];
    visible[p] = !b.Mesh.Boundary.empty() && !hv::OutsideFrustum(b, f.WCDC);
  }
  this->AssignResidency(visible);
  const double uploadStart = vtkTimerLog::GetUniversalTime();
  if (!this->UploadBricks(window, f.FieldKey))
  {
    return false;
  }
  this->LastUploadSeconds = vtkTimerLog::GetUniversalTime() - uploadStart;

  // Transfer function: the CTF's node range is the window.
  f.Property = vol->GetProperty();
  double scalarWindow[2];
  if (!this->UploadColorMap(window, f.Property, scalarWindow) ||
    !this->UploadOpacityMap(window, scalarWindow))
  {
    return false;
  }
  this->CountTextureBytes(f.Size[0], f.Size[1], f.RaySize[0], f.RaySize[1], f.Scale);
  // The largest cells and whether any is not a tetrahedron (the shaders' paths).
  int maxCellPoints = 4, maxCellEdges = 6;
  bool nonTetrahedra = false;
  for (auto& b : in.Bricks)
  {
    maxCellPoints = std::max(maxCellPoints, b->Mesh.MaxCellPoints);
    maxCellEdges = std::max(maxCellEdges, b->Mesh.MaxCellEdges);
    nonTetrahedra = nonTetrahedra || b->Mesh.HasNonTetrahedra;
  }
  f.Order = this->FrontToBackOrder(f.Eye);
  this->SetFrameUniforms(scalarWindow);

  // Programs: only the paths this scene needs (compiled once per variant, hv::ProgramCache).
  f.Sources = MakeSources(in.Programs, this->OpticalModel, this->BoundaryMode, f.Scheme,
    in.ScalarOnCells, in.DOIMode, in.MeshInterior && f.WantInterior && nonTetrahedra,
    maxCellPoints, maxCellEdges);
  const int* rs = f.RaySize;
  if (!in.Targets.Ensure(window, rs[0], rs[1]) ||
    (f.Scale > 1 && !in.Magnifier.Ensure(window, f.Size[0], f.Size[1], rs[0], rs[1])))
  {
    vtkErrorMacro("cannot create the framebuffers of the depth peels");
    return false;
  }
  return true;
}

// The uniforms every brick of the frame shares (hvBrickPasses.h FrameUniforms).
void vtkOpenGLHybridVolumeMapper::SetFrameUniforms(const double scalarWindow[2])
{
  vtkInternals& in = *this->Internals;
  vtkInternals::FrameState& f = in.Frame;
  hv::FrameUniforms& u = f.Uniforms;
  for (int k = 0; k < 3; ++k)
  {
    u.Forward[k] = static_cast<float>(f.Pinhole.Forward[k]);
    u.Right[k] = static_cast<float>(f.Pinhole.Right[k]);
    u.Up[k] = static_cast<float>(f.Pinhole.Up[k]);
    u.BoundaryColor[k] = static_cast<float>(this->BoundaryColor[k]);
  }
  u.Tan[0] = static_cast<float>(f.Pinhole.TanHalfX);
  u.Tan[1] = static_cast<float>(f.Pinhole.TanHalfY);
  u.Size[0] = static_cast<float>(f.RaySize[0]);
  u.Size[1] = static_cast<float>(f.RaySize[1]);
  u.MeanValueSpacing = static_cast<float>(f.MeanValueSpacing * in.MaxCellDiameter);
  u.LinearSpacing = static_cast<float>(f.LinearSpacing * in.MaxCellDiameter);
  u.Window[0] = static_cast<float>(scalarWindow[0]);
  u.Window[1] = static_cast<float>(scalarWindow[1]);
  u.FocusOpacity = static_cast<float>(this->FocusOpacity);
  u.ContextOpacity = static_cast<float>(this->ContextOpacity);
  u.ContextLuminance = static_cast<float>(this->ContextLuminance);
  u.UnitDistance =
    static_cast<float>(f.Property ? f.Property->GetScalarOpacityUnitDistance(0) : 1.0);
  u.MaxSteps = static_cast<int>(std::min<long long>(8LL * f.MaxBrickCells + 16, 1LL << 30));
  u.ColorMapNodes = in.ColorMapNodes;
  u.OpacityMapNodes = in.OpacityMapNodes;
  // Brushes on the rendered array (HV_DOI_MODE 4) on the window axis, as the shader's x.
  u.BrushCount = 0;
  u.BrushAnd = this->DOIFilter &&
    this->DOIFilter->GetCombineMode() == vtkHybridVolumeDOIFilter::COMBINE_AND;
  if (in.DOIMode == 4)
  {
    const double span = scalarWindow[1] - scalarWindow[0];
    std::vector<hv::Brush> brushes;
    this->DOIFilter->GetBrushList(brushes);
    for (const hv::Brush& b : brushes)
    {
      float* ub = u.Brushes[u.BrushCount++];
      ub[0] = static_cast<float>((b.Low - scalarWindow[0]) / span);
      ub[1] = static_cast<float>((b.High - scalarWindow[0]) / span);
      ub[2] = static_cast<float>(b.Smooth / span);
      ub[3] = b.Negate ? 1.0f : 0.0f;
    }
  }
}

// Render's third step: the bricks front to back into the accumulation, from position
// firstBrick of the order; with `progressive`, ProgressiveBricks of them. False on
// error.
bool vtkOpenGLHybridVolumeMapper::DrawBricks(
  vtkOpenGLRenderWindow* window, std::size_t firstBrick, bool progressive)
{
  vtkInternals& in = *this->Internals;
  const vtkInternals::FrameState& f = in.Frame;
  const glm::dvec3& E = f.Pinhole.Eye;
  vtkOpenGLState* state = window->GetState();
  this->LastNumberOfRenderedBricks = 0;
  this->LastNumberOfBoxMarchedBricks = 0;
  this->LastNumberOfWalkedBricks = 0;
  int interactiveResamples = 0;
  hv::BrickPasses passes(window, in.Targets, in.ColorMap, in.OpacityMap, f.Sources, f.Uniforms);
  int drawnThisRender = 0;
  for (std::size_t position = firstBrick; position < f.Order.size(); ++position)
  {
    const int brickIndex = f.Order[position];
    Brick& br = *in.Bricks[brickIndex];
    if (!br.Resident)
    {
      continue; // outside the view
    }
    if (progressive && drawnThisRender == this->ProgressiveBricks)
    {
      in.ProgressNext = position;
      this->LastRenderComplete = false;
      break;
    }
    ++drawnThisRender;
    // Interactive frames draw a brick that still frames walk structured once its
    // structured form is made (InteractiveResampleLimit per frame; until then walked).
    br.DrawClass = f.Preset == INTERACTIVE ? br.InteractiveClass : br.Class;
    if (br.DrawClass == hv::BrickClass::Structured && !br.Volume && br.Class == hv::BrickClass::Unstructured)
    {
      if (interactiveResamples == this->InteractiveResampleLimit)
      {
        br.DrawClass = hv::BrickClass::Unstructured;
      }
      else
      {
        ++interactiveResamples;
      }
    }
    if (br.DrawClass == hv::BrickClass::Structured && !br.Volume)
    {
      if (!this->UploadBrickVolume(brickIndex))
      {
        return false;
      }
      (br.Class == hv::BrickClass::Unstructured ? this->UnstructuredTextureBytes : this->StructuredTextureBytes) +=
        static_cast<vtkIdType>(br.VolumeBytes);
      this->TextureBytes += static_cast<vtkIdType>(br.VolumeBytes);
    }
    // Structured and empty bricks inside the mesh draw in one box march (boundary
    // samples only at walls on the box). Empty bricks draw only boundary samples.
    const bool boxMarch =
      br.DrawClass != hv::BrickClass::Unstructured && br.Clip && br.Contact.Inside && !hv::EyeInCellBox(br, E);
    if (br.DrawClass == hv::BrickClass::Empty &&
      (this->BoundaryMode == BOUNDARY_NONE || (boxMarch && br.Contact.WallFaces == 0)))
    {
      continue;
    }
    ++this->LastNumberOfRenderedBricks;
    const hv::BrickView view = hv::MakeBrickView(br, E, f.WCDC);
    int rect[4];
    hv::ScreenRect(br, f.WCDC, f.RaySize[0], f.RaySize[1], rect);
    state->vtkglScissor(rect[0], rect[1], rect[2], rect[3]);
    state->vtkglEnable(GL_SCISSOR_TEST);
    int peels = 0;
    const bool drawn = boxMarch
      ? passes.BoxMarch(br, view)
      : passes.Peel(br, view, f.Preset == INTERACTIVE && this->InteractiveSinglePeel,
          this->MaximumNumberOfPeels, peels,
          brickIndex == in.EyeBrick ? in.EyeCells : std::vector<int>());
    if (!drawn)
    {
      vtkErrorMacro(<< passes.GetError());
      return false;
    }
    this->LastNumberOfPeels += boxMarch ? 1 : peels;
    this->LastNumberOfBoxMarchedBricks += boxMarch ? 1 : 0;
    this->LastNumberOfWalkedBricks += br.DrawClass == hv::BrickClass::Unstructured ? 1 : 0;
  }
  return true;
}

void vtkOpenGLHybridVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // A render that stops early (an error, nothing to draw) leaves nothing to go on with.
  const bool previousComplete = this->LastRenderComplete;
  this->LastRenderComplete = true;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkInternals& in = *this->Internals;
  this->LastNumberOfPeels = 0;
  this->LastPartitionSeconds = this->LastClassifySeconds = this->LastResampleSeconds = 0.0;
  this->LastOpenGLError = 0;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren ? ren->GetRenderWindow() : nullptr);
  if (!window || !vol)
  {
    vtkErrorMacro("Render needs an OpenGL renderer and a volume");
    return;
  }
  if (!this->IsSupported(window))
  {
    vtkErrorMacro(<< this->SupportMessage);
    return;
  }
  if (in.Window && in.Window != window)
  {
    in.ReleaseGL(in.Window);
  }
  vtkInternals::FrameState& f = in.Frame;
  int& w = f.Size[0];
  int& h = f.Size[1];
  ren->GetTiledSizeAndOrigin(&w, &h, &f.Origin[0], &f.Origin[1]);
  vtkImageData* last = in.LastImage;
  if (this->CaptureImage)
  {
    hv::ResetRGBAImage(last, w, h);
  }
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
  if (!input || !input->GetPoints() || input->GetNumberOfCells() == 0 || w <= 0 || h <= 0)
  {
    return; // nothing to draw
  }
  f.Property = vol->GetProperty(); // PrepareFrame's classes may read its opacity function
  if (!this->PrepareFrame(window, input) || !this->PrepareView(ren, vol, window))
  {
    return;
  }
  timer->StopTimer();
  this->LastPrepareSeconds = timer->GetElapsedTime();

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglEnableDisable savedDepth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable savedScissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglScissor savedScissorBox(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(state);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDisable(GL_SCISSOR_TEST);

  // Progressive still rendering: a render of the same view and scene as the last,
  // incomplete one goes on with its next bricks over its accumulation (the same
  // operations in the same order as one full render: the same final image).
  const int* rs = f.RaySize;
  const bool progressive = this->ProgressiveBricks > 0 && f.Preset != INTERACTIVE;
  const std::string progressKey = progressive
    ? this->ProgressKey(f.WCDC, rs[0], rs[1], f.Preset, f.Property, input, f.FieldKey)
    : std::string();
  const bool resume = progressive && !previousComplete && in.ProgressKey == progressKey;
  in.ProgressKey = progressKey;

  hv::PeelTargets& targets = in.Targets;
  state->PushFramebufferBindings();
  state->vtkglViewport(0, 0, rs[0], rs[1]);
  targets.WalkFBO->Bind();
  targets.WalkFBO->ActivateDrawBuffers(2);
  if (!resume)
  {
    const GLfloat zero[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    glClearBufferfv(GL_COLOR, 0, zero);
  }
  hv::PeelTargets::ClearExits();
  targets.VAO->Bind();
  bool failed = !this->DrawBricks(window, resume ? in.ProgressNext : 0, progressive);
  state->vtkglDisable(GL_SCISSOR_TEST);
  targets.VAO->Release();
  if (!failed && f.Scale > 1)
  {
    failed = !this->Magnify(window, f.Sources.QuadVS, f.Eye, f.WCDC);
  }
  if (this->CaptureImage && !failed)
  {
    (f.Scale > 1 ? in.Magnifier.ImageFBO : targets.WalkFBO)->Bind();
    ReadImage(vtkFloatArray::SafeDownCast(last->GetPointData()->GetScalars()), w, h);
  }
  state->PopFramebufferBindings();

  // Composite the volume (premultiplied) over the framebuffer.
  const int viewport[4] = { f.Origin[0], f.Origin[1], w, h };
  vtkTextureObject* image = f.Scale > 1 ? in.Magnifier.Image : targets.AccumTexture;
  if (!failed &&
    !hv::CompositeImage(
      window, targets.VAO, image, f.Sources.QuadVS, PrepareSource(hvCompositeFS), viewport))
  {
    vtkErrorMacro("the composite shader did not compile");
  }
  // Report (and clear) GL errors: the first one is kept for tests and callers.
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
  {
    if (!this->LastOpenGLError)
    {
      this->LastOpenGLError = error;
      vtkErrorMacro("OpenGL error " << error << " while rendering the volume");
    }
  }
  timer->StopTimer();
  this->LastRenderSeconds = timer->GetElapsedTime();
}

void vtkOpenGLHybridVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bricks prepared: " << this->Internals->Bricks.size() << "\n";
}
