#include "vtkRayMarchShaderComposer.h"

#include "raymarch_glsl_blend_additive.h"
#include "raymarch_glsl_blend_average_intensity.h"
#include "raymarch_glsl_blend_composite.h"
#include "raymarch_glsl_blend_composite_2d.h"
#include "raymarch_glsl_blend_composite_components.h"
#include "raymarch_glsl_blend_composite_gradient_opacity.h"
#include "raymarch_glsl_blend_composite_label_map.h"
#include "raymarch_glsl_blend_composite_preintegrated.h"
#include "raymarch_glsl_blend_composite_shaded.h"
#include "raymarch_glsl_blend_defaults.h"
#include "raymarch_glsl_blend_extreme_intensity.h"
#include "raymarch_glsl_blend_isosurface_lab.h"
#include "raymarch_glsl_blend_isosurface_vtk.h"
#include "raymarch_glsl_brick_resolve_fs.h"
#include "raymarch_glsl_bricks_over_frame_fs.h"
#include "raymarch_glsl_classify_components.h"
#include "raymarch_glsl_classify_grayscale.h"
#include "raymarch_glsl_classify_table.h"
#include "raymarch_glsl_classify_table_2d.h"
#include "raymarch_glsl_clip_cropping.h"
#include "raymarch_glsl_clip_mask.h"
#include "raymarch_glsl_clip_none.h"
#include "raymarch_glsl_clip_planes.h"
#include "raymarch_glsl_clip_planes_vtk.h"
#include "raymarch_glsl_clip_sample_none.h"
#include "raymarch_glsl_clip_wedge.h"
#include "raymarch_glsl_composite_corrected.h"
#include "raymarch_glsl_composite_first_order.h"
#include "raymarch_glsl_coverage_pixel.h"
#include "raymarch_glsl_coverage_samples.h"
#include "raymarch_glsl_depth_none.h"
#include "raymarch_glsl_depth_opaque.h"
#include "raymarch_glsl_gradient.h"
#include "raymarch_glsl_gradient_opacity.h"
#include "raymarch_glsl_hit_depth.h"
#include "raymarch_glsl_hit_none.h"
#include "raymarch_glsl_jitter_noise.h"
#include "raymarch_glsl_jitter_none.h"
#include "raymarch_glsl_raymarch_fs.h"
#include "raymarch_glsl_raymarch_vs.h"
#include "raymarch_glsl_refine_bisection.h"
#include "raymarch_glsl_refine_none.h"
#include "raymarch_glsl_shade_lab.h"
#include "raymarch_glsl_shade_vtk.h"
#include "raymarch_glsl_shade_vtk_lights.h"
#include "raymarch_glsl_shading_off.h"
#include "raymarch_glsl_shading_on.h"
#include "raymarch_glsl_shading_sample.h"
#include "raymarch_glsl_skip_blocks.h"
#include "raymarch_glsl_skip_none.h"
#include "raymarch_glsl_slabs.h"

#include <cassert>

//------------------------------------------------------------------------------
bool vtkRayMarchShaderComposer::ReplaceHook(std::string& source,
  const std::string& hook,
  const std::string& code)
{
  const std::string tag = "//RAYMARCH::" + hook;
  const std::string::size_type begin = source.find(tag);
  if (begin == std::string::npos)
  {
    return false;
  }
  std::string::size_type end = source.find('\n', begin);
  end = (end == std::string::npos) ? source.size() : end + 1;
  source.replace(begin, end - begin, code);
  return true;
}

//------------------------------------------------------------------------------
std::string vtkRayMarchShaderComposer::VertexShader()
{
  return raymarch_glsl_raymarch_vs;
}

//------------------------------------------------------------------------------
bool vtkRayMarchShaderComposer::TestsEntryDepth(const vtkRayMarchFeatureSet& features)
{
  return features.CoverageSamples > 0 && features.OpaqueDepth && !features.IsoSurfaceDepth;
}

