// Opaque geometry stops the rays: the depth buffer, copied before the volume is drawn, gives
// the NDC depth of the nearest surface; unprojected, it is a point on this pixel's ray.
uniform sampler2D in_opaqueDepth;
uniform vec4 in_viewport; // lower-left corner and size of the viewport, window pixels
// The viewport the fragments lie in: in_viewport, or a reduced one (ImageSampleDistance),
// whose pixel centres are mapped to the full-resolution pixel under them.
uniform vec4 in_fragmentViewport;

#define RAYMARCH_OPAQUE_DEPTH // opaqueDepthAtFragment() is defined (hit_depth.glsl uses it)

// The window-space depth [0, 1] of the opaque geometry at this fragment (1: none).
float opaqueDepthAtFragment()
{
  vec2 pixel = (gl_FragCoord.xy - in_fragmentViewport.xy) * (in_viewport.zw / in_fragmentViewport.zw);
  return texelFetch(in_opaqueDepth, ivec2(pixel), 0).r;
}

float opaqueGeometryDistance(vec2 ndcXY)
{
  float depth = opaqueDepthAtFragment();
  if (depth >= 1.0)
  {
    return 3.4e38; // nothing drawn at this pixel
  }
  vec4 surfaceTC = in_ndcToTC * vec4(ndcXY, 2.0 * depth - 1.0, 1.0);
  return length(in_tcToMC * (surfaceTC.xyz / surfaceTC.w - g_rayOriginTC));
}
