/**
 * @file CompareCommon.h
 * @brief What every part of raymarch-compare shares: the options (one per scene-file key), the
 * scene built from them, the comparison's result, and the functions of each part.
 *
 * Everything of the program lives in the namespace raymarchCompare; raymarch-compare.cxx
 * lists which file holds what. Names: a SampleDistance is in physical units (the input's
 * spacing units, as vtkVolumeMapper::SetSampleDistance); a quantity in voxels says so
 * (SampleDistanceInVoxels, GradientStepInVoxels). The keys keep their names.
 */
#ifndef CompareCommon_h
#define CompareCommon_h

#include "vtkRayMarchImageMetrics.h"

#include <vtkImageData.h>
#include <vtkPlane.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>

#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

class vtkRenderer;
class vtkRenderWindow;

namespace raymarchCompare
{
const char* const Program = "raymarch-compare";
constexpr int ExitThresholdMissed = 3;
constexpr int ExitSkipped = 77;

/// vtkRegressionTestImage (VTK 9.1) passes when vtkImageDifference's thresholded error is at
/// most this.
constexpr double VTKRegressionThreshold = 0.15;

/** The volume file is absent and the scene says skip-if-missing: exit code 77. */
struct Skipped : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/** Ours rendered a scene it should refuse (expect-error): exit code 3. */
struct ExpectationMissed : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

//------------------------------------------------------------------------------
// Options (CompareOptions.cxx: the command line and the scene file; CompareSettings.cxx:
// the table of keys that fills them).

struct Plane
{
  double Origin[3];
  double Normal[3];
  bool Relative; // origin in fractions of the volume's bounds
};

struct IsoValue
{
  double Value;
  bool Normalized; // a fraction of the data's scalar range
};

struct Options
{
  // Where the scene came from.
  std::string SceneFile;
  std::string Name;
  std::string Description;
  std::string Note;
  std::map<std::string, std::string> Defines;

  // The volume.
  std::string Volume = "phantom";
  bool SkipIfMissing = false;
  int PhantomSize[3] = { 64, 64, 64 };
  std::string PhantomType = "short";
  double Spacing[3] = { 1, 1, 1 };
  bool SpacingGiven = false;
  // The scalars as the mappers get them (CompareComponents.cxx): "cells" makes the volume's
  // values the cell scalars of an image one point larger along each axis (cell centres on the
  // volume's points); `Components` > 1 builds that many components from the volume (component
  // 0 the volume itself), independent (each with its own functions and weight) or not.
  std::string Scalars = "points";
  int Components = 1;
  bool IndependentComponents = true; // vtkVolumeProperty's default
  double ComponentWeights[4] = { 1, 1, 1, 1 };
  // vtkGPUVolumeRayCastMapper::SetMaskInput for both mappers: "sphere", an unsigned char mask
  // of the scalars' points (cells), 1 inside the ball of radius 0.3 about the centre in
  // fractions of each axis, 0 outside; MaskType binary or label-map (VTK's default).
  // "labels": the labels 1 (that ball), 2 (outside it, x fraction > 0.2) and 3 (the rest
  // with y fraction < -0.25), 0 elsewhere.
  std::string Mask = "none";
  std::string MaskType = "binary";
  double MaskBlendFactor = 1.0; // both mappers' (VTK's default 1)
  // The property's label functions (vtkVolumeProperty::SetLabelColor, ...), CompareComponents:
  // "none"; "colours": label 1 its colours turned once and 0.6 of the opacity, label 2 its
  // colours turned twice (the property's opacity), label 3 none; "gradient": also a
  // gradient-opacity ramp for label 1.
  std::string LabelFunctions = "none";

  // Classification and lighting.
  std::string TransferFunction = "phantom";
  std::string Interpolation = "linear";
  double ScalarOpacityUnitDistance = 1.0;
  bool Shade = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  std::string Blend = "composite"; // composite|isosurface|maximum|minimum|average|additive
  std::vector<IsoValue> IsoValues;
  bool AverageRangeGiven = false;        // else VTK's default AverageIPScalarRange (all doubles)
  double AverageRange[2] = { 0.0, 0.0 }; // scalar units (AverageIPScalarRange)
  // vtkVolumeProperty::SetGradientOpacity: (G, A) pairs, G in VTK's gradient-magnitude units
  // (scalar units per mean spacing, |grad s| s_mean; VTK's table covers 0..(max - min) / 4).
  std::vector<double> GradientOpacity;
  // vtkVolumeProperty TF_2D: "ramp" sets a 128 x 64 RGBA float function of the normalized
  // density d (x) and the gradient magnitude fraction g (y): colour (d, (d + g) / 2, 1 - d),
  // opacity 0 below d = 0.15, 0.05 d (0.2 + 0.8 g) above; "none" (default): TF_1D.
  std::string TransferFunction2D = "none";

