//VTK::System::Dec
//VTK::Output::Dec

// The volume rendered at a reduced resolution (ImageSampleDistance > 1), drawn over the
// full viewport with bilinear filtering, premultiplied (blended ONE, ONE_MINUS_SRC_ALPHA),
// as vtkGPUVolumeRayCastMapper 9.1 draws its image-sample texture.
in vec2 texCoord;
uniform sampler2D in_reducedImage;

void main()
{
  gl_FragData[0] = texture(in_reducedImage, texCoord);
}
