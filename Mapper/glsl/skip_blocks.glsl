// Empty-space skipping (vtkRayMarchOccupancyGrid): samples that fall in blocks whose
// densities the classification makes fully transparent are not taken, wherever the blocks
// lie along the ray (its ends, the lungs, the air between the skin and the holder).
// The texture holds each block's Chebyshev distance to the nearest occupied block (R, 0:
// occupied) and to the nearest empty one (G), so the cube of blocks within R - 1 of an empty
// block along every axis is empty, and the cube within G - 1 of an occupied one is
// occupied: the ray leaps to where it leaves the first, or marches every sample up to where
// it leaves the second, before the next lookup (Cohen and Sheffer 1994, proximity clouds,
// with the chessboard metric). One lookup per cube, one integer comparison per sample.
// Samples stay on the lattice tFirst + i * step and each leap stops short of the cube's
// face, so no sample that counts is lost or moved and the image is
// unchanged. Voxel index x = posTC * N - 0.5; block b covers x in [b B, (b + 1) B).
#define RAYMARCH_SKIP_EMPTY
uniform sampler3D in_occupancy; // Chebyshev distances / 255: to occupied, to empty (RG8)
uniform vec3 in_volumeSize;     // N per axis
uniform float in_blockSize;     // B voxels

int g_nextBlockLookup = 0; // the first sample index that needs a lookup again

vec3 blockOf(vec3 posTC)
{
  vec3 blocks = vec3(textureSize(in_occupancy, 0));
  return clamp(floor((posTC * in_volumeSize - 0.5) / in_blockSize), vec3(0.0), blocks - 1.0);
}

// The sample index at a distance t along the ray, rounded up, kept within
// [-1, in_maximumNumberOfSamples] (no sample beyond that is taken) before it becomes an int:
// at a tiny step the quotient can exceed any int.
int sampleIndexAfter(float t, float tFirst)
{
  return int(clamp(ceil((t - tFirst) / in_sampleDistance), -1.0, float(in_maximumNumberOfSamples)));
}

// How far short of a face a leap stops: a thousandth of a step, or more where t is large
// (about 8 float ulps of t), so that rounding in t, the face or the sample position never
// leaps a sample that lies just past the face; such a sample is looked up on its own. The
// blocks' ranges include a one-voxel apron on every side besides.
float leapMargin(float t)
{
  return max(1e-3 * in_sampleDistance, 1e-6 * abs(t));
}

// From sample i, leap over empty blocks to the first sample (index returned) in an occupied
// block, and set g_nextBlockLookup to the first sample past the cube of occupied blocks
// around it; or leap past tLeapEnd (the last sample the loop can take lies before it), and
// no lookup is due again. Each leap lands on a later sample (i + 1 at least), so the loop
// ends.
int leapEmptyBlocks(int i, float tFirst, float tLeapEnd)
{
  g_nextBlockLookup = in_maximumNumberOfSamples;
  while (i < in_maximumNumberOfSamples)
  {
    float t = tFirst + float(i) * in_sampleDistance;
    if (t > tLeapEnd)
    {
      break;
    }
    vec3 block = blockOf(g_rayOriginTC + t * g_rayDirTC);
    vec2 d = floor(texelFetch(in_occupancy, ivec3(block), 0).rg * 255.0 + 0.5);
    // The cube [block - r, block + r + 1) of empty (d.x > 0) or occupied blocks, r its
    // distance minus one, and where the ray leaves it.
    float r = max((d.x > 0.0 ? d.x : d.y) - 1.0, 0.0);
    float tCubeEnter, tCubeExit;
    intersectSlabs(((block - r) * in_blockSize + 0.5) / in_volumeSize,
      ((block + r + 1.0) * in_blockSize + 0.5) / in_volumeSize, tCubeEnter, tCubeExit);
    if (d.x == 0.0)
    {
      g_nextBlockLookup = max(i + 1, sampleIndexAfter(tCubeExit, tFirst));
      break;
    }
    i = max(i + 1, sampleIndexAfter(tCubeExit - leapMargin(tCubeExit), tFirst));
  }
  return i;
}
