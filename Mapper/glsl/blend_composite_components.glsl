// Composite blend of 2 to 4 components: every sample classified by its components
// (classify_components.glsl, premultiplied) and composited front to back as VTK 9.1 does,
//   C += (1 - A) src.
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  color += (1.0 - color.a) * classifyComponents(sampleComponents(posTC));
  return true;
}
