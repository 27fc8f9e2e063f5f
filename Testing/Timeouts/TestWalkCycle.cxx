// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// A ray walk that would never end stops at the walk-step cap with a warning (issue 17,
// timeouts), on both backends. The crafted mesh: a row of 4 hexahedra along x, and one
// polyhedron that shares the row's two end faces. The polyhedron is the row's box turned
// inside out (so that its faces point into the row) plus a larger box of its own away
// from the view, which keeps its volume positive: it passes hv::CheckMesh and is not
// reoriented. A ray from an eye inside the row walks to the far end face, into the
// polyhedron, which it leaves through the near end face, behind it, back into the
// first hexahedron, and on round the row for ever: every step after the first round is
// a crossing behind the ray's farthest point, of zero length. So the cap ends each ray
// with the colour of the row from the eye to the far end face, which is what the row
// alone gives (without a boundary sample there, as the far face is no boundary).
#include "hvMapperTestHarness.h"

#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPoints.h"
#include "vtkStringOutputWindow.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace hvtest;

namespace
{
const int Hexes = 4;
const char* const MapperWarning = "cell steps in a brick";
const char* const ReferenceWarning = "cell steps per cell";

// The warnings of one render, caught instead of printed.
std::string WarningsOf(const std::function<void()>& render)
{
  vtkNew<vtkStringOutputWindow> caught;
  vtkOutputWindow* previous = vtkOutputWindow::GetInstance();
  previous->Register(nullptr);
  vtkOutputWindow::SetInstance(caught);
  render();
  vtkOutputWindow::SetInstance(previous);
  previous->UnRegister(nullptr);
  return caught->GetOutput();
}

int Count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
  {
    ++n;
  }
  return n;
}

// The outward faces of a box given by its corners in VTK's hexahedron order.
std::vector<std::vector<vtkIdType>> BoxFaces(const vtkIdType c[8])
{
  return { { c[0], c[4], c[7], c[3] }, { c[1], c[2], c[6], c[5] }, { c[0], c[1], c[5], c[4] },
    { c[3], c[7], c[6], c[2] }, { c[0], c[3], c[2], c[1] }, { c[4], c[5], c[6], c[7] } };
}

// The row [0, 4] x [0, 2] x [0, 2] of hexahedra, with (cycle) or without the polyhedron.
vtkSmartPointer<vtkUnstructuredGrid> Row(bool cycle)
{
  auto g = NewGrid();
  vtkPoints* pts = g->GetPoints();
  // Point 4 i + k: corner k of the square x = i.
  const double square[4][2] = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  for (int i = 0; i <= Hexes; ++i)
  {
    for (const auto& yz : square)
    {
      pts->InsertNextPoint(i, yz[0], yz[1]);
    }
  }
  // The corners of the box from x = a to x = b in hexahedron order.
  auto corners = [](vtkIdType a, vtkIdType b, vtkIdType c[8])
  {
    const int k[8] = { 0, 0, 1, 1, 3, 3, 2, 2 };
    for (int m = 0; m < 8; ++m)
    {
      c[m] = 4 * (m == 0 || m == 3 || m == 4 || m == 7 ? a : b) + k[m];
    }
  };
  for (int i = 0; i < Hexes; ++i)
  {
    vtkIdType c[8];
    corners(i, i + 1, c);
    g->InsertNextCell(VTK_HEXAHEDRON, 8, c);
  }
  // The ballast: a box of volume 64 (the row's: 16), out of every ray's way; in the
  // row alone a hexahedron (the same points).
  vtkIdType o[8];
  const double lo[3] = { -10, 8, 0 };
  for (int m = 0; m < 8; ++m)
  {
    const int dx = (m == 1 || m == 2 || m == 5 || m == 6) ? 1 : 0;
    const int dy = (m == 2 || m == 3 || m == 6 || m == 7) ? 1 : 0;
    const int dz = m >= 4 ? 1 : 0;
    o[m] = pts->InsertNextPoint(lo[0] + 4 * dx, lo[1] + 4 * dy, lo[2] + 4 * dz);
  }
  // And a hexahedron larger than the polyhedron, also out of the way, in both: the
  // sample spacings are in units of the largest cell diameter.
  vtkIdType spacer[8];
  for (int m = 0; m < 8; ++m)
  {
    const int dx = (m == 1 || m == 2 || m == 5 || m == 6) ? 1 : 0;
    const int dy = (m == 2 || m == 3 || m == 6 || m == 7) ? 1 : 0;
    spacer[m] = pts->InsertNextPoint(-60 + 30 * dx, 30 + 30 * dy, m >= 4 ? 30 : 0);
  }
  g->InsertNextCell(VTK_HEXAHEDRON, 8, spacer);
  if (!cycle)
  {
    g->InsertNextCell(VTK_HEXAHEDRON, 8, o);
  }
  else
  {
    vtkIdType c[8];
    corners(0, Hexes, c);
    std::vector<std::vector<vtkIdType>> faces = BoxFaces(c);
    for (auto& f : faces)
    {
      std::reverse(f.begin(), f.end()); // inside out
    }
    for (const auto& f : BoxFaces(o))
    {
      faces.push_back(f);
    }
    std::vector<vtkIdType> ids(c, c + 8), stream;
    ids.insert(ids.end(), o, o + 8);
    for (const auto& f : faces)
    {
      stream.push_back(static_cast<vtkIdType>(f.size()));
      stream.insert(stream.end(), f.begin(), f.end());
    }
    g->InsertNextCell(VTK_POLYHEDRON, static_cast<vtkIdType>(ids.size()), ids.data(),
      static_cast<vtkIdType>(faces.size()), stream.data());
  }
  AddFields(g, 4.0);
  return g;
}

