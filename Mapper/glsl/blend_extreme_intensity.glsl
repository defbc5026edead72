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

vec4 extremeColour(float extreme)
{
  vec4 c = clamp(classify(extreme), 0.0, 1.0);
  return vec4(c.rgb * c.a, c.a);
}

#define RAYMARCH_BLEND_DEFINES_END
void endBlend(float tEnd, inout vec4 color)
{
  if (g_hasSample)
  {
    color = extremeColour(g_extremeDensity);
  }
}

// In bricks (vtkRayMarchBrickResolve): each brick writes the extreme of its own samples,
// (m, 0, 0, 1), or (-m, 0, 0, 1) for the minimum, and nothing (the target's clear value,
// alpha 0) without a sample; the bricks combine with the MAX blend equation, so that the
// target holds the whole ray's extreme, which resolvePartial classifies as endBlend does.
#define RAYMARCH_BLEND_PARTIAL
#ifdef RAYMARCH_MINIMUM_INTENSITY
const float c_extremeSign = -1.0;
#else
const float c_extremeSign = 1.0;
#endif

vec4 blendPartial()
{
  return g_hasSample ? vec4(c_extremeSign * g_extremeDensity, 0.0, 0.0, 1.0)
                     : vec4(-3.0e38, 0.0, 0.0, 0.0);
}

vec4 resolvePartial(vec4 partial)
{
  return partial.a > 0.0 ? extremeColour(c_extremeSign * partial.r) : vec4(0.0);
}
