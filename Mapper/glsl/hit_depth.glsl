// The first isosurface hit writes its depth (vtkRayMarchVolumeMapper::RenderIsoSurfaceDepth),
// so later geometry and depth-based tools see the surface; where the ray hits nothing the
// depth that was there is kept. Needs the Depth hook's depth_opaque.glsl (the mapper turns
// OpaqueDepth on with RenderIsoSurfaceDepth), for opaqueDepthAtFragment().
#ifndef RAYMARCH_OPAQUE_DEPTH
#error hit_depth.glsl needs depth_opaque.glsl at the Depth hook
#endif
uniform mat4 in_tcToNDC;
float g_firstHitT = -1.0;

void recordHit(float t)
{
  if (g_firstHitT < 0.0)
  {
    g_firstHitT = t;
  }
}

void finishRay()
{
  if (g_firstHitT < 0.0)
  {
    gl_FragDepth = opaqueDepthAtFragment();
    return;
  }
  vec4 hitNDC = in_tcToNDC * vec4(g_rayOriginTC + g_firstHitT * g_rayDirTC, 1.0);
  gl_FragDepth = clamp(0.5 * hitNDC.z / hitNDC.w + 0.5, 0.0, 1.0);
}
