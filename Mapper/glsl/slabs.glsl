// Slab test (Kay and Kajiya 1986): the t interval where origin + t dir is inside the box
// [lowTC, highTC]; empty when tEnter > tExit.
void intersectSlabsAlong(vec3 origin, vec3 dir, vec3 lowTC, vec3 highTC, out float tEnter,
  out float tExit)
{
  // Keep the sign of each direction component but never divide by zero.
  vec3 safeDir = mix(dir, sign(dir + 1e-30) * 1e-30, lessThan(abs(dir), vec3(1e-30)));
  vec3 t0 = (lowTC - origin) / safeDir;
  vec3 t1 = (highTC - origin) / safeDir;
  vec3 tNear = min(t0, t1);
  vec3 tFar = max(t0, t1);
  tEnter = max(max(tNear.x, tNear.y), tNear.z);
  tExit = min(min(tFar.x, tFar.y), tFar.z);
}
