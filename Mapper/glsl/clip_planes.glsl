// VTK's clipping planes: keep what lies on the side each normal points to, for every plane.
// Each plane is (n, w) in texture coordinates, kept where dot(n, p) + w >= 0. Along the ray,
// dot(n, p(t)) + w = dist + rate * t, so each plane moves one end of [tEnter, tStop].
uniform vec4 in_clippingPlanesTC[RAYMARCH_NUMBER_OF_PLANES];

// Whether a point lies on the removed side of any plane (UseClippedVoxelIntensity's taps).
bool tapIsClipped(vec3 posTC)
{
  for (int i = 0; i < RAYMARCH_NUMBER_OF_PLANES; ++i)
  {
    if (dot(in_clippingPlanesTC[i].xyz, posTC) + in_clippingPlanesTC[i].w < 0.0)
    {
      return true;
    }
  }
  return false;
}

void clipRayInterval(inout float tEnter, inout float tExit, inout float tStop)
{
  for (int i = 0; i < RAYMARCH_NUMBER_OF_PLANES; ++i)
  {
    vec4 plane = in_clippingPlanesTC[i];
    float dist = dot(plane.xyz, g_rayOriginTC) + plane.w;
    float rate = dot(plane.xyz, g_rayDirTC);
    if (rate > 0.0)
    {
      tEnter = max(tEnter, -dist / rate);
    }
    else if (rate < 0.0)
    {
      tStop = min(tStop, -dist / rate);
    }
    else if (dist < 0.0)
    {
      tStop = -1.0; // parallel to the plane, on the removed side
    }
  }
}
