//VTK::System::Dec
//HV::Extensions
// HybridVolume walk pass, fragment shader (one full-screen triangle per depth peel).
//
// The ray of this pixel (pixel centre, unit direction, t = distance from the eye, as
// the CPU reference renderer casts it) enters the mesh through the boundary triangle
// the entry pass found, then walks from cell to cell: in each cell it leaves through
// the nearest face triangle with an outward normal along the ray (watertight
// ray/triangle test of Woop, Benthin and Wald in float), steps to the neighbour cell
// across that triangle, and ends at a boundary triangle. Between the face crossings
// (exact barycentric values) the chosen scheme is sampled at t = k * ll and the
// optical model is integrated with midpoint sub-samples every lc, composited front
// to back with the opacity-to-extinction rule of optical-model.md. Boundary samples
// are composited at the entry and at the exit. It mirrors hvRayCaster.cxx /
// hvOptics.h (double on the CPU) operation for operation in float; interpolation
// mirrors Filters/Numerics (float variant). The defines below select the code paths.
//HV::Defines

uniform isamplerBuffer in_triangles;    // (p0, p1, p2, neighbour triangle) per triangle
uniform isamplerBuffer in_triangleCell; // (cell, local corners packed 3 x 8 bits)
uniform isamplerBuffer in_cells;        // (first triangle, count, interior record, type | npts << 8)
uniform samplerBuffer in_points;        // brick-local positions
uniform samplerBuffer in_pointValues;   // (scalar, doi) per point
uniform samplerBuffer in_cellValues;    // (scalar, doi, diameter, linear) per cell
uniform isamplerBuffer in_interior;     // per interior cell: first texel, ids, edges, edge count
uniform samplerBuffer in_cellPoints;    // per interior cell: frame (4 texels), local points
uniform isamplerBuffer in_cellPointIds; // point id per cell point
uniform isamplerBuffer in_cellEdges;    // per interior cell: edges, then triangle edge codes
uniform samplerBuffer in_colorMap;      // (x, r, g, b) control points
uniform samplerBuffer in_opacityMap;    // (x, d, 0, 0): the DOI as a function of s (HV_DOI_MODE 3)
uniform isampler2D in_entry;            // entry triangle of this peel, -1 none

uniform int in_colorMapSize;
uniform int in_opacityMapSize;
uniform vec3 in_eye; // brick-local
uniform vec3 in_forward;
uniform vec3 in_right;
uniform vec3 in_up;
uniform vec2 in_tan;
uniform vec2 in_size;
uniform float in_ll; // world units
uniform float in_lc;
uniform vec2 in_window;
uniform float in_focusOpacity;
uniform float in_contextOpacity;
uniform float in_contextLuminance;
uniform vec3 in_boundaryColor;
uniform float in_unitDistance;
uniform int in_maxSteps;
// The brick's box (brick-local; +-3e38 unbounded): the clip region of its cells. A
// straddling cell belongs to every brick it overlaps, so only the part of the ray
// inside the box is integrated here; knots (face crossings, scheme samples) are
// placed as without bricks, so the neighbour brick continues the same piecewise
// linear field and no seam shows.
uniform vec3 in_boxMin;
uniform vec3 in_boxMax;

layout(location = 0) out vec4 fragOutput0;  // premultiplied RGBA of this peel
layout(location = 1) out ivec2 fragOutput1; // (floatBitsToInt(exit t), entry triangle)

#define HV_TETRA 10
#define HV_VOXEL 11
#define HV_HEXAHEDRON 12
#define HV_WEDGE 13
#define HV_PYRAMID 14

// Mesa's llvmpipe runs fragments as SIMD lanes and executes the body of an `if`
// under a lane mask even when no lane takes it; loops stop for real when no lane is
// left. Rare, expensive blocks therefore run as loops of at most one trip:
// HV_IF(c) { ... } is skipped when no lane of the group needs it. (On GPUs both
// forms branch on a uniform condition; nothing is lost there.)
// The trip bound is a uniform (in_one = 1) so that the compiler cannot turn the loop
// back into an if.
uniform int in_one;
#define HV_IF(c) for (int hv_trip = (c) ? 0 : in_one; hv_trip < in_one; ++hv_trip)

vec4 g_acc = vec4(0.0); // premultiplied colour, alpha
vec3 g_dir;
float g_tb0 = -3.0e38, g_tb1 = 3.0e38; // the ray's interval inside the brick box

//----------------------------------------------------------------------------
// Optical model (hvOptics.h)
vec3 ColorMap(float x)
{
  if (in_colorMapSize <= 0)
  {
    return vec3(x);
  }
  vec4 first = texelFetch(in_colorMap, 0);
  if (x <= first.x)
  {
    return first.yzw;
  }
  vec4 a = first;
  for (int i = 1; i < in_colorMapSize; ++i)
  {
    vec4 b = texelFetch(in_colorMap, i);
    if (x <= b.x)
    {
      float f = (x - a.x) / (b.x - a.x);
      return a.yzw + f * (b.yzw - a.yzw);
    }
    a = b;
  }
  return a.yzw;
}

