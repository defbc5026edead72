// Composite blend with the property's shading on (VTK: computeColor lights every sample
// with opacity > 0 before it is composited); with RAYMARCH_GRADIENT_OPACITY the same
// gradient also scales the opacity by the gradient-opacity function.
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  vec4 src = classify(density);
  if (src.a > 0.0)
  {
    vec3 gradient = computeGradientTextureAxes(posTC);
#ifdef RAYMARCH_GRADIENT_OPACITY
    src.a *= gradientOpacity(gradient);
#endif
    src.rgb = shadeWithGradient(src.rgb, gradient, posTC);
  }
  composite(color, src);
  return true;
}
