// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume cell walk library, joined into the walk fragment shader at
// HV::CellWalk::Dec: where the ray enters and leaves a cell (by the sign of the
// watertight hit test, hvRayCaster.cxx), and where it enters the mesh when the
// rasterizer gave its pixel to a boundary triangle it misses.

// The exit of the ray from `cell`, entered through triangle `tri` at tIn (from
// `fromCell`, -1 none, entered at fromIn): the nearest face triangle the ray leaves
// through, by the sign of its hit test, at or after tIn; failing that, the nearest
// such hit behind tIn, and failing that, the nearest leaving plane (hvRayCaster.cxx).
// Returns the exit triangle, -1 if the walk is lost, and its corners and neighbour
// (exit4, as in_triangles holds them: the walk reads them once).
int FindExit(int tri, int cell, int fromCell, float fromIn, ivec4 header, float tIn,
  out float tOut, out vec3 bOut, out ivec4 exit4)
{
  float tolerance = 1e-5 * texelFetch(in_cellValues, cell).z;
  int exitTri = -1;
  float bestT = 1e30;
  vec3 bestB = vec3(0.0);
  ivec4 best4 = ivec4(0), near4 = ivec4(0);
  // Float cracks or rays in the plane of faces: no triangle reports a hit. Then the
  // convex-cell rule takes over: the ray leaves through the nearest leaving plane.
  int nearTri = -1;
  float nearT = 1e30;
  vec3 nearB = vec3(0.0);
  // A ray at a grazing angle to a face crosses it where round-off says, possibly
  // behind the entry; the hit test still names the face it leaves by.
  int behindTri = -1;
  float behindT = -1e30;
  vec3 behindB = vec3(0.0);
  ivec4 behind4 = ivec4(0);
  // The ray came from fromCell without going any length in it: through an edge or a
  // corner the two cells share, where round-off may let each one's faces send the
  // ray back into the other at tIn, again and again. Back it goes then only if it
  // does not go on in this cell, i.e. it enters this cell again (enterT) before it
  // leaves it some other way.
  bool bounced = fromCell >= 0 && tIn - fromIn <= tolerance;
  int backTri = -1;
  float backT = 1e30, enterT = 1e30;
  vec3 backB = vec3(0.0);
  ivec4 back4 = ivec4(0);
  for (int t = header.x; t < header.x + header.y; ++t)
  {
    if (t == tri)
    {
      continue;
    }
    float T, det;
    vec3 B;
    ivec4 t4 = texelFetch(in_triangles, t);
    bool hit = IntersectCorners(t4, T, B, det);
    if (!(det < 0.0))
    {
      if (bounced && hit && det > 0.0 && T > tIn + tolerance)
      {
        enterT = min(enterT, T);
      }
      continue; // only faces the ray leaves through
    }
    if (!(T >= tIn - tolerance))
    {
      // Not back into the cell the ray came from: through the other half of a
      // shared quad, that would start a cycle between the two cells.
      if (hit && T > behindT && (t4.w < 0 || texelFetch(in_triangleCell, t4.w).x != fromCell))
      {
        behindTri = t;
        behindT = T;
        behindB = B;
        behind4 = t4;
      }
      continue;
    }
    if (hit && bounced && T <= tIn + tolerance && t4.w >= 0 &&
      texelFetch(in_triangleCell, t4.w).x == fromCell)
    {
      if (T < backT)
      {
        backTri = t;
        backT = T;
        backB = B;
        back4 = t4;
      }
    }
    else if (hit && T < bestT)
    {
      bestT = T;
      bestB = B;
      exitTri = t;
      best4 = t4;
    }
    if (!hit && T < nearT)
    {
      nearTri = t;
      nearT = T;
      nearB = B;
      near4 = t4;
    }
  }
  if (backTri >= 0 && (exitTri < 0 || enterT < bestT))
  {
    exitTri = backTri;
    bestT = backT;
    bestB = backB;
    best4 = back4;
  }
  if (exitTri < 0 && behindTri >= 0)
  {
    exitTri = behindTri;
    bestT = behindT;
    bestB = behindB;
    best4 = behind4;
  }
  if (exitTri < 0 && nearTri >= 0)
  {
    exitTri = nearTri;
    bestT = nearT;
    bestB = ClampBarycentric(nearB);
    best4 = near4;
  }
  tOut = max(bestT, tIn);
  bOut = bestB;
  exit4 = best4;
  return exitTri;
}

