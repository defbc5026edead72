// Multisampled frames (VTK's default render window): the samples of this pixel whose rays
// miss the volume's box are left out of the fragment's coverage (gl_SampleMask), so that the
// box's edges are antialiased as vtkGPUVolumeRayCastMapper's rasterized box is. A sample's
// ray is built as the pixel's (raymarch_vs.glsl), at the sample's own window position.
uniform vec2 in_samplePositions[RAYMARCH_COVERAGE_SAMPLES]; // within the pixel, [0, 1)^2
uniform vec4 in_coverageViewport; // lower-left corner and size of the viewport, window pixels

bool sampleRayHitsBox(vec2 windowXY)
{
  vec2 ndcXY = (windowXY - in_coverageViewport.xy) / in_coverageViewport.zw * 2.0 - 1.0;
  vec4 nearTC = in_ndcToTC * vec4(ndcXY, -1.0, 1.0);
  vec4 farTC = in_ndcToTC * vec4(ndcXY, 1.0, 1.0);
  vec3 origin = nearTC.xyz / nearTC.w;
  vec3 dir = farTC.xyz / farTC.w - origin; // t in [0, 1] from the near to the far plane
  float tEnter;
  float tExit;
  intersectSlabsAlong(origin, dir, in_boxMinTC, in_boxMaxTC, tEnter, tExit);
  tEnter = max(tEnter, 0.0);
  tExit = min(tExit, 1.0);
  return tEnter <= tExit;
}

void writeSampleCoverage()
{
  vec2 pixel = floor(gl_FragCoord.xy);
  int mask = 0;
  for (int i = 0; i < RAYMARCH_COVERAGE_SAMPLES; ++i)
  {
    if (sampleRayHitsBox(pixel + in_samplePositions[i]))
    {
      mask |= 1 << i;
    }
  }
  gl_SampleMask[0] = mask;
}

#ifdef RAYMARCH_ENTRY_DEPTH
// VTK draws its box's front faces with the depth test on and depth writes off
// (vtkVolumeStateRAII): a sample that opaque geometry covers in front of the box keeps the
// geometry, the pixel's other samples get the volume. The fragment's depth is the window
// depth where this pixel's ray enters the box (or the pushed-in near plane); the renderer's
// depth function compares it with each sample's depth.
uniform mat4 in_tcToNDC;

void writeEntryDepth(float tEnter)
{
  vec4 entryNDC = in_tcToNDC * vec4(g_rayOriginTC + tEnter * g_rayDirTC, 1.0);
  gl_FragDepth = clamp(0.5 * entryNDC.z / entryNDC.w + 0.5, 0.0, 1.0);
}
#endif
