//VTK::System::Dec
//VTK::Output::Dec

// The volume rendered offscreen, drawn over the full viewport, premultiplied (blended ONE,
// ONE_MINUS_SRC_ALPHA): at a reduced resolution (ImageSampleDistance > 1) with bilinear
// filtering, as vtkGPUVolumeRayCastMapper 9.1 draws its image-sample texture (weight 1), or
// progressive refinement's sum of k frames with weight 1 / k: their mean.
in vec2 texCoord;
uniform sampler2D in_reducedImage;
uniform float in_weight;

void main()
{
  gl_FragData[0] = texture(in_reducedImage, texCoord) * in_weight;
}
