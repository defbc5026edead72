/**
 * @class   vtkRayMarchShaderComposer
 * @brief   Composes the ray marcher's GLSL from Mapper/glsl/ and a feature set.
 *
 * The fragment shader is a fixed skeleton (raymarch_fs.glsl) with one `//RAYMARCH::<Hook>`
 * line per replaceable part. For each hook the composer inserts exactly one small file of
 * pure functions, chosen by the vtkRayMarchFeatureSet (e.g. classify_table.glsl or
 * classify_grayscale.glsl), so a disabled feature leaves none of its code or uniforms in the
 * source. The result still holds VTK's `//VTK::System::Dec` and `//VTK::Output::Dec` lines,
 * which vtkOpenGLShaderCache replaces.
 */
#ifndef vtkRayMarchShaderComposer_h
#define vtkRayMarchShaderComposer_h

#include "vtkRayMarchFeatureSet.h"
#include "vtkRayMarchMapperModule.h" // for export macro

#include <string> // for std::string

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchShaderComposer
{
public:
  /// The vertex shader: a quad in normalized device coordinates.
  static std::string VertexShader();

  /// The fragment shader for this feature set.
  static std::string FragmentShader(const vtkRayMarchFeatureSet& features);

  /**
   * The fragment shader that resolves a projection drawn in bricks (brick_resolve_fs.glsl,
   * vtkRayMarchBrickResolve): the scene's classification and projection blend files, whose
   * resolvePartial() turns the bricks' combined partial results into colour. `features` must
   * be a projection's (vtkRayMarchFeatureSet::IsProjection).
   */
  static std::string BrickResolveShader(const vtkRayMarchFeatureSet& features);

  /**
   * The fragment shader that draws the bricks' image over a frame of `coverageSamples` (> 1)
   * samples a pixel, covering the samples whose rays hit the whole box
   * (bricks_over_frame_fs.glsl, vtkRayMarchBrickResolve::DrawCovered); with `entryDepth`
   * the box's entry depth too, for a depth test against opaque geometry.
   */
  static std::string BricksOverFrameShader(int coverageSamples, bool entryDepth);

  /**
   * Whether the fragment writes the depth where its ray enters the box and is depth-tested
   * (RAYMARCH_ENTRY_DEPTH): in multisampled frames with opaque geometry, as VTK tests its
   * rasterized box against each sample's depth, so geometry that covers part of a pixel in
   * front of the volume keeps its samples.
   */
  static bool TestsEntryDepth(const vtkRayMarchFeatureSet& features);

  /**
   * Replace the line holding `//RAYMARCH::<hook>` in `source` with `code`.
   * Returns false (and leaves `source` unchanged) when the hook is not there.
   */
  static bool ReplaceHook(std::string& source, const std::string& hook, const std::string& code);

private:
  // The projection's blend file (blend_extreme_intensity.glsl, ...), or null for the others.
  static const char* ProjectionBlend(const vtkRayMarchFeatureSet& features);
};

#endif
