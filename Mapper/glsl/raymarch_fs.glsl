//VTK::System::Dec
//RAYMARCH::Extensions
//VTK::Output::Dec
//RAYMARCH::Defines

// vtkRayMarch fragment shader skeleton: one ray per pixel, marched front to back through the
// volume's box in texture coordinates (TC). vtkRayMarchShaderComposer replaces each hook
// line below (RAYMARCH:: and a name) with one file of Mapper/glsl/, chosen by the feature set.
//
// The hooks' contract, in the order they are placed. Each file may use what the skeleton
// declares above the hooks (uniforms, g_* ray state, sampleDensity, intersectSlabsAlong
// (slabs.glsl, at the Slabs hook), intersectSlabs, intersectBox) and what the hooks before it
// define; nothing else.
//   Classify    vec4 classify(float density): colour and opacity of one step
//               (classify_table, classify_grayscale; empty with pre-integration); for 2 to
//               4 components instead vec4 sampleComponents(vec3 posTC) and the premultiplied
//               vec4 classifyComponents(vec4 densities) (classify_components); for TF_2D
//               vec4 classify2D(float density, vec3 gradient) (classify_table_2d).
//   Composite   void composite(inout vec4 acc, vec4 src): front-to-back "over"
//               (composite_corrected, composite_first_order; empty with pre-integration).
//   Jitter      float rayStartOffset(): the first sample's offset in steps, in [0, 1].
//   Clip        void clipRayInterval(inout tEnter, inout tExit, inout tStop).
//   ClipSample  bool sampleIsClipped(vec3 posTC): per-sample removal (the wedge, cropping).
//   Depth       float opaqueGeometryDistance(vec2 ndcXY); depth_opaque.glsl also defines
//               RAYMARCH_OPAQUE_DEPTH and float opaqueDepthAtFragment().
//   Shading     void initShading() and vec3 shadeSample(vec3 rgb, vec3 posTC); with shading
//               on, also the gradient's functions (gradient.glsl) and the lighting model's.
//   Hit         float refineHit(...) (isosurface blends only), void recordHit(float t) and
//               void finishRay(); hit_depth.glsl needs RAYMARCH_OPAQUE_DEPTH (Depth).
//   Coverage    void writeSampleCoverage(): the fragment's samples (multisampled frames);
//               with RAYMARCH_ENTRY_DEPTH also void writeEntryDepth(float tEnter).
//   Skip        with RAYMARCH_SKIP_EMPTY, int leapEmptyBlocks(i, tFirst, tLeapEnd): the next
//               sample index to take, at or after i, and int g_nextBlockLookup, the first
//               index that must call it again; int lastOccupiedSample(iFirst, tFirst,
//               tLeapEnd): the last index to take; RAYMARCH_SKIP_INTERIOR when the loop
//               leaps inside the ray too (skip_blocks.glsl; skip_none.glsl: nothing).
//   Blend       bool blendSample(t, posTC, density, firstSample, inout color): false ends
//               the ray; optional beginBlend, flushBlend, endBlend, each announced by
//               RAYMARCH_BLEND_DEFINES_BEGIN/_FLUSH/_END (blend_defaults.glsl, placed after
//               the blend, supplies the rest); a blend that defines RAYMARCH_LOOP_PAUSES
//               must define bool blendIsFull(), and the loop pauses to flush when it is;
//               one whose sample depends on the one before defines
//               RAYMARCH_BLEND_READS_PREVIOUS (a brick then primes it with that sample).
//
// Parametrisation: a ray is p(t) = g_rayOriginTC + t * g_rayDirTC, where g_rayOriginTC lies
// on the near plane and t is the distance from it in model coordinates (MC, the input's
// physical units), so that the step is exactly in_sampleDistance, as VTK's SampleDistance.

// Set up by vtkRayMarchRaySetup; every matrix is composed in double on the CPU.
uniform mat3 in_tcToMC;      // linear part of texture -> model coordinates (for lengths)
uniform vec3 in_boxMinTC;    // the box that holds the data: point data lie at texel centres,
uniform vec3 in_boxMaxTC;    // so the box is [0.5 / N, 1 - 0.5 / N] on each axis
uniform float in_sampleDistance;     // MC units
uniform int in_maximumNumberOfSamples;
uniform float in_opacityThreshold;   // early ray termination, 1 - 1/255 as VTK

