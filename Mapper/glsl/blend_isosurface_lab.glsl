// The lab's isosurface: the ray composites as usual until the density first reaches the
// threshold; there the hit, coloured by the classification at the threshold (white in
// grayscale) and diffusely shaded, is added onto what lies in front of it, alpha becomes 1
// and the ray ends.
uniform float in_isoValues[RAYMARCH_NUMBER_OF_ISO_VALUES + 2];

bool blendSample(vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  float threshold = in_isoValues[1];
  if (density >= threshold)
  {
#ifdef RAYMARCH_GRAYSCALE
    vec3 surface = vec3(1.0);
#else
    vec3 surface = classify(threshold).rgb;
#endif
    color.rgb += (1.0 - color.a) * shadeSample(surface, posTC);
    color.a = 1.0;
    return false;
  }
  composite(color, classify(density));
  return true;
}
