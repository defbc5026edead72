// Composite blend: every sample is classified and composited front to back.
bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  composite(color, classify(density));
  return true;
}

// Every sample is composited as it comes: nothing is deferred.
bool blendIsFull()
{
  return false;
}

void flushBlend(inout vec4 color)
{
}

// Nothing to do before the first sample or after the last for this blend.
void beginBlend(float tFirst)
{
}

void endBlend(float tEnd, inout vec4 color)
{
}
