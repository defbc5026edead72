// Shading with the gradient at the sample. The headlight sits at the camera; as in VTK, the
// light (= view = half) vector is taken once per ray, from its entry point to the camera.
uniform vec3 in_cameraPositionTC;
vec3 g_lightDirMC;

void initShading()
{
#ifdef RAYMARCH_PIECE
  // A piece lights its samples as the whole would: from the whole ray's entry.
  vec3 toCameraMC = in_tcToMC * (in_cameraPositionTC - g_wholeEntryTC);
#else
  vec3 toCameraMC = in_tcToMC * (in_cameraPositionTC - g_entryTC);
#endif
  float len = length(toCameraMC);
  g_lightDirMC = len > 0.0 ? toCameraMC / len : -normalize(in_tcToMC * g_rayDirTC);
}
