// Composite blend with pre-integrated classification (vtkRayMarchPreIntegrationTable):
// each step, from the previous sample's density (front) to this one's (back), is looked up
// as a whole: premultiplied colour and opacity of the segment, composited front to back,
//   C += (1 - A) C_segment,  A += (1 - A) A_segment.
// The ray's two end segments are shorter than a step: the first, from where the ray enters
// what is kept of the box to its first sample (a whole step without jitter, a fraction of
// one with it), and the last, from its last sample to where it leaves the box. Each takes
// the table's segment between its end densities and scales it to its length (partialSegment).
// When the first sample is clipped, the first one kept takes its segment at constant
// density, as after any clipped sample: what lies between was clipped away. (With the
// wedge, part of an end segment may lie in the removed region; it is taken whole.)
// Table texels sit at densities i / (W - 1): coordinate = d (W - 1) / W + 0.5 / W.
uniform sampler2D in_preIntegrated;
uniform float in_preIntegratedSize;
float g_frontDensity = -1.0; // below 0: no sample taken on this ray yet
float g_backT = 0.0;         // t of the last sample composited

// The table's whole-step segment from density `front` to density `back`.
vec4 segmentBetween(float front, float back)
{
  float scale = (in_preIntegratedSize - 1.0) / in_preIntegratedSize;
  float offset = 0.5 / in_preIntegratedSize;
  return textureLod(in_preIntegrated, vec2(front, back) * scale + offset, 0.0);
}

// The segment over a fraction f of a step, from the whole step's: the opacity corrected as
// for a constant medium, A_f = 1 - (1 - A)^f, the premultiplied colour scaled with it (exact
// where the functions are constant between the two densities; the table holds whole steps).
vec4 partialSegment(vec4 segment, float f)
{
  // pow(0, 0) is undefined in GLSL: an opaque segment of length 0 must give 0.
  float opacity = f > 0.0 ? 1.0 - pow(max(1.0 - segment.a, 0.0), f) : 0.0;
  float scale = segment.a > 0.0 ? opacity / segment.a : f;
  return vec4(segment.rgb * scale, opacity);
}

// The first segment, from the entry to the first sample (index 0), worked out once before
// the loop: inside it a branch would cost every sample its work (SIMD lanes run both sides).
vec4 g_firstSegment;

void beginBlend(float tFirst)
{
  float front = clamp(sampleDensity(g_entryTC), 0.0, 1.0);
  float back = clamp(sampleDensity(g_rayOriginTC + tFirst * g_rayDirTC), 0.0, 1.0);
  float f = (tFirst - g_tEnter) / in_sampleDistance;
  vec4 segment = segmentBetween(front, back);
  g_firstSegment = f < 1.0 ? partialSegment(segment, max(f, 0.0)) : segment;
}

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  float back = clamp(density, 0.0, 1.0);
  vec4 segment = segmentBetween(firstSample ? back : g_frontDensity, back);
  segment = g_frontDensity < 0.0 && t <= g_tFirst ? g_firstSegment : segment;
  color += (1.0 - color.a) * segment;
  g_frontDensity = back;
  g_backT = t;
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

// The last segment, from the last sample to tEnd (where the ray leaves the box or meets
// geometry), when that is less than a step away; or the whole ray, from its entry, when it
// ends before its first sample. A ray that ended otherwise (opaque, at the sample cap, its
// last samples clipped) has none.
void endBlend(float tEnd, inout vec4 color)
{
  bool noSample = g_frontDensity < 0.0;
  float f = (tEnd - (noSample ? g_tEnter : g_backT)) / in_sampleDistance;
  vec3 endTC = g_rayOriginTC + tEnd * g_rayDirTC;
  if ((noSample && !(g_tFirst > tEnd)) || !(f > 0.0) || !(f < 1.0) ||
    color.a > in_opacityThreshold || sampleIsClipped(endTC))
  {
    return;
  }
  float front = noSample ? clamp(sampleDensity(g_entryTC), 0.0, 1.0) : g_frontDensity;
  float back = clamp(sampleDensity(endTC), 0.0, 1.0);
  color += (1.0 - color.a) * partialSegment(segmentBetween(front, back), f);
}