#if HV_DOI_MODE == 3
// The DOI at window position x (unclamped): piecewise linear, constant beyond the ends
// (hvOptics.h EvaluateOpacityMap). A binary search for the first node at or after x: a
// brush's function has about 130 nodes, and the same number of steps in every lane.
float OpacityMap(float x)
{
  vec4 first = texelFetch(in_opacityMap, 0);
  vec4 last = texelFetch(in_opacityMap, in_opacityMapSize - 1);
  if (x <= first.x || in_opacityMapSize < 2)
  {
    return first.y;
  }
  if (x > last.x)
  {
    return last.y;
  }
  int lo = 0, hi = in_opacityMapSize - 1; // x(lo) < x <= x(hi)
  while (hi - lo > 1)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(in_opacityMap, mid).x < x)
    {
      lo = mid;
    }
    else
    {
      hi = mid;
    }
  }
  vec4 a = texelFetch(in_opacityMap, lo);
  vec4 b = texelFetch(in_opacityMap, hi);
  return b.x > a.x ? a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y) : b.y;
}
#endif

#if HV_DOI_MODE == 4
uniform vec4 in_brushes[8]; // (low, high, smooth, not) on the window axis (hvBrush.h)
uniform int in_brushCount;
uniform int in_brushAnd; // combine by min (fuzzy AND), else by max (OR)

// The brushes' DOI at window position x, combined (hvBrush.h EvaluateBrush, CombineBrushes).
float Brushes(float x)
{
  float d = in_brushCount > 0 && in_brushAnd == 0 ? 0.0 : 1.0;
  for (int i = 0; i < in_brushCount; ++i)
  {
    vec4 b = in_brushes[i];
    float dist = max(max(b.x - x, x - b.y), 0.0);
    float t = b.z > 0.0 ? min(dist / b.z, 1.0) : (dist > 0.0 ? 1.0 : 0.0);
    float v = 1.0 - t * t * (3.0 - 2.0 * t);
    v = b.w > 0.5 ? 1.0 - v : v;
    d = in_brushAnd != 0 ? min(d, v) : max(d, v);
  }
  return d;
}
#endif

// Extinction (x) and colour (yzw) of a sample; NaN scalars are transparent.
vec4 Optics(float s, float d)
{
  if (isnan(s))
  {
    return vec4(0.0);
  }
  float x = (s - in_window.x) / (in_window.y - in_window.x);
#if HV_DOI_MODE == 3
  d = OpacityMap(x);
#elif HV_DOI_MODE == 4
  d = Brushes(x);
#endif
  d = isnan(d) ? 0.0 : clamp(d, 0.0, 1.0);
  float v = clamp(x, 0.0, 1.0);
  vec3 tf = ColorMap(v);
#if HV_MODEL == 1
  float weight = d * max(0.0, 1.0 - abs(2.0 * v - 1.0));
#else
  float weight = d;
#endif
  float a = weight * in_focusOpacity;
  vec3 c = weight * tf + (1.0 - weight) * vec3(in_contextLuminance);
  float sigma = -log(1.0 - min(a, 1.0 - 1e-6)) / in_unitDistance;
  return vec4(sigma, c);
}

void Composite(float alpha, vec3 c)
{
  float w = (1.0 - g_acc.a) * alpha;
  g_acc.rgb += w * c;
  g_acc.a += w;
}

bool Opaque()
{
  return g_acc.a > 1.0 - 1e-6;
}

// 1 - exp(-x), accurate for small x as expm1 is.
float OneMinusExp(float x)
{
  return x < 1e-3 ? x * (1.0 - x * (0.5 - x * (1.0 / 6.0))) : 1.0 - exp(-x);
}

// Slab test of the ray (g_dir from in_eye) against the brick box: g_tb0, g_tb1, and
// the per-axis entry and exit parameters lo, hi they are the max and min of.
void SetupBox(out vec3 lo, out vec3 hi)
{
  vec3 inv = 1.0 / g_dir;
  vec3 ta = (in_boxMin - in_eye) * inv, tb = (in_boxMax - in_eye) * inv;
  lo = min(ta, tb);
  hi = max(ta, tb);
  // Nothing behind the eye shows (an eye inside the mesh: the walk starts where the
  // ray entered the eye's cell, behind it).
  g_tb0 = max(0.0, max(lo.x, max(lo.y, lo.z)));
  g_tb1 = min(hi.x, min(hi.y, hi.z));
}

// Whether a boundary crossing at t is this brick's to composite (half-open box
// interval: a crossing on a shared brick face counts once).
bool InBox(float t)
{
  return t >= g_tb0 && t < g_tb1;
}

void BoundarySample(vec3 n)
{
#if HV_BOUNDARY == 1
  float nv = min(1.0, abs(dot(n, g_dir)));
  Composite(pow(1.0 - nv, 4.0) * in_contextOpacity, in_boundaryColor);
#elif HV_BOUNDARY == 2
  float nv = min(1.0, abs(dot(n, g_dir)));
  Composite(in_contextOpacity, in_boundaryColor * (0.2 + 0.8 * nv));
#endif
}

