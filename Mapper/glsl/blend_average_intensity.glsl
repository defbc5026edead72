// Average intensity projection, as vtkGPUVolumeRayCastMapper 9.1's AVERAGE_INTENSITY_BLEND:
// over the samples whose scalar lies in vtkVolumeMapper's AverageIPScalarRange (here as
// densities, in_averageRange), the mean of a(d) d, with a the table's opacity as it is; an
// opaque grey of that value, clamped to [0, 1]. A ray without such a sample draws nothing.
//   v = clamp(sum_i a(d_i) d_i / n, 0, 1),  (r, g, b, a) = (v, v, v, 1).
uniform vec2 in_averageRange; // AverageIPScalarRange as normalized densities
float g_weightedSum = 0.0;
int g_averaged = 0;

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  if (in_averageRange.x <= density && density <= in_averageRange.y)
  {
    g_weightedSum += classify(density).a * density;
    ++g_averaged;
  }
  return true;
}

vec4 averageColour(float weightedSum, float count)
{
  return count > 0.0 ? vec4(vec3(clamp(weightedSum / count, 0.0, 1.0)), 1.0) : vec4(0.0);
}

#define RAYMARCH_BLEND_DEFINES_END
void endBlend(float tEnd, inout vec4 color)
{
  if (g_averaged > 0)
  {
    color = averageColour(g_weightedSum, float(g_averaged));
  }
}

// In bricks (vtkRayMarchBrickResolve): each brick writes its own sum and count, added over
// the bricks; resolvePartial takes the mean as endBlend does.
#define RAYMARCH_BLEND_PARTIAL
vec4 blendPartial()
{
  return vec4(g_weightedSum, float(g_averaged), 0.0, 0.0);
}

vec4 resolvePartial(vec4 partial)
{
  return averageColour(partial.r, partial.g);
}
