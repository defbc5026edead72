// Classification of 2 to 4 components, as VTK 9.1's composite blend classifies them
// (vtkVolumeShaderComposer: ComputeColorDeclaration, ComputeOpacityDeclaration and the
// composite branch of ShadingSingleInput). RAYMARCH_COMPONENTS is the number of components
// and one of RAYMARCH_COMPONENTS_INDEPENDENT, _COLOR_OPACITY, _RGBA says how they combine.
// Each component's density is (texel - offset) * scale, its own range mapped to [0, 1]
// (vtkRayMarchVolumeTexture); the tables are vtkRayMarchComponentTables', their alpha
// already the opacity of one step.
uniform vec4 in_componentOffsets;
uniform vec4 in_componentScales;
uniform sampler1D in_componentTable0;
#if defined(RAYMARCH_COMPONENTS_INDEPENDENT) || defined(RAYMARCH_COMPONENTS_COLOR_OPACITY)
uniform sampler1D in_componentTable1;
#endif
#if defined(RAYMARCH_COMPONENTS_INDEPENDENT) && RAYMARCH_COMPONENTS > 2
uniform sampler1D in_componentTable2;
#endif
#if defined(RAYMARCH_COMPONENTS_INDEPENDENT) && RAYMARCH_COMPONENTS > 3
uniform sampler1D in_componentTable3;
#endif
#ifdef RAYMARCH_COMPONENTS_INDEPENDENT
uniform vec4 in_componentWeights; // vtkVolumeProperty::GetComponentWeight, 0 past the last
#endif

// The components' densities at a point (unused ones 0).
vec4 sampleComponents(vec3 posTC)
{
  return (textureLod(in_volume, posTC, 0.0) - in_componentOffsets) * in_componentScales;
}

// Each component's colour and opacity of one step, not premultiplied: independent, c_i from
// table i (unused ones 0); colour + opacity, c_0 = (table 0's colour at the first density,
// table 1's opacity at the second); RGBA, c_0 = (the first three densities, table 0's
// opacity at the fourth).
void classifyEachComponent(vec4 d, out vec4 c[4])
{
  c[1] = vec4(0.0);
  c[2] = vec4(0.0);
  c[3] = vec4(0.0);
#ifdef RAYMARCH_COMPONENTS_INDEPENDENT
  c[0] = textureLod(in_componentTable0, d.x, 0.0);
  c[1] = textureLod(in_componentTable1, d.y, 0.0);
#if RAYMARCH_COMPONENTS > 2
  c[2] = textureLod(in_componentTable2, d.z, 0.0);
#endif
#if RAYMARCH_COMPONENTS > 3
  c[3] = textureLod(in_componentTable3, d.w, 0.0);
#endif
#elif defined(RAYMARCH_COMPONENTS_COLOR_OPACITY)
  c[0] = vec4(textureLod(in_componentTable0, d.x, 0.0).rgb,
    textureLod(in_componentTable1, d.y, 0.0).a);
#else
  c[0] = vec4(clamp(d.rgb, 0.0, 1.0), textureLod(in_componentTable0, d.w, 0.0).a);
#endif
}

// The premultiplied colour and the opacity of one step from the components' own.
vec4 combineComponents(vec4 c[4])
{
#ifdef RAYMARCH_COMPONENTS_INDEPENDENT
  // Component i: c_i, a_i from its own table, weight w_i. With A = sum a_i w_i > 0:
  //   rgb = sum (w_i > 0) c_i a_i w_i,  alpha = sum (w_i > 0) a_i^2 / A;  nothing when A = 0.
  float total = 0.0;
  for (int i = 0; i < RAYMARCH_COMPONENTS; ++i)
  {
    total += c[i].a * in_componentWeights[i];
  }
  vec4 src = vec4(0.0);
  if (total > 0.0)
  {
    for (int i = 0; i < RAYMARCH_COMPONENTS; ++i)
    {
      float w = in_componentWeights[i];
      if (w > 0.0)
      {
        src += vec4(c[i].rgb * (c[i].a * w), c[i].a * c[i].a / total);
      }
    }
  }
  return src;
#else
  return vec4(c[0].rgb * c[0].a, c[0].a);
#endif
}

// The premultiplied colour and the opacity of one step.
vec4 classifyComponents(vec4 d)
{
  vec4 c[4];
  classifyEachComponent(d, c);
  return combineComponents(c);
}
