// vtkVolumeMapper's cropping, as vtkGPUVolumeRayCastMapper 9.1 tests it per sample
// (vtkVolumeShaderComposer, CroppingImplementation): two planes per axis split the volume
// into 27 regions, numbered r = x + 3 (y - 1) + 9 (z - 1) with x, y, z = 1, 2, 3 below,
// between and above the planes (p < low: 1; low <= p < high: 2; p >= high: 3); a sample in
// a region whose bit r - 1 of CroppingRegionFlags is 0 is skipped.
uniform vec3 in_cropLowTC;  // the lower plane of each axis, in texture coordinates
uniform vec3 in_cropHighTC; // the upper one
uniform int in_cropFlags;   // CroppingRegionFlags

int cropRegionCoord(float p, float low, float high)
{
  return p < low ? 1 : (p < high ? 2 : 3);
}

bool sampleIsClipped(vec3 posTC)
{
  int region = cropRegionCoord(posTC.x, in_cropLowTC.x, in_cropHighTC.x) +
    3 * (cropRegionCoord(posTC.y, in_cropLowTC.y, in_cropHighTC.y) - 1) +
    9 * (cropRegionCoord(posTC.z, in_cropLowTC.z, in_cropHighTC.z) - 1);
  return ((in_cropFlags >> (region - 1)) & 1) == 0;
}
