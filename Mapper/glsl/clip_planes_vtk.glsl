// VTK 9.1's clipping, reproduced step by step (vtkVolumeShaderComposer,
// AdjustSampleRangeForClipping) for vtkRayMarchVolumeMapper::SetVTKCompatible:
// the entry and the stop point are taken to world coordinates with VTK's unadjusted
// texture-to-dataset matrix (texture coordinates 0 and 1 read as the first and last
// points, not texel edges), moved along the true ray direction onto each plane that cuts
// them, and brought back; the samples then start from the moved entry, which can lie a
// little off the ray, and VTK counts the samples to the stop point by distance only.
//
// A brick moves the whole ray as one texture would (raymarch_fs.glsl's clipWholeRay): from
// the whole's entry, in the whole's box, with the whole's unadjusted matrix (in the brick's
// texture coordinates, vtkRayMarchRaySetup).
#define RAYMARCH_CLIP_MOVES_RAY
// VTK measures the samples to the stop point in its texture's coordinates: a brick's
// lengths in the whole's (its TC axes scaled by N / N_whole, in_wholeTCPerTC).
#ifdef RAYMARCH_BRICK
#define RAYMARCH_CLIP_BOX_MIN in_wholeBoxMinTC
#define RAYMARCH_CLIP_BOX_MAX in_wholeBoxMaxTC
uniform vec3 in_wholeTCPerTC;
#define RAYMARCH_VTK_TC_LENGTH(v) length((v)*in_wholeTCPerTC)
#else
#define RAYMARCH_VTK_TC_LENGTH(v) length(v)
#define RAYMARCH_CLIP_BOX_MIN in_boxMinTC
#define RAYMARCH_CLIP_BOX_MAX in_boxMaxTC
#endif
uniform vec4 in_clipOriginsWC[RAYMARCH_NUMBER_OF_PLANES]; // xyz: a point of the plane
uniform vec4 in_clipNormalsWC[RAYMARCH_NUMBER_OF_PLANES]; // xyz: unit normal, kept side
uniform mat4 in_vtkClipTCToWC;  // VTK's unadjusted texture -> world
uniform mat4 in_vtkClipWCToTC;  // its inverse
uniform mat3 in_tcToWCLinear;   // the true texture -> world, linear part (ray direction)

// Whether a point lies on the removed side of any plane, as VTK tests its gradient taps:
// taken to world coordinates with the same unadjusted matrix (clip_texToObjMat).
bool tapIsClipped(vec3 posTC)
{
  vec3 p = (in_vtkClipTCToWC * vec4(posTC, 1.0)).xyz;
  for (int i = 0; i < RAYMARCH_NUMBER_OF_PLANES; ++i)
  {
    if (dot(in_clipOriginsWC[i].xyz - p, in_clipNormalsWC[i].xyz) > 0.0)
    {
      return true;
    }
  }
  return false;
}

void clipRayInterval(inout float tEnter, inout float tExit, inout float tStop)
{
  vec3 entryTC = g_rayOriginTC + tEnter * g_rayDirTC;
  // VTK's stop: the opaque geometry's depth, or the far plane.
  vec3 stopTC = g_rayOriginTC + min(tStop, g_segmentLengthMC) * g_rayDirTC;
  vec3 start = (in_vtkClipTCToWC * vec4(entryTC, 1.0)).xyz;
  vec3 stop = (in_vtkClipTCToWC * vec4(stopTC, 1.0)).xyz;
  vec3 dirWC = normalize(in_tcToWCLinear * g_rayDirTC);
  bool startMoved = false;
  bool stopMoved = false;
  for (int i = 0; i < RAYMARCH_NUMBER_OF_PLANES; ++i)
  {
    vec3 o = in_clipOriginsWC[i].xyz;
    vec3 n = in_clipNormalsWC[i].xyz;
    float sd = dot(n, o - start);
    float ed = dot(n, o - stop);
    if (sd > 0.0 && ed > 0.0)
    {
      tStop = -1.0; // the whole segment is on the removed side
      return;
    }
    float rdn = dot(dirWC, n);
    if (rdn > 0.0 && sd > 0.0)
    {
      start += (sd / rdn) * dirWC;
      startMoved = true;
    }
    if (rdn <= 0.0 && ed > 0.0)
    {
      stop += (ed / rdn) * dirWC;
      stopMoved = true;
    }
  }
  vec3 movedEntryTC = startMoved ? (in_vtkClipWCToTC * vec4(start, 1.0)).xyz : entryTC;
  vec3 movedStopTC = stopMoved ? (in_vtkClipWCToTC * vec4(stop, 1.0)).xyz : stopTC;
  float offset = rayStartOffset() * in_sampleDistance;
  vec3 firstTC = movedEntryTC + offset * g_rayDirTC;
  if (any(greaterThan(firstTC, RAYMARCH_CLIP_BOX_MAX)) ||
    any(lessThan(firstTC, RAYMARCH_CLIP_BOX_MIN)))
  {
    tStop = -1.0; // VTK discards a ray whose first sample left the box
    return;
  }
  // Samples from the moved entry on, along the same direction; the box exit of that ray.
  g_rayOriginTC = movedEntryTC - tEnter * g_rayDirTC;
  float tBoxEnter;
  float tBoxExit;
  intersectSlabs(RAYMARCH_CLIP_BOX_MIN, RAYMARCH_CLIP_BOX_MAX, tBoxEnter, tBoxExit);
  if (tBoxEnter <= tBoxExit)
  {
    tExit = min(tExit, tBoxExit);
  }
  tStop = tEnter + offset +
    RAYMARCH_VTK_TC_LENGTH(movedStopTC - firstTC) / RAYMARCH_VTK_TC_LENGTH(g_rayDirTC);
}