//----------------------------------------------------------------------------
// The exit a peel reports: the next peel enters behind it (up to the entry pass's
// tolerance, 1e-5 relative, for touching meshes). A peel that got less far than
// twice that tolerance (entering and leaving triangles at about one depth, e.g. a
// cell of zero volume on a brick face) reports that much, so that peels cannot
// alternate between nearly coincident triangles.
float PeelExit(float tEntry, float tExit)
{
  return max(tExit, tEntry + 2e-5 * abs(tEntry));
}

//----------------------------------------------------------------------------
// Watertight ray / triangle test (hvRayMesh.cxx, in float). The permutation and
// shear of Woop, Benthin and Wald are folded into one matrix per ray, so each
// corner costs one matrix product and no dynamically indexed vector components.
vec3 g_o;
mat3 g_ray; // brick-local offset from the eye -> sheared ray space (ray along +z)

void SetupRay(vec3 o, vec3 d)
{
  g_o = o;
  vec3 a = abs(d);
  int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  int kx = kz == 2 ? 0 : kz + 1;
  int ky = kx == 2 ? 0 : kx + 1;
  if (d[kz] < 0.0)
  {
    int k = kx;
    kx = ky;
    ky = k;
  }
  vec3 ex = vec3(kx == 0, kx == 1, kx == 2);
  vec3 ey = vec3(ky == 0, ky == 1, ky == 2);
  vec3 ez = vec3(kz == 0, kz == 1, kz == 2);
  float dz = dot(d, ez);
  // Rows: x' = A[kx] - d[kx]/d[kz] A[kz], y' = A[ky] - d[ky]/d[kz] A[kz], z' = A[kz] / d[kz].
  g_ray = transpose(mat3(ex - (dot(d, ex) / dz) * ez, ey - (dot(d, ey) / dz) * ez, ez / dz));
}

vec3 RaySpace(vec3 p)
{
  return g_ray * (p - g_o);
}

// Ray against a triangle given in ray space. Returns whether the ray passes through
// it; T, B (barycentrics of the three corners) and det are filled whenever the ray
// is not parallel to its plane. det < 0 exactly when the outward normal points along
// the ray (a face the ray leaves through), so no separate normal is needed.
bool IntersectRS(vec3 A, vec3 B3, vec3 C, out float T, out vec3 B, out float det)
{
  float U = C.x * B3.y - C.y * B3.x;
  float V = A.x * C.y - A.y * C.x;
  float W = B3.x * A.y - B3.y * A.x;
  bool miss = (U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0);
  det = U + V + W;
  if (det == 0.0)
  {
    T = 1e30;
    B = vec3(1.0 / 3.0);
    return false;
  }
  T = (U * A.z + V * B3.z + W * C.z) / det;
  B = vec3(U, V, W) / det;
  return !miss;
}

bool Intersect(vec3 pa, vec3 pb, vec3 pc, out float T, out vec3 B)
{
  float det;
  return IntersectRS(RaySpace(pa), RaySpace(pb), RaySpace(pc), T, B, det);
}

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
#if HV_SCALAR_ON_CELLS || HV_DOI_MODE == 2
  vec2 cv = texelFetch(in_cellValues, cell).xy;
#endif
#if HV_SCALAR_ON_CELLS
  v.x = cv.x;
#endif
#if HV_DOI_MODE == 0
  v.y = 1.0;
#elif HV_DOI_MODE == 2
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

#if HV_INTERIOR
//----------------------------------------------------------------------------
// Interpolation inside a cell, in the cell's local frame (Filters/Numerics, float).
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

