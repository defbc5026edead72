// A sample's colour, shaded with its gradient along the texture axes (gradient.glsl): the
// headlight model (shade) or, with RAYMARCH_SCENE_LIGHTS, the renderer's lights.
vec3 shadeWithGradient(vec3 color, vec3 gradientTextureAxes, vec3 posTC)
{
#ifdef RAYMARCH_SCENE_LIGHTS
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
