/**
 * @class   vtkRayMarchVolumeMapper
 * @brief   A GPU volume mapper with its own GLSL ray marcher.
 *
 * vtkRayMarchVolumeMapper renders a vtkImageData (1 to 4 components of point or cell scalars)
 * by marching one ray per pixel through the volume's box, in the volume's texture coordinates. It
 * reads the settings VTK already expresses, with VTK's meaning, so that swapping
 * vtkGPUVolumeRayCastMapper for this class is all a VTK user has to do:
 *
 * - the vtkVolumeProperty's colour and scalar-opacity functions, gradient opacity, its
 *   interpolation type, ScalarOpacityUnitDistance (opacity correction as VTK does it),
 *   shading with the renderer's lights (VTK's headlight, scene, camera and positional
 *   lights), UseClippedVoxelIntensity; IndependentComponents and ComponentWeight (2 to 4
 *   components, composite blend, unshaded); TF_2D (one component, composite, unshaded);
 * - SampleDistance, in the input's physical (model) units, AutoAdjustSampleDistances (on by
 *   default: the step follows the spacing and, under an interactor's frame rate, VTK's
 *   reduction factor), ImageSampleDistance, LockSampleDistanceToInputSpacing;
 * - every blend mode but slice (composite, maximum, minimum and average intensity, additive,
 *   isosurface), cropping, the clipping planes of vtkAbstractMapper, UseJittering (with VTK's
 *   noise by default);
 * - opaque geometry already drawn in the frame stops the rays, in multisampled windows too.
 * - SetMaskInput with a binary mask or a label map (the property's label functions,
 *   MaskBlendFactor).
 * What it cannot render as VTK does (the slice blend, several components with gradient
 * opacity or another blend, a 2D transfer function with another blend, dual depth peeling
 * of volumes, ...) is refused with an error naming it.
 *
 * Beyond VTK it offers what the lab's renderer has: grayscale classification (colour =
 * opacity = density, the density being the scalar normalized to [0, 1] by the scalar range)
 * and a raw lookup table, the first-order compositing model, blue/white/user jitter noise,
 * the lab's isosurface model with a gradient step h, the two-plane wedge clip, and a cap on
 * the number of samples per ray (MaximumNumberOfSamples); and empty-space skipping,
 * pre-integration and progressive refinement. Where VTK 9.1 and the exact model differ,
 * VTKCompatible (on by default) chooses VTK's image.
 *
 * The mapper is made of small parts, one job each: vtkRayMarchVolumeTexture (the 3D texture),
 * vtkRayMarchTransferFunctionTable (the lookup table), vtkRayMarchRaySetup (matrices and box),
 * vtkRayMarchShaderComposer (the GLSL, from Mapper/glsl/).
 *
 * @sa vtkGPUVolumeRayCastMapper vtkRayMarchPhantomSource
 */
#ifndef vtkRayMarchVolumeMapper_h
#define vtkRayMarchVolumeMapper_h