uniform sampler3D in_volume;
uniform mat4 in_ndcToTC; // normalized device -> texture coordinates (raymarch_vs.glsl)

noperspective in vec2 v_ndcXY;  // this fragment's NDC x, y (raymarch_vs.glsl)
noperspective in vec4 v_nearTC; // in_ndcToTC * (x, y, -1, 1)
noperspective in vec4 v_farTC;  // in_ndcToTC * (x, y, +1, 1)
noperspective in vec4 v_capTC;  // in_ndcToTC * (x, y, in_nearCapNDC, 1)
uniform vec2 in_densityOffsetScale;  // density = (texel - offset) * scale, in [0, 1]
#ifdef RAYMARCH_PIECE
uniform vec3 in_wholeBoxMinTC; // the box of the whole data set this input is a piece of,
uniform vec3 in_wholeBoxMaxTC; // in this piece's TC
bool g_holdsWholeFirst; // this piece takes the whole ray's sample 0 past the whole's exit
vec3 g_wholeEntryTC;    // where the ray enters the whole box (its light vector's origin)
#endif
#ifdef RAYMARCH_BRICK
float g_wholeEnterT;    // where the whole ray starts, clipped, and ends (box, far plane)
float g_wholeExitT;
float g_latticeStartT;  // the whole ray's sample 0
int g_brickFirstIndex;  // the whole ray's index of this brick's first sample
bool g_rayEnded = false; // the blend or early termination ended the ray in this brick
#endif
#ifdef RAYMARCH_BRICK_READS_FRONT
uniform sampler2D in_frontImage; // the bricks in front, drawn into the target drawn into
#endif
float g_opacityThreshold; // the opacity this ray's own samples end it at

vec3 g_rayOriginTC;
vec3 g_rayDirTC;   // TC displacement per MC unit
vec3 g_entryTC;    // where the ray enters what is kept of the box
float g_tEnter;    // and its distance
float g_tFirst;    // the distance of the ray's first sample (sample index 0)
float g_segmentLengthMC; // from the near to the far plane

// Normalized density at a point: the scalar mapped to [0, 1] by the scalar range. The
// textures have no mipmaps, so every lookup reads level 0 explicitly (textureLod): no
// implicit derivatives, which are undefined inside the marching loop's non-uniform flow.
float sampleDensity(vec3 posTC)
{
  return (textureLod(in_volume, posTC, 0.0).r - in_densityOffsetScale.x) * in_densityOffsetScale.y;
}

//RAYMARCH::Slabs

// The same for this pixel's ray, p(t) = g_rayOriginTC + t * g_rayDirTC.
void intersectSlabs(vec3 lowTC, vec3 highTC, out float tEnter, out float tExit)
{
  intersectSlabsAlong(g_rayOriginTC, g_rayDirTC, lowTC, highTC, tEnter, tExit);
}

// The t interval where the ray is inside the box that holds the data.
bool intersectBox(out float tEnter, out float tExit)
{
  intersectSlabs(in_boxMinTC, in_boxMaxTC, tEnter, tExit);
  return tEnter <= tExit;
}

// Whether the ray ends before its sample i, at t = tFirst + i step: the sample lies past the
// box's exit (but sample 0 with RAYMARCH_FIRST_SAMPLE_ALWAYS), or the sample before it at or
// past tStop (main's comment gives VTK's reasons). Monotone in i: rounding never makes t
// decrease, so once true it stays true.
bool rayEndsBefore(int i, float tFirst, float tExit, float tStop)
{
  float t = tFirst + float(i) * in_sampleDistance;
#if defined(RAYMARCH_FIRST_SAMPLE_ALWAYS) && defined(RAYMARCH_PIECE)
  bool pastExit = t > tExit && (i > 0 || !g_holdsWholeFirst);
#elif defined(RAYMARCH_FIRST_SAMPLE_ALWAYS)
  bool pastExit = t > tExit && i > 0;
#else
  bool pastExit = t > tExit;
#endif
  return pastExit || t - in_sampleDistance >= tStop;
}

