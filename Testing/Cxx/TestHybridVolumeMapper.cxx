// Image tests of vtkHybridVolumeMapper (OpenGL) against the CPU reference renderer
// of the same scene (vtkHybridVolumeReferenceRenderer), plus its error paths.
//
// Each image test renders one scene with both renderers at a small size (Mesa
// llvmpipe is software) and compares the mapper's float image (premultiplied RGBA,
// GetLastImage) with the reference's, and the window's 8-bit pixels with the
// reference composited over the background; it prints the RMSE and its bound.
#include "hvTestDisplay.h"
#include "hvTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumeReferenceRenderer.h"
#include "vtkHybridVolumeScene.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
const int Size = 128;
// RMSE bound (float RGBA) of structured (resampled) bricks, against the reference and
// against the unstructured image; see TestStructured for the measured values.
const double StructuredBound = 0.01;

// The scenes' bounds were measured with unit distance 1 where they set none (before
// the mesh's default unit distance): they keep it.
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

// A lattice box of hexahedra [lo, hi] with n cubes per axis; kind(i, j, k) picks
// "hex", "tet" (6 Kuhn tetrahedra), "wedge" (2 wedges) or "" (no cell) per cube.
// Point ids are offset by the grid's current point count (own points per box).
void AddBox(vtkUnstructuredGrid* g, const double lo[3], const double hi[3], const int n[3],
  const std::function<std::string(int, int, int)>& kind)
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

vtkSmartPointer<vtkUnstructuredGrid> NewGrid()
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  g->SetPoints(pts);
  g->Allocate(1000);
  return g;
}

// Analytic point field in [0,1] (a smooth non-linear function) and a DOI.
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
    s->InsertNextValue(0.5 + 0.45 * std::sin(2.0 * x[0] + x[1]) * std::cos(1.5 * x[2] - 0.5 * x[0]));
    d->InsertNextValue(0.35 + 0.65 * std::fabs(std::sin(x[0] + 2.0 * x[2])));
  }
  g->GetPointData()->AddArray(s);
  g->GetPointData()->AddArray(d);
}

struct Images
{
  std::vector<float> Mapper, Reference; // premultiplied RGBA floats
  std::vector<unsigned char> Window;     // 8-bit RGBA of the window
  double Background[3];
  int Peels = 0;
  int Preset = -1;
  int Bricks = 0, RenderedBricks = 0, BoxMarched = 0, Resampled = 0;
  int Empty = 0, Unstructured = 0, Structured = 0;
  long long UnstructuredBytes = 0, StructuredBytes = 0;
  long long LinearCells = 0;
  unsigned int GLError = 0;
};

// Extra mapper settings of the next RenderBoth calls (e.g. the texture budget).
std::function<void(vtkHybridVolumeMapper*)> Configure;

// The mapper's last captured image (CaptureImageOn), premultiplied RGBA floats.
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

// Largest per-channel difference of two images (1e30 when their sizes differ).
double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double m = a.size() == b.size() ? 0.0 : 1e30;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    m = std::max(m, static_cast<double>(std::fabs(a[i] - b[i])));
  }
  return m;
}

// The window's 8-bit RGBA (back buffer).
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

// The CPU reference renderer's image of the scene at the spacings of `preset`.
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
  int scheme, Images& out, int preset = vtkHybridVolumeMapper::STILL, vtkIdType cellsPerBrick = -1)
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
  if (Configure)
  {
    Configure(mapper);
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
  out.Peels = mapper->GetLastNumberOfPeels();
  out.Preset = mapper->GetLastQualityPreset();
  out.Bricks = mapper->GetLastNumberOfBricks();
  out.RenderedBricks = mapper->GetLastNumberOfRenderedBricks();
  out.BoxMarched = mapper->GetLastNumberOfBoxMarchedBricks();
  out.Resampled = mapper->GetNumberOfResampledBricks();
  out.Empty = mapper->GetNumberOfEmptyBricks();
  out.Unstructured = mapper->GetNumberOfUnstructuredBricks();
  out.Structured = mapper->GetNumberOfStructuredBricks();
  out.UnstructuredBytes = mapper->GetUnstructuredTextureBytes();
  out.StructuredBytes = mapper->GetStructuredTextureBytes();
  out.GLError = mapper->GetLastOpenGLError();
  out.LinearCells = mapper->GetNumberOfLinearCells();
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

// Pixels the mapper draws (alpha > 0.05) where the reference has nothing, and pixels
// it leaves empty where the reference draws: the silhouette's pixels.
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

// The demo mesh the build generated (HYBRIDVOLUME_DEMO_MESH); nullptr, with a failed
// check, without it.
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

void TestDemo()
{
  const char* source = std::getenv("HYBRIDVOLUME_SOURCE_DIR");
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo || !source)
  {
    hvtest::Check(source != nullptr, "HYBRIDVOLUME_SOURCE_DIR set");
    return;
  }
  vtkNew<vtkHybridVolumeScene> scene;
  const std::string data = std::string(source) + "/Testing/Data/";
  if (!scene->LoadTransferFunction((data + "demo_tf.json").c_str()) ||
    !scene->LoadCamera((data + "demo_camera.json").c_str()))
  {
    hvtest::Check(false, "demo scene files load");
    return;
  }
  // The demo scene at 128x128: the same files, as text.
  std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, "
                   "0.02, 0.15]], \"window\": [300.0, 400.0], \"focus_opacity\": 0.8, "
                   "\"context_opacity\": 0.3, \"boundary\": \"silhouette\", \"unit_distance\": 0.5, "
                   "\"background\": [0.1, 0.1, 0.15], \"doi\": \"DOI\"}";
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    // Measured 1.9e-3: one silhouette pixel where the rasterizer's sub-pixel coverage of a
    // grazing boundary triangle differs from the exact ray (0.24 there); elsewhere < 1e-2.
    Compare("demo mesh, still, mean value, silhouette", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  Images iso;
  std::string tfIso = tf;
  tfIso.insert(tfIso.size() - 1, ", \"optical_model\": \"iso\"");
  tfIso.replace(tfIso.find("\"silhouette\""), 12, "\"surface\"");
  if (RenderBoth(demo, "Temperature", tfIso, Camera(eye, focal, up),
        vtkHybridVolumeMapper::ISOPARAMETRIC, iso))
  {
    Compare("demo mesh, still, isoparametric, iso model, surface", iso, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The still scene in kD bricks of at most 10,000 cells.
  Images bricked;
  if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, bricked, vtkHybridVolumeMapper::STILL, 10000))
  {
    hvtest::Check(bricked.Bricks >= 8, "demo mesh: bricks of 10,000 cells (" +
        std::to_string(bricked.Bricks) + ", " + std::to_string(bricked.RenderedBricks) + " drawn)");
    Compare("demo mesh, still, mean value, silhouette, bricks of 10,000 cells", bricked, 1.0 / 255.0,
      2.0 / 255.0);
    // A ray that misses the cap triangle the rasterizer gave its pixel is aimed at the
    // triangle's nearest point. Measured: max 2.9e-4 (2.9e-3 with the ray aimed at
    // clamped barycentrics, which moves it far along a thin ear-clipped triangle).
    const double maxError = MaxDifference(bricked.Mapper, bricked.Reference);
    std::printf("  bricks of 10,000 cells: max difference %.3g (bound 1e-3)\n", maxError);
    hvtest::Check(maxError < 1e-3, "demo mesh in bricks: no pixel off at the caps");
  }
  // Interactive: faces-only (linear) scheme, lc = 1/8, half resolution, against the
  // full-resolution reference of the same scheme and spacing. The error is the
  // magnification: measured 7.6e-3 float, 5.7e-3 window (1.0e-2 and 1.1e-2 when the
  // first and last boundary samples were interpolated with the rest: the silhouette
  // lines, thinner than a texel; 1.1e-2 float with plain bilinear magnification), so
  // the bound is 2.5/255 for both.
  Images fast;
  if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
        vtkHybridVolumeMapper::LINEAR, fast, vtkHybridVolumeMapper::INTERACTIVE))
  {

    hvtest::Check(fast.Preset == vtkHybridVolumeMapper::INTERACTIVE, "interactive preset used");
    Compare("demo mesh, interactive (half resolution), linear, silhouette", fast, 2.5 / 255.0,
      2.5 / 255.0);
  }
}

// A U-shaped block of 3 x 3 x 1 cubes without the notch x in [1, 2], y >= 1
// (hexahedra, tetrahedra and wedges), with the analytic fields.
vtkSmartPointer<vtkUnstructuredGrid> NewUBlock()
{
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 3, 3, 1 };
  const int n[3] = { 3, 3, 1 };
  AddBox(g, lo, hi, n, [](int i, int j, int) -> std::string {
    if (i == 1 && j >= 1)
    {
      return ""; // the notch
    }
    return (i + j) % 3 == 0 ? "hex" : ((i + j) % 3 == 1 ? "tet" : "wedge");
  });
  AddFields(g, 3.0);
  return g;
}

