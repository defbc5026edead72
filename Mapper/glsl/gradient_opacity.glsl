// Gradient opacity, as vtkGPUVolumeRayCastMapper 9.1 computes it (vtkVolumeShaderComposer,
// ComputeGradientDeclaration with gradient opacity): the central differences in scalar units
// over one cell, each axis divided by its spacing relative to the mean spacing s_mean, give
// the magnitude m = |grad s| s_mean / ((max - min) / 4), clamped to [0, 1], at which the
// property's gradient-opacity function is read (vtkRayMarchGradientOpacityTable). VTK's
// taps lie 1 / (N - 1) of the texture apart, N / (N - 1) spacings, and it divides by the
// spacing: in_gradientMagnitudeScale = 4 s_mean N / (N - 1) per texture axis, applied to
// the gradient along the texture axes in density per model unit.
uniform vec3 in_gradientMagnitudeScale;

float gradientMagnitude(vec3 gradientTextureAxes)
{
  return clamp(length(gradientTextureAxes * in_gradientMagnitudeScale), 0.0, 1.0);
}

#ifdef RAYMARCH_GRADIENT_OPACITY
uniform sampler1D in_gradientOpacity;

float gradientOpacity(vec3 gradientTextureAxes)
{
  return textureLod(in_gradientOpacity, gradientMagnitude(gradientTextureAxes), 0.0).r;
}
#endif

#ifdef RAYMARCH_LABEL_GRADIENT_OPACITY
// A label's gradient opacity (vtkVolumeProperty::SetLabelGradientOpacity): row `label` of
// the label map's table, read nearest at the same m (vtkRayMarchLabelMapTables).
uniform sampler2D in_labelMapGradientOpacity;

float labelGradientOpacity(vec3 gradientTextureAxes, float label)
{
  return textureLod(
    in_labelMapGradientOpacity, vec2(gradientMagnitude(gradientTextureAxes), label), 0.0)
    .r;
}
#endif
