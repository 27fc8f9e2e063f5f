// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOpenGLHybridVolumeMapper, the structured-form checks (StructuredErrorTolerance):
// which bricks in view the budget may promote to cell by cell because their structured
// form would show (Filters/Core/hvStructuredForm.h).
#include "vtkHybridVolumeRenderStatistics.h"
#include "vtkOpenGLHybridVolumeMapper.h"
#include "vtkOpenGLHybridVolumeMapperInternals.h"

#include "hvBrickUpload.h"
#include "hvBrush.h"
#include "hvGPUBrick.h"
#include "hvResidencyManager.h"
#include "hvStructuredForm.h"
#include "vtkColorTransferFunction.h"
#include "vtkHybridVolumeBrickResampler.h"
#include "vtkHybridVolumeDOIFilter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTimerLog.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace
{
// The optics of optical-model.md for one sample, as StructuredFormError compares them:
// colour and opacity relative to the focus opacity (lambda: d, or d t01 for the
// iso-surface model).
struct Optics
{
  vtkColorTransferFunction* Colors = nullptr;
  double Window[2] = { 0, 1 };
  bool Iso = false;
  double ContextLuminance = 0;
  hv::DOISource DOIMode = hv::DOISource::Constant;
  vtkPiecewiseFunction* DOIFunction = nullptr;
  std::vector<hv::Brush> Brushes;
  hv::BrushCombine Combine = hv::BrushCombine::Or;

  std::array<double, 4> operator()(double s, double d) const
  {
    if (std::isnan(d))
    {
      // The DOI as a function of the scalar (or constant).
      d = 1.0;
      if (this->DOIMode == hv::DOISource::OpacityMap && this->DOIFunction)
      {
        d = hv::ClampDOI(this->DOIFunction->GetValue(s));
      }
      else if (this->DOIMode == hv::DOISource::Brushes)
      {
        double values[16];
        const std::size_t n = std::min<std::size_t>(this->Brushes.size(), 16);
        for (std::size_t i = 0; i < n; ++i)
        {
          values[i] = hv::EvaluateBrush(this->Brushes[i], s);
        }
        d = hv::CombineBrushes(values, n, this->Combine);
      }
    }
    const double span = this->Window[1] - this->Window[0];
    const double w = std::min(1.0, std::max(0.0, (s - this->Window[0]) / span));
    const double lambda = this->Iso ? d * std::max(0.0, 1.0 - std::fabs(2.0 * w - 1.0)) : d;
    double rgb[3] = { 1, 1, 1 };
    if (this->Colors)
    {
      this->Colors->GetColor(this->Window[0] + w * span, rgb);
    }
    std::array<double, 4> out;
    for (int k = 0; k < 3; ++k)
    {
      out[k] = lambda * rgb[k] + (1.0 - lambda) * this->ContextLuminance;
    }
    out[3] = lambda;
    return out;
  }
};
}

