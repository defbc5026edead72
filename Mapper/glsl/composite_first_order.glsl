// The lab's first-order compositing (accuracy-notes: "first order"):
//   C += ds (1 - A) c_premultiplied,   A += ds (1 - A) alpha,
// with ds = SampleDistance / ScalarOpacityUnitDistance. The per-sample weight ds * alpha is
// clamped to 1, so transmittance never goes negative and no channel exceeds 1 at any step.
uniform float in_stepLength;

void composite(inout vec4 acc, vec4 src)
{
  float w = min(in_stepLength * src.a, 1.0);
  acc += (1.0 - acc.a) * w * vec4(src.rgb, 1.0);
}
