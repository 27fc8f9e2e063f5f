// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvMapperTestHarness.h"

#include <string>

using namespace hvtest;

namespace
{
// VTK's object factory: New() gives the OpenGL implementation (this executable
// registers HybridVolume::RenderingOpenGL2 through vtk_module_autoinit).
void TestFactory()
{
  vtkNew<vtkHybridVolumeMapper> mapper;
  hvtest::Check(mapper->IsA("vtkOpenGLHybridVolumeMapper") != 0,
    std::string("factory: vtkHybridVolumeMapper::New() gives ") + mapper->GetClassName());
}
}

int main()
{
  TestFactory();
  return ExitStatus();
}
