// Composite blend with pre-integrated classification (vtkRayMarchPreIntegrationTable):
// each step, from the previous sample's density (front) to this one's (back), is looked up
// as a whole: premultiplied colour and opacity of the segment, composited front to back,
//   C += (1 - A) C_segment,  A += (1 - A) A_segment.
// The ray's two end segments are shorter than a step: the first, from where the ray enters
// what is kept of the box to its first sample (a whole step without jitter, a fraction of
// one with it), and the last, from its last sample to the ray's end (where it leaves the
// box, or meets opaque geometry or a clipping plane; a last sample past that end, which the
// loop takes as VTK's does, has its segment cut there). Each takes the table's segment
// between its end densities and scales it to its length (partialSegment).
// When the first sample is clipped, the first one kept takes its segment at constant
// density, as after any clipped sample: what lies between was clipped away. (With the
// wedge, part of an end segment may lie in the removed region; it is taken whole.)
// Table texels sit at densities i / (W - 1): coordinate = d (W - 1) / W + 0.5 / W.
#define RAYMARCH_BLEND_READS_PREVIOUS // a segment spans two samples
uniform sampler2D in_preIntegrated;      // premultiplied colour and opacity of a step
uniform sampler2D in_preIntegratedTransmittance; // its exp(-T) (0 where it meets opacity 1)
uniform float in_preIntegratedSize;
float g_frontDensity = -1.0; // below 0: no sample taken on this ray yet
float g_backT = 0.0;         // t of the last sample composited

vec2 tableCoordinate(float front, float back)
{
  float scale = (in_preIntegratedSize - 1.0) / in_preIntegratedSize;
  return vec2(front, back) * scale + 0.5 / in_preIntegratedSize;
}

// The table's whole-step segment from density `front` to density `back`.
vec4 segmentBetween(float front, float back)
{
  return textureLod(in_preIntegrated, tableCoordinate(front, back), 0.0);
}

// The segment over a fraction f of a step: optical depth f T, T the whole step's, so the
// opacity is 1 - exp(-T)^f (f = 0 gives 0, never GLSL's undefined pow(0, 0); a step that
// meets opacity 1 has exp(-T) = 0 and is opaque over any f > 0), and the premultiplied
// colour is the whole step's scaled with the opacity (exact where the functions are
// constant between the two densities; the table holds whole steps).
vec4 partialSegment(float front, float back, float f)
{
  vec2 coordinate = tableCoordinate(front, back);
  vec4 segment = textureLod(in_preIntegrated, coordinate, 0.0);
  float transmittance = textureLod(in_preIntegratedTransmittance, coordinate, 0.0).r;
  float opacity = f > 0.0 ? 1.0 - pow(max(transmittance, 0.0), f) : 0.0;
  float scale = segment.a > 0.0 ? opacity / segment.a : f;
  return vec4(segment.rgb * scale, opacity);
}

// The first segment, from the entry to the first sample (index 0), worked out once before
// the loop: inside it a branch would cost every sample its work (SIMD lanes run both sides).
vec4 g_firstSegment;
float g_entryDensity;
// The last segment composited: the colour before it, where it starts and its front density,
// so that endBlend can redo it when its sample lies past the ray's end.
vec4 g_colourBeforeLast = vec4(0.0);
float g_lastStart = 0.0;
float g_lastFront = 0.0;

void beginBlend(float tFirst)
{
  g_entryDensity = clamp(sampleDensity(g_entryTC), 0.0, 1.0);
  float back = clamp(sampleDensity(g_rayOriginTC + tFirst * g_rayDirTC), 0.0, 1.0);
  float f = (tFirst - g_tEnter) / in_sampleDistance;
  g_firstSegment = f < 1.0 ? partialSegment(g_entryDensity, back, max(f, 0.0))
                           : segmentBetween(g_entryDensity, back);
}

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  float back = clamp(density, 0.0, 1.0);
  float front = firstSample ? back : g_frontDensity;
  bool first = g_frontDensity < 0.0 && t <= g_tFirst;
  vec4 segment = first ? g_firstSegment : segmentBetween(front, back);
  g_colourBeforeLast = color;
  g_lastStart = first ? g_tEnter : t - in_sampleDistance;
  g_lastFront = first ? g_entryDensity : front;
  color += (1.0 - color.a) * segment;
  g_frontDensity = back;
  g_backT = t;
  return true;
}

// The ray's end, tEnd = min(tExit, tStop) (the box, the geometry or a clipping plane):
// - its last sample lies past tEnd (the loop takes one sample past tStop, as VTK's): that
//   sample's segment is redone from where it starts to tEnd;
// - it lies less than a step before tEnd (f up to 1 + 1e-3, for the float rounding of t:
//   then one whole step): the segment from it to tEnd is added;
// - the ray ended before its first sample: it is one segment from its entry to tEnd.
// A ray that ended otherwise (opaque, at the sample cap, its last samples clipped, its end
// clipped by the wedge) has none.
void endBlend(float tEnd, inout vec4 color)
{
  vec3 endTC = g_rayOriginTC + tEnd * g_rayDirTC;
  if (sampleIsClipped(endTC))
  {
    return;
  }
  float endDensity = clamp(sampleDensity(endTC), 0.0, 1.0);
  if (g_frontDensity < 0.0)
  {
    float f = (tEnd - g_tEnter) / in_sampleDistance;
    if (g_tFirst > tEnd && f > 0.0 && f < 1.001)
    {
      color = partialSegment(g_entryDensity, endDensity, min(f, 1.0));
    }
    return;
  }
  if (g_backT > tEnd)
  {
    float f = clamp((tEnd - g_lastStart) / in_sampleDistance, 0.0, 1.0);
    color = g_colourBeforeLast +
      (1.0 - g_colourBeforeLast.a) * partialSegment(g_lastFront, endDensity, f);
    return;
  }
  float f = (tEnd - g_backT) / in_sampleDistance;
  if (f > 0.0 && f < 1.001 && color.a <= g_opacityThreshold)
  {
    color += (1.0 - color.a) * partialSegment(g_frontDensity, endDensity, min(f, 1.0));
  }
}

// Optional hooks this blend defines (blend_defaults.glsl supplies the others).
#define RAYMARCH_BLEND_DEFINES_BEGIN
#define RAYMARCH_BLEND_DEFINES_END
