// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvStructuredForm.h
 * @brief How far a structured brick's image is from its cell-by-cell one: the 3D
 * texture sampled as the GPU samples it, at the brick's own points, where the walk's
 * interpolant equals the point values. Plain C++17, no VTK, no GL.
 *
 * The paper classifies bricks by importance under a memory budget (Muigg et al. 2007,
 * section 3.3); with a budget that fits every brick that walks every brick, which on
 * smooth fields costs several times a structured frame for no visible gain. The check
 * here lets a renderer walk a brick only where its structured form would show: the
 * difference, in the optical functions' own units (colour in [0,1], opacity relative
 * to the focus opacity), between the field at the brick's points and its texture
 * there, as a root mean square over the points where either form is visible (single
 * points are a poor guide: at a smooth brush's edge one vertex may differ by a third
 * where the image differs by 1/1000). It sees the texture's resolution, its 16-bit quantization and
 * the validity mask at the mesh boundary; it does not see what lies between the points (a field
 * that varies inside cells more than across them).
 */
#ifndef hvStructuredForm_h
#define hvStructuredForm_h

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace hv
{
/**
 * A structured brick's texture as the mapper uploads it: Dims voxels of four unorm16
 * channels (scalar x mask, DOI x mask, mask, 0), voxel (0,0,0) centred at Origin.
 */
struct VolumeTexels
{
  int Dims[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  const unsigned short* Texels = nullptr;
};

/**
 * The texture at x as hvMarchFS.glsl's VolumeValue reads it (trilinear filtering,
 * clamped to the edge voxels, each channel divided by the filtered mask): the scalar
 * channel in [0,1] and the DOI. False where the filtered mask is at most 1e-4 (the
 * shader's NaN: no valid voxel near x).
 */
inline bool SampleVolume(const VolumeTexels& v, const double x[3], double& scalar, double& doi)
{
  int i0[3], i1[3];
  double t[3];
  for (int a = 0; a < 3; ++a)
  {
    const double u = (x[a] - v.Origin[a]) / v.Spacing[a];
    const double c = std::min(std::max(u, 0.0), static_cast<double>(v.Dims[a] - 1));
    i0[a] = std::min(static_cast<int>(std::floor(c)), v.Dims[a] - 1);
    i1[a] = std::min(i0[a] + 1, v.Dims[a] - 1);
    t[a] = c - i0[a];
  }
  double sum[3] = { 0, 0, 0 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const int i = corner & 1 ? i1[0] : i0[0];
    const int j = corner & 2 ? i1[1] : i0[1];
    const int k = corner & 4 ? i1[2] : i0[2];
    const double w = (corner & 1 ? t[0] : 1 - t[0]) * (corner & 2 ? t[1] : 1 - t[1]) *
      (corner & 4 ? t[2] : 1 - t[2]);
    const unsigned short* texel =
      v.Texels + 4 * ((static_cast<long long>(k) * v.Dims[1] + j) * v.Dims[0] + i);
    for (int c = 0; c < 3; ++c)
    {
      sum[c] += w * texel[c] / 65535.0;
    }
  }
  if (!(sum[2] > 1e-4))
  {
    return false;
  }
  scalar = sum[0] / sum[2];
  doi = sum[1] / sum[2];
  return true;
}

/**
 * One check point: the field there (scalar, DOI; the DOI NaN where it is a function of
 * the scalar or constant) and what the texture gives (NaN where it gives nothing).
 */
struct FormCheck
{
  float Scalar, DOI, TextureScalar, TextureDOI;
};

/**
 * The optics a sample's (scalar, DOI) maps to: colour in [0,1] and opacity relative to
 * the largest (the DOI applied). The DOI argument is NaN where the DOI is a function of
 * the scalar, which the callee then evaluates.
 */
using SampleOptics = std::function<std::array<double, 4>(double scalar, double doi)>;

/**
 * The structured form's error at one check: the opacity difference, or the colour
 * difference weighted by the larger opacity if that is larger; a point the texture
 * misses counts its whole opacity. `opacity` gets the larger of the two opacities.
 */
inline double CheckError(const FormCheck& c, const SampleOptics& optics, double& opacity)
{
  opacity = 0;
  if (std::isnan(c.Scalar))
  {
    return 0.0; // no value: transparent in both forms
  }
  const std::array<double, 4> exact = optics(c.Scalar, c.DOI);
  if (std::isnan(c.TextureScalar))
  {
    opacity = exact[3];
    return exact[3];
  }
  const std::array<double, 4> texture = optics(c.TextureScalar, c.TextureDOI);
  opacity = std::max(exact[3], texture[3]);
  double colour = 0;
  for (int k = 0; k < 3; ++k)
  {
    colour = std::max(colour, std::fabs(exact[k] - texture[k]));
  }
  return std::max(std::fabs(exact[3] - texture[3]), colour * opacity);
}

/// Checks where either form's opacity is below this (relative to the focus opacity)
/// show nothing in either: they do not count in FormError::RMS.
constexpr double VisibleCheckOpacity = 0.01;

struct FormError
{
  /// Root mean square over the visible checks (VisibleCheckOpacity): what the image's
  /// error follows. Over all checks it would shrink with the brick's transparent part
  /// (a steep layer through a brick of context): measured on the foreign meshes, the
  /// smooth scenes' bricks gave 0.012-0.045 (images within 0.15/255 RMSE of the walk),
  /// the steep ones 0.036-0.40 (0.36/255 to 4.7/255).
  double RMS = 0;
  double Max = 0; ///< the worst check
  long long Visible = 0;
  double SquaredSum() const { return this->RMS * this->RMS * static_cast<double>(this->Visible); }
};

/// The structured form's error over the checks (0 without visible checks).
inline FormError StructuredFormError(
  const std::vector<FormCheck>& checks, const SampleOptics& optics)
{
  FormError e;
  double sum = 0;
  for (const FormCheck& c : checks)
  {
    double opacity = 0;
    const double x = CheckError(c, optics, opacity);
    e.Max = std::max(e.Max, x);
    if (opacity > VisibleCheckOpacity)
    {
      sum += x * x;
      ++e.Visible;
    }
  }
  e.RMS = e.Visible > 0 ? std::sqrt(sum / static_cast<double>(e.Visible)) : 0.0;
  return e;
}

/**
 * Which of the checked bricks to walk: those whose structured form's error is above
 * `tolerance`. Per brick, not over the scene: the scene's RMS is a weighted mean of the
 * bricks' (never above the largest), and walking only until it is within the tolerance
 * left visible errors where a feature is thinner than the cells (a tanh layer of a sixth
 * of a cell: image RMSE 0.021 against 0.0015 per brick, TestMapperStructuredErrors);
 * smaller bricks make this rule walk more, never less. `checked[b]` 0: not known, not
 * walked here (the budget decides). Returns per brick 1 to walk; `remaining` gets the RMS
 * over the visible checks of the checked bricks left structured.
 */
inline std::vector<char> BricksToWalk(const std::vector<FormError>& errors,
  const std::vector<char>& checked, double tolerance, double& remaining)
{
  std::vector<char> walk(errors.size(), 0);
  double sum = 0, count = 0;
  for (std::size_t b = 0; b < errors.size(); ++b)
  {
    if (b >= checked.size() || !checked[b])
    {
      continue;
    }
    walk[b] = errors[b].RMS > tolerance ? 1 : 0;
    if (!walk[b])
    {
      sum += errors[b].SquaredSum();
      count += static_cast<double>(errors[b].Visible);
    }
  }
  remaining = count > 0 ? std::sqrt(sum / count) : 0.0;
  return walk;
}
}

#endif
