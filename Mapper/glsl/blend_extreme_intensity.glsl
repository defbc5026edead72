// Maximum (or, with RAYMARCH_MINIMUM_INTENSITY, minimum) intensity projection, as
// vtkGPUVolumeRayCastMapper 9.1's MAXIMUM_INTENSITY_BLEND and MINIMUM_INTENSITY_BLEND: the
// extreme density over the ray's samples is classified once, at the end, with the table's
// opacity as it is (no step correction, no shading), and drawn premultiplied:
//   m = max_i d_i (min_i d_i),  (r, g, b, a) = (c(m) a(m), a(m)).
// A ray without a sample draws nothing.
float g_extremeDensity = 0.0;
bool g_hasSample = false;

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
#ifdef RAYMARCH_MINIMUM_INTENSITY
  bool more = density < g_extremeDensity;
#else
  bool more = density > g_extremeDensity;
#endif
  if (!g_hasSample || more)
  {
    g_extremeDensity = density;
  }
  g_hasSample = true;
  return true; // no early termination: any later sample may be the extreme
}

#define RAYMARCH_BLEND_DEFINES_END
void endBlend(float tEnd, inout vec4 color)
{
  if (!g_hasSample)
  {
    return;
  }
  vec4 c = clamp(classify(g_extremeDensity), 0.0, 1.0);
  color = vec4(c.rgb * c.a, c.a);
}