// A U-shaped block (hexahedra, tetrahedra and wedges): rays through both arms cross
// the boundary four times.
void TestNonConvex()
{
  auto g = NewUBlock();
  // Looking along +x through both arms (slightly from above and the side).
  const double eye[3] = { -6.0, 2.4, 1.4 }, focal[3] = { 1.5, 1.6, 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    hvtest::Check(im.Peels >= 2, "non-convex: at least two depth peels (" + std::to_string(im.Peels) + ")");
    Compare("non-convex U block, 4 boundary crossings", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The interactive preset peels on behind the first exit too (with one peel per
  // brick the far arm is missing: RMSE 0.044 here). At full resolution (no
  // magnification error) it is held to the still bound.
  Configure = [](vtkHybridVolumeMapper* m) { m->SetInteractiveSubsampling(1); };
  Images fast;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::LINEAR, fast, vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("non-convex U block, interactive at full resolution", fast, 1.0 / 255.0, 2.0 / 255.0);
  }
  Configure = nullptr;
  // DOI data outside [0,1] are clamped before interpolation (optical-model.md), as the
  // reference does: a DOI of 2.4 d - 0.7 (range -0.7..1.7).
  {
    vtkDataArray* doi = g->GetPointData()->GetArray("doi");
    vtkNew<vtkDoubleArray> wide;
    wide->SetName("doiWide");
    for (vtkIdType p = 0; p < doi->GetNumberOfTuples(); ++p)
    {
      wide->InsertNextValue(2.4 * doi->GetComponent(p, 0) - 0.7);
    }
    g->GetPointData()->AddArray(wide);
    Images clamped;
    if (RenderBoth(g, "s", TF(", \"doi\": \"doiWide\", \"unit_distance\": 0.5"),
          Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, clamped))
    {
      Compare("non-convex U block, DOI data outside [0,1] clamped", clamped, 1.0 / 255.0, 2.0 / 255.0);
    }
  }
  // Every brick structured (budget 0, bricks of at most 4 cells, resampled finely: a
  // brick of 4 cells gets 2 voxels per axis at scale 1).
  Configure = [](vtkHybridVolumeMapper* m)
  {
    m->SetTextureBudget(0);
    m->SetResampleResolutionScale(16.0);
  };
  Images structured;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, structured, vtkHybridVolumeMapper::STILL, 4))
  {
    std::printf("  non-convex, budget 0: %d bricks, %d structured, %d unstructured, %d peels\n",
      structured.Bricks, structured.Structured, structured.Unstructured, structured.Peels);
    hvtest::Check(structured.Unstructured == 0 && structured.Structured > 1,
      "non-convex, budget 0: every brick structured");
    Compare("non-convex U block, every brick structured", structured, StructuredBound,
      2.0 * StructuredBound);
  }
  Configure = nullptr;
}

// Two boxes that touch along x = 1, each with its own points: the interface keeps both
// boundary copies (two boundary samples there).
void TestTouching()
{
  auto g = NewGrid();
  const double lo0[3] = { 0, 0, 0 }, hi0[3] = { 1, 1, 1 }, lo1[3] = { 1, 0, 0 }, hi1[3] = { 2, 1, 1 };
  const int n[3] = { 3, 3, 3 };
  AddBox(g, lo0, hi0, n, [](int, int, int) -> std::string { return "tet"; });
  AddBox(g, lo1, hi1, n, [](int, int, int) -> std::string { return "hex"; });
  AddFields(g, 2.0);
  const double eye[3] = { -3.0, -2.5, 2.2 }, focal[3] = { 1.0, 0.5, 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    hvtest::Check(im.Peels >= 2, "touching: at least two depth peels (" + std::to_string(im.Peels) + ")");
    Compare("two touching meshes, surface boundary", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // Interactive (at full resolution: no magnification error) goes on into the second
  // body too.
  Configure = [](vtkHybridVolumeMapper* m) { m->SetInteractiveSubsampling(1); };
  Images fast;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, fast, vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("two touching meshes, interactive at full resolution", fast, 1.0 / 255.0, 2.0 / 255.0);
  }
  Configure = nullptr;
}

// Cell data scalars, linear scheme, no DOI, far from the origin (offset 1e6).
void TestCellDataFarAway()
{
  auto g = NewGrid();
  const double lo[3] = { 1e6, 1e6, 1e6 }, hi[3] = { 1e6 + 1, 1e6 + 1, 1e6 + 1 };
  const int n[3] = { 4, 4, 4 };
  AddBox(g, lo, hi, n, [](int i, int, int) -> std::string { return i % 2 ? "hex" : "wedge"; });
  vtkNew<vtkDoubleArray> cs;
  cs->SetName("cs");
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
  {
    cs->InsertNextValue((c % 7) / 6.0);
  }
  g->GetCellData()->AddArray(cs);
  const double eye[3] = { 1e6 - 1.5, 1e6 - 2.0, 1e6 + 2.5 }, focal[3] = { 1e6 + 0.5, 1e6 + 0.5, 1e6 + 0.5 },
               up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "cs", TF(", \"unit_distance\": 0.3"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::LINEAR, im))
  {
    Compare("cell data, linear scheme, offset 1e6", im, 1.0 / 255.0, 2.0 / 255.0);
  }
}

// kD bricks far from the origin (offset 1e6): caps, welding and the box tests work
// in brick-local floats and size-relative tolerances.
void TestBricksFarAway()
{
  auto g = NewGrid();
  const double lo[3] = { 1e6, 1e6, 1e6 }, hi[3] = { 1e6 + 2, 1e6 + 1.5, 1e6 + 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, [](int i, int j, int k) -> std::string {
    const int c = (i + 2 * j + k) % 3;
    return c == 0 ? "hex" : (c == 1 ? "tet" : "wedge");
  });
  AddFields(g, 2.0);
  const double eye[3] = { 1e6 - 2.0, 1e6 - 2.6, 1e6 + 2.4 },
               focal[3] = { 1e6 + 1.0, 1e6 + 0.75, 1e6 + 0.5 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.4"), Camera(eye, focal, up),
        vtkHybridVolumeMapper::MEAN_VALUE, im, vtkHybridVolumeMapper::STILL, 40))
  {
    hvtest::Check(im.Bricks >= 16, "far bricks: many small bricks (" + std::to_string(im.Bricks) + ")");
    Compare("bricks: 40 cells per brick, offset 1e6", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // Every brick structured: the bricks inside the box-shaped mesh box-march, their
  // walls found within float offsets from brick origins 1e6 away.
  Images structured;
  Configure = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  const bool ok = RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.4"),
    Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, structured,
    vtkHybridVolumeMapper::STILL, 40);
  Configure = nullptr;
  if (ok)
  {
    std::printf("  far bricks, budget 0: %d of %d drawn bricks box-marched\n", structured.BoxMarched,
      structured.RenderedBricks);
    hvtest::Check(structured.Structured > 0 && structured.BoxMarched > 0,
      "far bricks, budget 0: bricks box-march at offset 1e6");
    Compare("bricks: every brick structured, offset 1e6", structured, StructuredBound,
      2.0 * StructuredBound);
  }
}

void TestErrors()
{
  vtkNew<vtkHybridVolumeMapper> mapper;
  hvtest::Check(!mapper->IsSupported(nullptr), "IsSupported(nullptr) is false");
  std::printf("  message: %s\n", mapper->GetSupportMessage());
  hvtest::Check(std::string(mapper->GetSupportMessage()).find("render window") != std::string::npos,
    "IsSupported(nullptr) says why");

  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.2, 0.3, 0.4);
  auto window = hvtest::NewWindow(64, 64);
  window->AddRenderer(renderer);
  vtkNew<hvtest::MessageCatcher> catcher;
  catcher->Watch(mapper);

  // An empty grid draws nothing and leaves no GL error.
  auto empty = NewGrid();
  mapper->SetInputData(empty);
  mapper->SetScalarArrayName("s");
  mapper->CaptureImageOn();
  window->Render();
  hvtest::Check(mapper->IsSupported(window), std::string("IsSupported(window): ") + mapper->GetSupportMessage());
  window->Render();
  const unsigned int error = mapper->GetLastOpenGLError();
  hvtest::Check(error == 0, "empty grid: no GL error (" + std::to_string(error) + ")");
  hvtest::Check(catcher->Error.empty(), "empty grid: no VTK error (" + catcher->Error + ")");
  double maxValue = 0.0;
  vtkDataArray* rgba = mapper->GetLastImage()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; rgba && i < rgba->GetNumberOfValues(); ++i)
  {
    maxValue = std::max(maxValue, std::fabs(rgba->GetVariantValue(i).ToDouble()));
  }
  hvtest::Check(rgba && maxValue == 0.0, "empty grid: the volume image is empty");

  // A scene without a window takes the range of the finite values (an Inf value is
  // left out, as the reference renderer leaves it out).
  {
    auto inf = NewGrid();
    const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
    const int n[3] = { 2, 2, 2 };
    AddBox(inf, lo, hi, n, [](int, int, int) -> std::string { return "hex"; });
    AddFields(inf, 1.0);
    vtkDataArray* s = inf->GetPointData()->GetArray("s");
    double finite[2];
    s->GetRange(finite);
    s->SetComponent(0, 0, std::numeric_limits<double>::infinity());
    vtkNew<vtkHybridVolumeMapper> m;
    m->SetInputData(inf);
    m->SetScalarArrayName("s");
    vtkNew<vtkVolumeProperty> p;
    vtkNew<vtkHybridVolumeScene> scene;
    scene->ParseTransferFunction(
      "{\"colormap\": [[0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 0.0, 0.0]], \"background\": [0, 0, 0]}");
    vtkNew<vtkRenderer> r;
    const bool applied = m->ApplyScene(scene, p, r);
    double range[2] = { 0.0, 0.0 };
    if (applied)
    {
      p->GetRGBTransferFunction(0)->GetRange(range);
    }
    std::printf("  no window, one Inf value: window [%g, %g], finite values up to %g\n", range[0],
      range[1], finite[1]);
    hvtest::Check(applied && std::isfinite(range[1]) && range[1] <= finite[1] && range[0] >= finite[0],
      "no window, one Inf value: the window is the finite values' range");
  }

  // A missing array is a clear error naming the array and the arrays there are.
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 2, 2, 2 };
  AddBox(g, lo, hi, n, [](int, int, int) -> std::string { return "hex"; });
  AddFields(g, 1.0);
  mapper->SetInputData(g);
  mapper->SetScalarArrayName("NoSuchArray");
  renderer->ResetCamera();
  catcher->Clear();
  window->Render();
  std::printf("  error: %s\n", catcher->Error.c_str());
  hvtest::Check(catcher->ErrorContains("scalar array 'NoSuchArray' not found") &&
      catcher->ErrorContains("'s'"),
    "missing scalar array: clear error");
  mapper->SetScalarArrayName("s");
  mapper->SetDOIArrayName("NoDOI");
  catcher->Clear();
  window->Render();
  hvtest::Check(catcher->ErrorContains("DOI array 'NoDOI' not found"), "missing DOI array: clear error");
  mapper->SetDOIArrayName(nullptr);
  catcher->Clear();
  window->Render();
  hvtest::Check(catcher->Error.empty(), "valid arrays: no error");
  hvtest::Check(mapper->GetLastOpenGLError() == 0, "valid render: no GL error");
  hvtest::Check(mapper->GetLastNumberOfPeels() == 1,
    "convex box: one peel (" + std::to_string(mapper->GetLastNumberOfPeels()) + ")");
  // AutoInteractive: a window asking for more frames per second than the still rate
  // renders with the interactive preset (half resolution), else with the chosen one.
  mapper->AutoInteractiveOn();
  window->SetDesiredUpdateRate(15.0);
  window->Render();
  hvtest::Check(mapper->GetLastQualityPreset() == vtkHybridVolumeMapper::INTERACTIVE,
    "AutoInteractive: DesiredUpdateRate 15 renders interactive");
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  hvtest::Check(mapper->GetLastQualityPreset() == vtkHybridVolumeMapper::STILL,
    "AutoInteractive: DesiredUpdateRate 0.0001 renders still");
  mapper->AutoInteractiveOff();
  hvtest::Check(catcher->Error.empty(), "AutoInteractive renders: no error");
  mapper->ReleaseGraphicsResources(window);
  window->Render();
  hvtest::Check(catcher->Error.empty() && mapper->GetLastNumberOfPeels() == 1,
    "renders again after ReleaseGraphicsResources");
}
}

