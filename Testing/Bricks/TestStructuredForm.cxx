// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The structured-form check (Filters/Core/hvStructuredForm.h, plain C++): the texture
// sampled as hvMarchFS.glsl samples it (trilinear reproduces a linear field between
// voxel centres, clamps at the edge voxels, normalizes by the validity mask, gives
// nothing where no voxel is valid), and the error of a form under given optics.
#include "hvStructuredForm.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  std::printf("%s %s\n", ok ? "OK  " : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

unsigned short Unorm(double x)
{
  return static_cast<unsigned short>(std::lround(std::min(1.0, std::max(0.0, x)) * 65535.0));
}

// A 4 x 3 x 5 texture of f(x) = (x + 2y + 3z) / 40 on voxel centres (origin 1, spacing
// 0.5 / 1 / 2), DOI 0.25, with the voxels of `invalid` masked out.
struct Texture
{
  std::vector<unsigned short> Texels;
  hv::VolumeTexels V;
  static double F(const double x[3]) { return (x[0] + 2 * x[1] + 3 * x[2]) / 40.0; }

  explicit Texture(const std::vector<int>& invalid = {})
  {
    const int dims[3] = { 4, 3, 5 };
    const double origin[3] = { 1, 1, 1 }, spacing[3] = { 0.5, 1, 2 };
    for (int a = 0; a < 3; ++a)
    {
      this->V.Dims[a] = dims[a];
      this->V.Origin[a] = origin[a];
      this->V.Spacing[a] = spacing[a];
    }
    this->Texels.assign(4 * 60, 0);
    for (int v = 0; v < 60; ++v)
    {
      if (std::find(invalid.begin(), invalid.end(), v) != invalid.end())
      {
        continue;
      }
      const double x[3] = { origin[0] + spacing[0] * (v % 4),
        origin[1] + spacing[1] * ((v / 4) % 3), origin[2] + spacing[2] * (v / 12) };
      this->Texels[4 * v] = Unorm(F(x));
      this->Texels[4 * v + 1] = Unorm(0.25);
      this->Texels[4 * v + 2] = 65535;
    }
    this->V.Texels = this->Texels.data();
  }
};
}