#include "vtkCommand.h"              // for vtkCommand::UserEvent
#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h" // for VTK_LINEAR_INTERPOLATION

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkRayMarchContextResources;
class vtkRayMarchProgressiveRefinement;
class vtkRayMarchRaySetup;
class vtkRayMarchVolumeTexture;
struct vtkRayMarchProgressiveFrame;
struct vtkRayMarchFeatureSelection;
struct vtkRayMarchFeatureSet;
class vtkRenderer;
class vtkShaderProgram;
class vtkVolume;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkRayMarchVolumeMapper* New();
  vtkTypeMacro(vtkRayMarchVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How a density becomes a colour and an opacity.
  enum Classification
  {
    /// The vtkVolumeProperty's colour and scalar-opacity functions (VTK's behaviour).
    TRANSFER_FUNCTION = 0,
    /// The lab's grayscale: (r, g, b, a) = (d, d, d, d) with d the normalized density.
    GRAYSCALE = 1,
    /// A raw 1 x N RGBA table (SetLookupTable) over the normalized density.
    LOOKUP_TABLE = 2
  };

  /// How samples are composited.
  enum Compositing
  {
    /// VTK's: a = 1 - (1 - alpha)^(SampleDistance / ScalarOpacityUnitDistance). Default.
    OPACITY_CORRECTED = 0,
    /// The lab's first order: C += ds (1 - A) c_premultiplied, ds = SampleDistance /
    /// ScalarOpacityUnitDistance; the weight ds * alpha is clamped to 1 (never above 1).
    FIRST_ORDER = 1
  };

  /// The noise that jitters the first sample of each ray.
  enum JitterNoise
  {
    BLUE_NOISE = 0,  ///< 64 x 64 void-and-cluster blue noise made by the project (the lab's)
    WHITE_NOISE = 1, ///< 64 x 64 white noise, fixed seed
    USER_NOISE = 2,  ///< SetJitterNoiseImage's 2D image (integers over their type's range)
    VTK_NOISE = 3    ///< VTK 9.1's 64 x 64 Perlin noise, as vtkGPUVolumeRayCastMapper (default)
  };

  /// Which isosurface model ISOSURFACE_BLEND draws.
  enum IsoSurfaceModel
  {
    /// VTK's: only crossings of the property's iso values contribute, with the colour and
    /// opacity at the iso value, shaded when the property's Shade is on; several iso values
    /// composite front to back. Default.
    VTK_ISOSURFACE = 0,
    /// The lab's: the ray composites until the density reaches the first iso value (the
    /// threshold); the diffusely shaded hit is added on top, alpha becomes 1, the ray ends.
    LAB_ISOSURFACE = 1
  };

  /// How the clipping planes cut.
  enum ClipMode
  {
    /// VTK's: keep what lies on the side each normal points to, for every plane (up to 8).
    CLIP_ALL_PLANES = 0,
    /// The lab's wedge: with the first two planes, remove a sample only when it lies on the
    /// side opposite to both normals at once.
    CLIP_WEDGE = 1
  };

  /// How the shader reads the 1D transfer-function tables (SetTableLookup).
  enum TableLookup
  {
    /// REFINED on a software rasterizer (llvmpipe, softpipe, SwiftShader), FILTERED on a GPU.
    TABLE_LOOKUP_AUTOMATIC = 0,
    /// The texture unit's linear filter between the table's entries, as VTK reads its tables.
    TABLE_LOOKUP_FILTERED = 1,
    /// A nearest read of a table up to 16 times wider holding the filtered values.
    TABLE_LOOKUP_REFINED = 2
  };

  ///@{
  /**
   * Distance between two samples along a ray, in the input's physical units (VTK's
   * SampleDistance). Default 1.0, as vtkGPUVolumeRayCastMapper. Must be > 0 and finite:
   * other values are refused with an error (the distance stays as it was); values below
   * 1e-12 are raised to it.
   */
  virtual void SetSampleDistance(double distance);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * Choose the step from the data as vtkGPUVolumeRayCastMapper 9.1 does (on by default, as
   * VTK): the smallest of the input's spacings, each scaled by the volume's matrix
   * (UpdateSamplingDistance), and SampleDistance is not used. Turn it off to march at
   * SampleDistance. While an interactor asks for frames faster than they render, the step
   * is lengthened by the reduction factor, as VTK's (see ImageSampleDistance below).
   */
  vtkSetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  /**
   * The step the last frame marched at: SampleDistance, or the automatic one (0 before the
   * first frame).
   */
  double GetActualSampleDistance() const;

  ///@{
  /**
   * As vtkGPUVolumeRayCastMapper 9.1. ImageSampleDistance d (default 1, clamped to
   * [0.1, 100]): rays are cast for a viewport of its size / d (truncated) and the image drawn
   * over the full viewport with bilinear filtering; opaque geometry still stops each ray at
   * its depth, read at full resolution. With AutoAdjustSampleDistances, the reduction
   * factor f (GetReductionFactor) follows the time the volume is given
   * (vtkVolume::GetAllocatedRenderTime, which the interactor's DesiredUpdateRate sets) and
   * the last frames' times, in steps of 1, 0.5, 0.2, 0.1, with 1 / f kept within
   * [MinimumImageSampleDistance, MaximumImageSampleDistance] (defaults 1 and 10); the step
   * becomes the automatic one / f. Still frames (the default update rate) keep f = 1. A
   * frame given less than a second waits for the GPU before its time is taken (glFinish),
   * as VTK's frame in effect does. ContinuousReductionFactor (beyond VTK; off by default):
   * f is not rounded to those steps, so frames land near the budget instead of in the step
   * below it (the step changes from frame to frame while the budget is missed).
   * LockSampleDistanceToInputSpacing (AutoAdjust off): the step is half the mean spacing
   * (vtkVolumeMapper::SpacingAdjustedSampleDistance) whatever SampleDistance says.
   */
  vtkSetClampMacro(ImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(ImageSampleDistance, double);
  vtkSetClampMacro(MinimumImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(MinimumImageSampleDistance, double);
  vtkSetClampMacro(MaximumImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(MaximumImageSampleDistance, double);
  vtkSetMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  vtkGetMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  vtkBooleanMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  double GetReductionFactor() const;
  vtkSetMacro(ContinuousReductionFactor, vtkTypeBool);
  vtkGetMacro(ContinuousReductionFactor, vtkTypeBool);
  vtkBooleanMacro(ContinuousReductionFactor, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Largest number of samples a ray takes; 0 (default, as VTK, which has no cap) means as
   * many as the longest ray through the box needs, itself bounded by HardSampleLimit so that
   * no setting can hang the GPU. Rays longer than MaximumNumberOfSamples * the step stop
   * early; the mapper warns once per setting when that happens. The lab's renderer caps its
   * rays at 1000 (vtkRayMarchTissuePreset::LabMaximumNumberOfSamples).
   */
  vtkSetClampMacro(MaximumNumberOfSamples, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSamples, int);
  ///@}

  /**
   * The most samples a ray may take whatever MaximumNumberOfSamples says: 65535, because
   * some drivers stop every shader loop there (Mesa's llvmpipe counts all iterations of a
   * fragment's loops, nested or not, and ends them after 65535), which would cut rays
   * silently; the mapper cuts them itself and says so. At the default step (half a voxel)
   * that is a ray through 32768 voxels.
   */
  static constexpr int HardSampleLimit = 65535;

  ///@{
  /** Classification: TRANSFER_FUNCTION (default), GRAYSCALE or LOOKUP_TABLE. */
  vtkSetClampMacro(Classification, int, TRANSFER_FUNCTION, LOOKUP_TABLE);
  vtkGetMacro(Classification, int);
  void SetClassificationToTransferFunction() { this->SetClassification(TRANSFER_FUNCTION); }
  void SetClassificationToGrayscale() { this->SetClassification(GRAYSCALE); }
  void SetClassificationToLookupTable() { this->SetClassification(LOOKUP_TABLE); }
  ///@}

  ///@{
  /**
   * The raw lookup table of LOOKUP_TABLE classification: N tuples of 4 components (r, g, b,
   * alpha) in [0, 1]. Entry i covers the normalized densities [i / N, (i + 1) / N): the
   * shader samples it at the density with texel-centre addressing. With nearest filtering
   * (the default) a band edge that falls on an entry boundary (the lab's 0.25 and 0.28 with
   * N = 100) stays a sharp step exactly there; with linear filtering the table is
   * interpolated between entry centres, so each edge becomes a ramp one entry wide, centred
   * on the edge. Alpha is per ScalarOpacityUnitDistance, as the property's opacity.
   */
  void SetLookupTable(vtkDataArray* rgba);
  vtkDataArray* GetLookupTable() const;
  vtkSetClampMacro(LookupTableInterpolation,
    int,
    VTK_NEAREST_INTERPOLATION,
    VTK_LINEAR_INTERPOLATION);
  vtkGetMacro(LookupTableInterpolation, int);
  ///@}

  ///@{
  /**
   * How the shader reads the 1D tables of linearly interpolated classification (the
   * property's colour and scalar opacity, the components' tables, LOOKUP_TABLE's with linear
   * LookupTableInterpolation). TABLE_LOOKUP_FILTERED: the texture unit's linear filter
   * between the table's entries, as VTK. TABLE_LOOKUP_REFINED: one nearest read of a table
   * up to 16 times wider whose texels hold that filter's values at their centres
   * (vtkRayMarchTransferFunctionTable::RefinedWidth): the same function within 1/32 of one
   * entry's step at 16 times, 1/8 at the least refinement, 4 times (a wider table is not
   * refined). TABLE_LOOKUP_AUTOMATIC (default): REFINED on a software rasterizer, where the
   * filtered read costs about a quarter of an unshaded sample (llvmpipe,
   * docs/performance.md), FILTERED on a GPU, whose texture unit filters at no extra cost.
   */
  vtkSetClampMacro(TableLookup, int, TABLE_LOOKUP_AUTOMATIC, TABLE_LOOKUP_REFINED);
  vtkGetMacro(TableLookup, int);
  /// Whether the last frame chose the refined lookup (TABLE_LOOKUP_AUTOMATIC's choice); a
  /// table is refined only where it is read linearly and narrow enough (RefinedWidth).
  bool GetLastTableLookupRefined() const;
  ///@}

  ///@{
  /** Compositing model: OPACITY_CORRECTED (default, VTK's) or FIRST_ORDER (the lab's). */
  vtkSetClampMacro(Compositing, int, OPACITY_CORRECTED, FIRST_ORDER);
  vtkGetMacro(Compositing, int);
  ///@}

  ///@{
  /**
   * Offset the first sample of each ray by a random fraction of the step (VTK's name).
   * Off by default. The fraction is fract(noise(pixel) + JitterRotation): changing
   * JitterRotation between frames (e.g. by the golden ratio) gives frames whose average
   * converges to the image at a much smaller step.
   */
  vtkSetMacro(UseJittering, vtkTypeBool);
  vtkGetMacro(UseJittering, vtkTypeBool);
  vtkBooleanMacro(UseJittering, vtkTypeBool);
  vtkSetClampMacro(JitterNoise, int, BLUE_NOISE, VTK_NOISE);
  vtkGetMacro(JitterNoise, int);
  void SetJitterNoiseImage(vtkImageData* image);
  vtkImageData* GetJitterNoiseImage() const;
  vtkSetClampMacro(JitterRotation, double, 0.0, 1.0);
  vtkGetMacro(JitterRotation, double);
  ///@}

  ///@{
  /**
   * Progressive refinement (beyond VTK; off by default). While nothing that changes the image
   * changes (vtkRayMarchFrameSignature: the camera, the property and its functions, the
   * input, the clipping planes, cropping, the viewport's size, any setting of this mapper,
   * the volume's matrix, the renderer's lights, any other 3D prop's time or visibility, the
   * step), each frame k = 0, 1, ... marches with jittering on (whatever UseJittering says,
   * with JitterNoise) and the rotation r_k = fract(k 0.618033988749895) (in place of
   * JitterRotation), and is added to a float (RGBA32F) sum; the frame drawn is the mean of the
   * frames so far (premultiplied colours averaged), blended over what the renderer drew
   * before it (ONE, ONE_MINUS_SRC_ALPHA). Each frame's rays stop at the opaque geometry's
   * depth as without refinement. Any change restarts at k = 0. After ProgressiveFrames
   * frames (default 16, at least 1) nothing more is marched: each frame draws the mean
   * again (a full-screen quad, cheap), and the frame that completed it fires
   * ProgressiveRefinementConvergedEvent (call data: the int frame count). The mapper adds a
   * frame only when it is rendered: an application renders again (a repeating timer, say)
   * until the event. ProgressiveFirstStep s (0, default: none) > the step: the first frame
   * after a change marches at step s, is shown alone as a preview and is not counted; the
   * next frame starts the mean. The sum is single-sampled, at the size of the rays'
   * viewport (ImageSampleDistance's, drawn back bilinearly); in a multisampled frame it is
   * drawn as a full-screen quad (every sample of a pixel gets the pixel's mean, as with
   * ImageSampleDistance), and the volume's edges are not antialiased per sample. With
   * refinement on, RenderIsoSurfaceDepth writes no depth (the target has none). The sum is
   * kept per render window.
   *
   * ProgressiveHalvings n (default 0, at most 8): the mean of jittered frames converges to
   * the image averaged over jitter offsets at its step, which keeps a bias of the order of
   * the step squared (compositing is not linear in the samples); with n > 0, after
   * ProgressiveFrames frames the step halves and a new mean starts (level L: the step / 2^L),
   * up to level n, whose ProgressiveFrames-th frame converges. GetProgressiveFrameCount is
   * then the current level's, GetProgressiveLevel the level, and
   * GetProgressiveRefinementConverged whether the last frame completed (or showed) it.
   */
  vtkSetMacro(ProgressiveRefinement, vtkTypeBool);
  vtkGetMacro(ProgressiveRefinement, vtkTypeBool);
  vtkBooleanMacro(ProgressiveRefinement, vtkTypeBool);
  vtkSetClampMacro(ProgressiveFrames, int, 1, VTK_INT_MAX);
  vtkGetMacro(ProgressiveFrames, int);
  /// A non-finite or negative step is refused with an error (the step stays as it was).
  virtual void SetProgressiveFirstStep(double step);
  vtkGetMacro(ProgressiveFirstStep, double);
  /// Frames in the mean the last frame drew (0 without refinement and after a preview).
  int GetProgressiveFrameCount() const;
  vtkSetClampMacro(ProgressiveHalvings, int, 0, 8);
  vtkGetMacro(ProgressiveHalvings, int);
  /// The level of the mean the last frame drew (its step: the step / 2^level).
  int GetProgressiveLevel() const;
  /// Whether refinement had converged by the last frame (false without refinement).
  bool GetProgressiveRefinementConverged() const;
  ///@}

  ///@{
  /**
   * A mask, as vtkGPUVolumeRayCastMapper 9.1's SetMaskInput: an image of the input's
   * dimensions (its scalars chosen by the same ScalarMode and array as the input's, point or
   * cell data as the input's) that says which samples are drawn. MaskType BinaryMaskType: a
   * sample is skipped, in every blend mode, where the mask's value read as VTK reads it
   * (nearest; 8- and 16-bit integers GL-normalized, v / 255 for unsigned char, float values as
   * they are, other types normalized by their range) is at most 0. LabelMapMaskType (VTK's
   * default), as VTK 9.1 in its composite blend (its other blends ignore the mask): the mask
   * value normalized by its range as VTK does, quantized to the N + 1 labels 0 to N (N the
   * largest label given a function by vtkVolumeProperty::SetLabelColor,
   * SetLabelScalarOpacity or SetLabelGradientOpacity), colours a labelled sample from its
   * label's functions (the property's where the label has none; its opacity not corrected
   * for the step, as VTK's), shaded and times its label's gradient opacity, then mixed with
   * the unmasked sample by MaskBlendFactor (default 1, in [0, 1]: 1 the label's alone, 0 no
   * mask); label 0 samples are drawn unmasked. One component, the 1D transfer functions and
   * opacity-corrected compositing only (others are refused). Null (default): no mask.
   */
  void SetMaskInput(vtkImageData* mask);
  vtkImageData* GetMaskInput() const;
  enum MaskTypes
  {
    BinaryMaskType = 0,
    LabelMapMaskType = 1
  };
  vtkSetClampMacro(MaskType, int, BinaryMaskType, LabelMapMaskType);
  vtkGetMacro(MaskType, int);
  void SetMaskTypeToBinary() { this->SetMaskType(BinaryMaskType); }
  void SetMaskTypeToLabelMap() { this->SetMaskType(LabelMapMaskType); }
  vtkSetClampMacro(MaskBlendFactor, float, 0.0f, 1.0f);
  vtkGetMacro(MaskBlendFactor, float);
  ///@}

  /// The event fired when progressive refinement has accumulated ProgressiveFrames frames.
  enum ProgressiveEvents
  {
    ProgressiveRefinementConvergedEvent = vtkCommand::UserEvent + 1801
  };

  ///@{
  /**
   * ISOSURFACE_BLEND: the iso values come from vtkVolumeProperty::GetIsoSurfaceValues().
   * IsoSurfaceModel chooses VTK's (default) or the lab's. GradientStep h is the central
   * differences' step in voxels (default 1, as VTK), a voxel being, as in VTK, one cell of
   * the point lattice (1 / (N - 1) of the texture along an axis of N points); it is clamped
   * to [1e-6, 1000].
   */
  vtkSetClampMacro(IsoSurfaceModel, int, VTK_ISOSURFACE, LAB_ISOSURFACE);
  vtkGetMacro(IsoSurfaceModel, int);
  vtkSetClampMacro(GradientStep, double, 1e-6, 1000.0);
  vtkGetMacro(GradientStep, double);
  ///@}

  ///@{
  /**
   * Refine each isosurface hit by this many bisections of the step that brackets the
   * crossing (Hadwiger et al. 2005); the gradient is then taken at the refined point.
   * 0 (default) shades at the sample after the crossing, as VTK 9.1 does (hit error up to
   * one step); n steps leave at most step / 2^(n + 1). Clamped to [0, 16].
   */
  vtkSetClampMacro(IsoSurfaceRefinementSteps, int, 0, 16);
  vtkGetMacro(IsoSurfaceRefinementSteps, int);
  ///@}

  ///@{
  /**
   * Empty-space skipping (composite blend): samples in the blocks of 8^3 voxels that the
   * classification leaves fully transparent (vtkRayMarchOccupancyGrid) are not taken. Each
   * ray is cut to its bounds, from its first to its last sample in an occupied block, by
   * leaping over the empty blocks at its two ends (one lookup of a block's Chebyshev
   * distance to the nearest occupied block per leap, a few per pixel); with
   * InteriorEmptySpaceSkipping it leaps inside too. Where the classification leaves no
   * block empty the shader without skipping draws. The samples it takes stay on the same
   * lattice, so the image does not change. The blocks' density ranges are taken once per
   * volume, their occupancy and distances again only when the classification changes. On
   * by default (issue #19: the ray's bounds never lost beyond noise on any benchmark scene,
   * docs/performance.md).
   */
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  /**
   * With EmptySpaceSkipping, leap over the empty blocks inside each ray too (the lungs, the
   * air between skin and holder), not only at its ends: the loop marches in passes of a
   * block's worth of samples (16 at least) and looks up the block between passes. Off by
   * default: the passes cost more than they leap on most scenes (docs/performance.md).
   */
  vtkSetMacro(InteriorEmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(InteriorEmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(InteriorEmptySpaceSkipping, vtkTypeBool);
  /**
   * With EmptySpaceSkipping, draw the shader without skipping on frames where the leaps
   * cannot pay: unshaded one-component classification (no gradient, no TF_2D, no label map)
   * with E B / step < 1, E the share of empty blocks and B = 8 voxels
   * (vtkRayMarchOccupancyGrid::LeapsPay; the step in voxels of the finest spacing, so on
   * strongly anisotropic data it leaves the leaps out sooner; with InteriorEmptySpaceSkipping
   * too). The image is the same either way. On by default
   * (the ray's bounds took 1.04 to 1.07 x the time of no skipping on the trunk CT at 4
   * voxels, E B / step = 0.41; docs/performance.md); off: leap wherever a block is empty.
   */
  vtkSetMacro(AutomaticEmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(AutomaticEmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(AutomaticEmptySpaceSkipping, vtkTypeBool);
  /// Whether the last frame's shader leapt over empty blocks (in any of its bricks).
  bool GetLastFrameSkippedEmptySpace() const;
  /// Share of blocks the last frame could skip (0 when skipping is off).
  double GetEmptyBlockShare() const;
  ///@}

  ///@{
  /**
   * Precomputed gradients (shading, gradient opacity): the central differences of GradientStep
   * taken once at the grid points (vtkRayMarchGradientTexture, 6 bytes a voxel, rebuilt when
   * the volume or GradientStep change) and read with one trilinear lookup per sample instead
   * of six taps. The normal is then the gradient's interpolation rather than the
   * interpolant's gradient, so the image is not VTK's (docs/performance.md measures both);
   * ignored with UseClippedVoxelIntensity's clipping. Off by default.
   */
  vtkSetMacro(PrecomputedGradients, vtkTypeBool);
  vtkGetMacro(PrecomputedGradients, vtkTypeBool);
  vtkBooleanMacro(PrecomputedGradients, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Pre-integrated classification (Engel, Kraus, Ertl 2001; vtkRayMarchPreIntegrationTable):
   * each step between two samples is classified as a whole, for a linear density between
   * them, from a 1024 x 1024 table rebuilt when the classification or the step change. Thin
   * features of the transfer function (the lab's muscle band) then survive large steps. The
   * segments at a ray's two ends, from where it enters to its first sample and from its last
   * sample to where it leaves (shorter than a step), count for their length, so a constant
   * medium's transmittance is exp(-tau L) at any step, without the wood grain of whole steps.
   * Applies to the unshaded composite blend with opacity-corrected compositing; it replaces
   * empty-space skipping there. Off by default.
   */
  vtkSetMacro(PreIntegration, vtkTypeBool);
  vtkGetMacro(PreIntegration, vtkTypeBool);
  vtkBooleanMacro(PreIntegration, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Write the depth of each ray's first isosurface hit into the depth buffer (rays without
   * a hit keep the depth that was there). Off by default, as VTK.
   */
  vtkSetMacro(RenderIsoSurfaceDepth, vtkTypeBool);
  vtkGetMacro(RenderIsoSurfaceDepth, vtkTypeBool);
  vtkBooleanMacro(RenderIsoSurfaceDepth, vtkTypeBool);
  ///@}

  ///@{
  /** How the clipping planes cut: CLIP_ALL_PLANES (VTK's, default) or CLIP_WEDGE. */
  vtkSetClampMacro(ClipMode, int, CLIP_ALL_PLANES, CLIP_WEDGE);
  vtkGetMacro(ClipMode, int);

  ///@}

  ///@{
  /**
   * Render exactly as vtkGPUVolumeRayCastMapper 9.1 does where the two deliberately differ
   * (on by default, so that swapping the mapper class keeps VTK's image). On:
   * - 8- and 16-bit integers are read as VTK reads them, k v with k = 256 / 255 for unsigned
   *   char (32768 / 32767 for short, ...; vtkVolumeTexture::GetScaleAndBias); off: exactly v;
   * - opacities of at most 1e-4 per unit distance are not opacity-corrected
   *   (vtkOpenGLVolumeOpacityTable); off: every table entry is corrected;
   * - every ray takes its first sample, even where it lies past the box's exit (a ray that
   *   crosses less than one step still composites one sample); off: only samples inside;
   * - clipping planes are placed as VTK places them: it takes a ray's entry and stop point
   *   to world coordinates with its unadjusted texture-to-dataset matrix, which displaces
   *   its planes towards the box's faces by up to half a voxel (and, where the volume's
   *   sides have different numbers of points, moves a clipped entry slightly off the ray);
   *   off: planes cut exactly where they are.
   * Off gives the exact model that the reference renderer (RayMarch::Reference) computes;
   * docs/parity.md has the figure of each difference.
   */
  vtkSetMacro(VTKCompatible, vtkTypeBool);
  vtkGetMacro(VTKCompatible, vtkTypeBool);
  vtkBooleanMacro(VTKCompatible, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The most bytes the volume's 3D texture may take in one context; 0 (default): as much as
   * the context allows (a proxy texture asks it before anything is converted). A volume that
   * needs more is drawn in bricks that each fit (MaximumBrickSize), refused with an error only
   * where no brick fits.
   */
  vtkSetClampMacro(VolumeMemoryLimit, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(VolumeMemoryLimit, vtkIdType);
  ///@}

  ///@{
  /**
   * Bricking (beyond VTK). A volume is split into bricks of at most MaximumBrickSize points
   * along each axis, the overlap included (vtkRayMarchBrickLayout: each brick stores its own
   * cells and the points beyond its shared faces that trilinear reads, GradientStep's
   * gradients and the sample before its first need, max(h N / (N - 1), the step in voxels)
   * rounded up, plus one). Each brick is its own texture (8- and 16-bit data stay 8/16-bit),
   * marched as a piece of the whole (see WholeExtent): on the whole's sample lattice, from
   * the whole ray's clipped entry, each sample taken by exactly one brick; the bricks are drawn
   * back to front, each blended over the frame, so that the image is the unbricked one.
   * 0 (default): automatic, one texture while the volume fits the context's 3D textures and
   * VolumeMemoryLimit, else the largest bricks that fit (halving from the context's largest
   * 3D texture). Bricks take the composite and VTK isosurface blends, jitter, cropping,
   * exact clipping planes (VTKCompatible off) and the wedge, skipping, pre-integration,
   * shading and opaque geometry; what they cannot render as one texture (the projections,
   * the lab's isosurface, VTK's clipping-plane placement, progressive refinement,
   * masks, cell scalars, 2 to 4 components, TF_2D, RenderIsoSurfaceDepth) is refused with an
   * error naming it; ImageSampleDistance and MaximumNumberOfSamples (counted along the whole
   * ray) work as for one texture. Each brick ends its rays on its own opacity (early
   * termination at 1 - 1/255), so where one texture ends a ray, the bricks behind still add
   * what is left, at most 1/255 (Render.Bricks.*: 73 dB for composite against one texture).
   * The bricks' copies of the scalars are kept in host memory until the input changes.
   * Clamped to >= 0; a size that cannot hold one cell and its two overlaps is refused.
   */
  vtkSetClampMacro(MaximumBrickSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumBrickSize, int);
  /// Bricks the last frame drew the volume in (1: one texture).
  int GetNumberOfBricks() const;
  /**
   * Of them, those the classification leaves empty (composite blend, one component, a 1D
   * classification, without pre-integration: zero opacity over the brick's whole density
   * range, the occupancy grid's test), neither uploaded nor marched. The first brick of a
   * frame, which brings the classification up to date, is always drawn.
   */
  int GetNumberOfEmptyBricks() const;

  /**
   * The most bytes the bricks' textures may take together in one context; 0 (default): no
   * budget, every brick a frame draws stays resident. Under a budget, a brick that does not
   * fit beside those resident is uploaded after the least recently drawn ones are freed
   * (drawn back to front, the front bricks, the most visible, are the ones left resident at
   * the end of a frame); a frame whose bricks need more than the budget streams them, each
   * uploaded again in every frame (slower), with a warning saying so, once per budget and
   * need. GetNumberOfStreamedBricks: bricks freed to make room in the last frame.
   */
  vtkSetClampMacro(GPUMemoryBudget, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(GPUMemoryBudget, vtkIdType);
  int GetNumberOfStreamedBricks() const;
  ///@}

  ///@{
  /**
   * The extent of the whole data set of which the input is a piece (one process's share of
   * a distributed image, as ParaView's ranks hold). When it is larger than the input's
   * extent, the piece's samples lie where the whole's would (each ray's samples through the
   * whole box, taken where they fall inside the piece; a sample on a face between two pieces
   * goes to the piece above it), so that the pieces, composited in visibility order, give the
   * image of the whole. Default empty (0, -1, 0, -1, 0, -1): the pipeline's WHOLE_EXTENT of
   * the input, where it has one. A piece's ghost layers (cells marked DUPLICATECELL in the
   * vtkGhostType cell array) are read for interpolation and gradients but not marched: the
   * rays march the box of its other cells. A whole extent that does not hold the input's extent is
   * refused with an error. The whole lattice starts at the whole box's entry: clipping
   * planes, which move the entry of a single volume, do not move it.
   */
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  /**
   * Draw the volume into the current frame. Called by vtkVolume; not meant to be called
   * directly.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /**
   * The box the rays march, in the input's physical coordinates: the points' bounds, one
   * voxel wide across an axis with a single point (a 1 x N x N slice still has a box).
   */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->vtkVolumeMapper::GetBounds(bounds); }

  /** Free every OpenGL object the mapper holds for this window. */
  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /**
   * What the mapper did, for tests and benchmarks: how many times the volume texture and
   * the transfer-function table were uploaded, the last composed fragment shader and its
   * program.
   */
  int GetVolumeUploadCount() const;
  int GetTableBuildCount() const;
  const char* GetLastFragmentShaderSource() const;
  /// The program of the last frame, owned by the window's shader cache (one per variant).
  vtkShaderProgram* GetLastShaderProgram() const;
  ///@}

protected:
  vtkRayMarchVolumeMapper();
  ~vtkRayMarchVolumeMapper() override;

  double SampleDistance = 1.0;
  int MaximumNumberOfSamples = 0;
  int Classification = TRANSFER_FUNCTION;
  int LookupTableInterpolation = VTK_NEAREST_INTERPOLATION;
  int TableLookup = TABLE_LOOKUP_AUTOMATIC;
  int Compositing = OPACITY_CORRECTED;
  vtkTypeBool UseJittering = 0;
  int JitterNoise = VTK_NOISE;
  double JitterRotation = 0.0;
  int IsoSurfaceModel = VTK_ISOSURFACE;
  double GradientStep = 1.0;
  int IsoSurfaceRefinementSteps = 0;
  vtkTypeBool RenderIsoSurfaceDepth = 0;
  vtkTypeBool EmptySpaceSkipping = 1;
  vtkTypeBool InteriorEmptySpaceSkipping = 0;
  vtkTypeBool AutomaticEmptySpaceSkipping = 1;
  vtkTypeBool PrecomputedGradients = 0;
  vtkTypeBool PreIntegration = 0;
  int ClipMode = CLIP_ALL_PLANES;
  vtkTypeBool VTKCompatible = 1;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  vtkTypeBool ContinuousReductionFactor = 0;
  double ImageSampleDistance = 1.0;
  double MinimumImageSampleDistance = 1.0;
  double MaximumImageSampleDistance = 10.0;
  vtkTypeBool LockSampleDistanceToInputSpacing = 0;
  vtkIdType VolumeMemoryLimit = 0;
  int MaximumBrickSize = 0;
  vtkIdType GPUMemoryBudget = 0;
  vtkTypeBool ProgressiveRefinement = 0;
  int ProgressiveFrames = 16;
  double ProgressiveFirstStep = 0.0;
  int ProgressiveHalvings = 0;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int MaskType = LabelMapMaskType; // VTK's default
  float MaskBlendFactor = 1.0f;

private:
  vtkRayMarchVolumeMapper(const vtkRayMarchVolumeMapper&) = delete;
  void operator=(const vtkRayMarchVolumeMapper&) = delete;

  // The steps of Render, in order (docs/architecture.md).
  bool ValidateInput(vtkImageData*& image, vtkDataArray*& scalars, bool& cellData);
  bool PieceWholeExtent(vtkImageData* image, int whole[6]);
  static bool InsideDepthPeeling(vtkVolume* vol);
  int FrameSamples();
  void WarnAboutIsoValues(const vtkRayMarchFeatureSelection& selection, const double range[2]);
  vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* window,
    const vtkRayMarchFeatureSet& features);
  // `gpu`: the volume's (or the brick's) texture, gradients and occupancy; `tables`: the
  // frame's classification tables and noise, which every brick shares.
  bool UpdateClassification(vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    vtkRayMarchContextResources& tables,
    vtkVolumeProperty* property,
    vtkImageData* image,
    vtkDataArray* scalars,
    const vtkRayMarchFeatureSet& features);
  // The last window's progressive schedule while ProgressiveRefinement is on, else null.
  const vtkRayMarchProgressiveRefinement* ActiveProgressiveSchedule() const;
  vtkDataArray* CheckedMaskScalars(vtkImageData* input, bool cellData);
  bool UpdateMask(vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    vtkImageData* mask,
    vtkDataArray* scalars,
    bool cellData,
    vtkDataArray* wholeScalars);
  double SampleCap(const vtkRayMarchRaySetup& rays, const vtkRayMarchFeatureSet& features);
  void DrawBricksOverFrame(vtkRenderer* ren,
    vtkVolume* vol,
    vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    vtkImageData* image,
    bool otherProps,
    int frameSamples,
    vtkRayMarchProgressiveFrame& progressive,
    const int targetSize[2]);
  // Progressive refinement's plan for this frame (its step into Internals' Step); false when
  // it drew the converged mean alone.
  bool BeginProgressiveFrame(vtkRenderer* ren,
    vtkVolume* vol,
    vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    vtkImageData* image,
    vtkDataArray* scalars,
    vtkRayMarchProgressiveFrame& progressive);
  void SetMapperUniforms(vtkShaderProgram* program,
    const vtkRayMarchRaySetup& rays,
    const vtkRayMarchFeatureSelection& selection,
    const double range[2],
    double cap,
    vtkVolumeProperty* property);
  // `brick`: the image of the brick being drawn, whose TC the planes are taken to.
  void SetCroppingUniforms(vtkShaderProgram* program,
    vtkImageData* input,
    bool cellData,
    vtkImageData* brick = nullptr);
  void SetClippedIntensityUniform(vtkShaderProgram* program,
    vtkVolumeProperty* property,
    const vtkRayMarchVolumeTexture& volume);
  static void SetClippingUniforms(vtkShaderProgram* program,
    const vtkRayMarchRaySetup& rays,
    const vtkRayMarchFeatureSet& features);

  // Draw the frame in bricks when MaximumBrickSize asks for them or the volume does not fit
  // one texture (each brick one RenderFrame, back to front); false: draw it whole.
  bool RenderBricks(vtkRenderer* ren,
    vtkVolume* vol,
    vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    vtkImageData* image,
    vtkDataArray* scalars,
    bool cellData);
  // What bricks cannot draw as one texture would (a frame's features), or an empty string.
  std::string BrickRefusal(const vtkRayMarchFeatureSet& features) const;
  // Free the bricks' textures and copies (the volume is drawn whole again).
  void ReleaseBricks(vtkOpenGLRenderWindow* window, vtkRayMarchContextResources& gpu);
  // Free the least recently drawn resident bricks but `brick` until `need` more bytes fit
  // GPUMemoryBudget; returns the bricks freed.
  int MakeRoomForBrick(vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    int brick,
    double need);
  // Whether `brick` adds nothing by the classification (tables as brick `drawn` left them).
  bool BrickIsEmpty(vtkRayMarchContextResources& gpu,
    int brick,
    int drawn,
    vtkVolumeProperty* property);
  // The largest brick side (points) that fits the context and VolumeMemoryLimit.
  int AutomaticBrickSize(vtkOpenGLRenderWindow* window,
    vtkRayMarchContextResources& gpu,
    vtkImageData* image,
    vtkDataArray* scalars,
    int overlap);

  // The step of this frame: SampleDistance, or VTK's automatic one.
  double StepFor(vtkImageData* image, vtkVolume* vol);
  // The frame itself (Render times it); the reduction factor before it.
  void RenderFrame(vtkRenderer* ren, vtkVolume* vol);
  void ComputeReductionFactor(double allocatedTime);

  // r = step / ScalarOpacityUnitDistance of component 0.
  double OpacityExponent(vtkVolumeProperty* property) const;
  /// AutomaticEmptySpaceSkipping's test for this frame (true where it does not apply).
  bool LeapsPay(const vtkRayMarchFeatureSet& features,
    const vtkRayMarchContextResources& gpu,
    vtkImageData* image) const;

  // The classification as (colour, opacity per unit distance) at 1024 densities i / 1023.
  std::vector<float> RawClassification(vtkVolumeProperty* property, const double range[2]) const;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
