// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume interpolation library, interior part (HV_INTERIOR), joined in at
// HV::Cell::Dec of hvFieldFS.glsl: a cell's points and values loaded once per cell
// segment, the fallback of degenerate cells, and the scheme samples, mean value
// (hvMeanValueFS.glsl at HV::MeanValue::Dec) or isoparametric
// (hvIsoparametricFS.glsl at HV::Isoparametric::Dec, HV_SCHEME_ISOPARAMETRIC).
uniform isamplerBuffer in_interior;     // per interior cell: first texel, ids, edges, edge count
uniform samplerBuffer in_cellPoints;    // per interior cell: frame (4 texels), local points
uniform isamplerBuffer in_cellPointIds; // point id per cell point
uniform isamplerBuffer in_cellEdges;    // per interior cell: edges, then triangle edge codes

// Mesa's llvmpipe runs fragments as SIMD lanes and executes the body of an `if`
// under a lane mask even when no lane takes it; loops stop for real when no lane is
// left. Rare, expensive blocks therefore run as loops of at most one trip:
// HV_IF(c) { ... } is skipped when no lane of the group needs it. (On GPUs both
// forms branch on a uniform condition; nothing is lost there.)
// The trip bound is a uniform (in_one = 1) so that the compiler cannot turn the loop
// back into an if.
uniform int in_one;
#define HV_IF(c) for (int hv_trip = (c) ? 0 : in_one; hv_trip < in_one; ++hv_trip)

//----------------------------------------------------------------------------
// Interpolation inside a cell, in the cell's local frame (Filters/Core, float).
// LoadCell reads a cell's frame, points, point values and edge table once per cell
// segment; every scheme sample in that segment reuses them.
vec3 g_p[HV_MAX_POINTS];  // local points of the loaded cell
vec2 g_pv[HV_MAX_POINTS]; // their (scalar, doi)
vec3 g_cellOrigin;
mat3 g_toLocalT;          // columns = rows of toLocal
int g_edgeBase;           // first entry of the loaded cell in in_cellEdges
int g_numEdges;

void LoadCell(ivec4 header)
{
  ivec4 record = texelFetch(in_interior, header.z);
  int n = (header.w >> 8) & 255;
  g_cellOrigin = texelFetch(in_cellPoints, record.x).xyz;
  g_toLocalT = mat3(texelFetch(in_cellPoints, record.x + 1).xyz,
    texelFetch(in_cellPoints, record.x + 2).xyz, texelFetch(in_cellPoints, record.x + 3).xyz);
  for (int i = 0; i < n; ++i)
  {
    g_p[i] = texelFetch(in_cellPoints, record.x + 4 + i).xyz;
    g_pv[i] = PointValue(texelFetch(in_cellPointIds, record.y + i).x);
  }
  g_edgeBase = record.z;
  g_numEdges = record.w;
}

// The interpolants below return the (scalar, doi) of the loaded cell at local x
// directly, sum_i w_i v_i / sum_i w_i, instead of filling a weight array: a write
// to a local array at a lane-varying index is a per-lane loop on llvmpipe.

// Fallback (degenerate cells, hvTriangleWeights.h): nearest vertex. The CPU core
// takes the closest point of the closest triangle; the difference only shows in
// cells of ~zero volume.
vec2 FallbackValue(int n, vec3 x)
{
  vec2 value = g_pv[0];
  float dn = 3.0e38;
  for (int i = 0; i < n; ++i)
  {
    vec3 e = x - g_p[i];
    float d2 = dot(e, e);
    if (d2 < dn)
    {
      dn = d2;
      value = g_pv[i];
    }
  }
  return value;
}

ivec3 LocalCorners(int tri)
{
  int corners = texelFetch(in_triangleCell, tri).y;
  return ivec3(corners & 255, (corners >> 8) & 255, (corners >> 16) & 255);
}

//HV::MeanValue::Dec
//HV::Isoparametric::Dec

// (scalar, doi) at brick-local x inside the cell LoadCell loaded.
vec2 InteriorValues(int cell, ivec4 header, vec3 x)
{
  int type = header.w & 255;
  int n = (header.w >> 8) & 255;
  bool degenerate = ((header.w >> 16) & 1) != 0;
  vec3 xl = (x - g_cellOrigin) * g_toLocalT; // row vector times = toLocal * (x - origin)
  vec2 v;
  if (degenerate)
  {
    v = FallbackValue(n, xl);
  }
  else
  {
#if HV_SCHEME == HV_SCHEME_ISOPARAMETRIC
    v = IsoparametricValue(type, n, header.x, header.y, xl);
#else
    v = MeanValue(n, header.x, header.y, xl);
#endif
  }
  return WithCellValues(v, cell);
}
