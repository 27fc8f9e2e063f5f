//VTK::System::Dec
// HybridVolume exit pass of structured bricks, fragment shader: keeps the boundary
// triangles the ray of this pixel leaves through (outward normal along the ray) that
// lie behind this peel's entry; the depth test then keeps the nearest one, where the
// ray leaves the brick's cells (the ray-march pass reads its index).
// The triangle of this fragment: primitive gl_PrimitiveID of a draw that starts at
// entry in_firstEntry of the brick's entry list.
uniform isamplerBuffer in_boundary;
uniform int in_firstEntry;
int ip_triangle;

uniform isamplerBuffer in_triangles;
uniform samplerBuffer in_points;
uniform isampler2D in_entry; // this peel's entry triangle, -1 none
uniform vec3 in_eye;         // brick-local
uniform vec3 in_forward;
uniform vec3 in_right;
uniform vec3 in_up;
uniform vec2 in_tan;
uniform vec2 in_size;

layout(location = 0) out int fragOutput0;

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

void main()
{
  ip_triangle = texelFetch(in_boundary, gl_PrimitiveID + in_firstEntry).x;
  int entry = texelFetch(in_entry, ivec2(gl_FragCoord.xy), 0).x;
  if (entry < 0 || entry == ip_triangle)
  {
    discard;
  }
  vec2 ndc = gl_FragCoord.xy / in_size * 2.0 - 1.0;
  vec3 dir = normalize(in_forward + ndc.x * in_tan.x * in_right + ndc.y * in_tan.y * in_up);
  float nd, ndEntry;
  float tExit = PlaneT(ip_triangle, dir, nd);
  if (!(nd > 0.0))
  {
    discard; // the ray enters (or grazes) here: not an exit
  }
  float tEntry = PlaneT(entry, dir, ndEntry);
  // Behind the entry by more than the peels' tolerance (hvWalkFS.glsl PeelExit): a
  // leaving triangle at the entry's depth (a coincident face) is no exit.
  if (!(tExit > tEntry + 2e-5 * abs(tEntry)))
  {
    discard;
  }
  fragOutput0 = ip_triangle;
}
