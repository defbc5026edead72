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

//RAYMARCH::Defines
//RAYMARCH::Slabs
//RAYMARCH::Coverage

#ifdef RAYMARCH_BOX_ENTRY_DEPTH
// With opaque geometry: the depth where the pixel's ray enters the whole box (or the pushed-in
// near plane), depth-tested against each sample's, as one texture's fragment
// (coverage_samples.glsl's writeEntryDepth): a sample the geometry covers in front keeps it.
noperspective in vec4 v_nearTC; // raymarch_vs.glsl's
noperspective in vec4 v_farTC;
noperspective in vec4 v_capTC;
uniform mat4 in_tcToNDC;

void writeBoxEntryDepth()
{
  vec3 origin = v_nearTC.xyz / v_nearTC.w;
  vec3 dir = v_farTC.xyz / v_farTC.w - origin; // t in [0, 1] from the near to the far plane
  float tEnter;
  float tExit;
  intersectSlabsAlong(origin, dir, in_boxMinTC, in_boxMaxTC, tEnter, tExit);
  float tCap = dot(v_capTC.xyz / v_capTC.w - origin, dir) / dot(dir, dir);
  vec4 entryNDC = in_tcToNDC * vec4(origin + max(tEnter, tCap) * dir, 1.0);
  gl_FragDepth = clamp(0.5 * entryNDC.z / entryNDC.w + 0.5, 0.0, 1.0);
}
#endif

void main()
{
  writeSampleCoverage();
#ifdef RAYMARCH_BOX_ENTRY_DEPTH
  writeBoxEntryDepth();
#endif
  gl_FragData[0] =
    texelFetch(in_bricksImage, ivec2(floor(gl_FragCoord.xy - in_coverageViewport.xy)), 0);
}
