// A sample's colour, shaded with the gradient at its position.
vec3 shadeSample(vec3 color, vec3 posTC)
{
  return shade(color, surfaceNormal(computeGradient(posTC)));
}