// hvMeanValue.h SnapToTriangle for one triangle: whether x lies on it (within the
// snap distances, local units), and then its exact 2D barycentrics b.
bool SnapToTriangle(ivec3 v, vec3 x, out vec3 b)
{
  const float faceSnap = 1e-6, edgeSnap = 3e-4;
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
  const float edgeSnap = 3e-4, vertexSnap = 1e-6;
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
    // Thin spherical triangle: the numerators cancel, take the exact rewrite. The CPU
    // core switches at |det| < 0.1 minPair; the direct form loses about
    // eps minPair / |det| of a weight, 1e-4 at the 1e-3 used here in float, far below
    // what shows in an image, and the rewrite (four sines, an arcsine) then runs in
    // few SIMD groups instead of most (measured: 0.4 s of 1.4 s on the demo mesh,
    // still preset, 512x512, when it ran at 0.1).
    HV_IF(abs(det) < 1e-3 * minPair)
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

#if HV_SCHEME == 1
// hvIsoparametric.h: VTK's shape functions, inverted by Newton from the centre.
int ShapeFunctions(int type, vec3 pc, out float sf[8], out float dr[8], out float ds[8],
  out float dt[8])
{
  float r = pc.x, s = pc.y, t = pc.z, rm = 1.0 - r, sm = 1.0 - s, tm = 1.0 - t;
  for (int i = 0; i < 8; ++i)
  {
    sf[i] = 0.0;
    dr[i] = 0.0;
    ds[i] = 0.0;
    dt[i] = 0.0;
  }
  if (type == HV_HEXAHEDRON || type == HV_VOXEL)
  {
    float f[8] = float[8](rm * sm * tm, r * sm * tm, r * s * tm, rm * s * tm, rm * sm * t,
      r * sm * t, r * s * t, rm * s * t);
    float fr[8] = float[8](-sm * tm, sm * tm, s * tm, -s * tm, -sm * t, sm * t, s * t, -s * t);
    float fs[8] = float[8](-rm * tm, -r * tm, r * tm, rm * tm, -rm * t, -r * t, r * t, rm * t);
    float ft[8] = float[8](-rm * sm, -r * sm, -r * s, -rm * s, rm * sm, r * sm, r * s, rm * s);
    // Voxel points are hexahedron points 0 1 3 2 4 5 7 6.
    int m[8] = int[8](0, 1, 2, 3, 4, 5, 6, 7);
    if (type == HV_VOXEL)
    {
      m = int[8](0, 1, 3, 2, 4, 5, 7, 6);
    }
    for (int i = 0; i < 8; ++i)
    {
      sf[m[i]] = f[i];
      dr[m[i]] = fr[i];
      ds[m[i]] = fs[i];
      dt[m[i]] = ft[i];
    }
    return 8;
  }
  if (type == HV_WEDGE)
  {
    float u = 1.0 - r - s;
    sf[0] = u * tm; sf[1] = r * tm; sf[2] = s * tm; sf[3] = u * t; sf[4] = r * t; sf[5] = s * t;
    dr[0] = -tm; dr[1] = tm; dr[2] = 0.0; dr[3] = -t; dr[4] = t; dr[5] = 0.0;
    ds[0] = -tm; ds[1] = 0.0; ds[2] = tm; ds[3] = -t; ds[4] = 0.0; ds[5] = t;
    dt[0] = -u; dt[1] = -r; dt[2] = -s; dt[3] = u; dt[4] = r; dt[5] = s;
    return 6;
  }
  if (type == HV_PYRAMID)
  {
    sf[0] = rm * sm * tm; sf[1] = r * sm * tm; sf[2] = r * s * tm; sf[3] = rm * s * tm; sf[4] = t;
    dr[0] = -sm * tm; dr[1] = sm * tm; dr[2] = s * tm; dr[3] = -s * tm; dr[4] = 0.0;
    ds[0] = -rm * tm; ds[1] = -r * tm; ds[2] = r * tm; ds[3] = rm * tm; ds[4] = 0.0;
    dt[0] = -rm * sm; dt[1] = -r * sm; dt[2] = -r * s; dt[3] = -rm * s; dt[4] = 1.0;
    return 5;
  }
  return 0;
}

float Det3(vec3 a, vec3 b, vec3 c)
{
  return dot(a, cross(b, c));
}

vec2 IsoparametricValue(int type, int n, int first, int count, vec3 x)
{
  HV_IF(type != HV_HEXAHEDRON && type != HV_VOXEL && type != HV_WEDGE && type != HV_PYRAMID)
  {
    return MeanValue(n, first, count, x);
  }
  float sf[8], dr[8], ds[8], dt[8];
  vec3 pc = vec3(0.5);
  if (type == HV_PYRAMID)
  {
    vec3 base = (g_p[0] + g_p[1] + g_p[2] + g_p[3]) / 4.0;
    vec3 da = x - g_p[4], dl = base - g_p[4];
    float dist2 = dot(da, da), length2 = dot(dl, dl);
    if (dist2 == 0.0 || (length2 != 0.0 && dist2 / length2 < 1e-6))
    {
      return g_pv[4];
    }
    pc = vec3(0.3333333);
  }
  bool converged = false;
  for (int it = 0; it < 10 && !converged; ++it)
  {
    ShapeFunctions(type, pc, sf, dr, ds, dt);
    vec3 f = vec3(0.0), rc = vec3(0.0), sc = vec3(0.0), tc = vec3(0.0);
    for (int i = 0; i < n; ++i)
    {
      f += g_p[i] * sf[i];
      rc += g_p[i] * dr[i];
      sc += g_p[i] * ds[i];
      tc += g_p[i] * dt[i];
    }
    f -= x;
    float d = Det3(rc, sc, tc);
    if (!(abs(d) >= 1e-20))
    {
      break;
    }
    vec3 next = vec3(pc.x - Det3(f, sc, tc) / d, pc.y - Det3(rc, f, tc) / d, pc.z - Det3(rc, sc, f) / d);
    converged = all(lessThan(abs(next - pc), vec3(1e-5)));
    pc = next;
    if (!converged && any(greaterThan(abs(pc), vec3(1e6))))
    {
      break;
    }
  }
  HV_IF(!converged)
  {
    return MeanValue(n, first, count, x);
  }
  ShapeFunctions(type, pc, sf, dr, ds, dt);
  vec2 v = vec2(0.0);
  for (int i = 0; i < n; ++i)
  {
    v += sf[i] * g_pv[i];
  }
  return v;
}
#endif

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
#if HV_SCHEME == 1
    v = IsoparametricValue(type, n, header.x, header.y, xl);
#else
    v = MeanValue(n, header.x, header.y, xl);
#endif
  }
  return WithCellValues(v, cell);
}
#endif