// Field-only updates (another channel, new values, a new time step sharing the
// mesh) re-upload values but do not prepare the mesh again; moved points do. After
// each update the image must equal that of a fresh mapper (no stale cache).
void TestFieldOnlyUpdates()
{
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 3, 3, 3 };
  AddBox(g, lo, hi, n, [](int i, int, int) -> std::string { return i == 1 ? "tet" : "hex"; });
  AddFields(g, 1.0);
  vtkNew<vtkHybridVolumeScene> scene;
  const double eye[3] = { -1.5, -2.0, 2.5 }, focal[3] = { 0.5, 0.5, 0.5 }, up[3] = { 0, 0, 1 };
  scene->ParseTransferFunction(TF(", \"unit_distance\": 0.5").c_str());
  scene->ParseCamera(Camera(eye, focal, up).c_str());
  auto render = [&](vtkUnstructuredGrid* grid, const char* array, vtkHybridVolumeMapper* mapper) {
    mapper->SetInputData(grid);
    mapper->SetScalarArrayName(array);
    mapper->CaptureImageOn();
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(volume);
    auto window = hvtest::NewWindow(64, 64);
    window->AddRenderer(renderer);
    mapper->ApplyScene(scene, property, renderer);
    renderer->ResetCameraClippingRange();
    window->Render();
    std::vector<float> image = CapturedImage(mapper);
    mapper->ReleaseGraphicsResources(window);
    return image;
  };
  const auto maxDiff = MaxDifference;
  auto fresh = [&](vtkUnstructuredGrid* grid, const char* array) {
    vtkNew<vtkHybridVolumeMapper> other;
    return render(grid, array, other);
  };
  vtkNew<vtkHybridVolumeMapper> mapper;
  const std::vector<float> first = render(g, "s", mapper);
  hvtest::Check(mapper->GetNumberOfMeshBuilds() == 1, "field updates: first render prepares the mesh");

  const std::vector<float> channel = render(g, "doi", mapper);
  hvtest::Check(mapper->GetNumberOfMeshBuilds() == 1, "another scalar channel: no mesh preparation");
  hvtest::Check(maxDiff(channel, first) > 1e-3 && maxDiff(channel, fresh(g, "doi")) == 0.0,
    "another scalar channel: the image of a fresh mapper");

  vtkDataArray* s = g->GetPointData()->GetArray("s");
  for (vtkIdType p = 0; p < s->GetNumberOfTuples(); ++p)
  {
    s->SetComponent(p, 0, 1.0 - s->GetComponent(p, 0));
  }
  s->Modified();
  const std::vector<float> values = render(g, "s", mapper);
  hvtest::Check(mapper->GetNumberOfMeshBuilds() == 1, "new values: no mesh preparation");
  hvtest::Check(maxDiff(values, fresh(g, "s")) == 0.0, "new values: the image of a fresh mapper");

  // A new time step: a new grid sharing points and cells, with its own arrays.
  vtkNew<vtkUnstructuredGrid> step;
  step->ShallowCopy(g);
  vtkNew<vtkDoubleArray> s2;
  s2->DeepCopy(g->GetPointData()->GetArray("doi"));
  s2->SetName("s");
  step->GetPointData()->RemoveArray("s");
  step->GetPointData()->AddArray(s2);
  const std::vector<float> timeStep = render(step, "s", mapper);
  hvtest::Check(mapper->GetNumberOfMeshBuilds() == 1, "new time step on the same mesh: no mesh preparation");
  hvtest::Check(maxDiff(timeStep, fresh(step, "s")) == 0.0, "new time step: the image of a fresh mapper");

  // A moving mesh prepares again.
  vtkPoints* pts = g->GetPoints();
  for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
  {
    double x[3];
    pts->GetPoint(p, x);
    x[2] *= 1.2;
    pts->SetPoint(p, x);
  }
  pts->Modified();
  const std::vector<float> moved = render(g, "s", mapper);
  hvtest::Check(mapper->GetNumberOfMeshBuilds() == 2, "moved points: the mesh is prepared again (" +
      std::to_string(mapper->GetNumberOfMeshBuilds()) + " preparations)");
  hvtest::Check(maxDiff(moved, fresh(g, "s")) == 0.0, "moved points: the image of a fresh mapper");
}

// Bricks: the same scene forced into many small kD bricks against one brick, and
// against the reference. Straddling cells are clipped to each brick's box, so every
// cell segment is integrated once; a seam would show as large errors on pixels
// whose rays cross brick faces, so the maximum difference is bounded too.
void TestBricks()
{
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 2, 1.5, 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, [](int i, int j, int k) -> std::string {
    const int c = (i + 2 * j + k) % 3;
    return c == 0 ? "hex" : (c == 1 ? "tet" : "wedge");
  });
  AddFields(g, 2.0);
  const double eye[3] = { -2.0, -2.6, 2.4 }, focal[3] = { 1.0, 0.75, 0.5 }, up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"doi\": \"doi\", \"unit_distance\": 0.4");
  Images one, many;
  if (RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, one,
        vtkHybridVolumeMapper::STILL, 0) &&
    RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, many,
      vtkHybridVolumeMapper::STILL, 40))
  {
    std::printf("  %d cells in %d bricks (%d drawn)\n", static_cast<int>(g->GetNumberOfCells()),
      many.Bricks, many.RenderedBricks);
    hvtest::Check(one.Bricks == 1 && many.Bricks >= 16, "bricks: many small bricks (" +
        std::to_string(many.Bricks) + ")");
    Compare("bricks: 40 cells per brick vs the reference", many, 1.0 / 255.0, 2.0 / 255.0);
    Images diff = many;
    diff.Reference = one.Mapper;
    // Measured: RMSE 1.5e-4, max 2.3e-3 (float); the window check compares the 8-bit
    // window of the bricked render with the one-brick float image.
    Compare("bricks: 40 cells per brick vs one brick (seams)", diff, 1.0 / 255.0, 2.0 / 255.0);
    const double maxError = MaxDifference(many.Mapper, one.Mapper);
    hvtest::Check(maxError < 0.1, "bricks: no seam (max difference " + std::to_string(maxError) + ")");
  }

  // Two touching meshes (duplicated interface faces at x = 1, a likely split plane),
  // a surface boundary, small bricks.
  auto t = NewGrid();
  const double lo0[3] = { 0, 0, 0 }, hi0[3] = { 1, 1, 1 }, lo1[3] = { 1, 0, 0 }, hi1[3] = { 2, 1, 1 };
  const int m[3] = { 3, 3, 3 };
  AddBox(t, lo0, hi0, m, [](int, int, int) -> std::string { return "tet"; });
  AddBox(t, lo1, hi1, m, [](int, int, int) -> std::string { return "hex"; });
  AddFields(t, 2.0);
  const double eye2[3] = { -3.0, -2.5, 2.2 }, focal2[3] = { 1.0, 0.5, 0.5 };
  Images touching;
  if (RenderBoth(t, "s", TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye2, focal2, up), vtkHybridVolumeMapper::MEAN_VALUE, touching,
        vtkHybridVolumeMapper::STILL, 30))
  {
    std::printf("  touching meshes: %d bricks\n", touching.Bricks);
    Compare("bricks: two touching meshes, 30 cells per brick, surface", touching, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The same with every brick structured (budget 0): entry and exit peeled
  // separately, so the duplicated interface faces leave one mesh and enter the next.
  Configure = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  Images touchingStructured;
  if (RenderBoth(t, "s", TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye2, focal2, up), vtkHybridVolumeMapper::MEAN_VALUE, touchingStructured,
        vtkHybridVolumeMapper::STILL, 30))
  {
    std::printf("  touching meshes, budget 0: %d bricks, %d structured, %d unstructured\n",
      touchingStructured.Bricks, touchingStructured.Structured, touchingStructured.Unstructured);
    hvtest::Check(touchingStructured.Unstructured == 0 && touchingStructured.Structured > 0,
      "bricks: touching meshes, budget 0: every brick structured");
    Compare("bricks: two touching meshes, every brick structured, surface", touchingStructured,
      StructuredBound, 2.0 * StructuredBound);
  }
  Configure = nullptr;
}

