// A sample's colour lit with its gradient along the texture axes (gradient.glsl), VTK 9.1's
// computeLighting: the headlight model (shade) or, with RAYMARCH_SCENE_LIGHTS, the renderer's
// lights; with RAYMARCH_NO_LIGHTS (no light on in the renderer) black, as VTK's
// LightComplexity 0, whose computeLighting adds no term at all (not even the ambient one).
// Not clamped: where ambient + diffuse + specular exceed 1 a sample can be brighter than
// white, and VTK composites it so under TF_2D and for a label-map label's colour.
vec3 lightWithGradient(vec3 color, vec3 gradientTextureAxes, vec3 posTC)
{
#if defined(RAYMARCH_NO_LIGHTS)
  return vec3(0.0);
#elif defined(RAYMARCH_SCENE_LIGHTS)
  return shadeSceneLights(color, gradientTextureAxes, posTC);
#else
  return shade(color, surfaceNormal(in_textureAxesToMC * gradientTextureAxes));
#endif
}

// The same clamped to [0, 1], as VTK 9.1's computeColor returns it for the 1D table and for
// components (vtkVolumeShaderComposer: clamp(computeLighting(...), 0.0, 1.0)).
vec3 shadeWithGradient(vec3 color, vec3 gradientTextureAxes, vec3 posTC)
{
  return clamp(lightWithGradient(color, gradientTextureAxes, posTC), 0.0, 1.0);
}

// A sample's colour, shaded with the gradient at its position.
vec3 shadeSample(vec3 color, vec3 posTC)
{
  return shadeWithGradient(color, computeGradientTextureAxes(posTC), posTC);
}
