// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <cstdio>
#include <string>

using namespace hvtest;

namespace
{
// Programs are compiled once per pass and variant of the scene (hv::ProgramCache), not
// per brick, peel or frame: many bricks walked and marched in several peels hold at
// most one program per pass kind; another frame adds none; another optical model adds
// a variant's programs, and going back to the first model adds none; interactive
// frames add their image passes once.
void TestProgramsPerVariant()
{
  vtkSmartPointer<vtkUnstructuredGrid> demo = ReadDemoMesh();
  if (!demo)
  {
    return;
  }
  const double eye[3] = { -0.1, -6.7, 4.1 }, focal[3] = { 1.95, 0.5, 0.35 }, up[3] = { 0, 0, 1 };
  KeptMapper kept;
  if (!kept.Setup(demo, DemoTransferFunction(), Camera(eye, focal, up), "programs"))
  {
    return;
  }
  vtkHybridVolumeMapper* mapper = kept.Mapper;
  vtkRenderWindow* window = kept.Window;
  vtkHybridVolumeRenderStatistics* stats = mapper->GetLastRenderStatistics();
  // Small bricks and a budget for some of them: walked and marched bricks alike.
  mapper->SetMaxCellsPerBrick(8000);
  mapper->SetTextureBudget(0);
  window->Render();
  const vtkIdType structuredBytes =
    stats->GetUnstructuredTextureBytes() + stats->GetStructuredTextureBytes();
  mapper->SetTextureBudget(3 * structuredBytes);
  window->Render();
  const int first = stats->GetNumberOfPrograms();
  const int walked = stats->GetLastNumberOfWalkedBricks();
  const int rendered = stats->GetLastNumberOfRenderedBricks();
  const int peels = stats->GetLastNumberOfPeels();
  window->Render();
  const int again = stats->GetNumberOfPrograms();
  mapper->SetOpticalModel(vtkHybridVolumeMapper::ISO);
  window->Render();
  const int iso = stats->GetNumberOfPrograms();
  mapper->SetOpticalModel(vtkHybridVolumeMapper::EMISSION_ABSORPTION);
  window->Render();
  const int back = stats->GetNumberOfPrograms();
  mapper->SetQualityPreset(vtkHybridVolumeMapper::INTERACTIVE);
  window->Render();
  const int interactive = stats->GetNumberOfPrograms();
  window->Render();
  const int interactiveAgain = stats->GetNumberOfPrograms();
  std::printf("  programs: %d after a frame of %d bricks (%d walked, %d peels), %d after "
              "another, %d with the iso model, %d back, %d and %d in two interactive frames\n",
    first, rendered, walked, peels, again, iso, back, interactive, interactiveAgain);
  // Twelve pass kinds (hv::ShaderPass): entry, ranked entry, exit, peel test, walk,
  // march, empty, box march, empty box, and the image passes composite, crossing and
  // magnify (the last two in interactive frames only).
  const int passKinds = 12;
  hvtest::Check(rendered > 4 && walked > 0 && walked < rendered && peels > rendered,
    "programs: the frame walks some bricks and marches others, in several peels");
  hvtest::Check(first > 0 && first <= passKinds,
    "programs: at most one program per pass kind for all bricks and peels");
  hvtest::Check(again == first, "programs: another frame compiles nothing");
  hvtest::Check(iso > first && iso <= first + passKinds,
    "programs: another optical model adds at most one program per pass kind");
  hvtest::Check(back == iso, "programs: back to the first model compiles nothing");
  hvtest::Check(
    interactive > back && interactive <= back + passKinds && interactiveAgain == interactive,
    "programs: interactive frames add their passes once");
  hvtest::Check(
    mapper->GetLastRenderStatistics()->GetLastOpenGLError() == 0, "programs: no OpenGL error");
}
}

int main()
{
  TestProgramsPerVariant();
  return ExitStatus();
}
