// Additive projection, as vtkGPUVolumeRayCastMapper 9.1's ADDITIVE_BLEND: the sum over the
// samples of a'(d) d, with a' the table's opacity scaled by the step (vtkOpenGLVolumeOpacityTable:
// a' = a r for a > 1e-4, r = step / ScalarOpacityUnitDistance; fainter entries as they are,
// under VTKCompatible only);
// an opaque grey of that sum, clamped to [0, 1].
//   v = clamp(sum_i a'(d_i) d_i, 0, 1),  (r, g, b, a) = (v, v, v, 1).
uniform float in_opacityExponent;  // r
uniform float in_faintOpacityLimit; // 1e-4 (VTKCompatible), or -1: every entry scaled
float g_sum = 0.0;

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  float a = classify(density).a;
  g_sum += (a > in_faintOpacityLimit ? a * in_opacityExponent : a) * density;
  return true;
}

#define RAYMARCH_BLEND_DEFINES_END
void endBlend(float tEnd, inout vec4 color)
{
  color = vec4(vec3(clamp(g_sum, 0.0, 1.0)), 1.0);
}
