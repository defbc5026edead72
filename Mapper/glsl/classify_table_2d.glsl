// Classification by the property's 2D transfer function (vtkVolumeProperty TF_2D, VTK 9.1):
// colour and opacity at (density, gradient magnitude) from a 2D RGBA texture
// (vtkRayMarchTransferFunction2DTable), its alpha used as it is (VTK corrects no 2D opacity).
// The magnitude is VTK's, m = |grad s| s_mean / ((max - min) / 4) clamped to [0, 1]
// (vtkVolumeShaderComposer ComputeGradientDeclaration, as gradient_opacity.glsl):
// in_gradientMagnitudeScale = 4 s_mean N / (N - 1) per texture axis, 0 where VTK reads the
// table at m = 0 (DisableGradientOpacity).
uniform sampler2D in_transferFunction2D;
uniform vec3 in_gradientMagnitudeScale;

vec4 classify2D(float density, vec3 gradientTextureAxes)
{
  float m = clamp(length(gradientTextureAxes * in_gradientMagnitudeScale), 0.0, 1.0);
  return textureLod(in_transferFunction2D, vec2(density, m), 0.0);
}
