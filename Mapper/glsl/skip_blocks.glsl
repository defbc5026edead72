// Empty-space skipping (vtkRayMarchOccupancyGrid): at the two ends of a ray, samples that
// fall in blocks whose densities the classification makes fully transparent are not taken.
// Samples stay on the lattice tFirst + i * step and each leap stops short of the block's
// face, so no sample that counts is lost or moved and the image is unchanged.
// Voxel index x = posTC * N - 0.5; block b covers x in [b B, (b + 1) B).
uniform sampler3D in_occupancy;
uniform vec3 in_volumeSize;  // N per axis
uniform float in_blockSize;  // B voxels

vec3 blockOf(vec3 posTC)
{
  vec3 blocks = vec3(textureSize(in_occupancy, 0));
  return clamp(floor((posTC * in_volumeSize - 0.5) / in_blockSize), vec3(0.0), blocks - 1.0);
}

// The sample index at a distance t along the ray, rounded down or up, kept within
// [-1, in_maximumNumberOfSamples] (no sample beyond that is taken) before it becomes an int:
// at a tiny step the quotient can exceed any int.
int sampleIndexBefore(float t, float tFirst)
{
  return int(clamp(floor((t - tFirst) / in_sampleDistance), -1.0, float(in_maximumNumberOfSamples)));
}

int sampleIndexAfter(float t, float tFirst)
{
  return int(clamp(ceil((t - tFirst) / in_sampleDistance), -1.0, float(in_maximumNumberOfSamples)));
}

bool blockIsOccupied(vec3 block)
{
  return texelFetch(in_occupancy, ivec3(block), 0).r > 0.0;
}

// Where the ray enters (tBlockEnter) and leaves (tBlockExit) a block's box.
void blockInterval(vec3 block, out float tBlockEnter, out float tBlockExit)
{
  vec3 lowTC = (block * in_blockSize + 0.5) / in_volumeSize;
  vec3 highTC = ((block + 1.0) * in_blockSize + 0.5) / in_volumeSize;
  intersectSlabs(lowTC, highTC, tBlockEnter, tBlockExit);
}

// How far short of a block's face a leap stops: a thousandth of a step, or more where t is
// large (about 8 float ulps of t), so that rounding in t, the face or the sample position
// never leaps a sample that lies just past the face; such a sample is tested on its own.
// The blocks' ranges include a one-voxel apron on every side besides.
float leapMargin(float t)
{
  return max(1e-3 * in_sampleDistance, 1e-6 * abs(t));
}

// Before marching: leap from the entry over the run of empty blocks to the first sample in
// an occupied block, and back from the exit to the last such sample. Done once per ray, so
// the loop between pays nothing per sample.
void skipEmptyEnds(float tFirst, inout int firstIndex, inout float tExit)
{
  int first = firstIndex;
  // The last sample the loop would take, by the loop's own test (t <= tExit).
  int last = sampleIndexBefore(tExit, tFirst);
  if (tFirst + float(last + 1) * in_sampleDistance <= tExit)
  {
    ++last;
  }
  int lastOfRay = last;
  while (first <= last)
  {
    vec3 block = blockOf(g_rayOriginTC + (tFirst + float(first) * in_sampleDistance) * g_rayDirTC);
    if (blockIsOccupied(block))
    {
      break;
    }
    float tBlockEnter, tBlockExit;
    blockInterval(block, tBlockEnter, tBlockExit);
    first = max(first + 1, sampleIndexAfter(tBlockExit - leapMargin(tBlockExit), tFirst));
  }
  while (last >= first)
  {
    vec3 block = blockOf(g_rayOriginTC + (tFirst + float(last) * in_sampleDistance) * g_rayDirTC);
    if (blockIsOccupied(block))
    {
      break;
    }
    float tBlockEnter, tBlockExit;
    blockInterval(block, tBlockEnter, tBlockExit);
    last = min(last - 1, sampleIndexBefore(tBlockEnter + leapMargin(tBlockEnter), tFirst));
  }
  firstIndex = first;
  // Only when samples at the end were leapt: end the ray half a step after the last one
  // kept, between two samples, so that rounding in the loop's test cannot drop that one.
  if (last < lastOfRay)
  {
    tExit = min(tExit, tFirst + (float(last) + 0.5) * in_sampleDistance);
  }
}
