// Composite blend with a 2D transfer function (classify_table_2d.glsl): each sample
// classified at its density and gradient magnitude and composited front to back, as
// vtkGPUVolumeRayCastMapper 9.1's composite blend does under TF_2D; shaded
// (RAYMARCH_SHADING), its colour lit with the same gradient (VTK's computeColor of TF_2D:
// computeLighting of the 2D table's colour, not clamped), the property's gradient opacity
// unread.
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  vec3 gradient = computeGradientTextureAxes(posTC);
  vec4 src = classify2D(density, gradient);
#ifdef RAYMARCH_SHADING
  if (src.a > 0.0)
  {
    src.rgb = lightWithGradient(src.rgb, gradient, posTC);
  }
#endif
  composite(color, src);
  return true;
}
