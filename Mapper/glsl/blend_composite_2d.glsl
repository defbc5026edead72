// Composite blend with a 2D transfer function (classify_table_2d.glsl): each sample
// classified at its density and gradient magnitude and composited front to back, as
// vtkGPUVolumeRayCastMapper 9.1's composite blend does under TF_2D (unshaded).
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  composite(color, classify2D(density, computeGradientTextureAxes(posTC)));
  return true;
}
