// The lab's first-order compositing (the forward Euler step of the emission-absorption
// integral; Max 1995, "Optical models for direct volume rendering"):
//   C += ds (1 - A) c_premultiplied,   A += ds (1 - A) alpha,
// with ds = SampleDistance / ScalarOpacityUnitDistance (in_opacityExponent). The per-sample
// weight ds * alpha is clamped to 1, so transmittance never goes negative and no channel
// exceeds 1 at any step.
uniform float in_opacityExponent; // ds, as classify_grayscale's r (never both in one shader)

void composite(inout vec4 acc, vec4 src)
{
  float w = min(in_opacityExponent * src.a, 1.0);
  acc += (1.0 - acc.a) * w * vec4(src.rgb, 1.0);
}
