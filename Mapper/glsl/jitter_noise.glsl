// Jitter: the first sample lies a random fraction of a step inside the box, the fraction read
// from a tiling noise texture at this pixel (VTK: noise(gl_FragCoord.xy / noiseSize) * step),
// rotated by in_jitterRotation (Cranley-Patterson rotation, fract(noise + r)) so that frames
// with different r average towards the integral.
uniform sampler2D in_noiseTexture;
uniform vec2 in_noiseSize;
uniform float in_jitterRotation;

float rayStartOffset()
{
  float noise = texture(in_noiseTexture, gl_FragCoord.xy / in_noiseSize).r;
  // Unrotated, the noise as it is (VTK's Perlin noise reaches 1: a whole step, as VTK).
  return in_jitterRotation == 0.0 ? noise : fract(noise + in_jitterRotation);
}
