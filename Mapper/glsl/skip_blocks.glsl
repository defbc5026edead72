// Empty-space skipping (vtkRayMarchOccupancyGrid): when the sample falls in a block whose
// densities the classification makes fully transparent, jump to the first sample index past
// that block. Samples stay on the lattice tFirst + i * step, so no sample that counts moves.
// Voxel index x = posTC * N - 0.5; block b covers x in [b B, (b + 1) B).
uniform sampler3D in_occupancy;
uniform vec3 in_volumeSize;  // N per axis
uniform float in_blockSize;  // B voxels
vec3 g_occupiedBlock = vec3(-1.0); // the last block found occupied: no fetch while inside it

int skipEmptySpace(int index, vec3 posTC, float tFirst)
{
  vec3 blocks = vec3(textureSize(in_occupancy, 0));
  vec3 block = clamp(floor((posTC * in_volumeSize - 0.5) / in_blockSize), vec3(0.0), blocks - 1.0);
  if (block == g_occupiedBlock)
  {
    return index;
  }
  if (texelFetch(in_occupancy, ivec3(block), 0).r > 0.0)
  {
    g_occupiedBlock = block;
    return index;
  }
  // Where the ray leaves this block's box (in TC), by the slab test.
  vec3 lowTC = (block * in_blockSize + 0.5) / in_volumeSize;
  vec3 highTC = ((block + 1.0) * in_blockSize + 0.5) / in_volumeSize;
  vec3 dir = g_rayDirTC;
  vec3 safeDir = mix(dir, sign(dir + 1e-30) * 1e-30, lessThan(abs(dir), vec3(1e-30)));
  vec3 tExits = (mix(lowTC, highTC, greaterThan(dir, vec3(0.0))) - g_rayOriginTC) / safeDir;
  float tLeave = min(min(tExits.x, tExits.y), tExits.z);
  return max(index + 1, int(ceil((tLeave - tFirst) / in_sampleDistance)));
}
