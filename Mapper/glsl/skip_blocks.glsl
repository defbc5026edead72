// Empty-space skipping (vtkRayMarchOccupancyGrid): samples that fall in blocks whose
// densities the classification makes fully transparent are not taken.
// The texture holds each block's Chebyshev distance d to the nearest occupied block (0:
// occupied), so the cube of blocks within d - 1 of an empty block along every axis is
// empty: the ray leaps to where it leaves that cube, one lookup per leap (Cohen and
// Sheffer 1994, proximity clouds, with the chessboard metric). Every ray is first cut to its
// bounds, its first and last samples in occupied blocks: leaps forward from its first sample
// and backward from its last (leapEmptyBlocks, lastOccupiedSample), a few lookups a pixel.
// With RAYMARCH_SKIP_INTERIOR (the composer defines it) the ray leaps inside too (the lungs,
// the air between the skin and the holder): in occupied blocks the loop marches a block's
// worth of samples, 16 at least, per pass (lookupPeriod) before it looks up again; the
// lookups are outside the per-sample loop (raymarch_fs.glsl). Samples stay on the lattice
// tFirst + i * step and each leap stops short of the cube's face, so no sample that counts
// is lost or moved and the image is unchanged.
// Voxel index x = posTC * N - 0.5; block b covers x in [b B, (b + 1) B).
#define RAYMARCH_SKIP_EMPTY
uniform sampler3D in_occupancy; // Chebyshev distance to an occupied block / 255 (R8)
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

// The same rounded down.
int sampleIndexBefore(float t, float tFirst)
{
  return int(
    clamp(floor((t - tFirst) / in_sampleDistance), -1.0, float(in_maximumNumberOfSamples)));
}

// The Chebyshev distance of the block that holds the sample at t, and the block.
float blockDistance(float t, out vec3 block)
{
  block = blockOf(g_rayOriginTC + t * g_rayDirTC);
  return floor(texelFetch(in_occupancy, ivec3(block), 0).r * 255.0 + 0.5);
}

// Where the ray enters and leaves the cube [block - r, block + r + 1) of empty blocks,
// r = d - 1, around a block at distance d.
void intersectEmptyCube(vec3 block, float d, out float tCubeEnter, out float tCubeExit)
{
  float r = d - 1.0;
  intersectSlabs(((block - r) * in_blockSize + 0.5) / in_volumeSize,
    ((block + r + 1.0) * in_blockSize + 0.5) / in_volumeSize, tCubeEnter, tCubeExit);
}

// How far short of a face a leap stops: a thousandth of a step, or more where t is large
// (about 8 float ulps of t), so that rounding in t, the face or the sample position never
// leaps a sample that lies just past the face; such a sample is looked up on its own. The
// blocks' ranges include a one-voxel apron on every side besides.
float leapMargin(float t)
{
  return max(1e-3 * in_sampleDistance, 1e-6 * abs(t));
}

// Samples between two lookups while the ray is in occupied blocks: about one block's worth,
// B voxels of the finest spacing over the step, and at least 16, the same for every ray
// (uniforms only). A pass costs about as much as a few samples, so at steps of a voxel or
// more (2 to 8 samples a block) a lookup per block cost more than it saved (trunk-ct at
// 2 voxels, 512^2: 1.97 x the time without skipping); there an empty run inside the volume
// is leapt from the first lookup that falls in it, every 16 samples.
int lookupPeriod()
{
  vec3 voxelMC = vec3(length(in_tcToMC[0]), length(in_tcToMC[1]), length(in_tcToMC[2])) /
    in_volumeSize;
  float voxel = min(min(voxelMC.x, voxelMC.y), voxelMC.z);
  return int(clamp(in_blockSize * voxel / in_sampleDistance, 16.0, 65536.0));
}

// From sample i, leap over empty blocks to the first sample (index returned) in an occupied
// block, and set g_nextBlockLookup to when the next lookup is due; or leap past tLeapEnd
// (the last sample the loop can take lies before it), and no lookup is due again. Each leap
// lands on a later sample (i + 1 at least), so the loop ends.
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
    vec3 block;
    float d = blockDistance(t, block);
    if (d == 0.0)
    {
      // The next lookup at the next multiple of the lookup period: neighbouring rays (SIMD
      // lanes on a CPU) march in step and pause together, none waits while another marches.
      g_nextBlockLookup = (i / lookupPeriod() + 1) * lookupPeriod();
      break;
    }
    float tCubeEnter, tCubeExit;
    intersectEmptyCube(block, d, tCubeEnter, tCubeExit);
    i = max(i + 1, sampleIndexAfter(tCubeExit - leapMargin(tCubeExit), tFirst));
  }
  return i;
}

// The ray's last sample in an occupied block, leaping backward from the last sample before
// tLeapEnd over the empty blocks at its far end; iFirst (leapEmptyBlocks' result) when none
// lies after it, so that the sample the loop would take first is still taken or refused by
// the loop itself (a ray's sample 0 past the box, RAYMARCH_FIRST_SAMPLE_ALWAYS). Each leap
// lands on an earlier sample and stops short of the cube's near face, as leapEmptyBlocks.
int lastOccupiedSample(int iFirst, float tFirst, float tLeapEnd)
{
  int i = min(sampleIndexBefore(tLeapEnd, tFirst), in_maximumNumberOfSamples - 1);
  while (i > iFirst)
  {
    vec3 block;
    float d = blockDistance(tFirst + float(i) * in_sampleDistance, block);
    if (d == 0.0)
    {
      break;
    }
    float tCubeEnter, tCubeExit;
    intersectEmptyCube(block, d, tCubeEnter, tCubeExit);
    i = min(i - 1, sampleIndexBefore(tCubeEnter + leapMargin(tCubeEnter), tFirst));
  }
  return max(i, iFirst);
}