int main()
{
  {
    Texture t;
    double worst = 0, doiWorst = 0;
    for (int i = 0; i < 50; ++i)
    {
      // Points between the first and last voxel centres.
      const double x[3] = { 1 + 1.5 * std::fmod(0.37 * i, 1.0), 1 + 2 * std::fmod(0.61 * i, 1.0),
        1 + 8 * std::fmod(0.23 * i + 0.1, 1.0) };
      double s = 0, d = 0;
      const bool ok = hv::SampleVolume(t.V, x, s, d);
      worst = std::max(worst, ok ? std::fabs(s - Texture::F(x)) : 1.0);
      doiWorst = std::max(doiWorst, ok ? std::fabs(d - 0.25) : 1.0);
    }
    // Only the 16-bit quantization: half a step.
    Expect(worst < 1e-5 && doiWorst < 1e-5,
      "trilinear reproduces a linear field between voxel centres (" + std::to_string(worst) + ")");
    const double outside[3] = { -5, 1.5, 100 }, edge[3] = { 1, 1.5, 9 };
    double s1 = 0, d1 = 0, s2 = 0, d2 = 0;
    hv::SampleVolume(t.V, outside, s1, d1);
    hv::SampleVolume(t.V, edge, s2, d2);
    Expect(std::fabs(s1 - s2) < 1e-12, "beyond the edge voxels the texture is clamped");
  }
  {
    // Voxel (1,1,1) masked: halfway between it and its seven neighbours towards +x+y+z
    // every voxel weighs 1/8, so the value is the mean of the seven valid ones.
    const int masked = 1 + 4 * 1 + 12 * 1;
    Texture t({ masked });
    const double maskedCentre[3] = { 1.5, 2, 3 }, between[3] = { 1.75, 2.5, 4 };
    const double expected = (8 * Texture::F(between) - Texture::F(maskedCentre)) / 7;
    double s = 0, d = 0;
    const bool ok = hv::SampleVolume(t.V, between, s, d);
    Expect(ok && std::fabs(s - expected) < 1e-4 && std::fabs(d - 0.25) < 1e-4,
      "a masked voxel: the value is normalized by the filtered mask");
    Expect(!hv::SampleVolume(t.V, maskedCentre, s, d),
      "at the masked voxel's centre nothing is valid (the shader's NaN)");
    std::vector<int> all;
    for (int v = 0; v < 60; ++v)
    {
      all.push_back(v);
    }
    Texture none(all);
    Expect(!hv::SampleVolume(none.V, between, s, d), "no valid voxel: no value (the shader's NaN)");
  }
  {
    // Optics: grey ramp colour, opacity = DOI (NaN: a function of the scalar, here s).
    const hv::SampleOptics optics = [](double s, double d)
    {
      const double a = std::isnan(d) ? s : d;
      return std::array<double, 4>{ { s, s, s, a } };
    };
    const float nan = std::nanf("");
    std::vector<hv::FormCheck> same = { { 0.5f, nan, 0.5f, nan }, { 0.2f, 0.7f, 0.2f, 0.7f } };
    hv::FormError e = hv::StructuredFormError(same, optics);
    Expect(e.RMS == 0 && e.Max == 0, "a texture equal to the field has no error");
    std::vector<hv::FormCheck> off = { { 0.5f, nan, 0.6f, nan }, { 0.5f, nan, 0.5f, nan },
      { 0.001f, nan, 0.002f, nan } };
    e = hv::StructuredFormError(off, optics);
    // Opacity 0.5 vs 0.6: 0.1; colour 0.1 x opacity 0.6 = 0.06: the opacity counts. The
    // third check is invisible in both forms (opacity below VisibleCheckOpacity).
    Expect(std::fabs(e.Max - 0.1) < 1e-6 && std::fabs(e.RMS - std::sqrt(0.01 / 2)) < 1e-6 &&
        e.Visible == 2,
      "the opacity difference, the largest and the RMS over the visible checks");
    std::vector<hv::FormCheck> colourOnly = { { 0.2f, 0.5f, 0.4f, 0.5f } };
    e = hv::StructuredFormError(colourOnly, optics);
    Expect(std::fabs(e.Max - 0.1) < 1e-6, "a colour difference weighted by the opacity");
    std::vector<hv::FormCheck> missed = { { 0.8f, nan, nan, nan }, { nan, nan, nan, nan } };
    e = hv::StructuredFormError(missed, optics);
    Expect(std::fabs(e.Max - 0.8) < 1e-6,
      "a point the texture misses counts its opacity; a NaN field point counts nothing");
  }
  {
    // Bricks of RMS 0.2, 0.3, 0, 0.1 over 100 visible checks each, and an unchecked
    // brick of a large error.
    std::vector<hv::FormError> errors(5);
    const double rms[5] = { 0.2, 0.3, 0.0, 0.1, 0.9 };
    for (int b = 0; b < 5; ++b)
    {
      errors[b].RMS = rms[b];
      errors[b].Visible = 100;
    }
    const std::vector<char> checked = { 1, 1, 1, 1, 0 };
    double remaining = 0;
    std::vector<char> walk = hv::BricksToWalk(errors, checked, 0.15, remaining);
    // Left structured: bricks 2 and 3, sqrt((0 + 1) / 200).
    Expect(walk == std::vector<char>({ 1, 1, 0, 0, 0 }) &&
        std::fabs(remaining - std::sqrt(1.0 / 200)) < 1e-12,
      "the bricks above the tolerance are walked; the rest's RMS over the scene");
    walk = hv::BricksToWalk(errors, checked, 0.3, remaining);
    Expect(walk == std::vector<char>({ 0, 0, 0, 0, 0 }) &&
        std::fabs(remaining - std::sqrt(14.0 / 400)) < 1e-12,
      "none above the tolerance: nothing walked (unchecked bricks are the budget's)");
    walk = hv::BricksToWalk(errors, checked, 0.0, remaining);
    Expect(walk == std::vector<char>({ 1, 1, 0, 1, 0 }) && remaining == 0,
      "tolerance 0: every checked brick with an error is walked");
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