  // Cropping (vtkVolumeMapper): planes in fractions of the volume's bounds, x0 x1 y0 y1 z0 z1.
  bool Cropping = false;
  double CroppingPlanes[6] = { 1.0 / 3, 2.0 / 3, 1.0 / 3, 2.0 / 3, 1.0 / 3, 2.0 / 3 };
  int CroppingFlags = VTK_CROP_SUBVOLUME; // vtkVolumeMapper's default
  bool CroppingDetailsGiven = false;      // cropping-planes or cropping-flags

  // Clipping.
  std::vector<Plane> Planes;

  // What only our mapper has (VTK's mapper renders VTK's equivalent).
  std::string Classification = "transfer-function";
  std::string Compositing = "corrected";
  std::string ClipMode = "all";
  bool VTKCompatible = true;
  bool VTKCompatibleGiven = false; // the defaults mode calls SetVTKCompatible only then
  std::string IsoModel = "vtk";
  double GradientStepInVoxels = 1.0;

  // Camera.
  std::string Camera = "reset";
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double Roll = 0.0;
  double ViewAngle = 30.0;
  bool ViewAngleGiven = false;
  bool Parallel = false;
  double Zoom = 1.0;
  bool HavePosition = false, PositionRelative = false;
  double Position[3] = { 0, 0, 0 };
  bool HaveFocalPoint = false, FocalPointRelative = false;
  double FocalPoint[3] = { 0, 0, 0 };
  bool HaveViewUp = false;
  double ViewUp[3] = { 0, 1, 0 };
  bool HaveClippingRange = false;
  double ClippingRange[2] = { 0.1, 1000 };

  // Beside the volume, in the same renderer and window (CompareActors.cxx).
  std::string Actor = "none"; // none|outline|plane|translucent
  // The renderer's lights (CompareActors.cxx): "headlight" (VTK's automatic one) or
  // "positional" (two positional spot lights with cone angles and attenuation, and a
  // directional scene light: VTK's LightComplexity 3), or "none" (AutomaticLightCreation off:
  // no light, VTK's LightComplexity 0).
  std::string Lights = "headlight";
  bool ActorGiven = false;
  int MultiSamples = 0; // the window's; VTK's default window has 8
  bool MultiSamplesGiven = false;
  bool DepthPeeling = false; // UseDepthPeeling and UseDepthPeelingForVolumes

  // Both mappers at their defaults, as a plain VTK program leaves them (key defaults).
  bool Defaults = false;

  // Sampling and image.
  double SampleDistance = 0.0;         // physical units; 0: SampleDistanceInVoxels
  double SampleDistanceInVoxels = 0.5; // in smallest spacings (key sample-distance-voxels)
  bool Jitter = false;
  int Width = 128;
  int Height = 128;
  int HeatScale = 8;

