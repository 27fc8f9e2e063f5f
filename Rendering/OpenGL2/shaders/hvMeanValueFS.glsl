// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume mean value interpolation (hvMeanValue.h, in float) of the cell
// hvCellFS.glsl loaded, joined in at HV::MeanValue::Dec.

// hvMeanValue.h SnapToTriangle for one triangle: whether x lies on it (within the
// snap distances, local units), and then its exact 2D barycentrics b.
bool SnapToTriangle(ivec3 v, vec3 x, out vec3 b)
{
  const float faceSnap = HV_FACE_SNAP, edgeSnap = HV_EDGE_SNAP;
  b = vec3(0.0);
  vec3 p0 = g_p[v.x], p1 = g_p[v.y], p2 = g_p[v.z];
  vec3 nn = cross(p1 - p0, p2 - p0);
  float n2 = dot(nn, nn);
  vec3 nrm = nn / sqrt(n2);
  float h = abs(dot(nrm, x - p0));
  if (h > edgeSnap)
  {
    return false;
  }
  vec3 pk[3] = vec3[3](p0, p1, p2);
  float minEdge = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    vec3 q1 = pk[k == 2 ? 0 : k + 1];
    vec3 q2 = pk[k == 0 ? 2 : k - 1];
    vec3 g = cross(nn, q2 - q1) / n2;
    b[k] = dot(g, x) - dot(g, q1);
    float e = b[k] / length(g);
    minEdge = k == 0 ? e : min(minEdge, e);
  }
  if (minEdge < -edgeSnap || (h > faceSnap && minEdge > edgeSnap))
  {
    return false;
  }
  b /= b.x + b.y + b.z;
  return true;
}