// demo_tf.json's transfer function (silhouettes) with the demo's DOI.
std::string DemoTransferFunction()
{
  return "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, "
         "0.15]], \"window\": [300.0, 400.0], \"focus_opacity\": 0.8, \"context_opacity\": 0.3, "
         "\"boundary\": \"silhouette\", \"unit_distance\": 0.5, \"background\": [0.1, 0.1, "
         "0.15], \"doi\": \"DOI\"}";
}

// Structured bricks: a texture budget of 0 makes every non-empty brick structured
// (ray-marched in its resampled 3D texture); DOI 0 everywhere makes every brick
// empty (boundary only).
void TestStructured()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = DemoTransferFunction();
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  Images unstructured, structured;
  const bool ok = RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
    vtkHybridVolumeMapper::MEAN_VALUE, unstructured, vtkHybridVolumeMapper::STILL, 10000);
  Configure = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  const bool ok2 = ok &&
    RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
      vtkHybridVolumeMapper::MEAN_VALUE, structured, vtkHybridVolumeMapper::STILL, 10000);
  Configure = nullptr;
  if (ok2)
  {
    std::printf("  default budget: %d empty, %d unstructured, %d structured bricks; %lld + %lld bytes\n",
      unstructured.Empty, unstructured.Unstructured, unstructured.Structured,
      unstructured.UnstructuredBytes, unstructured.StructuredBytes);
    std::printf("  budget 0: %d empty, %d unstructured, %d structured bricks; %lld + %lld bytes\n",
      structured.Empty, structured.Unstructured, structured.Structured,
      structured.UnstructuredBytes, structured.StructuredBytes);
    hvtest::Check(unstructured.Structured == 0 && unstructured.Unstructured > 0,
      "structured: the default budget keeps the demo's bricks unstructured");
    hvtest::Check(structured.Unstructured == 0 && structured.UnstructuredBytes == 0 &&
        structured.Structured > 0 && structured.Empty + structured.Structured == unstructured.Empty + unstructured.Unstructured,
      "structured: budget 0 makes every non-empty brick structured");
    hvtest::Check(structured.GLError == 0, "structured: no OpenGL error");
    // The channel's bricks away from the obstacle lie inside the mesh, walls on
    // their faces: one box march each (the silhouettes of the walls included).
    std::printf("  budget 0: %d of %d drawn bricks box-marched, %d peels\n", structured.BoxMarched,
      structured.RenderedBricks, structured.Peels);
    hvtest::Check(structured.BoxMarched > 0 && structured.BoxMarched < structured.RenderedBricks,
      "structured: bricks inside the mesh are box-marched, the others peel");
    // Measured (EXACT resampling, about one voxel per cell): 2.1e-3 against the
    // reference (the all-unstructured image has 1.9e-3, one silhouette pixel), 8.8e-4
    // against the unstructured image (max 0.017: no seam), 1.8e-3 over the covered
    // pixels. The bound leaves 5x for the resampling error of rougher fields.
    Compare("structured: demo mesh, every brick structured vs the reference", structured,
      StructuredBound, 2.0 * StructuredBound);
    Images diff = structured;
    diff.Reference = unstructured.Mapper;
    Compare("structured: every brick structured vs every brick unstructured", diff,
      StructuredBound, 2.0 * StructuredBound);
    const double maxError = MaxDifference(structured.Mapper, structured.Reference);
    // Against the reference, not the unstructured image: that one has a silhouette
    // pixel off by 0.24 (a ray grazing a wall), which the box march of the structured
    // bricks draws from the wall's plane. Measured: max 0.017.
    hvtest::Check(maxError < 0.1,
      "structured: no seam against the reference image (max difference " +
        std::to_string(maxError) + ")");
    // The same over the pixels the volume covers (reference alpha > 0.01), so the
    // empty background does not dilute it; and the volume is really drawn (the
    // structured image is not the boundary alone).
    double sum = 0.0, volume = 0.0;
    std::size_t covered = 0;
    for (std::size_t p = 0; p < structured.Mapper.size() / 4; ++p)
    {
      if (structured.Reference[4 * p + 3] > 0.01)
      {
        ++covered;
        for (int c = 0; c < 4; ++c)
        {
          const double d = structured.Mapper[4 * p + c] - unstructured.Mapper[4 * p + c];
          sum += d * d;
        }
        volume += structured.Mapper[4 * p + 3];
      }
    }
    const double coveredRMSE = covered ? std::sqrt(sum / (4.0 * covered)) : 0.0;
    std::printf("  structured vs unstructured over %zu covered pixels: RMSE %.3g (bound %.3g); "
                "mean alpha %.3g\n",
      covered, coveredRMSE, StructuredBound, covered ? volume / covered : 0.0);
    hvtest::Check(covered > 100 && coveredRMSE <= StructuredBound && volume > 0.05 * covered,
      "structured: covered pixels within the bound of the unstructured image");

    // A budget halfway between all structured and all unstructured: a mix of both
    // classes, every brick texture within the budget.
    const long long budget = structured.StructuredBytes +
      (unstructured.UnstructuredBytes - structured.StructuredBytes) / 2;
    Configure = [budget](vtkHybridVolumeMapper* m) { m->SetTextureBudget(budget); };
    Images mixed;
    if (RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
          vtkHybridVolumeMapper::MEAN_VALUE, mixed, vtkHybridVolumeMapper::STILL, 10000))
    {
      std::printf("  budget %lld: %d empty, %d unstructured, %d structured bricks; %lld + %lld bytes\n",
        budget, mixed.Empty, mixed.Unstructured, mixed.Structured, mixed.UnstructuredBytes,
        mixed.StructuredBytes);
      hvtest::Check(mixed.Unstructured > 0 && mixed.Structured > 0,
        "structured: half the budget mixes both classes");
      hvtest::Check(mixed.UnstructuredBytes + mixed.StructuredBytes <= budget,
        "structured: the bricks' textures within the budget");
      Compare("structured: mixed classes vs the reference", mixed, StructuredBound,
        2.0 * StructuredBound);
    }
    Configure = nullptr;
  }

  // DOI 0 everywhere: every brick empty, the boundary only, as the reference draws it.
  auto g = NewGrid();
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 2, 1.5, 1 };
  const int n[3] = { 8, 6, 4 };
  AddBox(g, lo, hi, n, [](int i, int j, int k) -> std::string {
    const int c = (i + 2 * j + k) % 3;
    return c == 0 ? "hex" : (c == 1 ? "tet" : "wedge");
  });
  AddFields(g, 2.0);
  vtkNew<vtkDoubleArray> zero;
  zero->SetName("zero");
  zero->SetNumberOfTuples(g->GetNumberOfPoints());
  zero->Fill(0.0);
  g->GetPointData()->AddArray(zero);
  const double eye2[3] = { -2.0, -2.6, 2.4 }, focal2[3] = { 1.0, 0.75, 0.5 };
  Images boundary;
  if (RenderBoth(g, "s", TF(", \"doi\": \"zero\", \"boundary\": \"surface\", \"context_opacity\": 0.2"),
        Camera(eye2, focal2, up), vtkHybridVolumeMapper::MEAN_VALUE, boundary,
        vtkHybridVolumeMapper::STILL, 40))
  {
    std::printf("  DOI 0: %d bricks, %d empty, %d unstructured, %d structured\n", boundary.Bricks,
      boundary.Empty, boundary.Unstructured, boundary.Structured);
    hvtest::Check(boundary.Bricks >= 16 && boundary.Unstructured == 0 && boundary.Structured == 0 &&
        boundary.Empty > 0, "structured: DOI 0 makes every brick empty");
    Compare("structured: DOI 0, boundary only (surface) vs the reference", boundary, 1.0 / 255.0,
      2.0 / 255.0);
  }

  // Budget changes on one mapper in one window: the bricks are classified again
  // without preparing the mesh again, and going back gives the first image exactly.
  {
    vtkNew<vtkHybridVolumeScene> scene;
    scene->ParseTransferFunction(TF(", \"doi\": \"doi\", \"unit_distance\": 0.4").c_str());
    scene->ParseCamera(Camera(eye2, focal2, up).c_str());
    vtkNew<vtkHybridVolumeMapper> mapper;
    mapper->SetInputData(g);
    mapper->SetScalarArrayName("s");
    mapper->SetMaxCellsPerBrick(40);
    mapper->CaptureImageOn();
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(volume);
    auto window = hvtest::NewWindow(64, 64);
    window->AddRenderer(renderer);
    mapper->ApplyScene(scene, property, renderer);
    renderer->ResetCameraClippingRange();
    auto render = [&]()
    {
      window->Render();
      return CapturedImage(mapper);
    };
    const auto maxDiff = MaxDifference;
    const std::vector<float> first = render();
    const int unstructuredFirst = mapper->GetNumberOfUnstructuredBricks();
    mapper->SetTextureBudget(0);
    const std::vector<float> zero = render();
    const int structuredZero = mapper->GetNumberOfStructuredBricks();
    mapper->SetTextureBudget(vtkIdType(512) << 20);
    const std::vector<float> back = render();
    std::printf("  budget switch: %d unstructured, then %d structured; difference %.3g, back %.3g; "
                "%d mesh preparations\n",
      unstructuredFirst, structuredZero, maxDiff(first, zero), maxDiff(first, back),
      mapper->GetNumberOfMeshBuilds());
    hvtest::Check(unstructuredFirst > 1 && structuredZero == unstructuredFirst &&
        mapper->GetNumberOfStructuredBricks() == 0 && mapper->GetNumberOfMeshBuilds() == 1,
      "structured: budget changes reclassify without preparing the mesh again");
    hvtest::Check(maxDiff(first, zero) > 0.0 && maxDiff(first, back) == 0.0 &&
        mapper->GetLastOpenGLError() == 0,
      "structured: back to the large budget gives the first image exactly");
  }
}

