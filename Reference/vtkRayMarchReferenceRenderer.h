/**
 * @class   vtkRayMarchReferenceRenderer
 * @brief   An independent CPU volume renderer in double precision: the truth the GPU mappers
 *          are measured against.
 *
 * vtkRayMarchReferenceRenderer renders the scene vtkRayMarchVolumeMapper renders (a
 * 1-component vtkImageData of point scalars, a vtkVolumeProperty, a vtkCamera, the vtkVolume's
 * matrix, clipping planes) on the CPU, in double precision, with none of the mapper's code:
 *
 * - **Rays** go through pixel centres: pixel (i, j) (j = 0 at the bottom, as VTK images)
 *   is the ray from NDC (2 (i + 0.5) / W - 1, 2 (j + 0.5) / H - 1, -1) on the near plane to
 *   the same point on the far plane, unprojected with
 *   vtkCamera::GetCompositeProjectionTransformMatrix(aspect, -1, 1) (perspective or parallel),
 *   then taken into the image's index space through the vtkVolume matrix and the image's
 *   origin, spacing and direction.
 * - **The box**: point data lie at texel centres, so the data span index [0, N - 1] on each
 *   axis (a single slice, N = 1, is one voxel thick: [-0.5, 0.5]), as in both GPU mappers.
 *   Clipping planes (world coordinates, any number) keep the side each normal points to;
 *   the ray interval is cut exactly.
 * - **Sampling**: trilinear interpolation of the scalars between grid points (nearest point
 *   when the property's interpolation type is nearest), clamped to the grid at its edges.
 *   The density is d = (v - min) / (max - min) over the finite scalar range (0 for a
 *   constant volume); NaN voxels become the finite minimum and infinities the range's ends,
 *   as the mapper does.
 * - **Classification**: TRANSFER_FUNCTION evaluates the property's colour (RGB or gray) and
 *   scalar-opacity functions of component 0 directly at the interpolated scalar, with VTK's
 *   own vtkColorTransferFunction / vtkPiecewiseFunction (a private copy per thread), never
 *   through a table; GRAYSCALE is the lab's (r, g, b, alpha) = (d, d, d, d).
 * - **Composite** (emission-absorption): the kept interval [0, L] (model units, the input's
 *   physical units, before the vtkVolume matrix, as the mappers' SampleDistance) is cut into
 *   n = ceil(L / ds) equal segments of length h = L / n <= ds, the sample distance ds =
 *   SampleDistanceInVoxels times the smallest spacing. On each segment the medium is taken
 *   as constant, sampled at the segment's midpoint (second order), and integrated exactly:
 *
 *       tau = -ln(1 - alpha) / ScalarOpacityUnitDistance     (OPACITY_EXTINCTION, default)
 *       a   = 1 - exp(-tau h),  C += T a c,  T *= 1 - a        (T: transmittance)
 *
 *   so a constant medium gives T = exp(-tau L) to rounding. Where the scalar over a segment
 *   (its ends and midpoint) reaches a node of the transfer functions, the segment is halved
 *   (down to 1/32 of it) and cut where the scalar crosses the nodes, found by bisection
 *   (SplitAtTransferFunctionNodes), so step-like functions stay second order too.
 *   LINEAR_EXTINCTION uses
 *   tau = alpha / ScalarOpacityUnitDistance instead: the continuum limit of the lab's
 *   first-order compositing (which therefore does not converge to the default integral as
 *   its step shrinks; see docs/performance.md).
 * - **Isosurfaces** (vtkVolumeMapper::ISOSURFACE_BLEND with the property's iso values): a
 *   crossing is searched between the segment ends and refined by BisectionSteps bisections.
 *   VTK_ISOSURFACE: every crossing composites front to back the colour and opacity the
 *   functions give at the iso value (no opacity correction, as VTK), lit with the property's
 *   ambient, diffuse, specular and specular power when its Shade is on; LAB_ISOSURFACE: the
 *   ray composites (as above) up to the first point where the density reaches the first
 *   iso value, then adds the hit, coloured by the classification at that value (white in
 *   grayscale), lit diffusely (N.L, no ambient or specular), and stops (alpha 1).
 * - **Shading** (Phong with the headlight, as VTK 9.1): normal = -gradient / |gradient|, the
 *   gradient by central differences of GradientStep voxels along each index axis, taken to
 *   world coordinates (inverse transpose); L = V = H = the direction from the ray's entry
 *   point to the camera, once per ray, as VTK; rgb = clamp(ka c + kd |N.L| c Ld +
 *   ks |N.H|^p Ls) with two-sided lighting (absolute values) when TwoSidedLighting is on.
 *   A vanishing gradient gives N = 0 (ambient only; lab: lit as facing the light).
 * - Rays stop when the transmittance falls below TerminationTransmittance (default 1e-6).
 *   Empty-space skipping (8^3 blocks, exact: a block is skipped only where the opacity is
 *   zero over the block's whole [min, max] scalar range and no iso value can be reached)
 *   changes no result beyond rounding, only the time.
 *
 * Output: premultiplied RGBA in float (the mapper's output before blending on black) and an
 * 8-bit RGB image composited over Background (black by default) and rounded as a framebuffer
 * rounds, for vtkRayMarchImageMetrics. Rows are multithreaded with vtkSMPTools.
 *
 * What it does not do: opaque geometry, the wedge clip, lookup-table classification, the
 * mappers' sample-count cap and early termination at 1 - 1/255 (it stops at 1 - 1e-6).
 *
 * @sa vtkRayMarchVolumeMapper vtkRayMarchPhantomSource vtkRayMarchImageMetrics
 */
