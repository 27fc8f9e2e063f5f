// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeWindowSelection.h"

#include "vtkHybridVolumeEGLRenderWindow.h"

#include "vtkGenericRenderWindowInteractor.h"
#include "vtkObjectFactory.h"
#include "vtkVersion.h"

#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
// The overrides: VTK's factory mechanism, with the choice made at run time (VTK 9.2's
// generated factories are unconditional).
class vtkHybridVolumeEGLObjectFactory : public vtkObjectFactory
{
public:
  static vtkHybridVolumeEGLObjectFactory* New()
  {
    auto* factory = new vtkHybridVolumeEGLObjectFactory;
    factory->InitializeObjectBase();
    return factory;
  }
  vtkTypeMacro(vtkHybridVolumeEGLObjectFactory, vtkObjectFactory);
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override { return "HybridVolume: OpenGL through EGL, no X"; }

protected:
  vtkHybridVolumeEGLObjectFactory()
  {
    this->RegisterOverride("vtkRenderWindow", "vtkHybridVolumeEGLRenderWindow",
      "EGL render window without X", 1,
      []() -> vtkObject* { return vtkHybridVolumeEGLRenderWindow::New(); });
    this->RegisterOverride("vtkRenderWindowInteractor", "vtkGenericRenderWindowInteractor",
      "interactor without X (no event loop)", 1,
      []() -> vtkObject* { return vtkGenericRenderWindowInteractor::New(); });
  }
};

struct SelectionState
{
  bool Installed = false;
  std::string Window;
  std::string Reason;
  vtkObjectFactory* Factory = nullptr;
};

SelectionState& State()
{
  static SelectionState state;
  return state;
}

// VTK's X classes, disabled in factories registered before ours (those registered
// after come later in the search and lose to ours).
void EnableXOverrides(bool enable)
{
  vtkObjectFactory::SetAllEnableFlags(enable, "vtkRenderWindow", "vtkXOpenGLRenderWindow");
  vtkObjectFactory::SetAllEnableFlags(
    enable, "vtkRenderWindowInteractor", "vtkXRenderWindowInteractor");
}
}

vtkStandardNewMacro(vtkHybridVolumeWindowSelection);

bool vtkHybridVolumeWindowSelection::Install()
{
  SelectionState& state = State();
  if (state.Installed)
  {
    return state.Window == "egl";
  }
  state.Installed = true;
  const char* requested = std::getenv("HYBRIDVOLUME_OPENGL_WINDOW");
  const std::string choice = requested ? requested : "";
  const char* display = std::getenv("DISPLAY");
  const bool hasDisplay = display && *display;
  if (choice == "egl")
  {
    state.Window = "egl";
    state.Reason = "HYBRIDVOLUME_OPENGL_WINDOW=egl";
  }
  else if (choice == "x" || choice == "glx")
  {
    state.Window = "x";
    state.Reason = "HYBRIDVOLUME_OPENGL_WINDOW=" + choice;
  }
  else
  {
    if (!choice.empty() && choice != "auto")
    {
      vtkGenericWarningMacro(<< "HYBRIDVOLUME_OPENGL_WINDOW=" << choice
                             << " is not egl, x or auto: choosing by DISPLAY");
    }
    state.Window = hasDisplay ? "x" : "egl";
    state.Reason = hasDisplay ? "DISPLAY is set" : "no DISPLAY";
  }
  if (state.Window == "egl")
  {
    state.Factory = vtkHybridVolumeEGLObjectFactory::New();
    vtkObjectFactory::RegisterFactory(state.Factory);
    EnableXOverrides(false);
  }
  return state.Window == "egl";
}

void vtkHybridVolumeWindowSelection::Uninstall()
{
  SelectionState& state = State();
  if (state.Factory)
  {
    vtkObjectFactory::UnRegisterFactory(state.Factory);
    state.Factory->Delete();
    state.Factory = nullptr;
    EnableXOverrides(true);
  }
  state.Window = "x";
  state.Reason = "Uninstall()";
}

const char* vtkHybridVolumeWindowSelection::GetSelectedWindow()
{
  return State().Window.c_str();
}

const char* vtkHybridVolumeWindowSelection::GetReason()
{
  return State().Reason.c_str();
}

// The module's auto-initialization (VTK_MODULE_AUTOINIT calls it where the module
// is linked or imported): the choice is made before the first window.
HYBRIDVOLUMERENDERINGEGL_EXPORT void HybridVolumeRenderingEGL_AutoInit_Construct()
{
  vtkHybridVolumeWindowSelection::Install();
}
