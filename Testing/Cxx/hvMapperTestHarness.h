// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The harness of the image tests of vtkHybridVolumeMapper (OpenGL) against the CPU
// reference renderer of the same scene (vtkHybridVolumeReferenceRenderer): one
// scenario per executable and ctest entry (Testing/Cxx/Mapper/TestMapper*.cxx, ctest
// cxx.Mapper.*), all linked with this library.
//
// Each image test renders one scene with both renderers at a small size (Mesa
// llvmpipe is software) and compares the mapper's float image (premultiplied RGBA,
// GetLastImage) with the reference's, and the window's 8-bit pixels with the
// reference composited over the background; it prints the RMSE and its bound.
// Failed checks are counted by hvtest::Check; a scenario's main returns ExitStatus().
#ifndef hvMapperTestHarness_h
#define hvMapperTestHarness_h

#include "hvTestUtilities.h"

#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumeScene.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <functional>
#include <string>
#include <vector>

class vtkDataSet;

namespace hvtest
{
/** Width and height of the image tests' windows. */
const int Size = 128;
// RMSE bound (float RGBA) of structured (resampled) bricks, against the reference and
// against the unstructured image; see TestMapperStructuredBricks for the measured values.
const double StructuredBound = 0.01;

// The scenes' bounds were measured with unit distance 1 where they set none (before
// the mesh's default unit distance): they keep it.
/** The tests' transfer function (JSON) with `extra` members (", \"doi\": ..."). */
std::string TF(const std::string& extra);

/** A camera (JSON) of view angle 30 degrees at Size x Size. */
std::string Camera(const double eye[3], const double focal[3], const double up[3]);

/** What AddBox puts in cube (i, j, k): "hex", "tet", "wedge" or "". */
using CubeKind = std::function<std::string(int, int, int)>;

// A lattice box of hexahedra [lo, hi] with n cubes per axis; kind(i, j, k) picks
// "hex", "tet" (6 Kuhn tetrahedra), "wedge" (2 wedges) or "" (no cell) per cube.
// Point ids are offset by the grid's current point count (own points per box).
void AddBox(vtkUnstructuredGrid* g, const double lo[3], const double hi[3], const int n[3],
  const CubeKind& kind);

/** Hexahedra, tetrahedra and wedges in turn ((i + 2j + k) mod 3): the mixed box of the
 *  brick tests. */
std::string MixedCubes(int i, int j, int k);

/** An empty grid with double points. */
vtkSmartPointer<vtkUnstructuredGrid> NewGrid();

// Analytic point field "s" in [0,1] (a smooth non-linear function of the points divided
// by `scale`) and a DOI "doi".
void AddFields(vtkUnstructuredGrid* g, double scale);

// A U-shaped block of 3 x 3 x 1 cubes without the notch x in [1, 2], y >= 1
// (hexahedra, tetrahedra and wedges), with the analytic fields.
vtkSmartPointer<vtkUnstructuredGrid> NewUBlock();

// The demo mesh the build generated (HYBRIDVOLUME_DEMO_MESH); nullptr, with a failed
// check, without it.
vtkSmartPointer<vtkUnstructuredGrid> ReadDemoMesh();

/** demo_tf.json's transfer function (silhouettes) with the demo's DOI. */
std::string DemoTransferFunction();

/** Both backends' images of one scene, and what the mapper reported about it. */
struct Images
{
  std::vector<float> Mapper, Reference; // premultiplied RGBA floats
  std::vector<unsigned char> Window;    // 8-bit RGBA of the window
  double Background[3];
  int Peels = 0;
  int Preset = -1;
  int Bricks = 0, RenderedBricks = 0, BoxMarched = 0, Resampled = 0;
  int Empty = 0, Unstructured = 0, Structured = 0;
  int Accurate = 0; // structured because within StructuredErrorTolerance
  double MaxStructuredError = 0, StructuredSceneError = 0;
  long long UnstructuredBytes = 0, StructuredBytes = 0;
  long long LinearCells = 0;
  unsigned int GLError = 0;
};

/** Extra mapper settings of one RenderBoth call (e.g. the texture budget). */
using MapperSettings = std::function<void(vtkHybridVolumeMapper*)>;

/** The mapper's last captured image (CaptureImageOn), premultiplied RGBA floats. */
std::vector<float> CapturedImage(vtkHybridVolumeMapper* mapper);

/** Largest per-channel difference of two images (1e30 when their sizes differ). */
double MaxDifference(const std::vector<float>& a, const std::vector<float>& b);

/** The window's 8-bit RGBA (back buffer). */
std::vector<unsigned char> WindowPixels(vtkRenderWindow* window);

/** The CPU reference renderer's image of the scene at the spacings of `preset`. */
std::vector<float> ReferenceImage(
  vtkDataSet* grid, const char* array, vtkHybridVolumeScene* scene, int scheme, int preset);

// Renders the scene (`tf`, `cam`: JSON) with a new mapper in a new Size x Size window,
// then with the reference renderer, into `out`. cellsPerBrick < 0 keeps the mapper's
// default; `settings` (if any) is applied to the mapper before the render. The mapper's
// StructuredErrorTolerance is 0 unless `settings` sets it (the walk and the budget's
// classes are what the image tests hold to the reference). False if the scene does not
// parse or apply.
bool RenderBoth(vtkDataSet* grid, const char* array, const std::string& tf, const std::string& cam,
  int scheme, Images& out, int preset = vtkHybridVolumeMapper::STILL, vtkIdType cellsPerBrick = -1,
  const MapperSettings& settings = nullptr);

// Prints the float RGBA RMSE of the mapper's image against the reference and the RGB
// RMSE of the window against the reference composited over the background, and checks
// that the scene is not empty and both are within their bounds.
void Compare(const std::string& what, const Images& im, double floatBound, double windowBound);

// Pixels the mapper draws (alpha > 0.05) where the reference has nothing, and pixels
// it leaves empty where the reference draws: the silhouette's pixels.
int DrawnOutside(const Images& im);
int MissedInside(const Images& im);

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
    const std::string& what);
};

/** Prints the number of failed checks; the exit status of a scenario (0: none failed). */
int ExitStatus();

/** The process's resident memory (VmRSS) in MiB; 0 where /proc is missing. */
double ResidentMiB();

/** The positive integer in environment variable `name`, or `fallback`. */
int EnvCount(const char* name, int fallback);
}

#endif