// Linear cells: where a cell's point values are linear within LinearCellTolerance
// (of the scalar range), the walk takes no mean value samples (they would give the
// linear samples' values). On a nearly linear field every hexahedron is linear and
// the image stays within the reference's bound; on a rough field none is, and the
// image is the one without the rule.
void TestLinearCells()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -1, -0.5 }, hi[3] = { 1, 1, 0.5 };
  const int n[3] = { 12, 12, 6 };
  AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  vtkPoints* pts = g->GetPoints();
  vtkNew<vtkDoubleArray> smooth, rough;
  smooth->SetName("smooth");
  rough->SetName("rough");
  for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
  {
    double x[3];
    pts->GetPoint(p, x);
    // Warped, so that the hexahedra are not parallelepipeds.
    x[2] += 0.04 * std::sin(3.0 * x[0]) * std::cos(2.0 * x[1]);
    pts->SetPoint(p, x);
    smooth->InsertNextValue(0.5 + 0.2 * x[0] + 0.15 * x[1] - 0.1 * x[2] + 1e-4 * x[0] * x[1]);
    rough->InsertNextValue(0.5 + 0.45 * std::sin(5.0 * x[0]) * std::cos(4.0 * x[1]));
  }
  g->GetPointData()->AddArray(smooth);
  g->GetPointData()->AddArray(rough);
  const vtkIdType cells = g->GetNumberOfCells();
  const double eye[3] = { -2.6, -3.0, 2.2 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"boundary\": \"surface\", \"unit_distance\": 0.5");
  for (const char* array : { "smooth", "rough" })
  {
    Images ruled, all;
    const bool ok = RenderBoth(g, array, tf, Camera(eye, focal, up),
      vtkHybridVolumeMapper::MEAN_VALUE, ruled, vtkHybridVolumeMapper::STILL, 0);
    Configure = [](vtkHybridVolumeMapper* m) { m->SetLinearCellTolerance(0.0); };
    const bool ok2 = ok &&
      RenderBoth(g, array, tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, all,
        vtkHybridVolumeMapper::STILL, 0);
    Configure = nullptr;
    if (!ok2)
    {
      hvtest::Check(false, std::string("linear cells: ") + array + " renders");
      continue;
    }
    const double difference = MaxDifference(ruled.Mapper, all.Mapper);
    std::printf("  linear cells, %s field: %lld of %lld cells linear (tolerance 0: %lld); "
                "max difference to scheme samples everywhere %.3g\n",
      array, ruled.LinearCells, static_cast<long long>(cells), all.LinearCells, difference);
    hvtest::Check(all.LinearCells == 0, std::string("linear cells: tolerance 0 marks none (") + array + ")");
    if (std::string(array) == "smooth")
    {
      hvtest::Check(ruled.LinearCells == cells && difference > 0.0 && difference < 1.0 / 255.0,
        "linear cells: a nearly linear field skips the scheme samples in every cell, within "
        "1/255 of the image with them");
    }
    else
    {
      hvtest::Check(ruled.LinearCells < cells / 10 && ruled.LinearCells < all.LinearCells + cells / 10,
        "linear cells: a rough field keeps the scheme samples in most cells");
    }
    Compare(std::string("linear cells, ") + array + " field vs the reference", ruled, 1.0 / 255.0,
      2.0 / 255.0);
  }
}

// VTK's object factory: New() gives the OpenGL implementation (this executable
// registers HybridVolume::RenderingOpenGL2 through vtk_module_autoinit).
void TestFactory()
{
  vtkNew<vtkHybridVolumeMapper> mapper;
  hvtest::Check(mapper->IsA("vtkOpenGLHybridVolumeMapper") != 0,
    std::string("factory: vtkHybridVolumeMapper::New() gives ") + mapper->GetClassName());
}

// Resampling on demand: zoomed in on the inlet, the bricks outside the view are
// neither resampled nor given a 3D texture, and the image still matches the reference.
void TestOnDemandResampling()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, "
                         "0.71, 0.02, 0.15]], \"window\": [300.0, 400.0], \"focus_opacity\": 0.8, "
                         "\"context_opacity\": 0.3, \"boundary\": \"surface\", "
                         "\"unit_distance\": 0.5, \"background\": [0.1, 0.1, 0.15]}";
  const double eye[3] = { 0.3, -1.2, 0.6 }, focal[3] = { 0.3, 0.5, 0.45 }, up[3] = { 0, 0, 1 };
  Images zoomed;
  Configure = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  const bool ok = RenderBoth(demo, "Temperature", tf, Camera(eye, focal, up),
    vtkHybridVolumeMapper::MEAN_VALUE, zoomed, vtkHybridVolumeMapper::STILL, 4000);
  Configure = nullptr;
  if (!ok)
  {
    hvtest::Check(false, "on demand: rendered");
    return;
  }
  std::printf("  on demand: %d bricks, %d structured, %d drawn, %d resampled\n", zoomed.Bricks,
    zoomed.Structured, zoomed.RenderedBricks, zoomed.Resampled);
  hvtest::Check(zoomed.Unstructured == 0 && zoomed.Resampled > 0 &&
      zoomed.Resampled <= zoomed.RenderedBricks && zoomed.Resampled < zoomed.Structured,
    "on demand: only the drawn structured bricks are resampled");
  Compare("on demand: zoomed in, every brick structured, surface", zoomed, StructuredBound,
    2.0 * StructuredBound);
}

// A mapper kept across renders (the tests of what one mapper does from frame to
// frame): the demo mesh in bricks of 4000 cells with `tf` and `camera`, its window and
// renderer. False (with a failed check named `what`) if the scene does not apply.
struct KeptMapper
{
  vtkNew<vtkHybridVolumeScene> Scene;
  vtkNew<vtkHybridVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;

  bool Setup(vtkUnstructuredGrid* grid, const std::string& tf, const std::string& camera,
    const std::string& what)
  {
    this->Scene->ParseTransferFunction(tf.c_str());
    this->Scene->ParseCamera(camera.c_str());
    this->Mapper->SetInputData(grid);
    this->Mapper->SetScalarArrayName("Temperature");
    this->Mapper->SetMaxCellsPerBrick(4000);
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
};

// The interactive preset draws more bricks structured: under a budget that walks
// some bricks in still frames, interactive frames walk only the promotions within
// InteractiveUnstructuredShare of the room, resampling at most
// InteractiveResampleLimit bricks a frame; every brick texture stays within the
// budget in both presets, and switching back and forth resamples nothing more and
// gives each preset's image exactly.
void TestInteractiveStructured()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = DemoTransferFunction();
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, tf, Camera(eye, focal, up), "interactive structured"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderWindow* window = kept.Window;
  vtkHybridVolumeScene* scene = kept.Scene;
  mapper->SetMaxCellsPerBrick(10000);
  long long worstBytes = 0;
  auto render = [&]()
  {
    window->Render();
    worstBytes = std::max<long long>(
      worstBytes, mapper->GetUnstructuredTextureBytes() + mapper->GetStructuredTextureBytes());
    return CapturedImage(mapper);
  };
  // Budget: all bricks structured, plus 60% of what walking every brick adds.
  mapper->SetTextureBudget(0);
  render();
  const long long structuredBytes = mapper->GetStructuredTextureBytes();
  mapper->SetTextureBudget(vtkIdType(1) << 30);
  render();
  const long long unstructuredBytes = mapper->GetUnstructuredTextureBytes();
  const long long budget = structuredBytes + 6 * (unstructuredBytes - structuredBytes) / 10;
  mapper->SetTextureBudget(budget);
  mapper->SetInteractiveUnstructuredShare(0.25);
  mapper->SetInteractiveResampleLimit(2);
  worstBytes = 0;
  const std::vector<float> still = render();
  const int stillWalked = mapper->GetLastNumberOfWalkedBricks();
  const int stillResampled = mapper->GetNumberOfResampledBricks();

  mapper->SetQualityPreset(vtkHybridVolumeMapper::INTERACTIVE);
  std::vector<float> interactive;
  int frames = 0, mostPerFrame = 0, firstWalked = -1;
  for (int before = -1; before != mapper->GetNumberOfResampledBricks() && frames < 64; ++frames)
  {
    before = mapper->GetNumberOfResampledBricks();
    interactive = render();
    mostPerFrame = std::max(mostPerFrame, mapper->GetNumberOfResampledBricks() - before);
    firstWalked = firstWalked < 0 ? mapper->GetLastNumberOfWalkedBricks() : firstWalked;
  }
  const int interactiveWalked = mapper->GetLastNumberOfWalkedBricks();
  const int interactiveResampled = mapper->GetNumberOfResampledBricks();
  Images im;
  im.Mapper = interactive;
  im.Window = WindowPixels(window);
  scene->GetBackground(im.Background);
  im.Reference = ReferenceImage(
    demo, "Temperature", scene, vtkHybridVolumeMapper::LINEAR, vtkHybridVolumeMapper::INTERACTIVE);

  mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
  const std::vector<float> stillAgain = render();
  const int stillAgainWalked = mapper->GetLastNumberOfWalkedBricks();
  mapper->SetQualityPreset(vtkHybridVolumeMapper::INTERACTIVE);
  const std::vector<float> interactiveAgain = render();
  std::printf("  interactive structured: budget %lld; still walks %d of %d bricks, interactive %d "
              "(%d in its first frame), after %d frames resampling at most %d bricks each; %d "
              "resampled before, %d after; most brick texture bytes %lld\n",
    budget, stillWalked, mapper->GetLastNumberOfRenderedBricks(), interactiveWalked, firstWalked,
    frames, mostPerFrame, stillResampled, interactiveResampled, worstBytes);
  hvtest::Check(stillWalked > 1 && interactiveWalked < stillWalked && firstWalked > interactiveWalked,
    "interactive structured: interactive frames walk fewer bricks once resampled");
  hvtest::Check(mostPerFrame <= 2 && frames > 2,
    "interactive structured: at most InteractiveResampleLimit (2) bricks resampled a frame");
  hvtest::Check(worstBytes <= budget, "interactive structured: brick textures within the budget");
  hvtest::Check(MaxDifference(still, stillAgain) == 0.0 && stillAgainWalked == stillWalked &&
      MaxDifference(interactive, interactiveAgain) == 0.0 &&
      mapper->GetNumberOfResampledBricks() == interactiveResampled,
    "interactive structured: switching presets resamples nothing and gives each image exactly");
  hvtest::Check(mapper->GetLastOpenGLError() == 0, "interactive structured: no OpenGL error");
  // Measured: 7.7e-3 float, 5.8e-3 window, as with every brick walked (7.6e-3, 5.7e-3
  // in TestDemo): the magnification's error, not the resampling's. The same bound.
  Compare("interactive structured: demo mesh, interactive with structured bricks", im,
    2.5 / 255.0, 2.5 / 255.0);

  // Share 1: interactive frames walk what still frames walk.
  mapper->SetInteractiveUnstructuredShare(1.0);
  render();
  const int shareOneWalked = mapper->GetLastNumberOfWalkedBricks();
  mapper->SetQualityPreset(vtkHybridVolumeMapper::STILL);
  render();
  hvtest::Check(shareOneWalked == mapper->GetLastNumberOfWalkedBricks(),
    "interactive structured: share 1 walks the still frames' bricks");
}

// Progressive still rendering: renders of an unchanged view go on brick by brick,
// the accumulation only grows, and the last one is the image of a single render;
// a camera change starts over.
void TestProgressive()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [1.0, 0.71, 0.02, 0.15]], "
                         "\"window\": [300.0, 400.0], \"boundary\": \"silhouette\", "
                         "\"unit_distance\": 0.5, \"background\": [0.1, 0.1, 0.15]}";
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, tf, Camera(eye, focal, up), "progressive"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderer* renderer = kept.Renderer;
  vtkRenderWindow* window = kept.Window;
  auto grab = [&]() { return CapturedImage(mapper); };
  window->Render();
  const std::vector<float> single = grab();
  const int bricks = mapper->GetLastNumberOfRenderedBricks();
  hvtest::Check(mapper->GetLastRenderComplete(), "progressive: off, one render is complete");

  mapper->SetProgressiveBricks(3);
  std::vector<float> previous(single.size(), 0.0f);
  int renders = 0, drawn = 0;
  bool grows = true, bounded = true;
  do
  {
    window->Render();
    ++renders;
    drawn += mapper->GetLastNumberOfRenderedBricks();
    bounded = bounded && mapper->GetLastNumberOfRenderedBricks() <= 3;
    const std::vector<float> image = grab();
    for (std::size_t i = 3; i < image.size(); i += 4)
    {
      grows = grows && image[i] >= previous[i] - 1e-6f;
    }
    previous = image;
  } while (!mapper->GetLastRenderComplete() && renders < 100);
  double maxDiff = MaxDifference(previous, single);
  std::printf("  progressive: %d bricks in %d renders of at most 3 (%d drawn); max difference "
              "to the single render %g\n",
    bricks, renders, drawn, maxDiff);
  hvtest::Check(bounded && drawn == bricks && renders >= (bricks + 2) / 3,
    "progressive: at most 3 bricks per render, each brick once");
  hvtest::Check(grows, "progressive: the accumulated opacity only grows");
  hvtest::Check(maxDiff < 1e-6, "progressive: the last render is the single render's image");

  // A camera change in the middle starts over: the bricks drawn for the old view
  // would show in the new view's final image.
  window->Render(); // the first 3 bricks of a new accumulation of the same view
  renderer->GetActiveCamera()->Azimuth(10.0);
  renders = 0;
  do
  {
    window->Render();
  } while (!mapper->GetLastRenderComplete() && ++renders < 100);
  const std::vector<float> moved = grab();
  mapper->SetProgressiveBricks(0);
  window->Render();
  const std::vector<float> movedSingle = grab();
  maxDiff = MaxDifference(moved, movedSingle);
  hvtest::Check(maxDiff < 1e-6,
    "progressive: a camera change starts over (max difference " + std::to_string(maxDiff) + ")");
}

// An eye inside the mesh: rays start in the cell around it. In one arm of the U block
// looking across the notch into the other arm (the ray leaves and re-enters); in the
// bricked demo channel, with every brick structured but the eye's, which only the
// walk can start in.
void TestEyeInside()
{
  auto g = NewUBlock();
  const double eye[3] = { 0.45, 2.35, 0.55 }, focal[3] = { 2.6, 2.0, 0.45 }, up[3] = { 0, 0, 1 };
  Images im;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"unit_distance\": 0.5"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    Compare("eye inside the U block, surface", im, 1.0 / 255.0, 2.0 / 255.0);
  }
  // The eye on the face between a hexahedron and tetrahedra (on a tetrahedron edge):
  // each ray starts in the cell it leaves the eye into.
  const double onFace[3] = { 1.0, 0.5, 0.5 }, onFaceFocal[3] = { 2.6, 2.2, 0.45 };
  Images face;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"unit_distance\": 0.5"),
        Camera(onFace, onFaceFocal, up), vtkHybridVolumeMapper::MEAN_VALUE, face))
  {
    Compare("eye on a shared face of the U block", face, 1.0 / 255.0, 2.0 / 255.0);
  }
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const double demoEye[3] = { 0.7, 0.45, 0.4 }, demoFocal[3] = { 3.0, 0.55, 0.3 };
  Configure = [](vtkHybridVolumeMapper* m) { m->SetTextureBudget(0); };
  Images channel;
  const bool ok = RenderBoth(demo, "Temperature",
    "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [1.0, 0.71, 0.02, 0.15]], \"window\": [300.0, "
    "400.0], \"boundary\": \"silhouette\", \"unit_distance\": 0.5, \"background\": [0.1, 0.1, "
    "0.15]}",
    Camera(demoEye, demoFocal, up), vtkHybridVolumeMapper::MEAN_VALUE, channel,
    vtkHybridVolumeMapper::STILL, 4000);
  Configure = nullptr;
  if (ok)
  {
    std::printf("  eye inside the channel: %d bricks, %d unstructured, %d structured\n",
      channel.Bricks, channel.Unstructured, channel.Structured);
    hvtest::Check(channel.Unstructured == 1, "eye inside, budget 0: the eye's brick is walked");
    Compare("eye inside the bricked demo channel, budget 0", channel, StructuredBound,
      2.0 * StructuredBound);
  }
}