//----------------------------------------------------------------------------
// Integration of one cell segment (RayCaster::Integrate)
void Segment(float t0, vec2 v0, float t1, vec2 v1)
{
  // Clip to the brick box, with the values of the linear piece at the clip points.
  float a = max(t0, g_tb0), b = min(t1, g_tb1);
  if (!(b > a))
  {
    return;
  }
  if (a > t0 || b < t1)
  {
    vec2 slope = (v1 - v0) / (t1 - t0);
    vec2 va = v0 + (a - t0) * slope, vb = v0 + (b - t0) * slope;
    t0 = a;
    t1 = b;
    v0 = va;
    v1 = vb;
  }
  float len = t1 - t0;
  int n = max(1, int(ceil(len / in_lc)));
  float dt = len / float(n);
  for (int m = 0; m < n; ++m)
  {
    float f = (float(m) + 0.5) / float(n);
    vec4 o = Optics(v0.x + f * (v1.x - v0.x), v0.y + f * (v1.y - v0.y));
    if (o.x > 0.0)
    {
      Composite(OneMinusExp(o.x * dt), o.yzw);
    }
  }
}

vec3 TriangleNormal(int tri)
{
  ivec4 t = texelFetch(in_triangles, tri);
  vec3 a = texelFetch(in_points, t.x).xyz;
  vec3 b = texelFetch(in_points, t.y).xyz;
  vec3 c = texelFetch(in_points, t.z).xyz;
  return normalize(cross(b - a, c - a));
}

// The ray against the face triangle with corners ti.xyz (IntersectRS).
bool IntersectCorners(ivec4 ti, out float T, out vec3 B, out float det)
{
  return IntersectRS(RaySpace(texelFetch(in_points, ti.x).xyz),
    RaySpace(texelFetch(in_points, ti.y).xyz), RaySpace(texelFetch(in_points, ti.z).xyz), T, B, det);
}

bool IntersectTriangle(int t, out float T, out vec3 B, out float det)
{
  return IntersectCorners(texelFetch(in_triangles, t), T, B, det);
}

// Barycentrics of a plane hit outside its triangle, moved onto the triangle.
vec3 ClampBarycentric(vec3 b)
{
  b = clamp(b, 0.0, 1.0);
  return b / (b.x + b.y + b.z);
}

// The exit of the ray from `cell`, entered through triangle `tri` at tIn (from
// `fromCell`, -1 none): the nearest face triangle the ray leaves through, by the
// sign of its hit test, at or after tIn; failing that, the nearest such hit behind
// tIn, and failing that, the nearest leaving plane (hvRayCaster.cxx). Returns the
// exit triangle, -1 if the walk is lost, and its corners and neighbour (exit4, as
// in_triangles holds them: the walk reads them once).
int FindExit(int tri, int cell, int fromCell, ivec4 header, float tIn, out float tOut,
  out vec3 bOut, out ivec4 exit4)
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
    if (hit && T < bestT)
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
    if (other < 0 || other4.w < -1)
    {
      return -1;
    }
    if (other4.w == -1)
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

// Whether every ray of this SIMD group / warp still walking waits for a scheme
// sample. Scheme samples (mean value, isoparametric) cost several times a cell
// step; evaluated where they fall, they run masked in every step in which any
// lane of the group needs one (on llvmpipe: 8 lanes, most of them idle). Rays that
// reach their next sample wait there instead while the others walk on, and the
// group evaluates its samples together. Same samples, same order per ray: the
// image does not change, only the schedule.
bool GroupReady(bool pending)
{
#ifdef GL_ARB_shader_group_vote
  return allInvocationsARB(pending);
#else
  return pending;
#endif
}

#if HV_STRUCTURED == 0
uniform int in_insideMesh; // the brick lies inside the mesh (hv::BoxContact::Inside)
// The eye lies in the brick's cells (in_eyeCellCount > 0): in the brick's first peel
// every ray starts in the cell around the eye that it leaves the eye into (several
// candidates when the eye lies on a face, edge or vertex; the enclosing one first),
// at the face it entered that cell by (behind the eye; SetupBox clips the walk to
// t >= 0), instead of at an entry.
uniform int in_eyeCells[64]; // hv::MaxEyeCells
uniform int in_eyeCellCount;

// The start of this ray in the cells around the eye: the cell, the face the ray
// enters it by at t <= 0 (tIn, bIn), with an exit ahead of the eye; -1 if none
// (the ray leaves the mesh at the eye).
int EyeStart(out int cell, out float tIn, out vec3 bIn)
{
  for (int i = 0; i < in_eyeCellCount; ++i)
  {
    int c = in_eyeCells[i];
    ivec4 header = texelFetch(in_cells, c);
    float tC, tO;
    vec3 bC, bO;
    ivec4 exit4;
    int tri = FindEntry(c, header, 0.0, tC, bC);
    if (tri < 0 || tC > 1e-5 * texelFetch(in_cellValues, c).z ||
      FindExit(tri, c, -1, header, tC, tO, bO, exit4) < 0 || !(tO > 0.0))
    {
      continue;
    }
    cell = c;
    tIn = tC;
    bIn = bC;
    return tri;
  }
  return -1;
}

