// Composite blend with the property's shading on (VTK: computeColor lights every sample
// with opacity > 0 before it is composited).
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  vec4 src = classify(density);
  if (src.a > 0.0)
  {
    src.rgb = shadeSample(src.rgb, posTC);
  }
  composite(color, src);
  return true;
}