#ifndef vtkRayMarchReferenceRenderer_h
#define vtkRayMarchReferenceRenderer_h

#include "vtkObject.h"
#include "vtkRayMarchReferenceModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkCamera;
class vtkImageData;
class vtkMatrix4x4;
class vtkPlaneCollection;
class vtkVolumeProperty;

class VTKRAYMARCHREFERENCE_EXPORT vtkRayMarchReferenceRenderer : public vtkObject
{
public:
  static vtkRayMarchReferenceRenderer* New();
  vtkTypeMacro(vtkRayMarchReferenceRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How a scalar becomes a colour and an opacity (values as vtkRayMarchVolumeMapper's).
  enum Classification
  {
    TRANSFER_FUNCTION = 0, ///< the property's functions, evaluated directly
    GRAYSCALE = 1          ///< (r, g, b, alpha) = (d, d, d, d), d the normalized density
  };

  /// Which isosurface model ISOSURFACE_BLEND draws (values as vtkRayMarchVolumeMapper's).
  enum IsoSurfaceModel
  {
    VTK_ISOSURFACE = 0, ///< only crossings contribute, front to back (VTK's)
    LAB_ISOSURFACE = 1  ///< composite up to the first value, add the lit hit, stop (the lab's)
  };

  /// The extinction coefficient an opacity alpha (per ScalarOpacityUnitDistance) stands for.
  enum Extinction
  {
    OPACITY_EXTINCTION = 0, ///< tau = -ln(1 - alpha) / u: VTK's opacity correction, exact
    LINEAR_EXTINCTION = 1   ///< tau = alpha / u: the limit of first-order compositing
  };

  ///@{
  /** The volume: one component of point scalars (the active point scalars). */
  void SetInputData(vtkImageData* image);
  vtkImageData* GetInput() const;
  ///@}

  ///@{
  /**
   * The volume property: colour and scalar-opacity functions of component 0, the
   * interpolation type, ScalarOpacityUnitDistance, the iso values, Shade and the lighting
   * coefficients. Needed for TRANSFER_FUNCTION and isosurfaces; GRAYSCALE without a
   * property uses a unit distance of 1 and linear interpolation.
   */
  void SetProperty(vtkVolumeProperty* property);
  vtkVolumeProperty* GetProperty() const;
  ///@}

  ///@{
  /** The camera (perspective or parallel). Required by Render(). */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera() const;
  ///@}

  ///@{
  /**
   * Model to world: the vtkVolume's matrix (vtkVolume::GetMatrix()), copied when set.
   * nullptr (default) is the identity.
   */
  void SetVolumeMatrix(vtkMatrix4x4* matrix);
  vtkMatrix4x4* GetVolumeMatrix() const;
  ///@}

  ///@{
  /** Clipping planes in world coordinates (keep the side each normal points to), or null. */
  void SetClippingPlanes(vtkPlaneCollection* planes);
  vtkPlaneCollection* GetClippingPlanes() const;
  ///@}

  ///@{
  /** Image size in pixels (default 256 x 256); each must be >= 1. */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /** Aspect ratio the projection is built for; 0 (default) means width / height. */
  vtkSetClampMacro(Aspect, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Aspect, double);
  ///@}

  ///@{
  /** vtkVolumeMapper::COMPOSITE_BLEND (default) or vtkVolumeMapper::ISOSURFACE_BLEND. */
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  ///@}

  ///@{
  /** TRANSFER_FUNCTION (default) or GRAYSCALE. */
  vtkSetClampMacro(Classification, int, TRANSFER_FUNCTION, GRAYSCALE);
  vtkGetMacro(Classification, int);
  ///@}

  ///@{
  /** VTK_ISOSURFACE (default) or LAB_ISOSURFACE. */
  vtkSetClampMacro(IsoSurfaceModel, int, VTK_ISOSURFACE, LAB_ISOSURFACE);
  vtkGetMacro(IsoSurfaceModel, int);
  ///@}

  ///@{
  /** OPACITY_EXTINCTION (default) or LINEAR_EXTINCTION. */
  vtkSetClampMacro(Extinction, int, OPACITY_EXTINCTION, LINEAR_EXTINCTION);
  vtkGetMacro(Extinction, int);
  ///@}

  ///@{
  /**
   * Largest segment length, in voxels of the smallest spacing (default 1/32): times that
   * spacing, the sample distance in model units. Every ray's kept interval is cut into equal
   * segments no longer than this.
   */
  vtkSetClampMacro(SampleDistanceInVoxels, double, 1e-4, 1000.0);
  vtkGetMacro(SampleDistanceInVoxels, double);
  ///@}

  ///@{
  /**
   * 0 (default): the data's own scalar. L > 0, in voxels of the smallest spacing (composite
   * blend only): along each ray the scalar is replaced by the straight line between the
   * data's values at points L apart (from where the ray enters the kept box; the last at its
   * end), and that line is integrated as finely as SampleDistanceInVoxels. This is the integral
   * that pre-integrated classification computes with samples L apart, free of its table's
   * resolution: the best any table over (front, back) can do at that step. Empty-space
   * skipping is not used with it (the block flags bound the data, not the line).
   */
  vtkSetClampMacro(LinearScalarStepInVoxels, double, 0.0, 1000.0);
  vtkGetMacro(LinearScalarStepInVoxels, double);
  ///@}

  ///@{
  /** Central differences' step h, in voxels along each index axis (default 1, as VTK). */
  vtkSetClampMacro(GradientStep, double, 1e-6, 1000.0);
  vtkGetMacro(GradientStep, double);
  ///@}

  ///@{
  /** Bisections that refine an isosurface crossing (default 30: h / 2^30). */
  vtkSetClampMacro(BisectionSteps, int, 0, 60);
  vtkGetMacro(BisectionSteps, int);
  ///@}

  ///@{
  /** A ray stops once its transmittance is below this (default 1e-6; 0: never). */
  vtkSetClampMacro(TerminationTransmittance, double, 0.0, 1.0);
  vtkGetMacro(TerminationTransmittance, double);
  ///@}

  ///@{
  /**
   * Split a segment where the scalar crosses a node of the colour or opacity function (found
   * by BisectionSteps bisections, after halving the segment up to 5 times where its ends and
   * midpoint span a node) and integrate each piece on its own (default on): steps and kinks
   * of the functions (the lab's preset is made of steps) then fall on a piece's end, and the
   * integral stays second order in the step instead of first.
   */
  vtkSetMacro(SplitAtTransferFunctionNodes, vtkTypeBool);
  vtkGetMacro(SplitAtTransferFunctionNodes, vtkTypeBool);
  vtkBooleanMacro(SplitAtTransferFunctionNodes, vtkTypeBool);
  ///@}

  ///@{
  /** Skip blocks that cannot contribute (exact; default on). */
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The headlight: diffuse and specular colour times intensity (default white, 1, as VTK's
   * default light), and two-sided lighting (default on, as vtkRenderer).
   */
  vtkSetVector3Macro(LightDiffuseColor, double);
  vtkGetVector3Macro(LightDiffuseColor, double);
  vtkSetVector3Macro(LightSpecularColor, double);
  vtkGetVector3Macro(LightSpecularColor, double);
  vtkSetMacro(TwoSidedLighting, vtkTypeBool);
  vtkGetMacro(TwoSidedLighting, vtkTypeBool);
  vtkBooleanMacro(TwoSidedLighting, vtkTypeBool);
  ///@}

  ///@{
  /** Background the 8-bit image is composited over (default black). */
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  /**
   * Render the image. Returns false, with a vtkErrorMacro, for bad input (no image, no
   * scalars, cell scalars, several components, an empty or degenerate image, no camera, no
   * property where one is needed, an unsupported blend mode, isosurface blend without iso
   * values, a bad image size or matrix).
   */
  bool Render();

  ///@{
  /**
   * The last Render()'s result: premultiplied RGBA, 4 floats a pixel, rows bottom to top
   * (GetRGBA), the same as a 4-component float vtkImageData (GetRGBAImage), and as an 8-bit
   * RGB vtkImageData composited over Background (GetRGBImage), for vtkRayMarchImageMetrics.
   * Empty before the first successful Render(). The images belong to the renderer (hold
   * them in a vtkSmartPointer to keep them); each Render() makes new ones, so an image taken
   * earlier keeps the earlier result. Python reaches the result through the two images.
   */
  const std::vector<float>& GetRGBA() const;
  vtkImageData* GetRGBAImage();
  vtkImageData* GetRGBImage();
  ///@}

  /**
   * Per pixel, the length in model units of the part of its ray that lies in the kept box
   * (0 where the ray misses): a GPU mapper with step s takes about floor(L / s) samples.
   */
  const std::vector<double>& GetRayLengths() const;

  /// Samples (trilinear interpolations) the last Render() took, gradients included.
  double GetNumberOfSamples() const;

  /**
   * Trace one ray from `p0` to `p1` (world coordinates) and return its premultiplied RGBA.
   * When `hit` is given it receives the world position of the first isosurface hit (NaN
   * when there is none or the blend is composite); `lengthMC` the length of the kept
   * interval in model units. The headlight sits at the camera when one is set, else at
   * `p0`. Returns false on bad input (as Render()). Not thread safe.
   */
  bool TraceRay(const double p0[3],
    const double p1[3],
    double rgba[4],
    double hit[3] = nullptr,
    double* lengthMC = nullptr);

protected:
  vtkRayMarchReferenceRenderer();
  ~vtkRayMarchReferenceRenderer() override;

  int ImageSize[2] = { 256, 256 };
  double Aspect = 0.0;
  int BlendMode = 0; // vtkVolumeMapper::COMPOSITE_BLEND
  int Classification = TRANSFER_FUNCTION;
  int IsoSurfaceModel = VTK_ISOSURFACE;
  int Extinction = OPACITY_EXTINCTION;
  double SampleDistanceInVoxels = 1.0 / 32.0;
  double LinearScalarStepInVoxels = 0.0;
  double GradientStep = 1.0;
  int BisectionSteps = 30;
  double TerminationTransmittance = 1e-6;
  vtkTypeBool EmptySpaceSkipping = 1;
  vtkTypeBool SplitAtTransferFunctionNodes = 1;
  double LightDiffuseColor[3] = { 1.0, 1.0, 1.0 };
  double LightSpecularColor[3] = { 1.0, 1.0, 1.0 };
  vtkTypeBool TwoSidedLighting = 1;
  double Background[3] = { 0.0, 0.0, 0.0 };

private:
  vtkRayMarchReferenceRenderer(const vtkRayMarchReferenceRenderer&) = delete;
  void operator=(const vtkRayMarchReferenceRenderer&) = delete;

  /// Check the input and take the scene into Internals, in these phases (false: an error).
  bool Prepare(bool needCamera);
  bool CheckInput(bool needCamera);
  bool CollectIsoValues(std::vector<double>& isoValues);
  bool PrepareGeometry();
  void PrepareVolume();
  void PrepareClassification();
  void PrepareMarching();
  void PrepareIsoValues(const std::vector<double>& isoValues);
  void PrepareClippingPlanes();

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