void main()
{
  bool fromEye = in_eyeCellCount > 0;
  int entry = fromEye ? -1 : texelFetch(in_entry, ivec2(gl_FragCoord.xy), 0).x;
  if (entry < 0 && !fromEye)
  {
    discard;
  }
  vec2 ndc = gl_FragCoord.xy / in_size * 2.0 - 1.0;
  g_dir = normalize(in_forward + ndc.x * in_tan.x * in_right + ndc.y * in_tan.y * in_up);
  SetupRay(in_eye, g_dir);
  vec3 lo, hi;
  SetupBox(lo, hi);

  int tri = entry;
  int cell = -1;
  ivec4 t4;
  float tIn = 0.0;
  vec3 bIn = vec3(1.0 / 3.0);
  if (fromEye)
  {
    tri = EyeStart(cell, tIn, bIn);
    if (tri < 0)
    {
      // Out of the mesh at once: the next peel enters where the ray meets it.
      fragOutput0 = vec4(0.0);
      fragOutput1 = ivec2(floatBitsToInt(0.0), -1);
      return;
    }
    t4 = texelFetch(in_triangles, tri);
  }
  else
  {
    cell = texelFetch(in_triangleCell, tri).x;
    t4 = texelFetch(in_triangles, tri);
    vec3 pa = texelFetch(in_points, t4.x).xyz;
    vec3 pb = texelFetch(in_points, t4.y).xyz;
    vec3 pc = texelFetch(in_points, t4.z).xyz;
    if (!Intersect(pa, pb, pc, tIn, bIn))
    {
      // The rasterizer (fixed-point, snapped) gave this pixel to a triangle its ray
      // just misses (within ~1/256 pixel of an edge). Across the edge the ray passes,
      // it enters by the next boundary triangle, or, past a silhouette edge, misses the
      // mesh there: nothing to draw, and the next peel goes on behind.
      int across = t4.w == -1 ? EntryAcross(tri, t4, bIn, tIn, bIn) : tri;
      if (across < 0)
      {
        fragOutput0 = vec4(0.0);
        fragOutput1 = ivec2(floatBitsToInt(PeelExit(tIn, tIn)), entry);
        return;
      }
      if (across != tri)
      {
        tri = across;
        cell = texelFetch(in_triangleCell, tri).x;
        t4 = texelFetch(in_triangles, tri);
      }
      else
      {
        // Otherwise (near a corner, a cap) aim the ray at the point of the triangle
        // nearest to where it meets the triangle's plane, moved slightly inside, so
        // that the walk starts in the right cell. (Clamping the barycentrics instead
        // moves the ray far along a thin triangle.)
        vec3 q = ClosestOnTriangle(bIn.x * pa + bIn.y * pb + bIn.z * pc, pa, pb, pc);
        q += 1e-4 * ((pa + pb + pc) / 3.0 - q);
        g_dir = normalize(q - in_eye);
        SetupRay(in_eye, g_dir);
        Intersect(pa, pb, pc, tIn, bIn);
        SetupBox(lo, hi);
      }
    }
  }
  float tEntry = fromEye ? 0.0 : tIn;
  if (t4.w == -4)
  {
    // A cap: the ray enters the box inside `cell`. The walk starts where the ray
    // enters that cell, so that its knots (and values) are those the neighbouring
    // brick integrated up to the box; Segment clips the part before the box.
    float tCell;
    vec3 bCell;
    tri = FindEntry(cell, texelFetch(in_cells, cell), tIn, tCell, bCell);
    if (tri < 0)
    {
      // Lost (a grazing ray): nothing to draw from this cap, but the exit must move
      // on (a discard would leave it, and every later peel would find this cap again).
      fragOutput0 = vec4(0.0);
      fragOutput1 = ivec2(floatBitsToInt(PeelExit(tEntry, tEntry)), entry);
      return;
    }
    tIn = tCell;
    bIn = bCell;
    t4 = texelFetch(in_triangles, tri);
  }
  vec2 vIn = FaceValues(tri, cell, bIn);
  // Faces cut by the brick (neighbour -2: the cell beyond is in another brick) are
  // entries but no boundary.
  if (t4.w == -1 && InBox(tIn))
  {
    BoundarySample(TriangleNormal(tri));
  }
  float exitT = tIn;
  bool beyond = false; // past the brick box: nothing more to draw here

  // The walk as a state machine: each iteration either finds the exit of the current
  // cell, or integrates up to the cell's exit and steps to the neighbour, or (when the
  // whole group is ready) evaluates the pending scheme sample; (tIn, vIn) is how far
  // the ray has been integrated.
  ivec4 header = ivec4(0);
  bool haveExit = false, pending = false, interior = false;
  float tOut = tIn, k = 0.0;
  vec2 vOut = vIn;
  int exitTri = -1;
  ivec4 exit4 = ivec4(0);
  int steps = 0;
  int fromCell = -1;
  float ll = in_ll;
  for (int it = 0; it < 4 * in_maxSteps; ++it)
  {
    if (Opaque() || steps >= in_maxSteps)
    {
      break;
    }
    if (!pending)
    {
      if (!haveExit)
      {
        header = texelFetch(in_cells, cell);
        vec3 bOut;
        exitTri = FindExit(tri, cell, fromCell, header, tIn, tOut, bOut, exit4);
        if (exitTri < 0)
        {
          break; // lost: end this peel here
        }
        vOut = FaceValuesAt(exit4, cell, bOut);
        haveExit = true;
#if HV_INTERIOR
        k = floor(tIn / ll) + 1.0;
        // No scheme samples where the point fields are linear (the linear samples
        // are the scheme's there: hvLinearFit.h).
        interior = header.z >= 0 && k * ll < tOut && texelFetch(in_cellValues, cell).w < 0.5;
        if (interior)
        {
          LoadCell(header); // once per cell, not per sample
        }
#endif
      }
      if (interior && k * ll < tOut)
      {
        pending = true;
      }
      else
      {
        Segment(tIn, vIn, tOut, vOut);
        exitT = tOut;
        ++steps;
        int neighbour = exit4.w;
        if (tOut >= g_tb1)
        {
          beyond = true; // past the box (which the ray never re-enters): done here
          break;
        }
        if (neighbour < 0)
        {
          if (neighbour == -1 && !Opaque() && InBox(tOut))
          {
            BoundarySample(TriangleNormal(exitTri));
          }
          // Once the ray has reached the box, it leaves the box through a cut face
          // (outside the open box, even where float rounding puts tOut before g_tb1)
          // and, in a brick inside the mesh, through mesh boundary (walls on the box).
          // Before the box (a fallback entry in a straddling cell) it may meet the
          // mesh again.
          beyond = tOut >= g_tb0 && (neighbour == -2 || (neighbour == -1 && in_insideMesh != 0));
          break;
        }
        tri = neighbour;
        fromCell = cell;
        cell = texelFetch(in_triangleCell, tri).x;
        tIn = tOut;
        vIn = vOut;
        haveExit = false;
        interior = false;
      }
    }
#if HV_INTERIOR
    if (GroupReady(pending))
    {
      float t = k * ll;
      vec2 v = InteriorValues(cell, header, g_o + t * g_dir);
      Segment(tIn, vIn, t, v);
      tIn = t;
      vIn = v;
      k += 1.0;
      pending = false;
    }
#endif
  }
  fragOutput0 = g_acc;
  fragOutput1 = ivec2(floatBitsToInt(Opaque() || beyond ? 3.0e38 : PeelExit(tEntry, exitT)), entry);
}
#endif

