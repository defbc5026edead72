// Composite blend with pre-integrated classification (vtkRayMarchPreIntegrationTable):
// each step, from the previous sample's density (front) to this one's (back), is looked up
// as a whole: premultiplied colour and opacity of the segment, composited front to back,
//   C += (1 - A) C_segment,  A += (1 - A) A_segment.
// The first sample's segment starts where the ray enters what is kept of the box (one whole
// step before it without jitter; with jitter the segment is shorter and is taken as a whole
// step, as post-classification takes the first sample; t = tFirst + 0 * step is exactly
// g_tFirst). When the first sample is clipped, the first one kept takes its segment at
// constant density, as after any clipped sample: what lies between was clipped away. (With
// the wedge, part of the first segment may lie in the removed region; it is taken whole.)
// Table texels sit at densities i / (W - 1): coordinate = d (W - 1) / W + 0.5 / W.
uniform sampler2D in_preIntegrated;
uniform float in_preIntegratedSize;
float g_frontDensity = -1.0; // below 0: no sample taken on this ray yet

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  float back = clamp(density, 0.0, 1.0);
  float front = firstSample ? back : g_frontDensity;
  if (g_frontDensity < 0.0 && t <= g_tFirst)
  {
    front = clamp(sampleDensity(g_entryTC), 0.0, 1.0);
  }
  float scale = (in_preIntegratedSize - 1.0) / in_preIntegratedSize;
  float offset = 0.5 / in_preIntegratedSize;
  vec4 segment = textureLod(in_preIntegrated, vec2(front, back) * scale + offset, 0.0);
  color += (1.0 - color.a) * segment;
  g_frontDensity = back;
  return true;
}

// Every sample is composited as it comes: nothing is deferred.
bool blendIsFull()
{
  return false;
}

void flushBlend(inout vec4 color)
{
}