bool vtkOpenGLHybridVolumeMapper::PromotableBricks(
  const std::vector<char>& visible, vtkVolumeProperty* property, std::vector<char>& promotable)
{
  vtkInternals& in = *this->Internals;
  const vtkInternals::FrameState& f = in.Frame;
  promotable.clear();
  this->Stats().NumberOfAccurateStructuredBricks = 0;
  this->Stats().MaxStructuredError = 0.0;
  this->Stats().StructuredSceneError = 0.0;
  hv::ResidencyManager& r = in.Residency;
  const bool checked = f.Preset == STILL || f.Preset == CUSTOM || f.Preset == INTERACTIVE;
  if (!(this->StructuredErrorTolerance > 0) || !r.Classified() || !checked)
  {
    return true;
  }
  // Still frames check the bricks in view (resampled once per classification: the
  // structured form every visible brick holds under the budget); interactive frames
  // check at most InteractiveResampleLimit more each and use what was found.
  const double start = vtkTimerLog::GetUniversalTime();
  const std::size_t nb = in.Bricks.size();
  int checks = 0;
  for (std::size_t p = 0; p < nb; ++p)
  {
    hv::GPUBrick& b = *in.Bricks[p];
    if (!visible[p] || r.BaseClass(p) == hv::BrickClass::Empty || b.Check.Made)
    {
      continue;
    }
    if (f.Preset == INTERACTIVE && checks++ >= this->InteractiveResampleLimit)
    {
      break;
    }
    std::string error;
    if (!hv::CheckStructuredForm(*b.Geometry, in.Resampler->GetBrickImage(static_cast<int>(p)),
          f.Fields, this->ScalarComponent, b.Check.Checks, error))
    {
      vtkErrorMacro("brick " << p << ": " << error);
      return false;
    }
    b.Check.Made = true;
    b.Check.Evaluated = false;
  }

  // The errors under this frame's optics, evaluated again when they change.
  Optics optics;
  vtkColorTransferFunction* ctf = property ? property->GetRGBTransferFunction(0) : nullptr;
  optics.Colors = ctf && ctf->GetSize() > 0 ? ctf : nullptr;
  optics.Window[0] = optics.Colors ? ctf->GetRange()[0] : in.ScalarRange[0];
  optics.Window[1] = optics.Colors ? ctf->GetRange()[1] : in.ScalarRange[1];
  if (!(optics.Window[1] > optics.Window[0]))
  {
    optics.Window[1] = optics.Window[0] + 1.0;
  }
  optics.Iso = this->OpticalModel == ISO;
  optics.ContextLuminance = this->ContextLuminance;
  optics.DOIMode = in.DOIMode;
  optics.DOIFunction = f.Fields.DOIFunction;
  if (optics.DOIMode == hv::DOISource::Brushes && this->DOIFilter)
  {
    this->DOIFilter->GetBrushList(optics.Brushes);
    optics.Combine = this->DOIFilter->GetCombineMode() == vtkHybridVolumeDOIFilter::COMBINE_AND
      ? hv::BrushCombine::And
      : hv::BrushCombine::Or;
  }
  const std::array<double, 8> opticsKey{ { static_cast<double>(optics.Colors ? ctf->GetMTime() : 0),
    optics.Window[0], optics.Window[1], optics.Iso ? 1.0 : 0.0, optics.ContextLuminance,
    static_cast<double>(optics.DOIMode),
    static_cast<double>(optics.DOIFunction ? optics.DOIFunction->GetMTime() : 0),
    static_cast<double>(this->DOIGeneration) } };
  if (opticsKey != in.OpticsKey)
  {
    in.OpticsKey = opticsKey;
    for (auto& b : in.Bricks)
    {
      b->Check.Evaluated = false;
    }
  }
  // The visible checked bricks whose structured forms are off by more than the
  // tolerance are the budget's to walk (hv::BricksToWalk); the others stay structured.
  std::vector<hv::FormError> errors(nb);
  std::vector<char> checkedInView(nb, 0);
  for (std::size_t p = 0; p < nb; ++p)
  {
    hv::GPUBrick::StructuredCheck& c = in.Bricks[p]->Check;
    if (!c.Made)
    {
      continue;
    }
    if (!c.Evaluated)
    {
      c.Error = hv::StructuredFormError(c.Checks, std::cref(optics));
      c.Evaluated = true;
    }
    errors[p] = c.Error;
    checkedInView[p] = visible[p];
    if (visible[p])
    {
      this->Stats().MaxStructuredError = std::max(this->Stats().MaxStructuredError, c.Error.RMS);
    }
  }
  double remaining = 0;
  const std::vector<char> walk =
    hv::BricksToWalk(errors, checkedInView, this->StructuredErrorTolerance, remaining);
  this->Stats().StructuredSceneError = remaining;
  promotable.assign(nb, 1);
  for (std::size_t p = 0; p < nb; ++p)
  {
    if (checkedInView[p] && !walk[p])
    {
      promotable[p] = 0;
      ++this->Stats().NumberOfAccurateStructuredBricks;
    }
  }
  this->Stats().LastResampleSeconds += vtkTimerLog::GetUniversalTime() - start;
  return true;
}