//------------------------------------------------------------------------------
const char* vtkRayMarchShaderComposer::ProjectionBlend(const vtkRayMarchFeatureSet& features)
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  switch (features.Blend)
  {
    case Blend::MaximumIntensity:
    case Blend::MinimumIntensity:
      return raymarch_glsl_blend_extreme_intensity;
    case Blend::AverageIntensity:
      return raymarch_glsl_blend_average_intensity;
    case Blend::Additive:
      return raymarch_glsl_blend_additive;
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
std::string vtkRayMarchShaderComposer::BrickResolveShader(const vtkRayMarchFeatureSet& features)
{
  assert(vtkRayMarchFeatureSet::IsProjection(features.Blend));
  // The projections classify with the table's opacity as it is (never opacity-corrected).
  std::string defines = "#define RAYMARCH_BRICK\n";
  if (features.Blend == vtkRayMarchFeatureSet::BlendKind::MinimumIntensity)
  {
    defines += "#define RAYMARCH_MINIMUM_INTENSITY\n";
  }
  std::string fs = raymarch_glsl_brick_resolve_fs;
  bool ok = ReplaceHook(fs, "Defines", defines);
  ok &= ReplaceHook(fs,
    "Classify",
    features.TransferFunction ? raymarch_glsl_classify_table : raymarch_glsl_classify_grayscale);
  ok &=
    ReplaceHook(fs, "Blend", std::string(ProjectionBlend(features)) + raymarch_glsl_blend_defaults);
  assert(ok && "brick_resolve_fs.glsl lost one of its hooks");
  (void)ok;
  return fs;
}

//------------------------------------------------------------------------------
std::string vtkRayMarchShaderComposer::BricksOverFrameShader(int coverageSamples, bool entryDepth)
{
  assert(coverageSamples > 1);
  std::string fs = raymarch_glsl_bricks_over_frame_fs;
  bool ok = ReplaceHook(fs, "Extensions", "#extension GL_ARB_sample_shading : require\n");
  ok &= ReplaceHook(fs, "Defines", entryDepth ? "#define RAYMARCH_BOX_ENTRY_DEPTH\n" : "");
  ok &= ReplaceHook(fs, "Slabs", raymarch_glsl_slabs);
  ok &= ReplaceHook(fs,
    "Coverage",
    "#define RAYMARCH_COVERAGE_SAMPLES " + std::to_string(coverageSamples) + "\n" +
      raymarch_glsl_coverage_samples);
  assert(ok && "bricks_over_frame_fs.glsl lost one of its hooks");
  (void)ok;
  return fs;
}

//------------------------------------------------------------------------------
std::string vtkRayMarchShaderComposer::FragmentShader(const vtkRayMarchFeatureSet& features)
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  const bool isoSurface = vtkRayMarchFeatureSet::IsIsoSurface(features.Blend);
  const bool projection = vtkRayMarchFeatureSet::IsProjection(features.Blend);

  std::string defines;
  if (features.OpacityCorrected)
  {
    defines += "#define RAYMARCH_OPACITY_CORRECTED\n";
  }
  if (features.Blend == Blend::MinimumIntensity)
  {
    defines += "#define RAYMARCH_MINIMUM_INTENSITY\n";
  }
  if (!features.TransferFunction)
  {
    defines += "#define RAYMARCH_GRAYSCALE\n";
  }
  if (features.PrecomputedGradients)
  {
    defines += "#define RAYMARCH_PRECOMPUTED_GRADIENTS\n";
  }
  if (features.ClippedVoxelIntensity)
  {
    defines += "#define RAYMARCH_CLIPPED_VOXEL_INTENSITY\n";
  }
  if (vtkRayMarchShaderComposer::TestsEntryDepth(features))
  {
    defines += "#define RAYMARCH_ENTRY_DEPTH\n";
  }
  if (features.FirstSampleAlways)
  {
    defines += "#define RAYMARCH_FIRST_SAMPLE_ALWAYS\n";
  }
  if (features.Piece)
  {
    defines += "#define RAYMARCH_PIECE\n";
  }
  if (features.Brick)
  {
    defines += "#define RAYMARCH_BRICK\n";
  }
  if (features.BrickReadsFront)
  {
    defines += "#define RAYMARCH_BRICK_READS_FRONT\n";
  }
  using Components = vtkRayMarchFeatureSet::ComponentKind;
  const bool components = features.Components != Components::One;
  if (components)
  {
    defines += "#define RAYMARCH_COMPONENTS " + std::to_string(features.ComponentCount) + "\n" +
      (features.Components == Components::Independent ? "#define RAYMARCH_COMPONENTS_INDEPENDENT\n"
          : features.Components == Components::ColorOpacity
          ? "#define RAYMARCH_COMPONENTS_COLOR_OPACITY\n"
          : "#define RAYMARCH_COMPONENTS_RGBA\n");
  }
  if (isoSurface)
  {
    defines += "#define RAYMARCH_NUMBER_OF_ISO_VALUES " + std::to_string(features.IsoValues) + "\n";
  }

  using Clip = vtkRayMarchFeatureSet::ClipKind;
  std::string clip = raymarch_glsl_clip_none;
  if ((features.Clip == Clip::Planes || features.Clip == Clip::PlanesVTK) &&
    features.ClippingPlanes > 0)
  {
    clip = "#define RAYMARCH_NUMBER_OF_PLANES " + std::to_string(features.ClippingPlanes) + "\n" +
      (features.Clip == Clip::PlanesVTK ? raymarch_glsl_clip_planes_vtk
                                        : raymarch_glsl_clip_planes);
  }

  // Shading: gradients, the light, the lighting model, then the per-sample call.
  std::string shading = raymarch_glsl_shading_off;
  if (features.Shading)
  {
    shading = std::string(raymarch_glsl_gradient) + raymarch_glsl_shading_on +
      (features.Blend == Blend::IsoSurfaceLab ? raymarch_glsl_shade_lab : raymarch_glsl_shade_vtk);
    if (features.LightComplexity == 0 && features.Blend != Blend::IsoSurfaceLab)
    {
      defines += "#define RAYMARCH_NO_LIGHTS\n"; // VTK's model with no light on
    }
    if (features.LightComplexity >= 2)
    {
      defines += "#define RAYMARCH_SCENE_LIGHTS\n";
      if (features.LightComplexity >= 3)
      {
        defines += "#define RAYMARCH_POSITIONAL_LIGHTS\n";
      }
      shading += raymarch_glsl_shade_vtk_lights;
    }
    shading += raymarch_glsl_shading_sample;
    defines += "#define RAYMARCH_SHADING\n";
    if (features.SpecularPower >= 0)
    {
      defines += "#define RAYMARCH_SPECULAR_POWER " + std::to_string(features.SpecularPower) + "\n";
    }
  }
  else if (features.GradientOpacity || features.TransferFunction2D || features.LabelGradientOpacity)
  {
    shading = std::string(raymarch_glsl_gradient) + raymarch_glsl_shading_off;
  }
  if (features.GradientOpacity)
  {
    defines += "#define RAYMARCH_GRADIENT_OPACITY\n";
  }
  if (features.LabelGradientOpacity)
  {
    defines += "#define RAYMARCH_LABEL_GRADIENT_OPACITY\n";
  }
  if (features.GradientOpacity || features.LabelGradientOpacity)
  {
    shading += raymarch_glsl_gradient_opacity;
  }

  const char* blend = features.Shading ? raymarch_glsl_blend_composite_shaded
    : features.GradientOpacity         ? raymarch_glsl_blend_composite_gradient_opacity
                                       : raymarch_glsl_blend_composite;
  if (features.PreIntegrated)
  {
    blend = raymarch_glsl_blend_composite_preintegrated;
  }
  if (features.LabelMap)
  {
    blend = raymarch_glsl_blend_composite_label_map; // composite only (the selector's rule)
  }
  if (components)
  {
    blend = raymarch_glsl_blend_composite_components; // composite only (the selector's rule)
  }
  if (features.TransferFunction2D)
  {
    blend = raymarch_glsl_blend_composite_2d; // composite only (the selector's rule)
  }
  if (features.Blend == Blend::IsoSurfaceVTK)
  {
    blend = raymarch_glsl_blend_isosurface_vtk;
  }
  else if (features.Blend == Blend::IsoSurfaceLab)
  {
    blend = raymarch_glsl_blend_isosurface_lab;
  }
  else if (projection)
  {
    blend = ProjectionBlend(features);
  }

  // Isosurface hits: refinement, then what the first hit does to the depth buffer.
  std::string hit = features.IsoSurfaceDepth ? raymarch_glsl_hit_depth : raymarch_glsl_hit_none;
  if (isoSurface)
  {
    std::string refine = raymarch_glsl_refine_none;
    if (features.RefinementSteps > 0)
    {
      refine = "#define RAYMARCH_REFINEMENT_STEPS " + std::to_string(features.RefinementSteps) +
        "\n" + raymarch_glsl_refine_bisection;
    }
    hit = refine + hit;
  }

  std::string fs = raymarch_glsl_raymarch_fs;
  bool ok = true;
  ok &= ReplaceHook(fs,
    "Extensions",
    features.CoverageSamples > 0 ? "#extension GL_ARB_sample_shading : require\n" : "");
  ok &= ReplaceHook(fs, "Defines", defines);
  ok &= ReplaceHook(fs, "Slabs", raymarch_glsl_slabs);
  // Pre-integration classifies whole steps itself: no 1D classification, no compositing.
  const char* classify =
    features.TransferFunction ? raymarch_glsl_classify_table : raymarch_glsl_classify_grayscale;
  const char* composite = features.OpacityCorrected ? raymarch_glsl_composite_corrected
                                                    : raymarch_glsl_composite_first_order;
  ok &= ReplaceHook(fs,
    "Classify",
    features.PreIntegrated          ? ""
      : components                  ? raymarch_glsl_classify_components
      : features.TransferFunction2D ? raymarch_glsl_classify_table_2d
                                    : classify);
  // The projections composite nothing; components composite premultiplied colour themselves.
  ok &= ReplaceHook(
    fs, "Composite", features.PreIntegrated || projection || components ? "" : composite);
  ok &= ReplaceHook(
    fs, "Jitter", features.Jitter ? raymarch_glsl_jitter_noise : raymarch_glsl_jitter_none);
  ok &= ReplaceHook(fs, "Clip", clip);
  std::string clipSample = features.Clip == Clip::Wedge ? raymarch_glsl_clip_wedge
    : features.Cropping                                 ? raymarch_glsl_clip_cropping
                                                        : raymarch_glsl_clip_sample_none;
  if (features.BinaryMask)
  {
    // The mask tests its texel, then what the other file removes, renamed.
    clipSample = "#define sampleIsClipped sampleIsClippedUnmasked\n" + clipSample +
      "#undef sampleIsClipped\n" + raymarch_glsl_clip_mask;
  }
  ok &= ReplaceHook(fs, "ClipSample", clipSample);
  ok &= ReplaceHook(
    fs, "Depth", features.OpaqueDepth ? raymarch_glsl_depth_opaque : raymarch_glsl_depth_none);
  ok &= ReplaceHook(fs, "Shading", shading);
  ok &= ReplaceHook(fs, "Hit", hit);
  ok &= ReplaceHook(fs,
    "Coverage",
    features.CoverageSamples > 0 ? "#define RAYMARCH_COVERAGE_SAMPLES " +
        std::to_string(features.CoverageSamples) + "\n" + raymarch_glsl_coverage_samples
                                 : std::string(raymarch_glsl_coverage_pixel));
  // Skipping cuts each ray to its occupied blocks; the define adds the leaps inside it.
  const std::string skip = !features.EmptySpaceSkipping ? raymarch_glsl_skip_none
    : features.InteriorEmptySpaceSkipping
    ? std::string("#define RAYMARCH_SKIP_INTERIOR\n") + raymarch_glsl_skip_blocks
    : raymarch_glsl_skip_blocks;
  ok &= ReplaceHook(fs, "Skip", skip);
  ok &= ReplaceHook(fs, "Blend", std::string(blend) + raymarch_glsl_blend_defaults);
  assert(ok && "raymarch_fs.glsl lost one of its hooks");
  (void)ok;
  return fs;
}
