// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// HybridVolume ray library, joined into the entry, exit, walk and march fragment
// shaders at HV::Ray::Dec: the ray of this pixel (pixel centre, unit direction,
// t = distance from the eye, as the CPU reference renderer casts it), its slab test
// against the brick box, triangle planes, and the watertight ray/triangle test.
uniform isamplerBuffer in_triangles; // (p0, p1, p2, neighbour triangle) per triangle
uniform samplerBuffer in_points;     // brick-local positions
uniform vec3 in_eye;                 // brick-local
uniform vec3 in_forward;
uniform vec3 in_right;
uniform vec3 in_up;
uniform vec2 in_tan;  // tan of the half view angles (x, y)
uniform vec2 in_size; // viewport size in pixels
// The brick's box (brick-local; +-3e38 unbounded): the clip region of its cells. A
// straddling cell belongs to every brick it overlaps, so only the part of the ray
// inside the box is integrated here; knots (face crossings, scheme samples) are
// placed as without bricks, so the neighbour brick continues the same piecewise
// linear field and no seam shows.
uniform vec3 in_boxMin;
uniform vec3 in_boxMax;

vec3 g_dir;
float g_tb0 = -3.0e38, g_tb1 = 3.0e38; // the ray's interval inside the brick box

// The unit direction of the ray of this pixel.
vec3 PixelRay()
{
  vec2 ndc = gl_FragCoord.xy / in_size * 2.0 - 1.0;
  return normalize(in_forward + ndc.x * in_tan.x * in_right + ndc.y * in_tan.y * in_up);
}

// Slab test of the ray from in_eye along d against the brick box: the per-axis
// entry and exit parameters lo, hi (the ray is in the box from the max of lo to the
// min of hi).
void BoxSlab(vec3 d, out vec3 lo, out vec3 hi)
{
  vec3 inv = 1.0 / d;
  vec3 ta = (in_boxMin - in_eye) * inv, tb = (in_boxMax - in_eye) * inv;
  lo = min(ta, tb);
  hi = max(ta, tb);
}

// The slab test of g_dir (lo, hi as BoxSlab's) and the interval g_tb0, g_tb1.
void SetupBox(out vec3 lo, out vec3 hi)
{
  BoxSlab(g_dir, lo, hi);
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

// A walk that ran out of loop trips (hvWalkFS.glsl LoopsSpent) hands its ray on to
// the next peel: the second entry of its exit record is then ResumeCode(the face to
// go on from) instead of its entry triangle (>= -1), and the next entry pass gives
// the pixel that face.
int ResumeCode(int tri)
{
  return -2 - tri;
}
bool IsResumeCode(int code)
{
  return code < -1;
}
int ResumedTriangle(int code)
{
  return -2 - code;
}

// The parameter where the ray along dir meets the plane of triangle tri, and nd, the
// dot of the triangle's (outward) normal with dir: < 0 where the ray enters.
float PlaneT(int tri, vec3 dir, out float nd)
{
  ivec4 t = texelFetch(in_triangles, tri);
  vec3 a = texelFetch(in_points, t.x).xyz;
  vec3 b = texelFetch(in_points, t.y).xyz;
  vec3 c = texelFetch(in_points, t.z).xyz;
  vec3 n = cross(b - a, c - a);
  nd = dot(n, dir);
  return dot(n, a - in_eye) / nd;
}

vec3 TriangleNormal(int tri)
{
  ivec4 t = texelFetch(in_triangles, tri);
  vec3 a = texelFetch(in_points, t.x).xyz;
  vec3 b = texelFetch(in_points, t.y).xyz;
  vec3 c = texelFetch(in_points, t.z).xyz;
  return normalize(cross(b - a, c - a));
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
