// VTK 9.1's computeLighting for the renderer's lights (vtkVolumeShaderComposer,
// ComputeLightingDeclaration), where they are more than its one headlight of intensity 1:
// LightComplexity 2 (directional lights) and, with RAYMARCH_POSITIONAL_LIGHTS, 3 (positional
// lights, with attenuation 1 / (a0 + a1 d + a2 d^2) and spot cones). In eye coordinates:
//   N = normalize(M g)   (M: VTK's texture -> eye matrix applied to its gradient)
//   rgb = ka sum_l La_l + kd c sum_l f_l |N.L_l| Ld_l + ks S,
// with L_l the light's direction of travel (focal point - position) or, positional,
// normalize(p - position); H = normalize(L + V). Reproduced as VTK computes it: the
// ambient term does not take the sample's colour, a directional light's specular term
// keeps only the last light's (S = Ls pow(N.H, p)) and its view vector is that of the
// point -p (VTK's vec4(-g_dataPos, 1.0)); a positional scene sums every light's.
#define RAYMARCH_MAX_LIGHTS 6
uniform int in_lightCount;
uniform vec3 in_lightAmbientColor[RAYMARCH_MAX_LIGHTS];  // colour * intensity
uniform vec3 in_lightDiffuseColor[RAYMARCH_MAX_LIGHTS];
uniform vec3 in_lightSpecularColor[RAYMARCH_MAX_LIGHTS];
uniform vec3 in_lightDirectionEC[RAYMARCH_MAX_LIGHTS];   // unit, focal point - position
#ifdef RAYMARCH_POSITIONAL_LIGHTS
uniform mat4 in_vtkTCToEC;     // VTK's texture -> eye (its unadjusted texture matrix)
#else
// The same taken at the whole's -p: for a piece of a larger whole (a brick), VTK's -p of the
// whole's texture coordinates, the sample reflected through the whole's TC origin.
uniform mat4 in_vtkMirrorTCToEC;
#endif
uniform mat3 in_gradientToEC;  // our texture-axes gradient -> VTK's eye-space normal
#ifdef RAYMARCH_POSITIONAL_LIGHTS
uniform int in_lightPositional[RAYMARCH_MAX_LIGHTS];
uniform vec3 in_lightPositionEC[RAYMARCH_MAX_LIGHTS];
uniform vec3 in_lightAttenuation[RAYMARCH_MAX_LIGHTS];
uniform float in_lightConeAngle[RAYMARCH_MAX_LIGHTS]; // degrees
uniform float in_lightExponent[RAYMARCH_MAX_LIGHTS];
#endif

float twoSided(float d)
{
  return (d < 0.0 && in_twoSidedLighting != 0) ? -d : d;
}

vec3 shadeSceneLights(vec3 color, vec3 gradientTA, vec3 posTC)
{
  vec3 g = in_gradientToEC * gradientTA;
  vec3 normal = length(g) > 0.0 ? normalize(g) : vec3(0.0);
  vec3 ambient = vec3(0.0);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
#ifdef RAYMARCH_POSITIONAL_LIGHTS
  vec4 p = in_vtkTCToEC * vec4(posTC, 1.0);
  vec3 posEC = p.xyz / p.w;
  vec3 view = normalize(-posEC);
#else
  vec4 p = in_vtkMirrorTCToEC * vec4(-posTC, 1.0);
  vec3 view = normalize(p.xyz / p.w);
#endif
  for (int l = 0; l < in_lightCount; ++l)
  {
    vec3 lightDir = in_lightDirectionEC[l];
    float attenuation = 1.0;
#ifdef RAYMARCH_POSITIONAL_LIGHTS
    if (in_lightPositional[l] != 0)
    {
      vec3 toSample = posEC - in_lightPositionEC[l];
      float distance = length(toSample);
      vec3 a = in_lightAttenuation[l];
      attenuation = 1.0 / (a.x + a.y * distance + a.z * distance * distance);
      toSample = normalize(toSample);
      if (in_lightConeAngle[l] <= 90.0)
      {
        float coneDot = dot(toSample, lightDir);
        attenuation = coneDot >= cos(radians(in_lightConeAngle[l]))
          ? attenuation * pow(coneDot, in_lightExponent[l])
          : 0.0;
      }
      lightDir = toSample;
    }
#endif
    float nDotL = twoSided(dot(normal, lightDir));
    if (nDotL > 0.0)
    {
      diffuse += max(0.0, attenuation * nDotL) * in_lightDiffuseColor[l];
    }
    float nDotH = twoSided(dot(normal, normalize(lightDir + view)));
    if (nDotH > 0.0)
    {
#ifdef RAYMARCH_POSITIONAL_LIGHTS
      specular += attenuation * specularPower(nDotH) * in_lightSpecularColor[l];
#else
      specular = in_lightSpecularColor[l] * specularPower(nDotH);
#endif
    }
    ambient += in_lightAmbientColor[l];
  }
  // Not clamped (shading_sample.glsl clamps it where VTK does).
  return in_shading.x * ambient + in_shading.y * diffuse * color + in_shading.z * specular;
}
