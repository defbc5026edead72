// Composite blend, unshaded, with the property's gradient opacity: each sample's opacity
// is multiplied by the gradient-opacity function of its gradient magnitude
// (gradient_opacity.glsl) before it is composited, as in vtkGPUVolumeRayCastMapper 9.1.
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  vec4 src = classify(density);
  if (src.a > 0.0)
  {
    src.a *= gradientOpacity(computeGradientTextureAxes(posTC));
  }
  composite(color, src);
  return true;
}
