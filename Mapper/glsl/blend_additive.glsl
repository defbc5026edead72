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

// In bricks (vtkRayMarchBrickResolve): each brick the whole ray is drawn in writes its own
// sum and a 1 (the ray is drawn, even without a sample, as one texture draws it), added
// over the bricks; resolvePartial clamps the whole sum as endBlend does.
#define RAYMARCH_BLEND_PARTIAL
vec4 blendPartial()
{
  return vec4(g_sum, 0.0, 0.0, 1.0);
}

vec4 resolvePartial(vec4 partial)
{
  return partial.a > 0.0 ? vec4(vec3(clamp(partial.r, 0.0, 1.0)), 1.0) : vec4(0.0);
}