void TestWalkCycle()
{
  // From inside the third hexahedron along the row: every ray of the 30 degree view
  // meets both end faces inside the row.
  const double eye[3] = { 2.3, 1.05, 0.97 }, focal[3] = { 6.0, 1.05, 0.97 }, up[3] = { 0, 0, 1 };
  const std::string tf = TF(", \"doi\": \"doi\", \"unit_distance\": 4.0, \"boundary\": \"none\"");
  const std::string cam = Camera(eye, focal, up);

  auto cycle = Row(true);
  // Interactive frames at full resolution: no magnification error against the reference.
  const MapperSettings fullResolution = [](vtkHybridVolumeMapper* m)
  { m->SetInteractiveSubsampling(1); };
  for (int preset : { vtkHybridVolumeMapper::STILL, vtkHybridVolumeMapper::INTERACTIVE })
  {
    const std::string what = preset == vtkHybridVolumeMapper::STILL ? "still" : "interactive";
    Images row;
    const std::string rowWarnings = WarningsOf(
      [&]
      {
        RenderBoth(
          Row(false), "s", tf, cam, vtkHybridVolumeMapper::LINEAR, row, preset, -1, fullResolution);
      });
    Check(Count(rowWarnings, MapperWarning) + Count(rowWarnings, ReferenceWarning) == 0,
      what + ": the row alone reaches no cap (" + rowWarnings + ")");

    Images im;
    bool rendered = false;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string warnings = WarningsOf(
      [&]
      {
        rendered = RenderBoth(
          cycle, "s", tf, cam, vtkHybridVolumeMapper::LINEAR, im, preset, -1, fullResolution);
      });
    std::printf("%s: both renders in %.2f s\n", what.c_str(),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    Check(rendered, what + ": the scene renders");
    Check(im.GLError == 0, what + ": no GL error");
    // (RenderBoth renders the window twice: its grab of the pixels renders again.)
    Check(Count(warnings, MapperWarning) >= 1, what + ": the mapper warns (" + warnings + ")");
    Check(Count(warnings, ReferenceWarning) == 1,
      what + ": the reference warns once (" + warnings + ")");
    Check(warnings.find(std::to_string(Size * Size) + " ray walks reached") != std::string::npos,
      what + ": every ray of the reference reached the cap");
    // Bounded: the colour each ray had when it began to go round, the row's.
    Compare(what + ": against the reference", im, 1.0 / 255.0, 2.0 / 255.0);
    Check(MaxDifference(im.Mapper, row.Mapper) < 1e-4,
      what + ": the mapper's image is the row's (" +
        std::to_string(MaxDifference(im.Mapper, row.Mapper)) + ")");
    Check(MaxDifference(im.Reference, row.Reference) < 1e-9,
      what + ": the reference's image is the row's (" +
        std::to_string(MaxDifference(im.Reference, row.Reference)) + ")");
  }

  // Once per render: one mapper, three renders with the eye moved a little each time.
  KeptMapper kept;
  if (kept.Setup(cycle, tf, cam, "three renders"))
  {
    kept.Mapper->SetScalarArrayName("s");
    kept.Mapper->SetInterpolationScheme(vtkHybridVolumeMapper::LINEAR);
    for (int frame = 0; frame < 3; ++frame)
    {
      kept.Renderer->GetActiveCamera()->SetPosition(eye[0] + 0.01 * frame, eye[1], eye[2]);
      const std::string warnings = WarningsOf([&] { kept.Window->Render(); });
      Check(Count(warnings, MapperWarning) == 1,
        "render " + std::to_string(frame) + ": one warning (" + warnings + ")");
    }
  }
}
}

int main()
{
  TestWalkCycle();
  return ExitStatus();
}
