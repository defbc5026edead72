// VTK 9.1's computeLighting for its headlight (LightComplexity 1): light, view and half
// vectors are one vector L, from the ray's entry point to the camera, computed once per ray;
// with two-sided lighting the dot products are taken in absolute value.
//   rgb = ka c + kd |N.L| c Ld + ks |N.H|^p Ls
uniform vec4 in_shading;          // ambient, diffuse, specular, specular power
uniform vec3 in_lightDiffuse;     // light colour * intensity
uniform vec3 in_lightSpecular;
uniform int in_twoSidedLighting;

vec3 shade(vec3 color, vec3 normal)
{
  float nDotL = dot(normal, g_lightDirMC);
  if (in_twoSidedLighting != 0)
  {
    nDotL = abs(nDotL);
  }
  float nDotH = nDotL; // headlight: H = L
  vec3 diffuse = nDotL > 0.0 ? nDotL * in_shading.y * in_lightDiffuse * color : vec3(0.0);
  vec3 specular = pow(max(nDotH, 0.0), in_shading.w) * in_shading.z * in_lightSpecular;
  return clamp(in_shading.x * color + diffuse + specular, 0.0, 1.0);
}
