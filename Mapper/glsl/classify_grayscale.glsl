// The lab's grayscale classification: colour and opacity both equal the density,
// (r, g, b, a) = (d, d, d, d).
#ifdef RAYMARCH_OPACITY_CORRECTED
uniform float in_opacityExponent; // r = SampleDistance / ScalarOpacityUnitDistance

// Opacity of one step, 1 - (1 - a)^r = -expm1(r * log1p(-a)). GLSL has neither expm1 nor
// log1p, and 1 - pow(1 - a, r) cancels for small a, so both use a series where it matters.
float stepOpacity(float a)
{
  a = clamp(a, 0.0, 1.0);
  float lnT = (a < 1e-3) ? -a * (1.0 + a * (0.5 + a / 3.0)) : log(max(1.0 - a, 1e-30));
  float x = in_opacityExponent * lnT;
  return (x > -1e-3) ? -x * (1.0 + x * (0.5 + x / 6.0)) : 1.0 - exp(x);
}
#endif

vec4 classify(float density)
{
  float d = clamp(density, 0.0, 1.0);
#ifdef RAYMARCH_OPACITY_CORRECTED
  return vec4(vec3(d), stepOpacity(d));
#else
  return vec4(d);
#endif
}
