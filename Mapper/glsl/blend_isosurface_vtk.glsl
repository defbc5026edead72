// VTK's isosurface blend (vtkVolumeShaderComposer 9.1): only crossings contribute. The iso
// values (normalized densities, sorted, padded with -1e20 and +1e20) bracket the density;
// when the density leaves its bracket between two samples, the crossed value s is
// classified (colour and opacity at s, opacity not corrected), shaded with the gradient at
// the current sample, and composited front to back. The ray goes on through further
// crossings. VTK does not refine hits (position error up to one step); refineHit() may
// (refine_bisection.glsl), then the gradient is taken at the refined position.
uniform float in_isoValues[RAYMARCH_NUMBER_OF_ISO_VALUES + 2];
int g_isoIndex;
float g_previousT;
float g_previousDensity;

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
    float tHit = refineHit(g_previousT, g_previousDensity, t, density, crossed);
    recordHit(tHit);
    vec4 src = classify(crossed);
    src.rgb = shadeSample(src.rgb, g_rayOriginTC + tHit * g_rayDirTC);
    color += (1.0 - color.a) * vec4(src.rgb * src.a, src.a);
  }
  g_previousT = t;
  g_previousDensity = density;
  return true;
}