#if HV_STRUCTURED
//----------------------------------------------------------------------------
// Structured (HV_STRUCTURED 1) and empty (2) bricks: the ray enters through this
// peel's entry triangle and leaves through the exit triangle of the exit pass
// (hvExitFS.glsl); in between, structured bricks ray-march the brick's resampled 3D
// texture at the midpoints of the intervals [k lc, (k+1) lc] (t from the eye, so the
// samples of neighbouring bricks continue each other and no seam shows), clipped to
// the brick box; empty bricks draw only the boundary samples.
uniform isampler2D in_exitTri; // this peel's exit triangle, -1 none
#ifndef HV_BOX_MARCH
#define HV_BOX_MARCH 0
#endif
#if HV_BOX_MARCH
uniform int in_wallFaces; // bit 2k (2k + 1): the box's min (max) face on axis k is a wall
#endif
#if HV_STRUCTURED == 1
uniform sampler3D in_volume;   // unorm (scalar m, doi m, m, 0): m the validity mask
uniform vec2 in_volumeRange;   // scalar = x + y * normalized scalar
uniform vec3 in_volumeOrigin;  // brick-local centre of voxel (0,0,0)
uniform vec3 in_volumeSpacing;
uniform vec3 in_volumeDims;

// The resampled field at x: trilinear, normalized by the interpolated validity mask
// (voxels outside the mesh carry no value); NaN (transparent) where no voxel near x
// is valid.
vec2 VolumeValue(vec3 x)
{
  vec3 tc = ((x - in_volumeOrigin) / in_volumeSpacing + 0.5) / in_volumeDims;
  vec4 v = texture(in_volume, tc);
  if (!(v.z > 1e-4))
  {
    return vec2(intBitsToFloat(0x7fc00000));
  }
  vec2 u = v.xy / v.z;
  return vec2(in_volumeRange.x + in_volumeRange.y * u.x, u.y);
}
#endif

float PlaneT(int tri)
{
  ivec4 t = texelFetch(in_triangles, tri);
  vec3 a = texelFetch(in_points, t.x).xyz;
  vec3 b = texelFetch(in_points, t.y).xyz;
  vec3 c = texelFetch(in_points, t.z).xyz;
  vec3 n = cross(b - a, c - a);
  return dot(n, a - in_eye) / dot(n, g_dir);
}

