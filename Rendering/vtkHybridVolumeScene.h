// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeScene
 * @brief The optical parameters, degree of interest and camera of one scene.
 *
 * Every HybridVolume renderer (the CPU reference renderer, the OpenGL mapper, the
 * command line and the ParaView representation) draws the same continuous image,
 * defined in Documentation/optical-model.md, from the parameters held here. They
 * are read from the JSON scene files of Documentation/scene-files.md (tf.json and
 * camera.json); unknown keys and malformed values are errors, never silently
 * replaced by defaults.
 *
 * The colour map is stored on the normalised window axis [0,1], as in tf.json.
 */
#ifndef vtkHybridVolumeScene_h
#define vtkHybridVolumeScene_h

#include "HybridVolumeRenderingModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class vtkCamera;
class vtkColorTransferFunction;
class vtkDataArray;
class vtkDataSet;
class vtkHybridVolumeDOIFilter;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkVolumeProperty;

class HYBRIDVOLUMERENDERING_EXPORT vtkHybridVolumeScene : public vtkObject
{
public:
  static vtkHybridVolumeScene* New();
  vtkTypeMacro(vtkHybridVolumeScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OpticalModels
  {
    EMISSION_ABSORPTION = 0,
    ISO = 1
  };
  enum BoundaryModes
  {
    BOUNDARY_NONE = 0,
    BOUNDARY_SILHOUETTE = 1,
    BOUNDARY_SURFACE = 2
  };

  ///@{
  /** Reads tf.json (from a file or from text). Returns false with an error on bad input. */
  bool LoadTransferFunction(const char* path);
  bool ParseTransferFunction(const char* jsonText);
  ///@}

  ///@{
  /** Reads camera.json (from a file or from text). Returns false with an error on bad input. */
  bool LoadCamera(const char* path);
  bool ParseCamera(const char* jsonText);
  ///@}

  /** The camera as camera.json text (used for the stats file). */
  std::string GetCameraJSON();

  ///@{
  /** Optical model (paper eq. 5-6 or 7-9). */
  vtkSetClampMacro(OpticalModel, int, EMISSION_ABSORPTION, ISO);
  vtkGetMacro(OpticalModel, int);
  ///@}

  ///@{
  /** f_alpha, c_alpha, c_l of the paper's Table 2. */
  vtkSetClampMacro(FocusOpacity, double, 0.0, 1.0);
  vtkGetMacro(FocusOpacity, double);
  vtkSetClampMacro(ContextOpacity, double, 0.0, 1.0);
  vtkGetMacro(ContextOpacity, double);
  vtkSetClampMacro(ContextLuminance, double, 0.0, 1.0);
  vtkGetMacro(ContextLuminance, double);
  ///@}

  ///@{
  /** Boundary rendering: none, silhouette or shaded surface, and its colour b_c. */
  vtkSetClampMacro(BoundaryMode, int, BOUNDARY_NONE, BOUNDARY_SURFACE);
  vtkGetMacro(BoundaryMode, int);
  vtkSetVector3Macro(BoundaryColor, double);
  vtkGetVector3Macro(BoundaryColor, double);
  ///@}

  ///@{
  /**
   * Opacity unit distance u (as vtkVolumeProperty's ScalarOpacityUnitDistance). When
   * UnitDistanceSet is false (tf.json without "unit_distance"), renderers use
   * DefaultUnitDistance of the mesh bounds (GetEffectiveUnitDistance).
   */
  void SetUnitDistance(double u);
  vtkGetMacro(UnitDistance, double);
  vtkSetMacro(UnitDistanceSet, bool);
  vtkGetMacro(UnitDistanceSet, bool);
  /**
   * The unit distance to render `mesh` with: UnitDistance when set, else the one that
   * gives a typical ray an optical depth of 1 (DefaultUnitDistance): the mean chord of
   * the mesh's bounding box, 2abc / (ab + bc + ca) for sides a, b, c (Cauchy's 4V/S),
   * times the mean extinction at unit distance 1 of the scene's optical model over
   * the values of `scalars` (component `component`, -1 the magnitude). `doi` holds the
   * DOI at the same points or cells (nullptr: the opacity map with OpacityDOI, else 1).
   * So the first image is neither an opaque box nor empty whatever the mesh's size,
   * units and value distribution; ParaView's representation uses the same rule.
   */
  double GetEffectiveUnitDistance(
    vtkDataSet* mesh, vtkDataArray* scalars, int component, vtkDataArray* doi) const;
  /** The rule above for a box and a mean extinction; 1 if either is degenerate. */
  static double DefaultUnitDistance(const double bounds[6], double meanExtinction);
#ifndef __VTK_WRAP__
  /**
   * The mean extinction's terms, for a mesh split over ranks (each rank sums its
   * share, the sums add up): the extinction at unit distance 1 summed over the values
   * of `scalars` whose `counted` flag is set (all when nullptr), and how many were
   * finite. range: the scalars' finite range over the whole mesh (nullptr: their own),
   * the window when the scene sets none.
   */
  void GetExtinctionSum(vtkDataArray* scalars, int component, vtkDataArray* doi,
    const double* range, const unsigned char* counted, double& sum, vtkIdType& count) const;
#endif
  ///@}

  ///@{
  /**
   * The DOI as a function of the rendered scalar, evaluated at every sample:
   * d = opacity(x), x = (s - tf_min) / (tf_max - tf_min), piecewise linear through
   * tf.json's "opacity" rows [x, d] (ParaView's scalar opacity function on the window
   * axis; constant beyond its first and last rows). Used when OpacityDOI is on and no
   * "doi" is set (a DOI array or brushes rule over it).
   */
  vtkPiecewiseFunction* GetOpacityMap() { return this->OpacityMap; }
  vtkSetMacro(OpacityDOI, bool);
  vtkGetMacro(OpacityDOI, bool);
  ///@}

  ///@{
  /** Background colour, composited behind the volume. */
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /**
   * Scalar window [tf_min, tf_max]. When WindowSet is false (tf.json without
   * "window"), renderers use the range of the chosen array.
   */
  vtkSetVector2Macro(Window, double);
  vtkGetVector2Macro(Window, double);
  vtkSetMacro(WindowSet, bool);
  vtkGetMacro(WindowSet, bool);
  /** The window to use for an array of range `range`. */
  void GetEffectiveWindow(const double range[2], double window[2]) const;
  ///@}

  /** Colour map tf on the normalised window axis [0,1]. */
  vtkColorTransferFunction* GetColorMap() { return this->ColorMap; }

  ///@{
  /**
   * Degree of interest: the "doi" value of tf.json as JSON text (an array name in
   * quotes, or a brush object), or empty for DOI = 1 everywhere. Applied to a
   * vtkHybridVolumeDOIFilter with ConfigureDOIFilter.
   */
  void SetDOIJSON(const std::string& json);
  std::string GetDOIJSON() const { return this->DOIJSON; }
  bool ConfigureDOIFilter(vtkHybridVolumeDOIFilter* filter) const;
  ///@}

  ///@{
  /**
   * Camera and image size. When CameraSet is false (no camera.json), renderers
   * reset the camera to the mesh bounds the way vtkRenderer::ResetCamera does.
   */
  vtkCamera* GetCamera() { return this->Camera; }
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  vtkSetMacro(CameraSet, bool);
  vtkGetMacro(CameraSet, bool);
  /** Places the camera as vtkRenderer::ResetCamera would for these bounds (aspect from Size). */
  void ResetCamera(const double bounds[6]);
  /**
   * The camera to render a mesh of these bounds with: the scene's, or without one the
   * ResetCamera view of the bounds at the scene's size and view angle (the scene itself
   * is not changed). Both renderers view a scene through this.
   */
  void GetViewCamera(const double bounds[6], vtkCamera* camera);
  /** The background and GetViewCamera on the renderer's active camera. */
  void ApplyToRenderer(vtkRenderer* renderer, const double bounds[6]);
  /**
   * The colour map and opacity map on the property for this window (data units): the
   * colour transfer function's node range is the window, and the opacity map becomes
   * the scalar opacity function (as ParaView's editor sets it, which
   * vtkHybridVolumeMapper::ScalarOpacityDOI reads). The unit distance is the mapper's
   * (vtkHybridVolumeMapper::ApplyScene).
   */
  void ApplyToProperty(vtkVolumeProperty* property, const double window[2]);
  ///@}

  /**
   * Fills a vtkVolumeProperty so that VTK's own mappers render the same continuous
   * image (optical-model.md, "Comparing with VTK's own mappers"): colour
   * d(s) tf_w(s) + (1 - d(s)) c_l and opacity d(s) f_alpha sampled at `samples`
   * points over `range`, unit distance `unitDistance`. Valid only for the
   * emission-absorption model with a DOI that is 1, the opacity map, or brushes on the
   * rendered array `scalarArrayName`;
   * returns false with an error otherwise. With `extinctionOpacity`, opacities are
   * written as -ln(1 - a) for VTK's CPU mappers that read them as extinction, and
   * every opacity point is also a colour point (their integrators read only the
   * first opacity point otherwise).
   */
  bool FillVolumeProperty(vtkVolumeProperty* property, const double range[2],
    const char* scalarArrayName, bool extinctionOpacity, double unitDistance,
    int samples = 256) const;

protected:
  vtkHybridVolumeScene();
  ~vtkHybridVolumeScene() override;

  int OpticalModel = EMISSION_ABSORPTION;
  double FocusOpacity = 0.8;
  double ContextOpacity = 0.3;
  double ContextLuminance = 0.0;
  int BoundaryMode = BOUNDARY_SILHOUETTE;
  double BoundaryColor[3] = { 1.0, 1.0, 1.0 };
  double UnitDistance = 1.0;
  bool UnitDistanceSet = false;
  vtkPiecewiseFunction* OpacityMap;
  bool OpacityDOI = false;
  double Background[3] = { 0.0, 0.0, 0.0 };
  double Window[2] = { 0.0, 1.0 };
  bool WindowSet = false;
  vtkColorTransferFunction* ColorMap;
  std::string DOIJSON;
  vtkCamera* Camera;
  int Size[2] = { 512, 512 };
  bool CameraSet = false;

private:
  vtkHybridVolumeScene(const vtkHybridVolumeScene&) = delete;
  void operator=(const vtkHybridVolumeScene&) = delete;
};

#endif
