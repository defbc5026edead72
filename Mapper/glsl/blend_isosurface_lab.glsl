// The lab's isosurface: the ray composites as usual until the density first reaches the
// threshold; there the hit, coloured by the classification at the threshold (white in
// grayscale) and diffusely shaded, is added onto what lies in front of it, alpha becomes 1
// and the ray ends. The hit is refined and shaded after the loop (flushBlend), once per
// ray: with the gradient's taps inside the marching loop, llvmpipe ran the loop 3 x slower
// even where no ray hit (measured on the isosurface benchmark scene).
//
// In bricks (drawn back to front, "over"): a brick's hit makes it opaque over every brick
// behind, so the whole ray's first hit is the one seen; a brick is primed with the sample
// before its first (RAYMARCH_BLEND_READS_PREVIOUS), the bracket of a hit at its seam.
#define RAYMARCH_BLEND_READS_PREVIOUS
uniform float in_isoValues[RAYMARCH_NUMBER_OF_ISO_VALUES + 2];
float g_previousT;
float g_previousDensity;
vec4 g_hitBracket; // (t before, density before, t after, density after) of the hit
vec3 g_hitSurface;
float g_hitWeight = -1.0; // the light left for the hit, 1 - A; below 0: no hit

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
    // The hit lies between the previous sample and this one (without a previous sample the
    // ray starts inside, at this sample).
    g_hitBracket = firstSample ? vec4(t, density, t, density)
                               : vec4(g_previousT, g_previousDensity, t, density);
    g_hitSurface = surface;
    g_hitWeight = 1.0 - color.a;
    color.a = 1.0;
    return false;
  }
  composite(color, classify(density));
  g_previousT = t;
  g_previousDensity = density;
  return true;
}

// The hit, refined when asked (not when the ray started inside) and shaded.
void flushBlend(inout vec4 color)
{
  if (g_hitWeight < 0.0)
  {
    return;
  }
  float tHit = g_hitBracket.x == g_hitBracket.z
    ? g_hitBracket.z
    : refineHit(g_hitBracket.x, g_hitBracket.y, g_hitBracket.z, g_hitBracket.w, in_isoValues[1]);
  recordHit(tHit);
  color.rgb += g_hitWeight * shadeSample(g_hitSurface, g_rayOriginTC + tHit * g_rayDirTC);
}

// Optional hooks this blend defines (blend_defaults.glsl supplies the others).
#define RAYMARCH_BLEND_DEFINES_FLUSH
