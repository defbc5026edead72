// Composite blend: every sample is classified and composited front to back.
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  composite(color, classify(density));
  return true;
}
