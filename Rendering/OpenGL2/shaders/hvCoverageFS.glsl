//VTK::System::Dec
// HybridVolume coverage pass (hvMagnify.h): marks the pixels whose rays meet one of
// the mesh's triangles.
layout(location = 0) out vec4 fragOutput0;
void main()
{
  fragOutput0 = vec4(1.0);
}
