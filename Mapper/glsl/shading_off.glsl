// The property's Shade is off: colours are used as classified (VTK: rgb unchanged).
vec3 shadeSample(vec3 color, vec3 posTC)
{
  return color;
}

void initShading()
{
}
