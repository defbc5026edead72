/**
 * @class   vtkRayMarchFeatureSet
 * @brief   What a scene asks of the ray marcher: the key of a shader variant.
 *
 * vtkRayMarchVolumeMapper fills one from its settings and the vtkVolumeProperty each frame;
 * vtkRayMarchShaderComposer turns it into GLSL that holds only the features that are on.
 * Two equal feature sets give the same source, so VTK's shader cache compiles each variant
 * once.
 *
 * Perspective and parallel projection are not a feature here: every ray is built by
 * unprojecting its pixel's near and far points through one NDC -> texture matrix
 * (raymarch_fs.glsl), which serves both projections with the same code.
 */
#ifndef vtkRayMarchFeatureSet_h
#define vtkRayMarchFeatureSet_h

#include <tuple> // for std::tie

struct vtkRayMarchFeatureSet
{
  /// How the clipping planes cut.
  enum class ClipKind
  {
    None,      ///< no clipping planes
    Planes,    ///< VTK's planes, placed exactly: each shortens the ray's interval
    PlanesVTK, ///< VTK's planes placed as VTK 9.1 places them (VTKCompatible)
    Wedge      ///< the lab's two-plane wedge, tested per sample
  };

  enum class BlendKind
  {
    Composite,        ///< classify and composite every sample
    IsoSurfaceVTK,    ///< only crossings contribute, composited (vtkGPUVolumeRayCastMapper)
    IsoSurfaceLab,    ///< composite, then the shaded hit ends the ray (the lab)
    MaximumIntensity, ///< the largest density, classified at the end (MIP)
    MinimumIntensity, ///< the smallest density, classified at the end
    AverageIntensity, ///< the mean of a(d) d over the AverageIPScalarRange, grey
    Additive          ///< the sum of a(d) r d, grey
  };

  /// How the scalars' components are classified (VTK 9.1's component modes).
  enum class ComponentKind
  {
    One,          ///< one component, the 1D table
    Independent,  ///< 2 to 4, each its own table and weight (IndependentComponents on)
    ColorOpacity, ///< 2, colour from the first, opacity from the second (off, VTK's LA)
    RGBA          ///< 4, the colour itself and opacity from the fourth (off)
  };

  /// Whether `blend` is one of the projections (maximum, minimum, average, additive).
  static bool IsProjection(BlendKind blend)
  {
    return blend == BlendKind::MaximumIntensity || blend == BlendKind::MinimumIntensity ||
      blend == BlendKind::AverageIntensity || blend == BlendKind::Additive;
  }
  /// Whether `blend` draws isosurfaces.
  static bool IsIsoSurface(BlendKind blend)
  {
    return blend == BlendKind::IsoSurfaceVTK || blend == BlendKind::IsoSurfaceLab;
  }