// The texture memory manager: the budget goes to the bricks in view. Zoomed in, the
// bricks out of view are evicted (they hold no textures), the brick textures stay
// within the budget and more of the visible bricks are cell by cell than in the full
// view; back in the full view, the classes and the image are the first render's.
void TestResidency()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const std::string tf = "{\"colormap\": [[0.0, 0.23, 0.30, 0.75], [1.0, 0.71, 0.02, 0.15]], "
                         "\"window\": [300.0, 400.0], \"boundary\": \"surface\", "
                         "\"unit_distance\": 0.5, \"background\": [0.1, 0.1, 0.15]}";
  const double fullEye[3] = { -0.1, -6.7, 4.1 }, fullFocal[3] = { 1.95, 0.5, 0.35 };
  const double zoomEye[3] = { 0.3, -1.2, 0.6 }, zoomFocal[3] = { 0.3, 0.5, 0.45 };
  const double up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, tf, Camera(fullEye, fullFocal, up), "residency"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderer* renderer = kept.Renderer;
  vtkRenderWindow* window = kept.Window;
  vtkHybridVolumeScene* scene = kept.Scene;
  vtkCamera* camera = renderer->GetActiveCamera();
  auto view = [&](const double eye[3], const double focal[3])
  {
    camera->SetPosition(eye[0], eye[1], eye[2]);
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetViewUp(up[0], up[1], up[2]);
    renderer->ResetCameraClippingRange();
    window->Render();
  };
  auto brickBytes = [&]()
  { return mapper->GetUnstructuredTextureBytes() + mapper->GetStructuredTextureBytes(); };
  // The budget: the full view's structured forms and a third of what promoting every
  // brick would add.
  mapper->SetTextureBudget(0);
  view(fullEye, fullFocal);
  const vtkIdType structured = brickBytes();
  mapper->SetTextureBudget(VTK_ID_MAX);
  view(fullEye, fullFocal);
  const vtkIdType unstructured = brickBytes();
  const vtkIdType budget = structured + (unstructured - structured) / 3;
  mapper->SetTextureBudget(budget);
  view(fullEye, fullFocal);
  const int bricks = mapper->GetLastNumberOfBricks();
  const int fullResident = mapper->GetNumberOfResidentBricks();
  const int fullUnstructured = mapper->GetNumberOfUnstructuredBricks();
  const std::vector<float> full = CapturedImage(mapper);
  const int evictedBefore = mapper->GetNumberOfEvictedBricks();

  view(zoomEye, zoomFocal);
  const int zoomResident = mapper->GetNumberOfResidentBricks();
  const int zoomUnstructured = mapper->GetNumberOfUnstructuredBricks();
  const int evicted = mapper->GetNumberOfEvictedBricks() - evictedBefore;
  const vtkIdType zoomBytes = brickBytes();
  std::printf("  residency: %d bricks, budget %.2f MiB; full view %d resident, %d unstructured; "
              "zoomed %d resident, %d unstructured, %d evicted, %.2f MiB\n",
    bricks, budget / 1048576.0, fullResident, fullUnstructured, zoomResident, zoomUnstructured,
    evicted, zoomBytes / 1048576.0);
  hvtest::Check(fullUnstructured > 0 && fullUnstructured < fullResident,
    "residency: the budget promotes some of the full view's bricks");
  hvtest::Check(zoomResident < fullResident && evicted == fullResident - zoomResident,
    "residency: zoomed in, the bricks out of view are evicted");
  hvtest::Check(zoomBytes <= budget, "residency: the brick textures stay within the budget");
  hvtest::Check(zoomUnstructured > 0 && zoomUnstructured <= zoomResident &&
      zoomUnstructured >= std::min(zoomResident, fullUnstructured),
    "residency: zoomed in, the budget goes to the visible bricks");
  Images zoomed;
  zoomed.Mapper = CapturedImage(mapper);
  zoomed.Window = WindowPixels(window);
  scene->ParseCamera(Camera(zoomEye, zoomFocal, up).c_str());
  zoomed.Reference = ReferenceImage(
    demo, "Temperature", scene, vtkHybridVolumeMapper::MEAN_VALUE, vtkHybridVolumeMapper::STILL);
  scene->GetBackground(zoomed.Background);
  Compare("residency: zoomed in, the visible bricks under the budget", zoomed, StructuredBound,
    2.0 * StructuredBound);

  view(fullEye, fullFocal);
  const double back = MaxDifference(CapturedImage(mapper), full);
  hvtest::Check(mapper->GetNumberOfResidentBricks() == fullResident &&
      mapper->GetNumberOfUnstructuredBricks() == fullUnstructured && back < 1e-6,
    "residency: back in the full view, the first render's classes and image (max difference " +
      std::to_string(back) + ")");
}

// A camera along a lattice axis puts whole rows of rays in the planes of faces (the
// diagonal faces of wedges and Kuhn tetrahedra, seen edge-on along the image
// diagonals): such a ray crosses them at a grazing angle or not at all, where
// round-off says, and its walk must go on all the same. Both backends against the
// reference renderer of the view turned by 1e-4 rad, where no ray lies in a face.
void TestAxisAlignedLattice()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 24, 24, 24 };
  AddBox(g, lo, hi, n,
    [](int i, int j, int k)
    {
      const char* kinds[3] = { "wedge", "tet", "hex" };
      return std::string(kinds[(i + 2 * j + k) % 3]);
    });
  AddFields(g, 1.0);
  const std::string tf =
    TF(", \"doi\": \"doi\", \"boundary\": \"silhouette\", \"unit_distance\": 0.5");
  const double eye[3] = { 0, 0, 5 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 1, 0 };
  Images axis;
  if (!RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, axis))
  {
    hvtest::Check(false, "axis-aligned lattice: rendered");
    return;
  }
  const double turn = 1e-4;
  const double turnedEye[3] = { 5 * std::sin(turn), 5 * std::sin(0.7 * turn), 5 * std::cos(turn) };
  vtkNew<vtkHybridVolumeScene> turnedScene;
  turnedScene->ParseTransferFunction(tf.c_str());
  turnedScene->ParseCamera(Camera(turnedEye, focal, up).c_str());
  const std::vector<float> turned = ReferenceImage(
    g, "s", turnedScene, vtkHybridVolumeMapper::MEAN_VALUE, vtkHybridVolumeMapper::STILL);
  auto report = [&](const char* what, const std::vector<float>& image)
  {
    double sum = 0.0;
    int off = 0;
    for (std::size_t p = 0; p < turned.size() / 4; ++p)
    {
      double worst = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        const double d = image[4 * p + c] - turned[4 * p + c];
        sum += d * d;
        worst = std::max(worst, std::fabs(d));
      }
      off += worst > 0.05 ? 1 : 0;
    }
    const double rmse = std::sqrt(sum / turned.size());
    std::printf("axis-aligned lattice, %s against the turned view: RMSE %.3g (bound %.3g), %d "
                "pixels off by more than 0.05 (bound 0)\n",
      what, rmse, 1.0 / 255.0, off);
    hvtest::Check(rmse <= 1.0 / 255.0, std::string("axis-aligned lattice: ") + what + " RMSE");
    hvtest::Check(off == 0, std::string("axis-aligned lattice: ") + what + " has no lost rays");
  };
  report("OpenGL", axis.Mapper);
  report("reference", axis.Reference);
  // Turned by 1e-7 rad, rays run at grazing angles to the face planes instead: their
  // crossings fall behind the entry by more than the float tolerance.
  const double nearly = 1e-7;
  const double nearlyEye[3] = { 5 * std::sin(nearly), 5 * std::sin(0.7 * nearly),
    5 * std::cos(nearly) };
  Images grazing;
  if (RenderBoth(g, "s", tf, Camera(nearlyEye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE,
        grazing))
  {
    report("OpenGL, turned by 1e-7,", grazing.Mapper);
  }
}

// Warped hexahedra: jittered corners make every face non-planar, so the boundary and
// the cells depend on how each quad is split into triangles (along its diagonal
// through the smallest point id). Bricks must split them as the whole mesh does,
// whatever order their points come in; a cap that did not fit its cell's triangles
// or a boundary split along the other diagonal shows along the kD planes.
void TestWarped()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  const int n[3] = { 10, 10, 10 };
  AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  vtkPoints* pts = g->GetPoints();
  for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
  {
    double x[3];
    pts->GetPoint(p, x);
    const double d = static_cast<double>(p);
    for (int a = 0; a < 3; ++a)
    {
      // Deterministic jitter of up to a quarter of the spacing 0.2, then a twist.
      x[a] += 0.05 * std::sin(12.9898 * d + 78.233 * a + 0.5 * a * d);
    }
    const double angle = 0.6 * (x[2] + 1.0);
    const double rx = x[0] * std::cos(angle) - x[1] * std::sin(angle);
    const double ry = x[0] * std::sin(angle) + x[1] * std::cos(angle);
    pts->SetPoint(p, rx, ry, x[2] + 0.3 * x[0]);
  }
  AddFields(g, 1.0);
  const double eye[3] = { -3.2, -3.6, 2.6 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
  for (const char* boundary : { "silhouette", "surface" })
  {
    const std::string tf = TF(std::string(", \"doi\": \"doi\", \"boundary\": \"") + boundary +
      "\", \"context_opacity\": 0.25, \"unit_distance\": 0.5");
    Images one, many;
    if (RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, one,
          vtkHybridVolumeMapper::STILL, 0) &&
      RenderBoth(g, "s", tf, Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, many,
        vtkHybridVolumeMapper::STILL, 120))
    {
      std::printf("  warped hexahedra: %d bricks\n", many.Bricks);
      hvtest::Check(many.Bricks >= 8, "warped hexahedra: many bricks");
      Compare(
        std::string("warped hexahedra, one brick, ") + boundary, one, 1.0 / 255.0, 2.0 / 255.0);
      Compare(std::string("warped hexahedra, 120 cells per brick, ") + boundary, many, 1.0 / 255.0,
        2.0 / 255.0);
      // Measured: max 5.6e-4 (silhouette) and 4.2e-4 (surface), as in one brick; with
      // quads split by local point order 0.49 and 0.63, with caps fanned 0.14, with
      // rays nudged into the rasterizer's triangle instead of entering the one across
      // the edge they pass 0.019.
      const double maxError = MaxDifference(many.Mapper, many.Reference);
      std::printf("  warped hexahedra in bricks, %s: max difference %.3g (bound 0.01)\n", boundary,
        maxError);
      hvtest::Check(
        maxError < 0.01, std::string("warped hexahedra in bricks: no seam, ") + boundary);
      // Pixels at the silhouette that the rasterizer gives to a boundary triangle their
      // ray misses: nothing to draw there (surfaces: two samples of opacity 0.25).
      const int outside = DrawnOutside(one) + DrawnOutside(many);
      std::printf("  warped hexahedra, %s: %d pixels drawn outside the silhouette (bound 0)\n",
        boundary, outside);
      hvtest::Check(outside == 0,
        std::string("warped hexahedra: nothing outside the silhouette, ") + boundary);
    }
  }
}

