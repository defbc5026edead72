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
// x^(2^k) for the bits k set in p: at most 12 multiplies (the factors of the bits not set
// are the constant 1, folded away with the squares no bit takes) instead of pow's
// exp2(p log2(x)); x^0 is 1, where pow(0, 0) is undefined.
#ifdef RAYMARCH_SPECULAR_POWER
#define RAYMARCH_POWER_BIT(bit, square) (((RAYMARCH_SPECULAR_POWER & (bit)) != 0) ? (square) : 1.0)
#endif
float specularPower(float x)
{
#ifdef RAYMARCH_SPECULAR_POWER
  float x2 = x * x;
  float x4 = x2 * x2;
  float x8 = x4 * x4;
  float x16 = x8 * x8;
  float x32 = x16 * x16;
  float x64 = x32 * x32;
  return RAYMARCH_POWER_BIT(1, x) * RAYMARCH_POWER_BIT(2, x2) * RAYMARCH_POWER_BIT(4, x4) *
    RAYMARCH_POWER_BIT(8, x8) * RAYMARCH_POWER_BIT(16, x16) * RAYMARCH_POWER_BIT(32, x32) *
    RAYMARCH_POWER_BIT(64, x64);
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
