// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume interpolation library, joined into the walk fragment shader at
// HV::Interpolation::Dec: the cell and field buffers, and the (scalar, doi) on
// face triangles (exact barycentric values where the ray crosses faces). With
// interior samples (HV_INTERIOR) the cells' interpolants follow at HV::Cell::Dec
// (hvCellFS.glsl). Interpolation mirrors Filters/Core (float variant).
uniform isamplerBuffer in_triangleCell; // (cell, local corners packed 3 x 8 bits)
uniform isamplerBuffer in_cells;        // (first triangle, count, interior record, type | npts << 8)
uniform samplerBuffer in_pointValues;   // (scalar, doi) per point
uniform samplerBuffer in_cellValues;    // (scalar, doi, diameter, linear) per cell

//----------------------------------------------------------------------------
// Field values
vec2 PointValue(int p)
{
  return texelFetch(in_pointValues, p).xy;
}

// The (scalar, doi) v interpolated from points, with what cell data and a constant
// DOI replace.
vec2 WithCellValues(vec2 v, int cell)
{
#if HV_SCALAR_ON_CELLS || HV_DOI_MODE == HV_DOI_CELLS
  vec2 cv = texelFetch(in_cellValues, cell).xy;
#endif
#if HV_SCALAR_ON_CELLS
  v.x = cv.x;
#endif
#if HV_DOI_MODE == HV_DOI_CONSTANT
  v.y = 1.0;
#elif HV_DOI_MODE == HV_DOI_CELLS
  v.y = cv.y;
#endif
  return v;
}

// (scalar, doi) on the triangle with corners t.xyz at barycentrics b.
vec2 FaceValuesAt(ivec4 t, int cell, vec3 b)
{
  return WithCellValues(b.x * PointValue(t.x) + b.y * PointValue(t.y) + b.z * PointValue(t.z), cell);
}

vec2 FaceValues(int tri, int cell, vec3 b)
{
  return FaceValuesAt(texelFetch(in_triangles, tri), cell, b);
}

//HV::Cell::Dec
