// VTK's isosurface blend (vtkVolumeShaderComposer 9.1): only crossings contribute. The iso
// values (normalized densities, sorted, padded with -1e20 and +1e20) bracket the density;
// when the density leaves its bracket between two samples, the crossed value s is
// classified (colour and opacity at s, opacity not corrected), shaded with the gradient at
// the current sample, and composited front to back. The ray goes on through further
// crossings. VTK does not refine hits (position error up to one step); refineHit() may
// (refine_bisection.glsl), then the gradient is taken at the refined position.
// A hit's opacity is composited at once (early termination needs it); its position is
// refined and its colour shaded after the marching loop, up to RAYMARCH_DEFERRED_HITS hits
// at a time (the loop pauses when the buffer is full, raymarch_fs.glsl): with the gradient's
// taps inside the loop, llvmpipe ran the loop 3 x slower even where no ray hit (measured on
// the isosurface benchmark scene).
#define RAYMARCH_BLEND_READS_PREVIOUS // a crossing spans two samples
#define RAYMARCH_LOOP_PAUSES // the marching loop pauses when blendIsFull()
#define RAYMARCH_DEFERRED_HITS 8
uniform float in_isoValues[RAYMARCH_NUMBER_OF_ISO_VALUES + 2];
int g_isoIndex;
float g_previousT;
float g_previousDensity;
vec4 g_hitBrackets[RAYMARCH_DEFERRED_HITS]; // (t before, density before, t after, after)
vec4 g_hitColours[RAYMARCH_DEFERRED_HITS];  // (classified rgb, weight (1 - A) a)
float g_hitValues[RAYMARCH_DEFERRED_HITS];  // the iso value crossed
int g_hitCount = 0;

// A hit's refined position and shaded colour.
vec3 shadedHit(vec4 bracket, float crossed, vec3 rgb, out float tHit)
{
  tHit = refineHit(bracket.x, bracket.y, bracket.z, bracket.w, crossed);
  return shadeSample(rgb, g_rayOriginTC + tHit * g_rayDirTC);
}

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  if (firstSample)
  {
    // in_isoValues[g_isoIndex] <= density < in_isoValues[g_isoIndex + 1]
    g_isoIndex = (RAYMARCH_NUMBER_OF_ISO_VALUES + 2) / 2;
    while (density > in_isoValues[g_isoIndex])
    {
      ++g_isoIndex;
    }
    while (density < in_isoValues[g_isoIndex])
    {
      --g_isoIndex;
    }
    g_previousT = t;
    g_previousDensity = density;
    return true;
  }
  g_isoIndex = clamp(g_isoIndex, 0, RAYMARCH_NUMBER_OF_ISO_VALUES);
  float crossed = 0.0;
  bool hit = false;
  if (density < in_isoValues[g_isoIndex])
  {
    crossed = in_isoValues[g_isoIndex];
    --g_isoIndex;
    hit = true;
  }
  if (density > in_isoValues[g_isoIndex + 1])
  {
    crossed = in_isoValues[g_isoIndex + 1];
    ++g_isoIndex;
    hit = true;
  }
  if (hit)
  {
    vec4 src = classify(crossed);
    float weight = (1.0 - color.a) * src.a;
    color.a += weight;
    // The loop pauses as soon as the buffer is full (blendIsFull), so there is room.
    g_hitBrackets[g_hitCount] = vec4(g_previousT, g_previousDensity, t, density);
    g_hitColours[g_hitCount] = vec4(src.rgb, weight);
    g_hitValues[g_hitCount] = crossed;
    ++g_hitCount;
  }
  g_previousT = t;
  g_previousDensity = density;
  return true;
}

bool blendIsFull()
{
  return g_hitCount == RAYMARCH_DEFERRED_HITS;
}

// The buffered hits, in ray order (the first one's depth is what recordHit keeps).
void flushBlend(inout vec4 color)
{
  for (int k = 0; k < g_hitCount; ++k)
  {
    float tHit;
    vec3 rgb = shadedHit(g_hitBrackets[k], g_hitValues[k], g_hitColours[k].rgb, tHit);
    recordHit(tHit);
    color.rgb += g_hitColours[k].a * rgb;
  }
  g_hitCount = 0;
}

// Optional hooks this blend defines (blend_defaults.glsl supplies the others).
#define RAYMARCH_BLEND_DEFINES_FLUSH