// hvMeanValue.h: snap to a face triangle (exact 2D barycentrics), else the vector
// form of Ju, Schaefer and Warren with atan2 edge angles, one angle per shared edge,
// and the exact rewrite of thin spherical triangles. The face snap is decided inside
// the main loop: the distance of x to a triangle's plane is |det| d0 d1 d2 / |n|
// (det = det[u0 u1 u2], n the triangle's normal), and |n| <= (d0 + d1)(d0 + d2),
// so the exact snap test runs only for triangles within that cheap bound, instead
// of a separate pass over all triangles. (The CPU core tests faces before
// vertices; both give the vertex value at a vertex.)
vec2 MeanValue(int n, int first, int count, vec3 x)
{
  const float edgeSnap = HV_EDGE_SNAP, vertexSnap = HV_VERTEX_SNAP;
  vec3 u[HV_MAX_POINTS];
  float invD[HV_MAX_POINTS], dist[HV_MAX_POINTS];
  for (int i = 0; i < n; ++i)
  {
    vec3 e = g_p[i] - x;
    float d = length(e);
    HV_IF(d < vertexSnap)
    {
      return g_pv[i];
    }
    dist[i] = d;
    invD[i] = 1.0 / d;
    u[i] = e * invD[i];
  }
  float theta[HV_MAX_EDGES], sinTheta[HV_MAX_EDGES];
  vec3 normal[HV_MAX_EDGES];
  for (int e = 0; e < g_numEdges; ++e)
  {
    int code = texelFetch(in_cellEdges, g_edgeBase + e).x;
    vec3 ua = u[code & 255];
    vec3 ub = u[(code >> 8) & 255];
    float lm = length(ua - ub); // 2 sin(theta / 2)
    float lp = length(ua + ub); // 2 cos(theta / 2)
    theta[e] = 2.0 * atan(lm, lp);
    sinTheta[e] = 0.5 * lm * lp;
    normal[e] = cross(ua, ub) * (1.0 / sinTheta[e]);
  }
  int codes = g_edgeBase + g_numEdges - first;
  vec3 sum = vec3(0.0); // sum of w v (scalar, doi), sum of w
  for (int t = first; t < first + count; ++t)
  {
    ivec3 vi = LocalCorners(t);
    int v[3] = int[3](vi.x, vi.y, vi.z);
    float det = dot(u[v[0]], cross(u[v[1]], u[v[2]]));
    float d0 = dist[v[0]], d1 = dist[v[1]], d2 = dist[v[2]];
    HV_IF(abs(det) * d0 * d1 * d2 <= edgeSnap * (d0 + d1) * (d0 + d2))
    {
      vec3 b;
      if (SnapToTriangle(vi, x, b))
      {
        return b.x * g_pv[v[0]] + b.y * g_pv[v[1]] + b.z * g_pv[v[2]];
      }
    }
    if (det == 0.0)
    {
      continue; // x in the plane of the triangle, outside it
    }
    int te = texelFetch(in_cellEdges, codes + t).x;
    float th[3], st[3];
    vec3 nk[3];
    for (int k = 0; k < 3; ++k)
    {
      int ek = (te >> (10 * k)) & 511;
      th[k] = theta[ek];
      st[k] = sinTheta[ek];
      // n_k: the normal of the great circle from u_{k+1} to u_{k+2}.
      nk[k] = ((te >> (10 * k + 9)) & 1) != 0 ? -normal[ek] : normal[ek];
    }
    float g01 = dot(nk[0], nk[1]), g12 = dot(nk[1], nk[2]), g20 = dot(nk[2], nk[0]);
    float num[3] = float[3](th[0] + th[1] * g01 + th[2] * g20, th[1] + th[2] * g12 + th[0] * g01,
      th[2] + th[0] * g20 + th[1] * g12);
    float minPair = min(st[0] * st[1], min(st[1] * st[2], st[2] * st[0]));
    // Thin spherical triangle: the numerators cancel, take the exact rewrite, at the
    // CPU core's switch (hv::kThinSpherical, hvMeanValue.h; numerics.md has why that
    // value).
    HV_IF(abs(det) < HV_THIN_SPHERICAL * minPair)
    {
      // detail::ThinNumerators
      float sumTh = th[0] + th[1] + th[2];
      float defect[3], sines[3];
      for (int j = 0; j < 3; ++j)
      {
        defect[j] = sumTh - 2.0 * th[j];
        sines[j] = sin(0.5 * defect[j]);
      }
      float sinS = sin(0.5 * sumTh);
      for (int j = 0; j < 3; ++j)
      {
        int j1 = j == 2 ? 0 : j + 1, j2 = j == 0 ? 2 : j - 1;
        if (defect[j] < 1.5 && sines[j] < sines[j1] && sines[j] < sines[j2] && sines[j] < sinS &&
          sines[j1] > 0.0 && sines[j2] > 0.0 && sinS > 0.0)
        {
          float sj = det * det / (4.0 * sinS * sines[j1] * sines[j2]);
          defect[j] = 2.0 * asin(min(sj, 1.0));
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        int k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
        float s1 = dot(nk[k], nk[k1]) >= 0.0 ? 1.0 : -1.0;
        float s2 = dot(nk[k], nk[k2]) >= 0.0 ? 1.0 : -1.0;
        float combo = s1 > 0.0 ? (s2 > 0.0 ? sumTh : defect[k2]) : (s2 > 0.0 ? defect[k1] : -defect[k]);
        vec3 e1 = nk[k] - s1 * nk[k1], e2 = nk[k] - s2 * nk[k2];
        num[k] = combo - 0.5 * (s1 * th[k1] * dot(e1, e1) + s2 * th[k2] * dot(e2, e2));
      }
    }
    float invDet = 1.0 / det;
    float wt[3];
    for (int k = 0; k < 3; ++k)
    {
      wt[k] = num[k] * st[k] * invD[v[k]] * invDet;
    }
    if (!isinf(wt[0]) && !isnan(wt[0]) && !isinf(wt[1]) && !isnan(wt[1]) && !isinf(wt[2]) &&
      !isnan(wt[2]))
    {
      for (int k = 0; k < 3; ++k)
      {
        sum += wt[k] * vec3(g_pv[v[k]], 1.0);
      }
    }
  }
  HV_IF(isnan(sum.z) || isinf(sum.z) || sum.z == 0.0)
  {
    return FallbackValue(n, x);
  }
  return sum.xy / sum.z;
}