// Whether the ray misses the entry triangle (corners entry4) only across edges it
// shares with the exit triangle (exitTri, corners exit4), or misses it and has no
// exit: the rasterizer, which snaps corners, gave this pixel to the front (and the
// back) of a silhouette edge that its ray passes outside of.
bool OutsideEdgeTo(ivec4 entry4, int exitTri, ivec4 exit4)
{
  float T;
  vec3 b;
  if (Intersect(texelFetch(in_points, entry4.x).xyz, texelFetch(in_points, entry4.y).xyz,
        texelFetch(in_points, entry4.z).xyz, T, b))
  {
    return false;
  }
  bool outside = false;
  for (int k = 0; k < 3; ++k)
  {
    if (b[k] < 0.0)
    {
      if (exitTri >= 0 &&
        (!any(equal(exit4.xyz, ivec3(entry4[(k + 1) % 3]))) ||
          !any(equal(exit4.xyz, ivec3(entry4[(k + 2) % 3])))))
      {
        return false;
      }
      outside = true;
    }
  }
  return outside;
}

void main()
{
  ivec2 px = ivec2(gl_FragCoord.xy);
#if !HV_BOX_MARCH
  int entry = texelFetch(in_entry, px, 0).x;
  if (entry < 0)
  {
    discard;
  }
#endif
  vec2 ndc = gl_FragCoord.xy / in_size * 2.0 - 1.0;
  g_dir = normalize(in_forward + ndc.x * in_tan.x * in_right + ndc.y * in_tan.y * in_up);
  SetupRay(in_eye, g_dir);
  vec3 lo, hi;
  SetupBox(lo, hi);
#if HV_BOX_MARCH
  // A brick inside the mesh, the eye outside its box (vtkHybridVolumeMapper): the ray
  // meets its cells exactly from g_tb0 to g_tb1, with no boundary between, so one
  // pass does what the entry, exit and peel passes do for other bricks.
  if (!(g_tb1 > g_tb0))
  {
    discard;
  }
  float tIn = g_tb0, tOut = g_tb1;
  // The faces the ray enters and leaves the box through: the slab bounds that give
  // g_tb0 and g_tb1 (min face on axis k when the ray goes along +k).
  int kIn = lo.x >= lo.y && lo.x >= lo.z ? 0 : (lo.y >= lo.z ? 1 : 2);
  int kOut = hi.x <= hi.y && hi.x <= hi.z ? 0 : (hi.y <= hi.z ? 1 : 2);
  int faceIn = 2 * kIn + (g_dir[kIn] < 0.0 ? 1 : 0);
  int faceOut = 2 * kOut + (g_dir[kOut] < 0.0 ? 0 : 1);
  if ((in_wallFaces & (1 << faceIn)) != 0)
  {
    BoundarySample(vec3(kIn == 0, kIn == 1, kIn == 2));
  }
#else
  float tIn = PlaneT(entry);
  ivec4 entry4 = texelFetch(in_triangles, entry);
  int exitTri = texelFetch(in_exitTri, px, 0).x;
  if (entry4.w == -1 &&
    OutsideEdgeTo(entry4, exitTri, texelFetch(in_triangles, max(exitTri, 0))))
  {
    // Past a silhouette edge (see OutsideEdgeTo): the ray misses the mesh here.
    fragOutput0 = vec4(0.0);
    fragOutput1 = ivec2(floatBitsToInt(PeelExit(tIn, tIn)), entry);
    return;
  }
  if (entry4.w == -1 && InBox(tIn))
  {
    BoundarySample(TriangleNormal(entry));
  }
  if (exitTri < 0)
  {
    // No exit behind the entry (a grazing ray): end this pixel's peels here.
    fragOutput0 = g_acc;
    fragOutput1 = ivec2(floatBitsToInt(3.0e38), entry);
    return;
  }
  float tOut = max(tIn, PlaneT(exitTri));
  int exitNeighbour = texelFetch(in_triangles, exitTri).w;
#endif
#if HV_STRUCTURED == 1
  float a = max(tIn, g_tb0), b = min(tOut, g_tb1);
  if (b > a)
  {
    float k = floor(a / in_lc);
    for (int m = 0; m < (1 << 22); ++m, k += 1.0)
    {
      float s0 = max(a, k * in_lc), s1 = min(b, (k + 1.0) * in_lc);
      if (s0 >= b || Opaque())
      {
        break;
      }
      if (s1 > s0)
      {
        vec2 v = VolumeValue(in_eye + 0.5 * (s0 + s1) * g_dir);
        vec4 o = Optics(v.x, v.y);
        if (o.x > 0.0)
        {
          Composite(OneMinusExp(o.x * (s1 - s0)), o.yzw);
        }
      }
    }
  }
#endif
#if HV_BOX_MARCH
  if ((in_wallFaces & (1 << faceOut)) != 0 && !Opaque())
  {
    BoundarySample(vec3(kOut == 0, kOut == 1, kOut == 2));
  }
  fragOutput0 = g_acc;
  fragOutput1 = ivec2(floatBitsToInt(3.0e38), -1);
#else
  if (exitNeighbour == -1 && !Opaque() && InBox(tOut))
  {
    BoundarySample(TriangleNormal(exitTri));
  }
  fragOutput0 = g_acc;
  // Done when opaque or past the box; a cut face (-2) lies outside the open box, so
  // leaving through one after reaching the box is leaving the box.
  bool done = Opaque() || tOut >= g_tb1 || (exitNeighbour == -2 && tOut >= g_tb0);
  fragOutput1 = ivec2(floatBitsToInt(done ? 3.0e38 : PeelExit(tIn, tOut)), entry);
#endif
}
#endif