// The ray's samples as one count, the first i in [0, cap] where rayEndsBefore(i) (cap if
// none), so that the marching loop tests its bound alone and not the exit and the stop at
// every sample. The quotient's estimate is one off where it is an integer, where sample 0
// is taken past the exit, and by t's rounding (about 6e-8 t / step: under 1 while the step
// is over 1e-7 of t), so it is moved by up to two indices each way to the exact index with
// the same test. In steps, not loops: llvmpipe counts every pass of every loop of a
// fragment against its 65 535 (HardSampleLimit), and two loops here cost rays one sample
// under the cap their last sample (Stability.StepLength.RaysOneSampleUnder...). The
// quotient is clamped before it becomes an int (at a tiny step or with tStop at 3.4e38 it
// exceeds any int).
int raySampleCount(float tFirst, float tExit, float tStop, int cap)
{
  float tLast = min(tExit, tStop + in_sampleDistance);
  int n = int(clamp(floor((tLast - tFirst) / in_sampleDistance) + 1.0, 0.0, float(cap)));
  n -= (n > 0 && rayEndsBefore(n - 1, tFirst, tExit, tStop)) ? 1 : 0;
  n -= (n > 0 && rayEndsBefore(n - 1, tFirst, tExit, tStop)) ? 1 : 0;
  n += (n < cap && !rayEndsBefore(n, tFirst, tExit, tStop)) ? 1 : 0;
  n += (n < cap && !rayEndsBefore(n, tFirst, tExit, tStop)) ? 1 : 0;
  return n;
}

//RAYMARCH::Classify
//RAYMARCH::Composite
//RAYMARCH::Jitter
//RAYMARCH::Clip
//RAYMARCH::ClipSample
//RAYMARCH::Depth
//RAYMARCH::Shading
//RAYMARCH::Hit
//RAYMARCH::Coverage
//RAYMARCH::Skip
//RAYMARCH::Blend

// The distance along this pixel's ray to the near plane pushed in (VTK's cap, when the camera
// is inside the box; the near plane itself otherwise).
float nearCapDistance()
{
  return length(in_tcToMC * (v_capTC.xyz / v_capTC.w - g_rayOriginTC));
}

#ifdef RAYMARCH_PIECE
// The whole ray's interval in the whole data set's box, beyond the near cap and before the
// far plane; false when the ray misses that box.
bool intersectWholeBox(out float tEnter, out float tExit)
{
  intersectSlabs(in_wholeBoxMinTC, in_wholeBoxMaxTC, tEnter, tExit);
  bool hit = tEnter <= tExit;
  tEnter = max(tEnter, nearCapDistance());
  tExit = min(tExit, g_segmentLengthMC);
  return hit;
}

// A piece of a larger whole takes the samples the whole would take, where they fall in the
// piece: the whole's lattice tWhole + (offset + k) step, tWhole where the ray enters the
// whole box (beyond the near cap), k the first index at or past the piece's entry tEnter:
//   k = max(0, ceil((tEnter - tWhole - offset step) / step)).
float pieceFirstSample(float tEnter, float offset)
{
  float tWholeEnter;
  float tWholeExit;
#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_CLIP_MOVES_RAY)
  tWholeEnter = g_wholeEnterT; // clipWholeRay took them, moving the ray
  tWholeExit = g_wholeExitT;
#else
  intersectWholeBox(tWholeEnter, tWholeExit);
#ifdef RAYMARCH_BRICK
  // A brick of one volume: its lattice starts where the unbricked ray's does, at the whole
  // box's entry moved by the clipping planes (the same planes, in this brick's TC).
  float tUnusedStop = 1e30;
  clipRayInterval(tWholeEnter, tWholeExit, tUnusedStop);
  g_wholeEnterT = tWholeEnter;
  g_wholeExitT = tWholeExit;
#endif
#endif
  g_wholeEntryTC = g_rayOriginTC + tWholeEnter * g_rayDirTC;
  float tLattice = tWholeEnter + offset * in_sampleDistance;
  float k = max(0.0, ceil((tEnter - tLattice) / in_sampleDistance));
  // A whole ray shorter than its first step still takes sample 0 (RAYMARCH_FIRST_SAMPLE_ALWAYS),
  // read clamped to the whole box: it belongs to the one piece that holds that clamped point.
  vec3 clampedTC =
    clamp(g_rayOriginTC + tLattice * g_rayDirTC, in_wholeBoxMinTC, in_wholeBoxMaxTC);
  g_holdsWholeFirst = tLattice > tWholeExit && all(greaterThanEqual(clampedTC, in_boxMinTC)) &&
    all(lessThanEqual(clampedTC, in_boxMaxTC));
#ifdef RAYMARCH_BRICK
  g_latticeStartT = tLattice;
  g_brickFirstIndex = int(k);
#endif
  return tLattice + k * in_sampleDistance;
}
#endif

