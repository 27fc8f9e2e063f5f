// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeWindowSelection
 * @brief Chooses the render window VTK makes: X (GLX) or EGL without X.
 *
 * HYBRIDVOLUME_OPENGL_WINDOW=egl selects vtkHybridVolumeEGLRenderWindow for
 * vtkRenderWindow and vtkGenericRenderWindowInteractor for vtkRenderWindowInteractor
 * (VTK's X interactor calls X even with no window), through an object factory;
 * "x" keeps VTK's X window; unset (or "auto") selects EGL when DISPLAY is unset or
 * empty. The module's auto-initialization calls Install(), so linking the module
 * (C++), importing hybridvolume (Python) or loading the plugin (ParaView) is enough.
 */
#ifndef vtkHybridVolumeWindowSelection_h
#define vtkHybridVolumeWindowSelection_h

#include "HybridVolumeRenderingEGLModule.h" // for export macro
#include "vtkObject.h"

class HYBRIDVOLUMERENDERINGEGL_EXPORT vtkHybridVolumeWindowSelection : public vtkObject
{
public:
  static vtkHybridVolumeWindowSelection* New();
  vtkTypeMacro(vtkHybridVolumeWindowSelection, vtkObject);

  /**
   * Applies the environment's choice; idempotent. Returns true where the EGL window
   * is selected. Call it before the first render window is made.
   */
  static bool Install();

  /** "egl" or "x": the window Install() selected ("" before it ran). */
  static const char* GetSelectedWindow();

  /** Why: "HYBRIDVOLUME_OPENGL_WINDOW=egl", "no DISPLAY", ... */
  static const char* GetReason();

  /** Removes the EGL override (VTK's X window again); for tests. */
  static void Uninstall();

protected:
  vtkHybridVolumeWindowSelection() = default;
  ~vtkHybridVolumeWindowSelection() override = default;

private:
  vtkHybridVolumeWindowSelection(const vtkHybridVolumeWindowSelection&) = delete;
  void operator=(const vtkHybridVolumeWindowSelection&) = delete;
};

#endif
