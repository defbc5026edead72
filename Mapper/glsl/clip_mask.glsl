// vtkGPUVolumeRayCastMapper 9.1's binary mask (SetMaskInput, MaskType binary;
// vtkVolumeShaderComposer BinaryMaskImplementation): a sample whose mask texel (nearest,
// read as VTK reads it: (texel - offset) * scale, vtkRayMarchVolumeTexture::TexelReading)
// is <= 0 is skipped, as are those the file before it removes (sampleIsClippedUnmasked:
// the cropping, the wedge or nothing).
uniform sampler3D in_mask;
uniform vec2 in_maskOffsetScale;

bool sampleIsClipped(vec3 posTC)
{
  float mask = (textureLod(in_mask, posTC, 0.0).r - in_maskOffsetScale.x) * in_maskOffsetScale.y;
  return mask <= 0.0 || sampleIsClippedUnmasked(posTC);
}