#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_FIRST_SAMPLE_ALWAYS)
// VTK's rule takes a whole ray's sample 0 even past the whole box's exit, read clamped to
// the box (RAYMARCH_FIRST_SAMPLE_ALWAYS): the brick holding that clamped point takes it,
// though the ray may not cross that brick (a ray grazing the box near a seam). Then its
// interval is empty at the whole's entry, where pieceFirstSample finds sample 0 its own.
bool holdsShortWholeRay(out float tEnter, out float tExit)
{
  float tWholeEnter;
  float tWholeExit;
  if (!intersectWholeBox(tWholeEnter, tWholeExit))
  {
    return false;
  }
  vec3 firstTC = clamp(g_rayOriginTC + (tWholeEnter + rayStartOffset() * in_sampleDistance) *
      g_rayDirTC,
    in_wholeBoxMinTC,
    in_wholeBoxMaxTC);
  tEnter = tWholeEnter;
  tExit = tWholeEnter;
  return all(greaterThanEqual(firstTC, in_boxMinTC)) && all(lessThanEqual(firstTC, in_boxMaxTC));
}
#endif

#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_CLIP_MOVES_RAY)
// VTK 9.1's plane placement moves the ray itself from where it enters (clip_planes_vtk.glsl):
// a brick moves the whole ray as one texture does, from the whole box's entry, then takes
// its own part [tEnter, tExit] of the moved ray. False when the ray misses either box.
bool clipWholeRay(out float tEnter, out float tExit, inout float tStop)
{
  float tWholeEnter;
  float tWholeExit;
  if (!intersectWholeBox(tWholeEnter, tWholeExit))
  {
    return false;
  }
  clipRayInterval(tWholeEnter, tWholeExit, tStop);
  g_wholeEnterT = tWholeEnter;
  g_wholeExitT = tWholeExit;
  if (!intersectBox(tEnter, tExit))
  {
    return false;
  }
  tEnter = max(tEnter, tWholeEnter);
  tExit = min(tExit, tWholeExit);
  return true;
}
#endif

