//VTK::System::Dec
// HybridVolume crossing count (hvMagnify.h): one crossing of the mesh boundary and
// its |n.v|, the term the boundary samples' colour and opacity depend on
// (optical-model.md). The pass blends additively into red and green, so each pixel
// gets the number of boundary triangles its ray meets and the sum of their |n.v|;
// with depth tests, blue and alpha get the |n.v| of the nearest and the farthest.
uniform vec3 in_eye; // brick-local
in vec3 position;
layout(location = 0) out vec4 fragOutput0;

void main()
{
  // The triangle's normal from the derivatives of its (planar) positions.
  vec3 n = cross(dFdx(position), dFdy(position));
  vec3 v = position - in_eye;
  float nv = abs(dot(n, v)) / max(length(n) * length(v), 1e-30);
  nv = min(nv, 1.0);
  fragOutput0 = vec4(1.0, nv, nv, nv);
}
