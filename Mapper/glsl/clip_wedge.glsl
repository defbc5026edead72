// The lab's two-plane wedge: a sample is removed only when it lies on the side opposite to
// the normal of both planes at once (dot(n, p) + w < 0 for both); everything else is kept.
// The lab cut a triangular region off the top of a volume this way.
uniform vec4 in_wedgePlanesTC[2];

bool sampleIsClipped(vec3 posTC)
{
  return dot(in_wedgePlanesTC[0].xyz, posTC) + in_wedgePlanesTC[0].w < 0.0 &&
    dot(in_wedgePlanesTC[1].xyz, posTC) + in_wedgePlanesTC[1].w < 0.0;
}
