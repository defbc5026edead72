// Composite blend of 2 to 4 components: every sample classified by its components
// (classify_components.glsl, premultiplied) and composited front to back as VTK 9.1 does,
//   C += (1 - A) src.
// Shaded (RAYMARCH_SHADING), as VTK 9.1's computeColor lights them: each independent
// component's colour with its own gradient, the dependent components' one colour with the
// first component's gradient (VTK's computeLighting(..., 0, ...)), before they combine.
#ifdef RAYMARCH_SHADING
// The components' gradients along the texture axes, by gradient.glsl's central differences
// (its steps), the six taps read once for all four channels; each component's own scale
// (> 0) leaves its direction as it is and is left out.
void componentGradients(vec3 posTC, out vec3 g[4])
{
  vec3 dx = vec3(in_gradientStepTC.x, 0.0, 0.0);
  vec3 dy = vec3(0.0, in_gradientStepTC.y, 0.0);
  vec3 dz = vec3(0.0, 0.0, in_gradientStepTC.z);
  vec4 gx = textureLod(in_volume, posTC + dx, 0.0) - textureLod(in_volume, posTC - dx, 0.0);
  vec4 gy = textureLod(in_volume, posTC + dy, 0.0) - textureLod(in_volume, posTC - dy, 0.0);
  vec4 gz = textureLod(in_volume, posTC + dz, 0.0) - textureLod(in_volume, posTC - dz, 0.0);
  vec3 inverseStep = 1.0 / (2.0 * in_gradientStepMC);
  for (int i = 0; i < 4; ++i)
  {
    g[i] = vec3(gx[i], gy[i], gz[i]) * inverseStep;
  }
}
#endif

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  vec4 d = sampleComponents(posTC);
#ifdef RAYMARCH_SHADING
  vec4 c[4];
  classifyEachComponent(d, c);
  // A sample no component makes visible adds nothing: no gradient for it (as the one
  // component's shaded blend).
  if (max(max(c[0].a, c[1].a), max(c[2].a, c[3].a)) > 0.0)
  {
    vec3 g[4];
    componentGradients(posTC, g);
#ifdef RAYMARCH_COMPONENTS_INDEPENDENT
    for (int i = 0; i < RAYMARCH_COMPONENTS; ++i)
    {
      c[i].rgb = shadeWithGradient(c[i].rgb, g[i], posTC);
    }
#else
    c[0].rgb = shadeWithGradient(c[0].rgb, g[0], posTC);
#endif
  }
  color += (1.0 - color.a) * combineComponents(c);
#else
  color += (1.0 - color.a) * classifyComponents(d);
#endif
  return true;
}
