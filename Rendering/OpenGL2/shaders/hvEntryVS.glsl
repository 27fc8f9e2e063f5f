//VTK::System::Dec
// HybridVolume entry pass, vertex shader: one vertex per corner of every boundary
// triangle of the brick, fetched from the mesh buffers by gl_VertexID (no vertex
// arrays). Positions are brick-local float offsets; in_mcdc folds the brick origin
// into the camera's world-to-clip matrix (composed in double on the CPU).
uniform isamplerBuffer in_boundary;  // boundary triangle index per primitive
uniform isamplerBuffer in_triangles; // (p0, p1, p2, neighbour) per triangle
uniform samplerBuffer in_points;     // brick-local point positions
uniform mat4 in_mcdc;

flat out int ip_triangle;

void main()
{
  int b = gl_VertexID / 3;
  int k = gl_VertexID - 3 * b;
  int tri = texelFetch(in_boundary, b).x;
  ivec4 t = texelFetch(in_triangles, tri);
  int p = k == 0 ? t.x : (k == 1 ? t.y : t.z);
  ip_triangle = tri;
  gl_Position = in_mcdc * vec4(texelFetch(in_points, p).xyz, 1.0);
}
