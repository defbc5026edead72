// VTK 9.1's computeLighting for its headlight (LightComplexity 1): light, view and half
// vectors are one vector L, from the ray's entry point to the camera, computed once per ray;
// with two-sided lighting the dot products are taken in absolute value.
//   rgb = ka c + kd |N.L| c Ld + ks |N.H|^p Ls
uniform vec4 in_shading;          // ambient, diffuse, specular, specular power
uniform vec3 in_lightDiffuse;     // light colour * intensity
uniform vec3 in_lightSpecular;
uniform int in_twoSidedLighting;

// The specular factor x^p, x = N.H in [0, 1]. With RAYMARCH_SPECULAR_POWER (the property's
// p when a whole number up to 127, the composer's constant) as the product of the squares
// x^(2^k) for the bits k set in p: at most 12 multiplies (the compiler removes the squares
// no bit takes) instead of pow's exp2(p log2(x)); x^0 is 1, where pow(0, 0) is undefined.
float specularPower(float x)
{
#ifdef RAYMARCH_SPECULAR_POWER
  float x2 = x * x;
  float x4 = x2 * x2;
  float x8 = x4 * x4;
  float x16 = x8 * x8;
  float x32 = x16 * x16;
  float x64 = x32 * x32;
  float power = 1.0;
#if (RAYMARCH_SPECULAR_POWER & 1) != 0
  power *= x;
#endif
#if (RAYMARCH_SPECULAR_POWER & 2) != 0
  power *= x2;
#endif
#if (RAYMARCH_SPECULAR_POWER & 4) != 0
  power *= x4;
#endif
#if (RAYMARCH_SPECULAR_POWER & 8) != 0
  power *= x8;
#endif
#if (RAYMARCH_SPECULAR_POWER & 16) != 0
  power *= x16;
#endif
#if (RAYMARCH_SPECULAR_POWER & 32) != 0
  power *= x32;
#endif
#if (RAYMARCH_SPECULAR_POWER & 64) != 0
  power *= x64;
#endif
  return power;
#else
  return pow(x, in_shading.w);
#endif
}

// The lit colour, not clamped (shading_sample.glsl clamps it where VTK does).
vec3 shade(vec3 color, vec3 normal)
{
  float nDotL = dot(normal, g_lightDirMC);
  if (in_twoSidedLighting != 0)
  {
    nDotL = abs(nDotL);
  }
  float nDotH = nDotL; // headlight: H = L
  vec3 diffuse = nDotL > 0.0 ? nDotL * in_shading.y * in_lightDiffuse * color : vec3(0.0);
  vec3 specular = specularPower(max(nDotH, 0.0)) * in_shading.z * in_lightSpecular;
  return in_shading.x * color + diffuse + specular;
}
