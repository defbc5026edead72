// Gradient opacity, as vtkGPUVolumeRayCastMapper 9.1 computes it (vtkVolumeShaderComposer,
// ComputeGradientDeclaration with gradient opacity): the central differences in scalar units
// over one cell, each axis divided by its spacing relative to the mean spacing s_mean, give
// the magnitude m = |grad s| s_mean / ((max - min) / 4), clamped to [0, 1], at which the
// property's gradient-opacity function is read (vtkRayMarchGradientOpacityTable). VTK's
// taps lie 1 / (N - 1) of the texture apart, N / (N - 1) spacings, and it divides by the
// spacing: in_gradientMagnitudeScale = 4 s_mean N / (N - 1) per texture axis, applied to
// the gradient along the texture axes in density per model unit.
uniform sampler1D in_gradientOpacity;
uniform vec3 in_gradientMagnitudeScale;

float gradientOpacity(vec3 gradientTextureAxes)
{
  float m = clamp(length(gradientTextureAxes * in_gradientMagnitudeScale), 0.0, 1.0);
  return textureLod(in_gradientOpacity, m, 0.0).r;
}