  /// Colour and opacity from a 1D lookup table, or the lab's (d, d, d, d).
  bool TransferFunction = true;
  /// The scalars' components and how they are classified (composite blend, unshaded).
  ComponentKind Components = ComponentKind::One;
  /// Number of components (1 to 4).
  int ComponentCount = 1;
  /// Colour and opacity from the property's 2D transfer function at (density, gradient
  /// magnitude): VTK 9.1's TF_2D (composite blend, unshaded, one component).
  bool TransferFunction2D = false;
  /// Opacity correction exp(-tau ds) as VTK (false: the lab's first-order ds * alpha).
  bool OpacityCorrected = true;
  /// First sample offset by a noise texture instead of one whole step.
  bool Jitter = false;
  ClipKind Clip = ClipKind::None;
  /// vtkVolumeMapper's cropping: samples in the regions its flags leave out are skipped.
  bool Cropping = false;
  /// vtkGPUVolumeRayCastMapper's binary mask (SetMaskInput): samples where it is 0 skipped.
  bool BinaryMask = false;
  /// vtkGPUVolumeRayCastMapper's label-map mask (SetMaskInput, LabelMapMaskType, composite
  /// blend): labelled samples coloured by their label's functions, mixed by MaskBlendFactor.
  bool LabelMap = false;
  /// The label map's gradient-opacity functions (vtkVolumeProperty::SetLabelGradientOpacity).
  bool LabelGradientOpacity = false;
  /// Number of VTK clipping planes (1 to 8) for Planes and PlanesVTK; 0 otherwise.
  int ClippingPlanes = 0;
  /// Rays stop at opaque geometry already in the depth buffer.
  bool OpaqueDepth = true;
  BlendKind Blend = BlendKind::Composite;
  /// Number of iso values (isosurface blends only).
  int IsoValues = 0;
  /// Gradient shading (the property's Shade, or the lab's isosurface).
  bool Shading = false;
  /// VTK's LightComplexity when shading with VTK's model: 1 its headlight (one light, a
  /// headlight of intensity 1), 2 directional lights, 3 positional lights; 0 unshaded, or
  /// shaded with no light on (black, as VTK 9.1 draws it).
  int LightComplexity = 0;
  /// VTK's specular power p when shading with VTK's model and p is a whole number in
  /// [0, MaximumWholeSpecularPower]: N.H^p by repeated squaring (RAYMARCH_SPECULAR_POWER);
  /// -1: GLSL's pow with the uniform (any other p, or no VTK shading).
  int SpecularPower = -1;
  static constexpr int MaximumWholeSpecularPower = 127;
  /// Each sample's opacity times the property's gradient-opacity function of the gradient
  /// magnitude (composite blend; only when the function is not 1 everywhere).
  bool GradientOpacity = false;
  /// Bisection steps that refine each isosurface hit (0: none, as VTK).
  int RefinementSteps = 0;
  /// The first isosurface hit writes the depth buffer.
  bool IsoSurfaceDepth = false;
  /// Rays leap over the runs of empty blocks at their two ends (composite blend).
  bool EmptySpaceSkipping = false;
  /// ... and inside (with EmptySpaceSkipping only).
  bool InteriorEmptySpaceSkipping = false;
  /// Each step classified as a whole from a 2D pre-integrated table (composite, unshaded).
  bool PreIntegrated = false;
  /// Gradients read from a precomputed texture (vtkRayMarchGradientTexture) instead of six
  /// taps per sample (shading or gradient opacity; not with ClippedVoxelIntensity).
  bool PrecomputedGradients = false;
  /// Gradient taps on the removed side of a clipping plane read the property's
  /// ClippedVoxelIntensity (vtkVolumeProperty::UseClippedVoxelIntensity, shading only).
  bool ClippedVoxelIntensity = false;
  /// Every ray takes its first sample, even one that lies past the box's exit (VTK 9.1's
  /// loop tests the exit after the first sample); false: only samples inside the box.
  bool FirstSampleAlways = false;
  /// Samples per pixel of a multisampled frame (0: single-sampled): the fragment's coverage
  /// is the samples whose rays hit the box, as VTK's rasterized box covers them.
  int CoverageSamples = 0;
  /// The input is a piece of a larger whole: its samples lie on the whole's lattice.
  bool Piece = false;
  /// The piece is a brick of this mapper's own volume (vtkRayMarchBrickLayout): its lattice
  /// starts where the whole ray starts once clipped, each brick primes its blend with the
  /// sample before its first, and only the brick with the ray's last sample ends the blend.
  bool Brick = false;
  /// The bricks are drawn front to back, each "under" those in front, reading their opacity
  /// (vtkRayMarchReducedImage::CanReadWhileDrawing): each ray ends where the whole's does.
  bool BrickReadsFront = false;

  /// Every member, once: what equality (and so the shader cache) keys on.
  auto Tie() const
  {
    return std::tie(this->TransferFunction,
      this->Components,
      this->ComponentCount,
      this->TransferFunction2D,
      this->OpacityCorrected,
      this->Jitter,
      this->Clip,
      this->Cropping,
      this->BinaryMask,
      this->LabelMap,
      this->LabelGradientOpacity,
      this->ClippingPlanes,
      this->OpaqueDepth,
      this->Blend,
      this->IsoValues,
      this->Shading,
      this->LightComplexity,
      this->SpecularPower,
      this->GradientOpacity,
      this->RefinementSteps,
      this->IsoSurfaceDepth,
      this->EmptySpaceSkipping,
      this->InteriorEmptySpaceSkipping,
      this->PreIntegrated,
      this->FirstSampleAlways,
      this->ClippedVoxelIntensity,
      this->CoverageSamples,
      this->PrecomputedGradients,
      this->Piece,
      this->Brick,
      this->BrickReadsFront);
  }
  bool operator==(const vtkRayMarchFeatureSet& o) const { return this->Tie() == o.Tie(); }
  bool operator!=(const vtkRayMarchFeatureSet& o) const { return !(*this == o); }
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchFeatureSet.h
