// A sample's colour, shaded with its gradient along the texture axes (gradient.glsl): the
// headlight model (shade) or, with RAYMARCH_SCENE_LIGHTS, the renderer's lights; with
// RAYMARCH_NO_LIGHTS (no light on in the renderer) black, as VTK 9.1's LightComplexity 0,
// whose computeLighting adds no term at all (not even the ambient one).
vec3 shadeWithGradient(vec3 color, vec3 gradientTextureAxes, vec3 posTC)
{
#if defined(RAYMARCH_NO_LIGHTS)
  return vec3(0.0);
#elif defined(RAYMARCH_SCENE_LIGHTS)
  return shadeSceneLights(color, gradientTextureAxes, posTC);
#else
  return shade(color, surfaceNormal(in_textureAxesToMC * gradientTextureAxes));
#endif
}

// A sample's colour, shaded with the gradient at its position.
vec3 shadeSample(vec3 color, vec3 posTC)
{
  return shadeWithGradient(color, computeGradientTextureAxes(posTC), posTC);
}