// Pixels at the silhouette: a box seen straight on, whose front face ends 1/1000
// pixel short of rows and columns of pixel centres. The rasterizer snaps corners
// (llvmpipe: to 1/256 pixel), so it gives pixels whose rays miss the box (by far
// more than float rounding) to the front face. They must stay empty, not get the
// surface's two samples. (A box reaching 1/1000 pixel past them has the converse:
// pixels whose rays meet it that the rasterizer gives to no front triangle; see the
// mapper's caveats.)
void TestSilhouettePixels()
{
  const double distance = 5.0, tanHalf = std::tan(vtkMath::RadiansFromDegrees(15.0));
  const double offset = -0.001; // pixels
  // ndc of the centre of pixel row (column) 100 of 128, plus the offset in pixels.
  const double ndc = (100.5 / Size) * 2.0 - 1.0 + offset * 2.0 / Size;
  const double half = ndc * tanHalf * (distance - 1.0);
  auto g = NewGrid();
  const double lo[3] = { -half, -half, -1 }, hi[3] = { half, half, 1 };
  const int n[3] = { 4, 4, 4 };
  AddBox(g, lo, hi, n, [](int, int, int) { return std::string("hex"); });
  AddFields(g, 1.0);
  const double eye[3] = { 0, 0, distance }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 1, 0 };
  Images im;
  if (!RenderBoth(g, "s",
        TF(", \"doi\": \"doi\", \"boundary\": \"surface\", \"context_opacity\": 0.3"),
        Camera(eye, focal, up), vtkHybridVolumeMapper::MEAN_VALUE, im))
  {
    hvtest::Check(false, "silhouette pixels: rendered");
    return;
  }
  const int outside = DrawnOutside(im), missed = MissedInside(im);
  const std::string what = "box ending just short of pixel centres";
  std::printf("%s: %d pixels drawn outside the silhouette, %d inside it missed (bound 0)\n",
    what.c_str(), outside, missed);
  hvtest::Check(outside == 0 && missed == 0, what + ": the silhouette's pixels as the reference's");
  Compare(what + ", surface", im, 1.0 / 255.0, 2.0 / 255.0);
}

// The interactive preset casts one ray per 2 x 2 pixels and magnifies the image
// (hvMagnify.h): a pixel whose ray misses the mesh stays empty, the others
// interpolate among the texels whose rays meet it and, with boundary samples, cross
// the same boundary layers, and composite their own first and last boundary samples.
// Values below are (measured; without matching the layers; plain bilinear
// magnification); where taking the first and last samples at full resolution
// changed them, the value before is given too.
void TestInteractiveMagnification()
{
  auto g = NewGrid();
  const double lo[3] = { -1, -0.8, -0.6 }, hi[3] = { 1, 0.8, 0.6 };
  const int n[3] = { 4, 4, 4 };
  AddBox(g, lo, hi, n,
    [](int i, int j, int) -> std::string { return (i + j) % 2 ? "hex" : "tet"; });
  AddFields(g, 1.0);
  const std::string doi = ", \"doi\": \"doi\", \"context_opacity\": 0.3";
  const std::string surface = TF(doi + ", \"boundary\": \"surface\"");
  const double eye[3] = { 2.2, 1.3, 4.5 }, focal[3] = { 0, 0, 0 }, up[3] = { 0.3, 1, 0 };
  // A box with surfaces, with silhouettes, without boundary. Pixels drawn outside
  // the silhouette: surface (0; 0; 402), silhouette (0; 0; 136), none (0; -; 35).
  // RMSE: surface (0.0042; 0.0095; 0.0333), silhouette (0.0072; 0.0088; 0.0135), none
  // (0.0039; -; 0.0050).
  const std::pair<std::string, double> boxes[] = { { "surface", 2.0 / 255.0 },
    { "silhouette", 2.0 / 255.0 }, { "none", 2.0 / 255.0 } };
  Images oneBrick; // the box with surfaces
  for (const auto& box : boxes)
  {
    Images im;
    if (!RenderBoth(g, "s", TF(doi + ", \"boundary\": \"" + box.first + "\""),
          Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, im,
          vtkHybridVolumeMapper::INTERACTIVE))
    {
      hvtest::Check(false, "interactive magnification: rendered");
      return;
    }
    const int outside = DrawnOutside(im), missed = MissedInside(im);
    const std::string what = "interactive box, half resolution, " + box.first;
    std::printf("%s: %d pixels drawn outside the silhouette, %d inside it missed (bound 0)\n",
      what.c_str(), outside, missed);
    hvtest::Check(
      outside == 0 && missed == 0, what + ": the silhouette's pixels as the reference's");
    Compare(what, im, box.second, box.second);
    if (box.first == "surface")
    {
      oneBrick = im;
    }
  }

  // The same box with surfaces in kD bricks of at most 8 cells: the same image as in
  // one brick. Each brick counts the crossings of the boundary triangles whose centroid
  // lies in its box; counting those of its straddling cells too (in two bricks) gave a
  // max difference of 0.19 here, RMSE 0.0053 against the reference.
  Images bricked;
  if (RenderBoth(g, "s", surface, Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, bricked,
        vtkHybridVolumeMapper::INTERACTIVE, 8))
  {
    const double difference = MaxDifference(bricked.Mapper, oneBrick.Mapper);
    std::printf("  interactive box in %d bricks: max difference %.3g to one brick (bound 0.02)\n",
      bricked.Bricks, difference);
    hvtest::Check(bricked.Bricks > 8, "interactive box: bricked");
    hvtest::Check(difference < 0.02, "interactive box in bricks: the image of one brick");
    Compare("interactive box in bricks, surface", bricked, 2.0 / 255.0, 2.0 / 255.0);
  }

  // Opaque surfaces (context opacity 1): a first sample that hides everything behind
  // it is not un-composited (it would divide by zero); the pixel shows its own. RMSE
  // 0.0028 (llvmpipe gave the same without the guard, clamping the infinities; GLSL
  // leaves NaN in clamp undefined).
  Images opaque;
  if (RenderBoth(g, "s", TF(", \"doi\": \"doi\", \"context_opacity\": 1.0, \"boundary\": \"surface\""),
        Camera(eye, focal, up), vtkHybridVolumeMapper::LINEAR, opaque,
        vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("interactive box, opaque surfaces", opaque, 2.0 / 255.0, 2.0 / 255.0);
  }

  // An eye inside the mesh: every ray meets it, so the magnification is bilinear
  // everywhere (the triangles of the mesh cover only the pixels they are seen in).
  const double inside[3] = { 0.3, 0.2, 0.1 }, ahead[3] = { -1, -0.4, -0.2 };
  Images in;
  if (RenderBoth(g, "s", surface, Camera(inside, ahead, up), vtkHybridVolumeMapper::LINEAR, in,
        vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("interactive, eye inside the box", in, 4.0 / 255.0, 4.0 / 255.0);
    hvtest::Check(MissedInside(in) == 0, "interactive, eye inside: no pixel left empty");
  }

  // The U block seen through both arms with surfaces: the edges of its far walls
  // and of its notch. RMSE (0.011; 0.0169; 0.0325).
  auto u = NewUBlock();
  const double uEye[3] = { -6.0, 2.4, 1.4 }, uFocal[3] = { 1.5, 1.6, 0.5 }, uUp[3] = { 0, 0, 1 };
  Images arms;
  if (RenderBoth(u, "s", surface, Camera(uEye, uFocal, uUp), vtkHybridVolumeMapper::LINEAR, arms,
        vtkHybridVolumeMapper::INTERACTIVE))
  {
    Compare("interactive, U block through both arms, surface", arms, 3.5 / 255.0, 3.5 / 255.0);
  }

  // A plate seen at a grazing angle, one to three texels tall: every pixel of it is
  // at its silhouette, and every ray through it crosses only its two faces. Pixels
  // drawn outside (0; 0; 304); RMSE (0.0009, 0.0116 before; 0.0138; 0.031), of the
  // window (8-bit; 0.0018, 0.0135 before; 0.0161; 0.0239), bound 1.5/255.
  auto plate = NewGrid();
  const double plo[3] = { -1, -1, -0.004 }, phi[3] = { 1, 1, 0.004 };
  const int pn[3] = { 4, 4, 1 };
  AddBox(plate, plo, phi, pn, [](int, int, int) -> std::string { return "hex"; });
  AddFields(plate, 1.0);
  const double side[3] = { 0.4, 4.2, 0.5 }, plateUp[3] = { 0, 0, 1 };
  Images thin;
  if (RenderBoth(plate, "s", surface, Camera(side, focal, plateUp), vtkHybridVolumeMapper::LINEAR,
        thin, vtkHybridVolumeMapper::INTERACTIVE))
  {
    const int plateOutside = DrawnOutside(thin), plateMissed = MissedInside(thin);
    std::printf("interactive, thin plate: %d pixels drawn outside the silhouette, %d inside it "
                "missed (bound 0)\n",
      plateOutside, plateMissed);
    hvtest::Check(plateOutside == 0 && plateMissed == 0,
      "interactive, thin plate: the silhouette's pixels as the reference's");
    Compare("interactive, thin plate", thin, 1.5 / 255.0, 1.5 / 255.0);
  }
}

int main()
{
  TestFactory();
  TestErrors();
  TestDemo();
  TestNonConvex();
  TestTouching();
  TestCellDataFarAway();
  TestBricksFarAway();
  TestFieldOnlyUpdates();
  TestBricks();
  TestStructured();
  TestInteractiveStructured();
  TestLinearCells();
  TestOnDemandResampling();
  TestProgressive();
  TestResidency();
  TestEyeInside();
  TestAxisAlignedLattice();
  TestWarped();
  TestSilhouettePixels();
  TestInteractiveMagnification();
  std::printf("%d failures\n", hvtest::Failures());
  return hvtest::Failures() == 0 ? 0 : 1;
}
