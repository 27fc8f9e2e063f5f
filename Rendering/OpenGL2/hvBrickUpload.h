// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// What a brick holds on the GPU, by class, and what that costs: the byte estimates
// the texture budget works with before anything is uploaded (hvBrickBudget.h), the
// bytes a brick holds after, and the uploads and evictions themselves. Which bricks
// are resident, and in which class, the mapper decides (AssignResidency). Private to
// HybridVolume::RenderingOpenGL2.
#ifndef hvBrickUpload_h
#define hvBrickUpload_h

#include "hvGPUBrick.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

class vtkPiecewiseFunction;

namespace hv
{
/**
 * The arrays a frame renders (DOI: nullptr for DOI 1; PointDOI: the point DOI the
 * uploads carry). The DOI as a function of the scalar, evaluated at every sample
 * instead: DOIFunction (the scalar opacity function) or BrushDOI (the DOI filter's
 * brushes, all on the rendered array).
 */
struct FieldArrays
{
  vtkDataArray* Scalars;
  bool ScalarsOnCells;
  vtkDataArray* DOI;
  bool DOIOnCells;
  vtkDataArray* PointDOI;
  vtkPiecewiseFunction* DOIFunction;
  bool BrushDOI;
};

/** A DOI value as optical-model.md defines it: the data are clamped to [0,1] (before
 *  any interpolation); NaN stays NaN (transparent). */
inline float ClampedDOI(double d)
{
  return std::isnan(d) ? std::nanf("") : static_cast<float>(std::min(1.0, std::max(0.0, d)));
}

/** The key of the field values brick b holds: the fields' identity and whether it
 *  holds them as buffers (unstructured) or not (structured, empty). */
std::string FieldKey(const std::string& fields, const GPUBrick& b);

/** Texture bytes of an unstructured brick with mesh m (its walk's buffers). */
vtkIdType UnstructuredBrickBytes(const GPUMesh& m);
/** Texture bytes of structured brick b: its boundary shell (computed once) and its
 *  RGBA16 3D texture at the resampler's resolution for the brick's box. */
vtkIdType StructuredBrickBytes(GPUBrick& b, double resolutionScale);
/** Texture bytes brick b holds now: buffers, element buffers and 3D texture. */
vtkIdType HeldBytes(GPUBrick& b);

/**
 * The field values of brick b as the walk reads them (when pointValues is given):
 * (scalar, doi) per point, (scalar, doi, diameter, linear) per cell; and the range of
 * its finite scalars. `linear` is 1 for a cell with interior samples whose point
 * scalars and DOI deviate from a linear field by at most linearTolerance[0] and [1]
 * (hvLinearFit.h): the walk takes no scheme samples in it. Tolerances <= 0: none.
 * Returns how many cells are linear.
 */
int BrickValues(const GPUBrick& b, const FieldArrays& fields, int component,
  std::vector<float>* pointValues, std::vector<float>* cellValues, double range[2],
  const double linearTolerance[2] = nullptr);

/** Structured brick b's resampled image (hvScalar, DOI, vtkValidPointMask) as its
 *  RGBA16 3D texture; false with error set on failure. */
bool UploadBrickVolume(
  GPUBrick& b, vtkImageData* image, vtkOpenGLRenderWindow* window, std::string& error);

/**
 * What resident brick b's class needs: its geometry (walk mesh or boundary shell),
 * the walk's cell sets, and the field values (cached by fieldKey, the fields'
 * identity); what its class no longer needs is released. False with error set.
 */
bool UploadBrick(GPUBrick& b, vtkOpenGLRenderWindow* window, const FieldArrays& fields,
  int component, const std::string& fieldKey, const double linearTolerance[2], std::string& error);

/** A brick that is not resident holds nothing on the GPU; its scalar range is kept
 *  for fieldKey. True when it held something. */
bool EvictBrick(GPUBrick& b, vtkOpenGLRenderWindow* window, const FieldArrays& fields,
  int component, const std::string& fieldKey);
}

#endif