// The point of triangle (a, b, c) nearest to p, a point of its plane (Ericson,
// Real-Time Collision Detection, 5.1.5).
vec3 ClosestOnTriangle(vec3 p, vec3 a, vec3 b, vec3 c)
{
  vec3 ab = b - a, ac = c - a, ap = p - a;
  float d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  vec3 bp = p - b;
  float d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + d1 / (d1 - d3) * ab;
  }
  vec3 cp = p - c;
  float d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + d2 / (d2 - d6) * ac;
  }
  float va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  float sum = va + vb + vc;
  if (!(abs(sum) > 0.0))
  {
    return (a + b + c) / 3.0; // a triangle of zero area
  }
  return a + ab * (vb / sum) + ac * (vc / sum);
}

// The next mesh boundary triangle on the edge (p, q) of boundary triangle `tri`:
// around the edge, from cell to cell through the faces that share it; -1 if the way
// round meets a cut face or a cap, or is not found within 64 cells.
int BoundaryAcross(int tri, int p, int q)
{
  int t = tri;
  for (int k = 0; k < 64; ++k)
  {
    int cell = texelFetch(in_triangleCell, t).x;
    ivec4 header = texelFetch(in_cells, cell);
    int other = -1;
    ivec4 other4 = ivec4(0);
    for (int i = header.x; i < header.x + header.y && other < 0; ++i)
    {
      ivec4 c4 = texelFetch(in_triangles, i);
      if (i != t && any(equal(c4.xyz, ivec3(p))) && any(equal(c4.xyz, ivec3(q))))
      {
        other = i;
        other4 = c4;
      }
    }
    if (other < 0 || other4.w < HV_NEIGHBOUR_MESH_BOUNDARY)
    {
      return -1;
    }
    if (other4.w == HV_NEIGHBOUR_MESH_BOUNDARY)
    {
      return other;
    }
    t = other4.w; // the same face, seen from the neighbour cell
  }
  return -1;
}

// The boundary triangle the ray of this pixel enters by, when the rasterizer gave
// the pixel to boundary triangle `tri` (corners t4), which the ray misses
// (barycentrics b, negative across the edges it passes): the next boundary triangle
// across such an edge if the ray hits it (tIn, bIn), else `tri`; -1 if the mesh
// turns away from the ray across every such edge (a silhouette: the ray misses the
// mesh there).
int EntryAcross(int tri, ivec4 t4, vec3 b, inout float tIn, inout vec3 bIn)
{
  bool outside = true;
  for (int k = 0; k < 3; ++k)
  {
    if (b[k] < 0.0)
    {
      int n = BoundaryAcross(tri, t4[(k + 1) % 3], t4[(k + 2) % 3]);
      if (n < 0)
      {
        outside = false;
        continue;
      }
      ivec4 n4 = texelFetch(in_triangles, n);
      float T, det;
      vec3 B;
      bool hit = IntersectCorners(n4, T, B, det);
      if (det > 0.0 && hit)
      {
        tIn = T;
        bIn = B;
        return n;
      }
      outside = outside && !(det > 0.0);
    }
  }
  return outside ? -1 : tri;
}

// The entry of the ray into `cell`, which it crosses at tCap (a cap of the brick):
// the farthest face triangle with an inward normal along the ray at or before tCap;
// if float cracks hide it, the farthest such plane; if the ray only enters the cell
// after tCap, that entry. Returns the triangle, -1 if none.
int FindEntry(int cell, ivec4 header, float tCap, out float tOut, out vec3 bOut)
{
  float tolerance = 1e-5 * texelFetch(in_cellValues, cell).z;
  int entryTri = -1, farTri = -1, laterTri = -1;
  float bestT = -1e30, farT = -1e30, laterT = 1e30;
  vec3 bestB = vec3(0.0), farB = vec3(0.0), laterB = vec3(0.0);
  for (int t = header.x; t < header.x + header.y; ++t)
  {
    float T, det;
    vec3 B;
    bool hit = IntersectTriangle(t, T, B, det);
    if (!(det > 0.0))
    {
      continue; // only faces the ray enters through
    }
    if (!(T <= tCap + tolerance))
    {
      if (hit && T < laterT)
      {
        // After the cap: its corners were welded, or it lies within float noise of a
        // neighbour's; the ray enters this cell a little later.
        laterTri = t;
        laterT = T;
        laterB = B;
      }
      continue;
    }
    if (hit && T > bestT)
    {
      bestT = T;
      bestB = B;
      entryTri = t;
    }
    if (!hit && T > farT)
    {
      farTri = t;
      farT = T;
      farB = B;
    }
  }
  if (entryTri < 0 && farTri >= 0)
  {
    entryTri = farTri;
    bestT = farT;
    bestB = ClampBarycentric(farB);
  }
  if (entryTri < 0 && laterTri >= 0)
  {
    tOut = laterT;
    bOut = laterB;
    return laterTri;
  }
  tOut = min(bestT, tCap);
  bOut = bestB;
  return entryTri;
}

