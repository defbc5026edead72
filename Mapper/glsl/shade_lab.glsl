// The lab's shading: diffuse N.L with a headlight, no ambient or specular term. A vanishing
// gradient (N = 0) is lit as if facing the light.
vec3 shade(vec3 color, vec3 normal)
{
  float nDotL = dot(normal, normal) > 0.0 ? max(dot(normal, g_lightDirMC), 0.0) : 1.0;
  return color * nDotL;
}
