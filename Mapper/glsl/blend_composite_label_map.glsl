// Composite blend through vtkGPUVolumeRayCastMapper 9.1's label-map mask (SetMaskInput with
// LabelMapMaskType; vtkVolumeShaderComposer CompositeMaskImplementation). The mask texel,
// read as VTK reads it (m = (texel - offset) * scale: range-normalized, 2^n per unit as VTK's
// GetScaleAndBias), gives the label q = floor(m N) / N, N the largest label with a function
// (in_labelCount, VTK's in_labelMapNumLabels). q = 0: the sample as without a mask. q > 0:
// colour and opacity from row q of the label table at the density (vtkRayMarchLabelMapTables:
// read nearest, the opacity not corrected for the step), shaded, times label q's gradient
// opacity (not the property's); with MaskBlendFactor f < 1 mixed with the unmasked sample,
// (1 - f) unmasked + f labelled, before the colour is premultiplied (composite()).
uniform sampler3D in_mask;
uniform vec2 in_maskOffsetScale;
uniform sampler2D in_labelMapTable;
uniform float in_labelCount;
uniform float in_maskBlendFactor;

#if defined(RAYMARCH_SHADING) || defined(RAYMARCH_GRADIENT_OPACITY) || \
  defined(RAYMARCH_LABEL_GRADIENT_OPACITY)
#define RAYMARCH_LABEL_MAP_GRADIENT
#endif

// VTK's computeColor: the classified sample shaded and times the property's gradient opacity.
vec4 unmaskedSample(vec4 src, vec3 gradient, vec3 posTC)
{
#ifdef RAYMARCH_GRADIENT_OPACITY
  src.a *= gradientOpacity(gradient);
#endif
#ifdef RAYMARCH_SHADING
  src.rgb = shadeWithGradient(src.rgb, gradient, posTC);
#endif
  return src;
}

// VTK's computeLighting for a label: lit (not clamped), times the label's gradient opacity.
vec4 labelledSample(vec4 src, vec3 gradient, vec3 posTC, float label)
{
#ifdef RAYMARCH_LABEL_GRADIENT_OPACITY
  src.a *= labelGradientOpacity(gradient, label);
#endif
#ifdef RAYMARCH_SHADING
  src.rgb = lightWithGradient(src.rgb, gradient, posTC);
#endif
  return src;
}

bool blendSample(float t, vec3 posTC, float density, bool firstSample, inout vec4 color)
{
  vec4 unmasked = classify(density);
  float m = (textureLod(in_mask, posTC, 0.0).r - in_maskOffsetScale.x) * in_maskOffsetScale.y;
  float label = in_labelCount > 0.0 ? floor(m * in_labelCount) / in_labelCount : 0.0;
  vec4 labelled = label > 0.0 ? textureLod(in_labelMapTable, vec2(density, label), 0.0) : vec4(0.0);
  vec3 gradient = vec3(0.0);
#ifdef RAYMARCH_LABEL_MAP_GRADIENT
  if (unmasked.a > 0.0 || labelled.a > 0.0)
  {
    gradient = computeGradientTextureAxes(posTC);
  }
#endif
  unmasked = unmasked.a > 0.0 ? unmaskedSample(unmasked, gradient, posTC) : vec4(0.0);
  vec4 src = unmasked;
  if (label > 0.0)
  {
    labelled = labelled.a > 0.0 ? labelledSample(labelled, gradient, posTC, label) : labelled;
    src = in_maskBlendFactor < 1.0 ? mix(unmasked, labelled, in_maskBlendFactor) : labelled;
  }
  composite(color, src);
  return true;
}
