// The lab's isosurface: the ray composites as usual until the density first reaches the
// threshold; there the hit, coloured by the classification at the threshold (white in
// grayscale) and diffusely shaded, is added onto what lies in front of it, alpha becomes 1
// and the ray ends.
uniform float in_isoValues[RAYMARCH_NUMBER_OF_ISO_VALUES + 2];
float g_previousT;
float g_previousDensity;

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  float threshold = in_isoValues[1];
  // Reaching the threshold counts, up to float rounding (a voxel at the threshold, or at the
  // data's maximum, computes to within a few ulps of it).
  if (density >= threshold - 1e-6)
  {
#ifdef RAYMARCH_GRAYSCALE
    vec3 surface = vec3(1.0);
#else
    vec3 surface = classify(threshold).rgb;
#endif
    // The hit lies between the previous sample and this one (refined when asked; without a
    // previous sample the ray starts inside, at this sample).
    float tHit = firstSample ? t : refineHit(g_previousT, g_previousDensity, t, density, threshold);
    recordHit(tHit);
    color.rgb += (1.0 - color.a) * shadeSample(surface, g_rayOriginTC + tHit * g_rayDirTC);
    color.a = 1.0;
    return false;
  }
  composite(color, classify(density));
  g_previousT = t;
  g_previousDensity = density;
  return true;
}
