// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeEGLRenderWindow
 * @brief An OpenGL render window without X: an EGL context on a pbuffer.
 *
 * For VTK builds without an EGL window of their own (Debian's ParaView 5.11 VTK is
 * built for X only). The display is the EGL device of index
 * HYBRIDVOLUME_EGL_DEVICE (or SetDeviceIndex), or by default the first device that
 * makes an OpenGL 3.2 core context, then Mesa's surfaceless platform. VTK renders
 * into its own framebuffers; the pbuffer only gives the context a drawable.
 *
 * Selected for vtkRenderWindow by vtkHybridVolumeWindowSelection (no DISPLAY, or
 * HYBRIDVOLUME_OPENGL_WINDOW=egl). Where no context can be made, Render() draws
 * nothing and GetLastError() says why in one line; VTK then reports OpenGL 2.0, so
 * vtkHybridVolumeMapper::IsSupported() is false.
 */
#ifndef vtkHybridVolumeEGLRenderWindow_h
#define vtkHybridVolumeEGLRenderWindow_h

#include "HybridVolumeRenderingEGLModule.h" // for export macro
#include "vtkOpenGLRenderWindow.h"

#include <memory> // for unique_ptr
#include <string> // for std::string

class HYBRIDVOLUMERENDERINGEGL_EXPORT vtkHybridVolumeEGLRenderWindow : public vtkOpenGLRenderWindow
{
public:
  static vtkHybridVolumeEGLRenderWindow* New();
  vtkTypeMacro(vtkHybridVolumeEGLRenderWindow, vtkOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** DeviceIndex values besides device indices (0, 1, ...). */
  enum
  {
    ANY_DEVICE = -1, // each device in turn, then the surfaceless platform
    SURFACELESS = -2 // Mesa's surfaceless platform only
  };

  ///@{
  /**
   * The EGL device to use: ANY_DEVICE (default; HYBRIDVOLUME_EGL_DEVICE unset), a device
   * index, or SURFACELESS (HYBRIDVOLUME_EGL_DEVICE=surfaceless). Takes effect at the
   * next Initialize().
   */
  vtkSetMacro(DeviceIndex, int);
  vtkGetMacro(DeviceIndex, int);
  ///@}

  /** Number of EGL devices (0 where EGL or its device enumeration is missing). */
  static int GetNumberOfEGLDevices();
  /** One line per EGL device: its index and extensions. */
  static std::string GetEGLDeviceDescriptions();

  /** What the context was made on ("EGL device 0 (EGL 1.5, Mesa Project)"), or "". */
  std::string GetDisplayDescription() const;
  /** Why no context could be made, one line; "" after a successful Initialize(). */
  std::string GetLastError() const;

  void Initialize() override;
  void Finalize() override;
  void Start() override;
  void Frame() override;
  void Render() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  void SetSize(int width, int height) override;
  void SetSize(int a[2]) override { this->SetSize(a[0], a[1]); }
  int* GetScreenSize() VTK_SIZEHINT(2) override;
  void SetFullScreen(vtkTypeBool) override {}
  void WindowRemap() override;
  vtkTypeBool IsDirect() override { return 1; }
  int SupportsOpenGL() override;
  void* GetGenericDisplayId() override;
  void* GetGenericContext() override;
  void* GetGenericDrawable() override;

protected:
  vtkHybridVolumeEGLRenderWindow();
  ~vtkHybridVolumeEGLRenderWindow() override;

  void CreateAWindow() override;
  void DestroyWindow() override;
  void OpenGLInitContext() override;

  int DeviceIndex = ANY_DEVICE;

private:
  vtkHybridVolumeEGLRenderWindow(const vtkHybridVolumeEGLRenderWindow&) = delete;
  void operator=(const vtkHybridVolumeEGLRenderWindow&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
