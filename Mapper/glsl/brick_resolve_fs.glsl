//VTK::System::Dec
//VTK::Output::Dec
//RAYMARCH::Defines

// The projections drawn in bricks, resolved (vtkRayMarchBrickResolve): each texel of
// in_partial holds what the bricks' blendPartial() wrote, combined over the bricks (the MAX
// blend equation for the extremes, a sum for the others); the blend's resolvePartial turns
// it into the premultiplied colour one texture's endBlend draws. vtkRayMarchShaderComposer
// places the scene's classification and blend files at the two hooks below.
in vec2 texCoord; // the full-screen quad's, over the target of in_partial's size
uniform sampler2D in_partial;

//RAYMARCH::Classify
//RAYMARCH::Blend

void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(in_partial, 0))); // the pixel's own
  gl_FragData[0] = resolvePartial(texelFetch(in_partial, texel, 0));
}
