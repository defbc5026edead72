// Jitter: the first sample lies a random fraction of a step inside the box, the fraction read
// from a tiling noise texture at this pixel (VTK: noise(gl_FragCoord.xy / noiseSize) * step).
uniform sampler2D in_noiseTexture;
uniform vec2 in_noiseSize;

float rayStartOffset()
{
  return texture(in_noiseTexture, gl_FragCoord.xy / in_noiseSize).r;
}
