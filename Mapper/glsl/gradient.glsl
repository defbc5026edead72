// Gradients by central differences (second-order accurate, error O(h^2)):
//   df/dx_a = (f(p + h e_a) - f(p - h e_a)) / (2 h),
// with h = GradientStep voxels along each texture axis, a voxel being one cell of the point
// lattice as in VTK (1 / (N - 1) of the texture along an axis of N points):
// in_gradientStepTC = h / (N - 1) per axis and in_gradientStepMC its length in model units,
// so the gradient is in density per model unit along the texture axes; in_textureAxesToMC
// turns it into model coordinates (the image's direction matrix).
uniform vec3 in_gradientStepTC;
uniform vec3 in_gradientStepMC;
uniform mat3 in_textureAxesToMC;

#ifdef RAYMARCH_CLIPPED_VOXEL_INTENSITY
// vtkVolumeProperty::UseClippedVoxelIntensity (VTK 9.1, vtkVolumeShaderComposer's
// ComputeGradient): a tap on the removed side of a clipping plane reads the property's
// ClippedVoxelIntensity instead of the data, so the cut face is lit as a surface.
uniform float in_clippedDensity; // (ClippedVoxelIntensity - min) / (max - min), clamped to 1e30

float gradientTap(vec3 posTC)
{
  return tapIsClipped(posTC) ? in_clippedDensity : sampleDensity(posTC);
}
#else
float gradientTap(vec3 posTC)
{
  return sampleDensity(posTC);
}
#endif

#ifdef RAYMARCH_PRECOMPUTED_GRADIENTS
// The same central differences taken at the grid points (vtkRayMarchGradientTexture),
// interpolated trilinearly: one lookup instead of six taps.
uniform sampler3D in_gradients;

vec3 computeGradientTextureAxes(vec3 posTC)
{
  return textureLod(in_gradients, posTC, 0.0).xyz;
}
#else
// The gradient along the texture axes (density per model unit).
vec3 computeGradientTextureAxes(vec3 posTC)
{
  vec3 g;
  vec3 dx = vec3(in_gradientStepTC.x, 0.0, 0.0);
  vec3 dy = vec3(0.0, in_gradientStepTC.y, 0.0);
  vec3 dz = vec3(0.0, 0.0, in_gradientStepTC.z);
  g.x = gradientTap(posTC + dx) - gradientTap(posTC - dx);
  g.y = gradientTap(posTC + dy) - gradientTap(posTC - dy);
  g.z = gradientTap(posTC + dz) - gradientTap(posTC - dz);
  return g / (2.0 * in_gradientStepMC);
}
#endif

// The gradient in model coordinates.
vec3 computeGradient(vec3 posTC)
{
  return in_textureAxesToMC * computeGradientTextureAxes(posTC);
}

// The unit normal facing the viewer, or vec3(0) where the gradient vanishes (never NaN:
// a zero gradient is not normalized).
vec3 surfaceNormal(vec3 gradient)
{
  float len = length(gradient);
  return len > 1e-20 ? -gradient / len : vec3(0.0);
}
