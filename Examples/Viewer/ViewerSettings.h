/**
 * @file ViewerSettings.h
 * @brief What the viewer's panel edits: the mapper mode and the volume's transform and material.
 *
 * Plain values, no VTK objects: ViewerPanel writes them, ViewerScene::Apply() pushes them to
 * the mappers, the volume property, the vtkVolume props and the clipping planes. The camera is
 * not copied here: the panel edits the vtkCamera itself.
 */
#ifndef ViewerSettings_h
#define ViewerSettings_h

/** Which mapper draws the view. */
enum class MapperMode
{
  Ours = 0,       ///< vtkRayMarchVolumeMapper
  Vtk = 1,        ///< vtkGPUVolumeRayCastMapper
  SideBySide = 2, ///< ours on the left, VTK's on the right, one camera
  Difference = 3  ///< |ours - VTK| as a heat map (vtkRayMarchImageMetrics::HeatMap)
};

/** The transfer-function presets of the panel (when the transfer function is on). */
enum class TissuePreset
{
  LabTissue = 0,  ///< vtkRayMarchTissuePreset: the lab's 1 x 100 table (ours), steps (VTK's)
  CtBoneSkin = 1, ///< raymarchPresets' "ct-bone-skin"
  Grayscale = 2   ///< raymarchPresets' "grayscale-ramp"
};

/** The blend modes of the panel: the values of vtkVolumeMapper's BlendModes. */
enum class ViewerBlend
{
  Composite = 0, ///< COMPOSITE_BLEND
  Maximum = 1,   ///< MAXIMUM_INTENSITY_BLEND
  Minimum = 2,   ///< MINIMUM_INTENSITY_BLEND
  Average = 3,   ///< AVERAGE_INTENSITY_BLEND (over AverageRange)
  Additive = 4,  ///< ADDITIVE_BLEND
  IsoSurface = 5 ///< ISOSURFACE_BLEND at ThresholdValue (the "Threshold" checkbox)
};

/** vtkVolumeMapper's CroppingRegionFlags presets (VTK_CROP_*), in the panel's order. */
enum class ViewerCropFlags
{
  SubVolume = 0,
  Fence = 1,
  InvertedFence = 2,
  Cross = 3,
  InvertedCross = 4
};

/** One clipping plane, in world coordinates. */
struct ViewerPlane
{
  bool Enabled = true;    ///< given to the mappers when clipping is on
  bool ShowWidget = true; ///< its vtkImplicitPlaneWidget2 in the 3D view
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 1.0, 0.0, 0.0 };
};

/** The panel's entities: the selected one's inspector is shown. */
enum class ViewerEntity
{
  Volume = 0,
  Camera = 1,
  Plane1 = 2, ///< the selected plane also draws its (faint) polygon in the view
  Plane2 = 3
};

struct ViewerSettings
{
  MapperMode Mode = MapperMode::Ours;
  ViewerEntity Entity = ViewerEntity::Volume;
  bool AutoClippingRange = true; ///< the camera's near and far follow the volume

  // The volume's model transform (vtkVolume position, orientation in degrees, scale), about
  // the centre of the data's bounds.
  double Translate[3] = { 0.0, 0.0, 0.0 };
  double Rotate[3] = { 0.0, 0.0, 0.0 };
  double Scale[3] = { 1.0, 1.0, 1.0 };

  // Material.
  ViewerBlend Blend = ViewerBlend::Composite; ///< both mappers' BlendMode
  double ThresholdValue = 0.5;                ///< normalized density in [0, 1]
  double AverageRange[2] = { 0.0, 1.0 };      ///< AverageIPScalarRange, fractions of the range
  bool LabIsoSurface = true;                  ///< LAB_ISOSURFACE (else VTK_ISOSURFACE); ours only
  double SampleDistance = 1.0;                ///< physical units (the input's spacing units)
  double GradientStepInVoxels = 1.0;          ///< h (GradientStep); ours only
  bool Jitter = false;                        ///< UseJittering (both mappers)
  int Noise = 0;                ///< vtkRayMarchVolumeMapper::JitterNoise (blue or white)
  bool TransferFunction = true; ///< off: ours GRAYSCALE, VTK's the grayscale ramp
  TissuePreset Preset = TissuePreset::CtBoneSkin;
  bool Shade = false;      ///< vtkVolumeProperty::Shade
  bool FirstOrder = false; ///< FIRST_ORDER compositing (else OPACITY_CORRECTED); ours only
  int MaxSamples = 0;      ///< MaximumNumberOfSamples (0: as many as a ray needs; lab: 1000)
  // Beyond VTK 9.1 (ours only).
  bool EmptySpaceSkipping = true; ///< EmptySpaceSkipping (the mapper's default)
  bool PreIntegration = false;    ///< PreIntegration (unshaded composite)
  int RefinementSteps = 0;        ///< IsoSurfaceRefinementSteps, 0 to 8 here
  bool Clipping = false;          ///< the enabled planes cut the volume
  bool Wedge = true;              ///< CLIP_WEDGE (else CLIP_ALL_PLANES); ours only
  bool VtkCompatible = true;      ///< VTKCompatible of ours (VTK 9.1's image where the two differ)
  // The frame-time dial. FrameBudget: both mappers AutoAdjustSampleDistances (VTK's step from
  // the spacing, reduced while the interactor's DesiredUpdateRate = UpdateRate asks for it).
  // Refine (ours): ProgressiveRefinement, RefineFrames frames once the view is still.
  bool FrameBudget = false;
  double UpdateRate = 10.0;         ///< frames per second while interacting (DesiredUpdateRate)
  bool ContinuousReduction = false; ///< ours' ContinuousReductionFactor (VTK's steps when off)
  bool Refine = false;
  int RefineFrames = 16;  ///< ProgressiveFrames (a level's, with halvings)
  int RefineHalvings = 0; ///< ProgressiveHalvings: the step halves after each level's frames
  ViewerPlane Planes[2];
  // Cropping (both mappers): the planes in fractions of the data's bounds, x0 x1 y0 y1 z0 z1.
  bool Cropping = false;
  double CropPlanes[6] = { 0.25, 0.75, 0.25, 0.75, 0.25, 0.75 };
  ViewerCropFlags CropFlags = ViewerCropFlags::SubVolume;
};

#endif
