// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The image both renderers produce (private to the project): w x h float RGBA,
// premultiplied, named "RGBA", the image's scalars.
#ifndef hvRGBAImage_h
#define hvRGBAImage_h

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

namespace hv
{
/** Makes `image` w x h with a new RGBA array of zeros as its scalars; returns it. */
inline vtkFloatArray* ResetRGBAImage(vtkImageData* image, int w, int h)
{
  image->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  rgba->Fill(0.0);
  image->GetPointData()->SetScalars(rgba);
  return rgba;
}
}

#endif
