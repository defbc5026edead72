// Front-to-back compositing of premultiplied colour, as VTK 9.1's composite blend:
//   C += (1 - A) a c,   A += (1 - A) a,
// where a is already the opacity of one step, a = 1 - (1 - alpha)^(ds / ds0). A transparent
// sample adds exactly zero (the table's colours are finite, clamped to [0, 1]); no branch,
// so that SIMD lanes never diverge here.
void composite(inout vec4 acc, vec4 src)
{
  acc += ((1.0 - acc.a) * src.a) * vec4(src.rgb, 1.0);
}