  // Outputs and checks.
  std::string OutputPrefix;
  std::string Json;
  std::string WriteImages = "always";
  double MinPSNR = std::numeric_limits<double>::quiet_NaN();
  double MinWithin2 = std::numeric_limits<double>::quiet_NaN();
  double MinCoverage = 0.05;
  std::string ExpectError; // ours must refuse the scene with an error (the matrix checks it)
  bool PrintGLInfo = false;
  bool Help = false;
};

/// The --help text.
void PrintUsage(std::ostream& os);

/// The options of the command line and of its scene file; throws UsageError.
Options ParseArguments(int argc, char* argv[]);

/// How a key takes its value: a value, on|off (the value may be left out on the command
/// line), or a value that adds to a list (repeatable).
enum class KeyKind
{
  Value,
  Boolean,
  Repeatable
};

/// Whether @p key is a setting (a scene-file key, a command-line option without its "--"),
/// and of which kind.
bool FindKey(const std::string& key, KeyKind& kind);

/// Apply one `key = value` (already expanded) to @p o; throws UsageError naming the key.
void ApplySetting(Options& o, const std::string& key, const std::string& value);

/// The settings @p o gives that the defaults mode leaves unset (what only our mapper has,
/// the step, jitter), as "key value, ..."; "" when none.
std::string IgnoredByDefaults(const Options& o);

//------------------------------------------------------------------------------
// The scene (CompareScene.cxx).

struct Scene
{
  vtkSmartPointer<vtkImageData> Image;
  std::string VolumeText; // for the report
  double Range[2] = { 0, 1 };
  double SampleDistance = 0.5;
  vtkSmartPointer<vtkVolumeProperty> Property;
  std::vector<vtkSmartPointer<vtkPlane>> Planes;
  double CroppingPlanes[6] = { 0, 0, 0, 0, 0, 0 }; // data coordinates (CroppingRegionPlanes)
  vtkSmartPointer<vtkImageData> Mask;              // SetMaskInput's, or null
};

/// The volume, the sample distance, the property and the planes; throws RuntimeError (or
/// Skipped).
Scene MakeScene(const Options& o);

/// The volume's scalars made into what o.Scalars and o.Components ask for
/// (CompareComponents.cxx); `range` is component 0's. Throws RuntimeError.
void ShapeScalars(const Options& o, Scene& scene);

/// Each component's colour and opacity functions and weight (independent components), or
/// IndependentComponents off, on @p property whose component 0 the scene's preset set.
void ApplyComponentFunctions(const Options& o, const Scene& scene, vtkVolumeProperty* property);

/// The label map's functions o.LabelFunctions asks for, on @p property.
void ApplyLabelFunctions(const Options& o, const Scene& scene, vtkVolumeProperty* property);

/// A point given in fractions of @p bounds (@p relative), or as it is.
void Place(const double in[3], bool relative, const double bounds[6], double out[3]);

/// The camera of @p renderer on the volume's @p bounds, as the options place it.
void ArrangeCamera(const Options& o, vtkRenderer* renderer, const double bounds[6]);

//------------------------------------------------------------------------------
// Beside the volume (CompareActors.cxx).

/// The actor o.Actor names (none adds nothing), placed in the volume's @p bounds, added to
/// @p renderer.
void AddSceneActor(const Options& o, vtkRenderer* renderer, const double bounds[6]);

/// The lights o.Lights names (headlight adds none), placed about the volume's @p bounds.
void AddSceneLights(const Options& o, vtkRenderer* renderer, const double bounds[6]);

//------------------------------------------------------------------------------
// The comparison (CompareRun.cxx).

struct GLInfo
{
  std::string Vendor, Renderer, Version;
};

/// vtkImageDifference's figures, as vtkTesting::RegressionTest (VTK 9.1) computes them.
struct VTKDifference
{
  int Threshold = 0;
  double ThresholdedError = 0.0;
  double Error = 0.0;
};

/// Both renders, their figures, and the thresholds' verdicts.
struct Comparison
{
  vtkSmartPointer<vtkImageData> Ours;
  vtkSmartPointer<vtkImageData> Theirs;
  GLInfo GL;
  vtkRayMarchImageMetrics::Result Metrics;
  VTKDifference Difference;
  std::string CameraText;        // the camera both rendered with, for the report
  int MultiSamples = 0;          // the window's, as it rendered
  bool OursVTKCompatible = true; // ours' VTKCompatible, as it rendered
  bool HavePSNR = false, HaveWithin2 = false;
  bool Checked = false; // a threshold was given
  bool PSNROK = true, Within2OK = true, CoverageOK = true;
  bool Pass = true;
};

/// Render @p scene with both mappers in one window and compare the images.
Comparison Compare(const Options& o, const Scene& scene);

/// GL_VENDOR, GL_RENDERER and GL_VERSION of @p window's context.
GLInfo QueryGLInfo(vtkRenderWindow* window);

/// --print-gl-info: the context's strings and VTK's version to stdout.
int PrintGLInfo();

//------------------------------------------------------------------------------
// The output (CompareOutput.cxx).

/// The images (as --write-images says), the figures to stdout and the JSON; returns the paths
/// of the images written.
std::vector<std::string> WriteImages(const Options& o, const Comparison& c);

/// The figures as text, to stdout.
void PrintReport(const Options& o,
  const Scene& scene,
  const Comparison& c,
  const std::vector<std::string>& written);

/// The figures as JSON, to o.Json.
void WriteJsonReport(const Options& o,
  const Scene& scene,
  const Comparison& c,
  const std::vector<std::string>& written);

} // namespace raymarchCompare

#endif
