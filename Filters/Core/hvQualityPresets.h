// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The quality presets (vtkHybridVolumeMapper::QualityPresets): the one table the
// OpenGL mapper, the reference renderer's command-line presets and the Python package
// read (they were written three times, and had drifted apart).
#ifndef hvQualityPresets_h
#define hvQualityPresets_h

namespace hv
{
/**
 * The sample spacings of a preset in units of the largest cell diameter: ll between
 * the scheme's samples inside cells, lc between the linear sub-samples; LinearScheme:
 * the preset replaces the chosen scheme by the linear one (face samples only).
 */
struct QualityPreset
{
  double MeanValueSpacing;
  double LinearSpacing;
  bool LinearScheme;
};

/** The preset's settings; false for CUSTOM (4) and unknown presets (keep your own). */
inline bool GetQualityPreset(int preset, QualityPreset& p)
{
  switch (preset)
  {
    case 0: // INTERACTIVE
      p = { 0.25, 1.0 / 8.0, true };
      return true;
    case 1: // STILL: the paper's static setting (cmax/4, cmax/16)
      p = { 0.25, 1.0 / 16.0, false };
      return true;
    case 2: // PRESENTATION
      p = { 1.0 / 8.0, 1.0 / 32.0, false };
      return true;
    case 3: // REFERENCE
      p = { 1.0 / 16.0, 1.0 / 64.0, false };
      return true;
    default:
      return false;
  }
}
}

#endif
