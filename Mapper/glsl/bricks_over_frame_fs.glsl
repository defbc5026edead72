//VTK::System::Dec
//RAYMARCH::Extensions
//VTK::Output::Dec

// The bricks' float image drawn over a multisampled frame (vtkRayMarchBrickResolve): the
// colour the bricks composited for the pixel, on the samples whose rays hit the whole
// volume's box (coverage_samples.glsl), as one texture's fragment covers them; the others
// keep the frame's. Drawn with raymarch_vs.glsl over the whole box's screen rectangle.
uniform mat4 in_ndcToTC;  // the whole volume's normalized device -> texture coordinates
uniform vec3 in_boxMinTC; // the whole volume's box
uniform vec3 in_boxMaxTC;
uniform sampler2D in_bricksImage; // the viewport's size

//RAYMARCH::Slabs
//RAYMARCH::Coverage

void main()
{
  writeSampleCoverage();
  gl_FragData[0] =
    texelFetch(in_bricksImage, ivec2(floor(gl_FragCoord.xy - in_coverageViewport.xy)), 0);
}
