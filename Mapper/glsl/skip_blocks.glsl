// Empty-space skipping (vtkRayMarchOccupancyGrid): samples that fall in a block whose
// densities the classification makes fully transparent are not taken. Samples stay on the
// lattice tFirst + i * step, so no sample that counts moves and the image is unchanged.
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

// Before marching: leap from the entry over the run of empty blocks to the first sample in
// an occupied block, and back from the exit to the last such sample. Done once per ray, so
// the loop between pays nothing per sample. A leap stops a thousandth of a step short of
// the block's face, so that rounding never leaps a sample that lies just past it; such a
// sample is then tested on its own.
void skipEmptyEnds(float tFirst, inout int firstIndex, inout float tExit)
{
  int first = firstIndex;
  int last = sampleIndexBefore(tExit, tFirst);
  while (first <= last)
  {
    vec3 block = blockOf(g_rayOriginTC + (tFirst + float(first) * in_sampleDistance) * g_rayDirTC);
    if (blockIsOccupied(block))
    {
      break;
    }
    float tBlockEnter, tBlockExit;
    blockInterval(block, tBlockEnter, tBlockExit);
    first = max(first + 1, sampleIndexAfter(tBlockExit - 1e-3 * in_sampleDistance, tFirst));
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
    last = min(last - 1, sampleIndexBefore(tBlockEnter + 1e-3 * in_sampleDistance, tFirst));
  }
  firstIndex = first;
  // The loop takes sample i while tFirst + i step <= tExit: end it half a step after the
  // last one kept (not on it, where rounding could drop it).
  tExit = min(tExit, tFirst + (float(last) + 0.5) * in_sampleDistance);
}