void main()
{
  writeSampleCoverage(); // before any discard: every path that goes on has its mask
#ifdef RAYMARCH_BRICK_READS_FRONT
  // Bricks front to back, each drawn under those in front (vtkRayMarchVolumeMapper::
  // RenderBricks): the whole ray ends where the opacity in front a_f and this brick's own a
  // pass the threshold T, a_f + (1 - a_f) a > T, i.e. a > (T - a_f) / (1 - a_f); a ray
  // already ended in front takes nothing here. (Each fragment reads its own texel once.)
  float frontAlpha = texelFetch(in_frontImage, ivec2(gl_FragCoord.xy), 0).a;
  if (frontAlpha > in_opacityThreshold)
  {
    discard;
  }
  g_opacityThreshold = (in_opacityThreshold - frontAlpha) / (1.0 - frontAlpha);
#else
  g_opacityThreshold = in_opacityThreshold;
#endif
  // The pixel's ray: from the near plane (NDC z = -1) to the far plane (z = +1).
  vec2 ndcXY = v_ndcXY;
  g_rayOriginTC = v_nearTC.xyz / v_nearTC.w;
  vec3 segmentTC = v_farTC.xyz / v_farTC.w - g_rayOriginTC;
  float segmentLengthMC = length(in_tcToMC * segmentTC);
  g_segmentLengthMC = segmentLengthMC;
  g_rayDirTC = segmentTC / segmentLengthMC;

  float tEnter;
  float tExit;
#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_CLIP_MOVES_RAY)
  float tStop = opaqueGeometryDistance(ndcXY);
  if (!clipWholeRay(tEnter, tExit, tStop))
  {
    discard;
  }
#else
#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_FIRST_SAMPLE_ALWAYS)
  if (!intersectBox(tEnter, tExit) && !holdsShortWholeRay(tEnter, tExit))
#else
  if (!intersectBox(tEnter, tExit))
#endif
  {
    discard;
  }
  // Only what lies beyond the near plane is seen. When the camera is inside the box, VTK
  // starts the rays on the near plane pushed in by max(0.001 (far - near), 1.19e-4), a plane
  // of constant NDC depth in_nearCapNDC.
  tEnter = max(tEnter, nearCapDistance());
  tExit = min(tExit, segmentLengthMC);
#ifdef RAYMARCH_ENTRY_DEPTH
  writeEntryDepth(tEnter); // depth-tested against each sample (coverage_samples.glsl)
#endif

  // Opaque geometry and the clipping planes end the ray at tStop.
  float tStop = opaqueGeometryDistance(ndcXY);
  clipRayInterval(tEnter, tExit, tStop);
#endif
#ifdef RAYMARCH_BRICK
  // The whole ray's one sample past its stop (below) may lie in a brick behind the stop.
  if (tStop + in_sampleDistance < tEnter)
#else
  if (tStop < tEnter)
#endif
  {
    discard;
  }

  // Samples at tEnter + (offset + i) * step, i = 0, 1, ...; without jitter offset = 1:
  // the first sample lies one whole step inside, as in vtkGPUVolumeRayCastMapper. A sample
  // is taken while it is inside the box, and (as VTK counts its steps to the depth or clip
  // point) while the sample before it lies in front of tStop. With
  // RAYMARCH_FIRST_SAMPLE_ALWAYS (VTKCompatible) sample 0 is taken even past the box's exit,
  // as VTK 9.1 takes it before its loop first tests the exit: a ray that crosses less than
  // one step of the box still composites one sample (clamped to the box's edge texels).
  g_entryTC = g_rayOriginTC + tEnter * g_rayDirTC;
  g_tEnter = tEnter;
  float tEnd = min(tExit, tStop); // the ray's end, before skipping moves tExit
#ifdef RAYMARCH_PIECE
  float tFirst = pieceFirstSample(tEnter, rayStartOffset()); // and g_wholeEntryTC
#ifdef RAYMARCH_BRICK
  if (tStop < g_wholeEnterT)
  {
    discard; // the whole ray ends before it starts, as one texture's would
  }
#endif
  initShading();
#else
  initShading();
  float tFirst = tEnter + rayStartOffset() * in_sampleDistance;
#endif
  g_tFirst = tFirst;
  vec4 color = vec4(0.0);
  bool firstSample = true;
  int i = 0;
#ifdef RAYMARCH_BRICK
  // The blend sees the whole ray: its sample 0 and, in the brick that holds it, its entry.
  g_tFirst = g_latticeStartT;
  if (g_brickFirstIndex == 0)
  {
    g_tEnter = g_wholeEnterT;
    g_entryTC = g_rayOriginTC + g_wholeEnterT * g_rayDirTC;
  }
#endif
  beginBlend(tFirst);
#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_BLEND_READS_PREVIOUS)
  // The whole ray's sample before this brick's first (in the brick's overlap) primes a blend
  // that reads the sample before (RAYMARCH_BLEND_READS_PREVIOUS) as it left it there: the
  // density an isosurface crossing or a pre-integrated segment starts from. Its colour is the
  // brick in front's, not this one's.
  if (g_brickFirstIndex > 0)
  {
    float tPrime = tFirst - in_sampleDistance;
    vec3 primeTC = g_rayOriginTC + tPrime * g_rayDirTC;
    if (!sampleIsClipped(primeTC))
    {
      vec4 frontColour = vec4(0.0);
      blendSample(tPrime, primeTC, sampleDensity(primeTC), true, frontColour);
      firstSample = false;
    }
  }
#endif
#ifdef RAYMARCH_BRICK
  // The cap counts the whole ray's samples, the first g_brickFirstIndex taken in front.
  int sampleCap = in_maximumNumberOfSamples - g_brickFirstIndex;
#else
  int sampleCap = in_maximumNumberOfSamples;
#endif
#ifdef RAYMARCH_SKIP_EMPTY
  // The ray's bounds: its first and last samples in occupied blocks, found by leaping over
  // the empty blocks at its two ends (a few lookups a pixel, none in the loop).
  float tLeapEnd = min(tExit, tStop + in_sampleDistance); // no sample is taken beyond
  i = leapEmptyBlocks(0, tFirst, tLeapEnd);
  int sampleEnd = min(sampleCap, lastOccupiedSample(i, tFirst, tLeapEnd) + 1);
#else
  int sampleEnd = sampleCap;
#endif
  sampleEnd = min(sampleEnd, raySampleCount(tFirst, tExit, tStop, sampleCap));
  // The marching loop, in passes where the blend defines RAYMARCH_LOOP_PAUSES: a blend that
  // defers work (the isosurface's hits, shaded outside the loop, where their gradient taps
  // cost nothing to the samples that need none) asks for a pause when its buffer is full, is
  // flushed, and the loop goes on at the next sample. With RAYMARCH_SKIP_INTERIOR each pass
  // ends where the next lookup is due and the next begins with a leap over empty blocks: the
  // lookup stays outside the per-sample loop (llvmpipe runs both sides of a branch, so inside
  // it every sample paid for it). Other blends march in one pass, without the outer loop (on
  // llvmpipe it cost 0.2 ms a frame at 256 x 256, marching or not).
#if defined(RAYMARCH_LOOP_PAUSES) || defined(RAYMARCH_SKIP_INTERIOR)
  bool paused = true;
  while (paused)
  {
    paused = false;
#endif
#ifdef RAYMARCH_SKIP_INTERIOR
    // The pass ends at the next lookup (the loop's own bound) unless the ray ends first.
    int passEnd = min(sampleEnd, g_nextBlockLookup);
    paused = passEnd < sampleEnd;
#else
    int passEnd = sampleEnd;
#endif
    // Early ray termination is tested in the loop's bound, before each sample: no sample
    // follows the one that made the colour opaque, as VTK's test after each sample (tested
    // after it, llvmpipe paid for a second exit in every sample).
    for (; i < passEnd && !(color.a > g_opacityThreshold); ++i)
    {
      float t = tFirst + float(i) * in_sampleDistance;
      vec3 posTC = g_rayOriginTC + t * g_rayDirTC;
      if (sampleIsClipped(posTC))
      {
        firstSample = true; // clipped samples are skipped, and a crossing needs two samples
        continue;
      }
      if (!blendSample(t, posTC, sampleDensity(posTC), firstSample, color))
      {
#ifdef RAYMARCH_BRICK
        g_rayEnded = true;
#endif
#ifdef RAYMARCH_SKIP_INTERIOR
        paused = false;
#endif
        break;
      }
      firstSample = false;
#ifdef RAYMARCH_LOOP_PAUSES
      if (blendIsFull())
      {
        ++i;
        paused = true;
        break;
      }
#endif
    }
    // An opaque ray ends: no later pass, and a brick ends the whole ray.
    bool opaque = color.a > g_opacityThreshold;
#ifdef RAYMARCH_BRICK
    g_rayEnded = g_rayEnded || opaque;
#endif
#if defined(RAYMARCH_LOOP_PAUSES) || defined(RAYMARCH_SKIP_INTERIOR)
    paused = paused && !opaque;
#endif
    flushBlend(color);
#ifdef RAYMARCH_SKIP_INTERIOR
    i = paused ? leapEmptyBlocks(i, tFirst, tLeapEnd) : i;
#endif
#if defined(RAYMARCH_LOOP_PAUSES) || defined(RAYMARCH_SKIP_INTERIOR)
  }
#endif
#if defined(RAYMARCH_BRICK) && defined(RAYMARCH_BLEND_PARTIAL)
  // A projection's brick holds a part of the whole ray's extreme or sums: it writes that
  // part (blendPartial), which the bricks combine and vtkRayMarchBrickResolve classifies.
  color = blendPartial();
#elif defined(RAYMARCH_BRICK)
  // Only the brick that took the whole ray's last sample ends it, at the whole's end: the
  // next sample lies past the whole's exit or the stop, or the blend ended the ray here.
  float tNext = tFirst + float(i) * in_sampleDistance;
  if ((i > 0 || g_rayEnded) &&
    (g_rayEnded || i >= sampleCap || tNext > g_wholeExitT ||
      tNext - in_sampleDistance >= tStop))
  {
    endBlend(min(g_wholeExitT, tStop), color);
  }
#else
  endBlend(tEnd, color);
#endif
  finishRay();
  // Premultiplied colour, blended with (ONE, ONE_MINUS_SRC_ALPHA).
  gl_FragData[0] = color;
}
