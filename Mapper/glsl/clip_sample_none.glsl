// No per-sample clipping.
bool sampleIsClipped(vec3 posTC)
{
  return false;
}
