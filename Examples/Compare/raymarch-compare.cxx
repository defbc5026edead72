// raymarch-compare: render one scene with vtkRayMarchVolumeMapper and with VTK's
// vtkGPUVolumeRayCastMapper, in the same window, with the same camera, and compare the two
// images pixel by pixel. Writes both PNGs, a difference heat map, and the figures (stdout and
// JSON). Run with --help for the options and the scene-file format.
//
// Both mappers are set up as the parity tests set them up (Testing/Cxx/TestParity.cxx):
// automatic sample distance off, the same SampleDistance, jitter off unless asked for, no
// sample cap for ours (SetMaximumNumberOfSamples(0)), and VTK-compatible plane placement for
// ours when clipping (SetVTKCompatibleClipping(1)) unless asked otherwise.
//
// Exit codes: 0 success (thresholds, if any, met), 1 runtime error, 2 usage error,
// 3 a threshold was missed, 77 skipped (skip-if-missing and the volume file is absent).

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVersion.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace
{

constexpr int ExitThresholdMissed = 3;
constexpr int ExitSkipped = 77;
const char* const Program = "raymarch-compare";

// vtkRegressionTestImage (VTK 9.1) passes when vtkImageDifference's thresholded error is at
// most this.
constexpr double VTKRegressionThreshold = 0.15;

/** The volume file is absent and the scene says skip-if-missing: exit code 77. */
struct Skipped : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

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

  // Classification and lighting.
  std::string TransferFunction = "phantom";
  std::string Interpolation = "linear";
  double ScalarOpacityUnitDistance = 1.0;
  bool Shade = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  std::string Blend = "composite";
  std::vector<IsoValue> IsoValues;

  // Clipping.
  std::vector<Plane> Planes;

  // What only our mapper has (VTK's mapper renders VTK's equivalent).
  std::string Classification = "transfer-function";
  std::string Compositing = "corrected";
  std::string ClipMode = "all";
  bool VTKCompatibleClipping = true;
  std::string IsoModel = "vtk";
  double GradientStep = 1.0;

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

  // Sampling and image.
  double SampleDistance = 0.0;       // physical units; 0: use SampleDistanceVoxels
  double SampleDistanceVoxels = 0.5; // in units of the smallest spacing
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
  bool PrintGLInfo = false;
  bool Help = false;
};

void PrintUsage(std::ostream& os)
{
  os << "Usage: " << Program
     << " [--scene-file FILE] [options]\n"
        "\n"
        "Render one scene with vtkRayMarchVolumeMapper (\"raymarch\") and with VTK's\n"
        "vtkGPUVolumeRayCastMapper (\"vtk\") in the same window and camera, compare the images\n"
        "pixel by pixel, and write PREFIX-raymarch.png, PREFIX-vtk.png, PREFIX-diff.png (heat\n"
        "map of the largest channel difference) and PREFIX.json; the figures also go to stdout.\n"
        "\n"
        "Scene (every option is also a scene-file key: 'key = value' lines, '#' comments;\n"
        "command-line options override the file; a repeatable option given on the command\n"
        "line replaces the file's list; '${NAME}' in a value is replaced by --define NAME=VALUE\n"
        "or the environment variable NAME; relative paths are relative to the scene file):\n"
        "  --scene-file FILE              read the scene from FILE first\n"
        "  --define NAME=VALUE            a value for ${NAME} in the scene file (repeatable)\n"
        "  --name TEXT                    the scene's name (default: the file's stem)\n"
        "  --description TEXT, --note TEXT  free text, copied to the JSON\n"
        "  --volume phantom|PATH          the analytic phantom (default) or a file: "
     << ReadVolumeSupportedFormats()
     << "\n"
        "  --skip-if-missing on|off       exit 77 (skipped) when the volume file is absent\n"
        "  --phantom-size N|NxNxN         phantom grid points per axis, 2..512 (default 64)\n"
        "  --phantom-type TYPE            uchar|short|ushort|int|float|double (default "
        "short)\n"
        "  --spacing SX,SY,SZ             phantom spacing, > 0 (default 1,1,1)\n"
        "  --transfer-function NAME       phantom (TestParity's smooth TF on the normalized\n"
        "                                 density), phantom-iso (its isosurface opacity),\n"
        "                                 ct-bone-skin, grayscale-ramp, tissue (the lab's\n"
        "                                 bands, vtkRayMarchTissuePreset::ApplyToProperty),\n"
        "                                 faint (opacities <= 1e-4: VTK skips their\n"
        "                                 correction) (default phantom)\n"
        "  --interpolation nearest|linear volume and table interpolation (default linear)\n"
        "  --scalar-opacity-unit-distance D  (> 0, default 1)\n"
        "  --shade on|off                 shading (default off); --ambient A, --diffuse D,\n"
        "                                 --specular S (>= 0), --specular-power P (0..128)\n"
        "  --blend composite|isosurface   blend mode (default composite)\n"
        "  --iso V                        an iso value in scalar units (repeatable)\n"
        "  --iso-normalized F             an iso value as a fraction of the scalar range\n"
        "  --clip 'OX OY OZ NX NY NZ'     a clipping plane in world units, keeping the side\n"
        "                                 the normal points to (repeatable, at most 8; 'none'\n"
        "                                 clears the list)\n"
        "  --clip-relative 'FX FY FZ NX NY NZ'  the same, origin in fractions of the bounds\n"
        "  --vtk-compatible-clipping on|off  place planes as VTK 9.1 does (default on)\n"
        "Only for raymarch (VTK's mapper renders VTK's behaviour; not parity settings):\n"
        "  --classification transfer-function|lookup-table|grayscale  lookup-table is the\n"
        "                                 lab's 1 x 100 table (needs --transfer-function\n"
        "                                 tissue), grayscale needs grayscale-ramp\n"
        "  --compositing corrected|first-order   (default corrected, VTK's)\n"
        "  --clip-mode all|wedge          (default all, VTK's)\n"
        "  --iso-model vtk|lab            (default vtk)\n"
        "  --gradient-step H              central differences' step in voxels (default 1)\n"
        "Camera (applied in this order):\n"
        "  --camera reset|"
     << JoinPresetNames(CameraPresetNames())
     << "\n"
        "                                 reset: vtkRenderer::ResetCamera's view (default)\n"
        "  --view-angle DEG (0..180), --parallel on|off, --azimuth DEG, --elevation DEG,\n"
        "  --roll DEG                     then the camera is fitted to the volume again\n"
        "                                 (except for the inside preset)\n"
        "  --position X,Y,Z  --focal-point X,Y,Z  --view-up X,Y,Z   explicit (no refit)\n"
        "  --position-relative, --focal-point-relative   in fractions of the bounds\n"
        "  --zoom F                       vtkCamera::Zoom (> 0)\n"
        "  --clipping-range NEAR,FAR      explicit (default: ResetCameraClippingRange)\n"
        "Sampling and image:\n"
        "  --sample-distance S            physical units, > 0\n"
        "  --sample-distance-voxels F     in smallest voxel spacings (default 0.5)\n"
        "  --jitter on|off                both mappers jitter (their noises differ: a jitter\n"
        "                                 scene is not a parity scene)\n"
        "  --size WxH|N                   image size, "
     << MinImageSize << ".." << MaxImageSize
     << " (default 128)\n"
        "  --heat-scale N                 heat-map full scale in levels (default 8)\n"
        "Outputs and checks:\n"
        "  --output-prefix PREFIX         default ./NAME; its folder is created\n"
        "  --json PATH                    default PREFIX.json\n"
        "  --write-images always|on-failure|never   (default always)\n"
        "  --min-psnr DB                  fail (exit 3) below this PSNR\n"
        "  --min-within2 F                fail (exit 3) when fewer than this fraction (0..1)\n"
        "                                 of the pixels are within 2/255\n"
        "  --min-coverage F               with a threshold, also fail when less than this\n"
        "                                 fraction of the image shows the volume (0.05)\n"
        "  --print-gl-info                print GL_VENDOR, GL_RENDERER, GL_VERSION and exit\n"
        "  --help                         print this help and exit\n"
        "\n"
        "Options take their value as the next argument or after '='; on|off options given\n"
        "without a value mean on. Needs an X display (run it under 'xvfb-run -a').\n"
        "Exit status: 0 success, 1 runtime error, 2 usage error, 3 threshold missed,\n"
        "77 skipped.\n";
}

//------------------------------------------------------------------------------
// Value parsing.

double Number(const std::string& key, const std::string& value)
{
  double v = 0.0;
  if (!ParseDouble(value, v) || !std::isfinite(v))
  {
    throw UsageError(key + ": '" + value + "' is not a finite number");
  }
  return v;
}

double NumberAtLeast(const std::string& key, const std::string& value, double low, bool strict)
{
  const double v = Number(key, value);
  if (strict ? !(v > low) : !(v >= low))
  {
    std::ostringstream os;
    os << key << ": " << value << " is out of range (must be " << (strict ? "> " : ">= ") << low
       << ")";
    throw UsageError(os.str());
  }
  return v;
}

double NumberIn(const std::string& key, const std::string& value, double low, double high)
{
  const double v = Number(key, value);
  if (v < low || v > high)
  {
    std::ostringstream os;
    os << key << ": " << value << " is out of range (" << low << ".." << high << ")";
    throw UsageError(os.str());
  }
  return v;
}

/** Numbers separated by commas and/or blanks: exactly `count` of them. */
std::vector<double> Numbers(const std::string& key, const std::string& value, size_t count)
{
  std::string text = value;
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream in(text);
  std::vector<double> out;
  std::string word;
  while (in >> word)
  {
    double v = 0.0;
    if (!ParseDouble(word, v) || !std::isfinite(v))
    {
      throw UsageError(key + ": '" + word + "' in '" + value + "' is not a finite number");
    }
    out.push_back(v);
  }
  if (out.size() != count)
  {
    throw UsageError(key + ": '" + value + "' must be " + std::to_string(count) +
      " numbers (separated by commas or blanks), not " + std::to_string(out.size()));
  }
  return out;
}

bool Boolean(const std::string& key, const std::string& value)
{
  const std::string v = Lower(value);
  if (v == "on" || v == "yes" || v == "true" || v == "1")
  {
    return true;
  }
  if (v == "off" || v == "no" || v == "false" || v == "0")
  {
    return false;
  }
  throw UsageError(key + ": '" + value + "' is not on or off");
}

bool IsBooleanWord(const std::string& value)
{
  for (const char* word : { "on", "off", "yes", "no", "true", "false", "1", "0" })
  {
    if (value == word)
    {
      return true;
    }
  }
  return false;
}

int Side(const std::string& key, const std::string& text, const std::string& whole, int lo, int hi)
{
  return ParseSide(key, Trim(text), whole, lo, hi, "N or WxH");
}

/** "N" or "AxB" (or "AxBxC" when `parts` is 3): fills `out` with `parts` sides. */
void Sizes(const std::string& key, const std::string& value, int parts, int lo, int hi, int* out)
{
  std::vector<std::string> pieces;
  std::string piece;
  for (char c : value)
  {
    if (c == 'x' || c == 'X')
    {
      pieces.push_back(piece);
      piece.clear();
    }
    else
    {
      piece += c;
    }
  }
  pieces.push_back(piece);
  if (pieces.size() == 1)
  {
    const int n = Side(key, pieces[0], value, lo, hi);
    std::fill(out, out + parts, n);
    return;
  }
  if (static_cast<int>(pieces.size()) != parts)
  {
    throw UsageError(key + ": '" + value + "' must be N or " + (parts == 2 ? "WxH" : "NXxNYxNZ"));
  }
  for (int i = 0; i < parts; ++i)
  {
    out[i] = Side(key, pieces[i], value, lo, hi);
  }
}

//------------------------------------------------------------------------------
// Settings: one table of keys, used by the scene file and the command line alike.

const std::vector<std::string>& RepeatableKeys()
{
  static const std::vector<std::string> keys = {
    "iso", "iso-normalized", "clip", "clip-relative", "define"
  };
  return keys;
}

const std::vector<std::string>& BooleanKeys()
{
  static const std::vector<std::string> keys = {
    "skip-if-missing", "shade", "parallel", "jitter", "vtk-compatible-clipping"
  };
  return keys;
}

const std::vector<std::string>& ValueKeys()
{
  static const std::vector<std::string> keys = { "name",
    "description",
    "note",
    "volume",
    "phantom-size",
    "phantom-type",
    "spacing",
    "transfer-function",
    "interpolation",
    "scalar-opacity-unit-distance",
    "ambient",
    "diffuse",
    "specular",
    "specular-power",
    "blend",
    "classification",
    "compositing",
    "clip-mode",
    "iso-model",
    "gradient-step",
    "camera",
    "azimuth",
    "elevation",
    "roll",
    "view-angle",
    "zoom",
    "position",
    "position-relative",
    "focal-point",
    "focal-point-relative",
    "view-up",
    "clipping-range",
    "sample-distance",
    "sample-distance-voxels",
    "size",
    "heat-scale",
    "output-prefix",
    "json",
    "write-images",
    "min-psnr",
    "min-within2",
    "min-coverage" };
  return keys;
}

bool Contains(const std::vector<std::string>& list, const std::string& key)
{
  return std::find(list.begin(), list.end(), key) != list.end();
}

bool IsKnownKey(const std::string& key)
{
  return Contains(RepeatableKeys(), key) || Contains(BooleanKeys(), key) ||
    Contains(ValueKeys(), key);
}

/** Apply one `key = value` (already expanded) to the options. */
void Apply(Options& o, const std::string& key, const std::string& value)
{
  if (value.empty())
  {
    throw UsageError(key + " needs a non-empty value");
  }
  if (key == "name")
  {
    o.Name = value;
  }
  else if (key == "description")
  {
    o.Description = value;
  }
  else if (key == "note")
  {
    o.Note = o.Note.empty() ? value : o.Note + " " + value;
  }
  else if (key == "define")
  {
    const auto eq = value.find('=');
    if (eq == std::string::npos || eq == 0)
    {
      throw UsageError("define: '" + value + "' must be NAME=VALUE");
    }
    o.Defines[value.substr(0, eq)] = value.substr(eq + 1);
  }
  else if (key == "volume")
  {
    o.Volume = value;
  }
  else if (key == "skip-if-missing")
  {
    o.SkipIfMissing = Boolean(key, value);
  }
  else if (key == "phantom-size")
  {
    Sizes(key, value, 3, 2, 512, o.PhantomSize);
  }
  else if (key == "phantom-type")
  {
    o.PhantomType =
      CheckChoice(key, value, { "uchar", "short", "ushort", "int", "float", "double" });
  }
  else if (key == "spacing")
  {
    const auto v = Numbers(key, value, 3);
    for (int i = 0; i < 3; ++i)
    {
      if (!(v[i] > 0.0))
      {
        throw UsageError("spacing: '" + value + "' must be three numbers > 0");
      }
      o.Spacing[i] = v[i];
    }
    o.SpacingGiven = true;
  }
  else if (key == "transfer-function")
  {
    o.TransferFunction = CheckChoice(key,
      value,
      { "phantom", "phantom-iso", "ct-bone-skin", "grayscale-ramp", "tissue", "faint" });
  }
  else if (key == "interpolation")
  {
    o.Interpolation = CheckChoice(key, value, { "nearest", "linear" });
  }
  else if (key == "scalar-opacity-unit-distance")
  {
    o.ScalarOpacityUnitDistance = NumberAtLeast(key, value, 0.0, true);
  }
  else if (key == "shade")
  {
    o.Shade = Boolean(key, value);
  }
  else if (key == "ambient")
  {
    o.Ambient = NumberAtLeast(key, value, 0.0, false);
  }
  else if (key == "diffuse")
  {
    o.Diffuse = NumberAtLeast(key, value, 0.0, false);
  }
  else if (key == "specular")
  {
    o.Specular = NumberAtLeast(key, value, 0.0, false);
  }
  else if (key == "specular-power")
  {
    o.SpecularPower = NumberIn(key, value, 0.0, 128.0);
  }
  else if (key == "blend")
  {
    o.Blend = CheckChoice(key, value, { "composite", "isosurface" });
  }
  else if (key == "iso" || key == "iso-normalized")
  {
    o.IsoValues.push_back({ Number(key, value), key == "iso-normalized" });
  }
  else if (key == "clip" || key == "clip-relative")
  {
    if (value == "none")
    {
      o.Planes.clear();
      return;
    }
    const auto v = Numbers(key, value, 6);
    Plane p{ { v[0], v[1], v[2] }, { v[3], v[4], v[5] }, key == "clip-relative" };
    if (vtkMath::Norm(p.Normal) == 0.0)
    {
      throw UsageError(key + ": '" + value + "' has a zero normal");
    }
    if (o.Planes.size() >= 8)
    {
      throw UsageError(key + ": at most 8 clipping planes");
    }
    o.Planes.push_back(p);
  }
  else if (key == "vtk-compatible-clipping")
  {
    o.VTKCompatibleClipping = Boolean(key, value);
  }
  else if (key == "classification")
  {
    o.Classification =
      CheckChoice(key, value, { "transfer-function", "lookup-table", "grayscale" });
  }
  else if (key == "compositing")
  {
    o.Compositing = CheckChoice(key, value, { "corrected", "first-order" });
  }
  else if (key == "clip-mode")
  {
    o.ClipMode = CheckChoice(key, value, { "all", "wedge" });
  }
  else if (key == "iso-model")
  {
    o.IsoModel = CheckChoice(key, value, { "vtk", "lab" });
  }
  else if (key == "gradient-step")
  {
    o.GradientStep = NumberIn(key, value, 1e-6, 1000.0);
  }
  else if (key == "camera")
  {
    std::vector<std::string> names = CameraPresetNames();
    names.insert(names.begin(), "reset");
    o.Camera = CheckChoice(key, value, names);
  }
  else if (key == "azimuth")
  {
    o.Azimuth = Number(key, value);
  }
  else if (key == "elevation")
  {
    o.Elevation = Number(key, value);
  }
  else if (key == "roll")
  {
    o.Roll = Number(key, value);
  }
  else if (key == "view-angle")
  {
    o.ViewAngle = NumberIn(key, value, 1e-3, 179.0);
    o.ViewAngleGiven = true;
  }
  else if (key == "parallel")
  {
    o.Parallel = Boolean(key, value);
  }
  else if (key == "zoom")
  {
    o.Zoom = NumberAtLeast(key, value, 0.0, true);
  }
  else if (key == "position" || key == "position-relative")
  {
    const auto v = Numbers(key, value, 3);
    std::copy(v.begin(), v.end(), o.Position);
    o.HavePosition = true;
    o.PositionRelative = key == "position-relative";
  }
  else if (key == "focal-point" || key == "focal-point-relative")
  {
    const auto v = Numbers(key, value, 3);
    std::copy(v.begin(), v.end(), o.FocalPoint);
    o.HaveFocalPoint = true;
    o.FocalPointRelative = key == "focal-point-relative";
  }
  else if (key == "view-up")
  {
    const auto v = Numbers(key, value, 3);
    std::copy(v.begin(), v.end(), o.ViewUp);
    if (vtkMath::Norm(o.ViewUp) == 0.0)
    {
      throw UsageError("view-up: '" + value + "' is a zero vector");
    }
    o.HaveViewUp = true;
  }
  else if (key == "clipping-range")
  {
    const auto v = Numbers(key, value, 2);
    if (!(v[0] > 0.0) || !(v[1] > v[0]))
    {
      throw UsageError("clipping-range: '" + value + "' must be NEAR,FAR with 0 < NEAR < FAR");
    }
    o.ClippingRange[0] = v[0];
    o.ClippingRange[1] = v[1];
    o.HaveClippingRange = true;
  }
  else if (key == "sample-distance")
  {
    o.SampleDistance = NumberAtLeast(key, value, 0.0, true);
  }
  else if (key == "sample-distance-voxels")
  {
    o.SampleDistanceVoxels = NumberAtLeast(key, value, 0.0, true);
    o.SampleDistance = 0.0;
  }
  else if (key == "jitter")
  {
    o.Jitter = Boolean(key, value);
  }
  else if (key == "size")
  {
    int wh[2];
    Sizes(key, value, 2, MinImageSize, MaxImageSize, wh);
    o.Width = wh[0];
    o.Height = wh[1];
  }
  else if (key == "heat-scale")
  {
    o.HeatScale = static_cast<int>(NumberIn(key, value, 1, 255));
  }
  else if (key == "output-prefix")
  {
    o.OutputPrefix = value;
  }
  else if (key == "json")
  {
    o.Json = value;
  }
  else if (key == "write-images")
  {
    o.WriteImages = CheckChoice(key, value, { "always", "on-failure", "never" });
  }
  else if (key == "min-psnr")
  {
    o.MinPSNR = Number(key, value);
  }
  else if (key == "min-within2")
  {
    const double v = Number(key, value);
    if (v < 0.0 || v > 1.0)
    {
      throw UsageError(
        "min-within2: " + value + " is out of range (a fraction 0..1, e.g. 0.995 for 99.5%)");
    }
    o.MinWithin2 = v;
  }
  else if (key == "min-coverage")
  {
    o.MinCoverage = NumberIn(key, value, 0.0, 1.0);
  }
  else
  {
    throw UsageError("unknown setting '" + key + "'");
  }
}

/** ${NAME} -> defines[NAME], else the environment's NAME; anything else is an error. */
std::string Expand(const std::string& value,
  const std::map<std::string, std::string>& defines,
  const std::string& where)
{
  std::string out;
  size_t i = 0;
  while (i < value.size())
  {
    if (value.compare(i, 2, "${") == 0)
    {
      const auto close = value.find('}', i + 2);
      if (close == std::string::npos)
      {
        throw UsageError(where + ": unterminated '${' in '" + value + "'");
      }
      const std::string name = value.substr(i + 2, close - i - 2);
      const auto it = defines.find(name);
      const char* env = std::getenv(name.c_str());
      if (it != defines.end())
      {
        out += it->second;
      }
      else if (env && *env)
      {
        out += env;
      }
      else
      {
        throw UsageError(where + ": ${" + name + "} is not defined (give --define " + name +
          "=VALUE or set " + name + " in the environment)");
      }
      i = close + 1;
    }
    else
    {
      out += value[i++];
    }
  }
  return out;
}

struct Setting
{
  std::string Key;
  std::string Value;
  std::string Where; // "file:line" or "command line"
};

/** The scene file's settings, in order. */
std::vector<Setting> ReadSceneFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw UsageError("scene-file: cannot open '" + path + "'");
  }
  std::vector<Setting> settings;
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::string where = path + ":" + std::to_string(number);
    // A comment: '#' at the start of the line or after a blank.
    for (size_t i = 0; i < line.size(); ++i)
    {
      if (line[i] == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1]))))
      {
        line.erase(i);
        break;
      }
    }
    line = Trim(line);
    if (line.empty())
    {
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
    {
      throw UsageError(where + ": expected 'key = value', got '" + line + "'");
    }
    const std::string key = Trim(line.substr(0, eq));
    const std::string value = Trim(line.substr(eq + 1));
    if (!IsKnownKey(key) || key == "define")
    {
      throw UsageError(where + ": unknown key '" + key + "' (see --help)");
    }
    settings.push_back({ key, value, where });
  }
  return settings;
}

Options ParseArguments(int argc, char* argv[])
{
  Options options;
  std::vector<Setting> commandLine;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--")
    {
      throw UsageError("unexpected argument '" + arg + "' (options start with --)");
    }
    std::string key = arg.substr(2);
    std::string value;
    bool hasValue = false;
    const auto eq = key.find('=');
    if (eq != std::string::npos)
    {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
      hasValue = true;
    }
    if (key == "help" || key == "print-gl-info")
    {
      if (hasValue)
      {
        throw UsageError("--" + key + " takes no value");
      }
      (key == "help" ? options.Help : options.PrintGLInfo) = true;
      continue;
    }
    if (key != "scene-file" && !IsKnownKey(key))
    {
      throw UsageError("unknown option '--" + key + "' (see --help)");
    }
    if (!hasValue)
    {
      const bool boolean = Contains(BooleanKeys(), key);
      const bool next = i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0;
      if (boolean)
      {
        value = next && IsBooleanWord(argv[i + 1]) ? argv[++i] : "on";
      }
      else if (next)
      {
        value = argv[++i];
      }
      else
      {
        throw UsageError("--" + key + " needs a value");
      }
    }
    if (key == "scene-file")
    {
      if (!options.SceneFile.empty())
      {
        throw UsageError("--scene-file given twice");
      }
      options.SceneFile = value;
      continue;
    }
    commandLine.push_back({ key, value, "--" + key });
  }
  if (options.Help || options.PrintGLInfo)
  {
    return options;
  }

  // Defines first (the scene file's values may use them).
  for (const Setting& s : commandLine)
  {
    if (s.Key == "define")
    {
      Apply(options, s.Key, s.Value);
    }
  }

  // The file's settings, minus the repeatable lists the command line replaces.
  std::vector<Setting> settings;
  if (!options.SceneFile.empty())
  {
    for (Setting& s : ReadSceneFile(options.SceneFile))
    {
      const bool replaced = Contains(RepeatableKeys(), s.Key) &&
        std::any_of(commandLine.begin(),
          commandLine.end(),
          [&](const Setting& c)
          {
            // --clip and --clip-relative share one list, as do --iso and --iso-normalized.
            auto family = [](const std::string& k) { return k.substr(0, k.find('-')); };
            return family(c.Key) == family(s.Key);
          });
      if (!replaced)
      {
        s.Value = Expand(s.Value, options.Defines, s.Where);
        settings.push_back(s);
      }
    }
  }
  for (const Setting& s : commandLine)
  {
    if (s.Key != "define")
    {
      settings.push_back(s);
    }
  }
  const fs::path base =
    options.SceneFile.empty() ? fs::path() : fs::path(options.SceneFile).parent_path();
  for (const Setting& s : settings)
  {
    try
    {
      std::string value = s.Value;
      // Relative paths in a scene file are relative to the file.
      const bool fromFile = s.Where.rfind("--", 0) != 0;
      if (fromFile && s.Key == "volume" && value != "phantom" && fs::path(value).is_relative())
      {
        value = (base / value).lexically_normal().string();
      }
      Apply(options, s.Key, value);
    }
    catch (const UsageError& e)
    {
      // Apply names the key ("size: ..."): on the command line say "--size: ...", in a
      // file "scene.scene:12: size: ...".
      std::string message = e.what();
      const bool fromFile = s.Where.rfind("--", 0) != 0;
      if (!fromFile && message.rfind(s.Key + ":", 0) == 0)
      {
        message = "--" + message;
      }
      else
      {
        message = s.Where + ": " + message;
      }
      throw UsageError(message);
    }
  }

  // Whole-scene checks.
  if (options.Name.empty())
  {
    options.Name = options.SceneFile.empty() ? std::string("scene")
                                             : fs::path(options.SceneFile).stem().string();
  }
  if (options.OutputPrefix.empty())
  {
    options.OutputPrefix = options.Name;
  }
  if (options.Json.empty())
  {
    options.Json = options.OutputPrefix + ".json";
  }
  const bool phantom = options.Volume == "phantom";
  if (!phantom && options.SpacingGiven)
  {
    throw UsageError("spacing applies to the phantom only (the file's spacing is used)");
  }
  if (options.Blend == "isosurface" && options.IsoValues.empty())
  {
    throw UsageError("blend = isosurface needs at least one iso or iso-normalized value");
  }
  if (options.Blend != "isosurface" && !options.IsoValues.empty())
  {
    throw UsageError("iso values need blend = isosurface");
  }
  if (options.Classification == "lookup-table" && options.TransferFunction != "tissue")
  {
    throw UsageError("classification = lookup-table (the lab's table) needs "
                     "transfer-function = tissue (VTK's mapper renders the same bands)");
  }
  if (options.Classification == "grayscale" && options.TransferFunction != "grayscale-ramp")
  {
    throw UsageError("classification = grayscale needs transfer-function = grayscale-ramp "
                     "(its transfer-function twin, for VTK's mapper)");
  }
  if (options.ClipMode == "wedge" && options.Planes.size() < 2)
  {
    throw UsageError("clip-mode = wedge needs two clipping planes");
  }
  return options;
}

//------------------------------------------------------------------------------
// The scene.

int PhantomScalarType(const std::string& name)
{
  static const std::map<std::string, int> types = { { "uchar", VTK_UNSIGNED_CHAR },
    { "short", VTK_SHORT },
    { "ushort", VTK_UNSIGNED_SHORT },
    { "int", VTK_INT },
    { "float", VTK_FLOAT },
    { "double", VTK_DOUBLE } };
  return types.at(name);
}

/**
 * Opacities at or below 1e-4 (which VTK 9.1 leaves uncorrected): soft tissue faint and
 * white at 8e-5 per unit, bone (d >= 0.5) at 0.05.
 */
void FaintTransferFunction(vtkVolumeProperty* property, const double range[2])
{
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s(0.0), 1.0, 1.0, 1.0);
  color->AddRGBPoint(s(1.0), 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s(0.0), 0.0);
  opacity->AddPoint(s(0.1), 0.0);
  opacity->AddPoint(s(0.12), 8e-5);
  opacity->AddPoint(s(0.45), 8e-5);
  opacity->AddPoint(s(0.5), 0.05);
  opacity->AddPoint(s(1.0), 0.05);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
}

struct Scene
{
  vtkSmartPointer<vtkImageData> Image;
  std::string VolumeText; // for the report
  double Range[2] = { 0, 1 };
  double SampleDistance = 0.5;
  vtkSmartPointer<vtkVolumeProperty> Property;
  std::vector<vtkSmartPointer<vtkPlane>> Planes;
};

/** A point given in fractions of the bounds, or as it is. */
void Place(const double in[3], bool relative, const double bounds[6], double out[3])
{
  for (int a = 0; a < 3; ++a)
  {
    out[a] = relative ? bounds[2 * a] + in[a] * (bounds[2 * a + 1] - bounds[2 * a]) : in[a];
  }
}

Scene MakeScene(const Options& o)
{
  Scene scene;
  std::string error;
  if (o.Volume == "phantom")
  {
    vtkNew<vtkRayMarchPhantomSource> source;
    source->SetDimensions(o.PhantomSize[0], o.PhantomSize[1], o.PhantomSize[2]);
    source->SetSpacing(o.Spacing[0], o.Spacing[1], o.Spacing[2]);
    source->SetOutputScalarType(PhantomScalarType(o.PhantomType));
    source->Update();
    scene.Image = source->GetOutput();
    std::ostringstream os;
    os << "phantom " << o.PhantomSize[0] << "x" << o.PhantomSize[1] << "x" << o.PhantomSize[2]
       << " " << o.PhantomType << ", spacing " << Join3(o.Spacing);
    scene.VolumeText = os.str();
  }
  else
  {
    std::error_code ec;
    if (!fs::exists(o.Volume, ec))
    {
      if (o.SkipIfMissing)
      {
        throw Skipped("the volume '" + o.Volume + "' is not on this machine");
      }
      throw RuntimeError("the volume '" + o.Volume + "' does not exist");
    }
    scene.Image = ReadVolume(o.Volume, error);
    if (!scene.Image)
    {
      throw RuntimeError(error);
    }
    int dims[3];
    scene.Image->GetDimensions(dims);
    std::ostringstream os;
    os << fs::path(o.Volume).filename().string() << " " << dims[0] << "x" << dims[1] << "x"
       << dims[2] << " " << scene.Image->GetPointData()->GetScalars()->GetDataTypeAsString()
       << ", spacing " << Join3(scene.Image->GetSpacing());
    scene.VolumeText = os.str();
  }
  vtkDataArray* scalars = scene.Image ? scene.Image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scene.Image->GetNumberOfPoints() == 0)
  {
    throw RuntimeError("the volume has no point scalars");
  }
  scalars->GetFiniteRange(scene.Range, 0);

  // The sample distance, and a step VTK's unbounded loop could not finish.
  const double* spacing = scene.Image->GetSpacing();
  const double smallest =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  scene.SampleDistance =
    o.SampleDistance > 0.0 ? o.SampleDistance : o.SampleDistanceVoxels * smallest;
  if (!(scene.SampleDistance > 0.0) || !std::isfinite(scene.SampleDistance))
  {
    throw RuntimeError("the volume's spacing gives no sample distance: give sample-distance");
  }
  double bounds[6];
  scene.Image->GetBounds(bounds);
  const double diagonal = std::sqrt(
    vtkMath::Distance2BetweenPoints(std::array<double, 3>{ bounds[0], bounds[2], bounds[4] }.data(),
      std::array<double, 3>{ bounds[1], bounds[3], bounds[5] }.data()));
  if (diagonal / scene.SampleDistance > vtkRayMarchVolumeMapper::HardSampleLimit)
  {
    std::ostringstream os;
    os << "sample distance " << scene.SampleDistance
       << " is too small for this volume: a ray would take up to "
       << static_cast<long long>(diagonal / scene.SampleDistance) << " samples (at most "
       << vtkRayMarchVolumeMapper::HardSampleLimit << ")";
    throw RuntimeError(os.str());
  }

  // The property, shared by both mappers.
  scene.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkVolumeProperty* property = scene.Property;
  if (o.TransferFunction == "phantom" || o.TransferFunction == "phantom-iso")
  {
    vtkRayMarchPhantomSource::ApplyTransferFunction(
      property, scene.Range, o.TransferFunction == "phantom-iso");
  }
  else if (o.TransferFunction == "faint")
  {
    FaintTransferFunction(property, scene.Range);
  }
  else if (o.TransferFunction == "tissue")
  {
    vtkRayMarchTissuePreset::ApplyToProperty(property, scene.Range);
  }
  else if (!ApplyTransferFunctionPreset(o.TransferFunction, scene.Range, property, error))
  {
    throw RuntimeError(error);
  }
  if (o.Interpolation == "linear")
  {
    property->SetInterpolationTypeToLinear();
  }
  else
  {
    property->SetInterpolationTypeToNearest();
  }
  property->SetScalarOpacityUnitDistance(o.ScalarOpacityUnitDistance);
  property->SetShade(o.Shade ? 1 : 0);
  property->SetAmbient(o.Ambient);
  property->SetDiffuse(o.Diffuse);
  property->SetSpecular(o.Specular);
  property->SetSpecularPower(o.SpecularPower);
  for (size_t i = 0; i < o.IsoValues.size(); ++i)
  {
    const IsoValue& iso = o.IsoValues[i];
    const double value =
      iso.Normalized ? scene.Range[0] + iso.Value * (scene.Range[1] - scene.Range[0]) : iso.Value;
    property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), value);
  }

  // Clipping planes in world coordinates (the volume is not transformed).
  for (const Plane& p : o.Planes)
  {
    double origin[3];
    Place(p.Origin, p.Relative, bounds, origin);
    auto plane = vtkSmartPointer<vtkPlane>::New();
    plane->SetOrigin(origin);
    plane->SetNormal(p.Normal[0], p.Normal[1], p.Normal[2]);
    scene.Planes.push_back(plane);
  }
  return scene;
}

void ArrangeCamera(const Options& o, vtkRenderer* renderer, const double bounds[6])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  renderer->ResetCamera(bounds);
  std::string error;
  if (o.Camera != "reset" && !ApplyCameraPreset(o.Camera, renderer, bounds, error))
  {
    throw RuntimeError(error);
  }
  if (o.ViewAngleGiven)
  {
    camera->SetViewAngle(o.ViewAngle);
  }
  camera->SetParallelProjection(o.Parallel ? 1 : 0);
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Roll(o.Roll);
  const bool explicitPlacement = o.HavePosition || o.HaveFocalPoint || o.HaveViewUp;
  if (o.Camera != "inside" && !explicitPlacement)
  {
    renderer->ResetCamera(bounds); // fit again: the same distance, the parallel scale
  }
  if (explicitPlacement)
  {
    double p[3];
    if (o.HavePosition)
    {
      Place(o.Position, o.PositionRelative, bounds, p);
      camera->SetPosition(p);
    }
    if (o.HaveFocalPoint)
    {
      Place(o.FocalPoint, o.FocalPointRelative, bounds, p);
      camera->SetFocalPoint(p);
    }
    if (o.HaveViewUp)
    {
      camera->SetViewUp(o.ViewUp[0], o.ViewUp[1], o.ViewUp[2]);
    }
    camera->OrthogonalizeViewUp();
  }
  camera->Zoom(o.Zoom);
  if (o.HaveClippingRange)
  {
    camera->SetClippingRange(o.ClippingRange[0], o.ClippingRange[1]);
  }
  else
  {
    renderer->ResetCameraClippingRange(bounds);
  }
}

//------------------------------------------------------------------------------
// Rendering.

struct GLInfo
{
  std::string Vendor, Renderer, Version;
};

GLInfo QueryGLInfo(vtkRenderWindow* window)
{
  GLInfo info;
  window->MakeCurrent();
  auto text = [](GLenum name)
  {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("unknown");
  };
  info.Vendor = text(GL_VENDOR);
  info.Renderer = text(GL_RENDERER);
  info.Version = text(GL_VERSION);
  return info;
}

/** Render, then read the frame back. */
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  return CaptureImage(window);
}

void Write(vtkImageData* image, const std::string& path)
{
  if (!WritePNG(image, path))
  {
    throw RuntimeError("writing '" + path + "' failed");
  }
}

struct VTKDifference
{
  int Threshold = 0;
  double ThresholdedError = 0.0;
  double Error = 0.0;
};

/** vtkImageDifference as vtkTesting::RegressionTest (VTK 9.1) runs it: its defaults. */
VTKDifference ImageDifference(vtkImageData* test, vtkImageData* baseline)
{
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(test);
  difference->SetImageData(baseline);
  difference->Update();
  VTKDifference d;
  d.Threshold = difference->GetThreshold();
  d.ThresholdedError = difference->GetThresholdedError();
  d.Error = difference->GetError();
  return d;
}

std::string JsonString(const std::string& text)
{
  std::ostringstream os;
  os << '"';
  for (unsigned char c : text)
  {
    if (c == '"' || c == '\\')
    {
      os << '\\' << c;
    }
    else if (c < 0x20)
    {
      os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
         << std::dec << std::setfill(' ');
    }
    else
    {
      os << c;
    }
  }
  os << '"';
  return os.str();
}

std::string JsonNumber(double v)
{
  if (std::isnan(v))
  {
    return "null";
  }
  if (std::isinf(v))
  {
    return v > 0 ? "1e999" : "-1e999"; // parsers read these as +-infinity
  }
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

/** The prefix's folder, created when missing. */
void PrepareOutput(const std::string& path)
{
  const fs::path folder = fs::absolute(path).parent_path();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
  {
    throw RuntimeError("cannot create the output folder '" + folder.string() +
      "': " + (ec ? ec.message() : std::string("not a folder")));
  }
}

std::string FormatPSNR(double psnr)
{
  if (std::isinf(psnr))
  {
    return "inf";
  }
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << psnr;
  return os.str();
}

std::string OnOff(bool on)
{
  return on ? "on" : "off";
}

int Run(const Options& o)
{
  Scene scene = MakeScene(o);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(o.Width, o.Height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(renderer);
  CheckDisplay(window);

  // Ours, with VTK's behaviour unless the scene asks for the lab's.
  vtkNew<vtkRayMarchVolumeMapper> ours;
  ours->SetInputData(scene.Image);
  ours->SetSampleDistance(scene.SampleDistance);
  ours->SetMaximumNumberOfSamples(0);
  ours->SetUseJittering(o.Jitter ? 1 : 0);
  ours->SetVTKCompatibleClipping(o.VTKCompatibleClipping ? 1 : 0);
  ours->SetCompositing(o.Compositing == "first-order" ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                                      : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  ours->SetClipMode(o.ClipMode == "wedge" ? vtkRayMarchVolumeMapper::CLIP_WEDGE
                                          : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  ours->SetIsoSurfaceModel(o.IsoModel == "lab" ? vtkRayMarchVolumeMapper::LAB_ISOSURFACE
                                               : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
  ours->SetGradientStep(o.GradientStep);
  if (o.Classification == "lookup-table")
  {
    ours->SetClassificationToLookupTable();
    ours->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
    ours->SetLookupTableInterpolation(
      o.Interpolation == "linear" ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  }
  else if (o.Classification == "grayscale")
  {
    ours->SetClassificationToGrayscale();
  }

  // VTK's, as its GPU tests set it up.
  vtkNew<vtkGPUVolumeRayCastMapper> theirs;
  theirs->SetInputData(scene.Image);
  theirs->SetAutoAdjustSampleDistances(0);
  theirs->SetLockSampleDistanceToInputSpacing(0);
  theirs->SetSampleDistance(static_cast<float>(scene.SampleDistance));
  theirs->SetUseJittering(o.Jitter ? 1 : 0);

  for (vtkVolumeMapper* mapper :
    { static_cast<vtkVolumeMapper*>(ours), static_cast<vtkVolumeMapper*>(theirs) })
  {
    mapper->SetBlendMode(o.Blend == "isosurface" ? vtkVolumeMapper::ISOSURFACE_BLEND
                                                 : vtkVolumeMapper::COMPOSITE_BLEND);
    for (const auto& plane : scene.Planes)
    {
      mapper->AddClippingPlane(plane);
    }
  }

  vtkNew<vtkVolume> volume;
  volume->SetMapper(ours);
  volume->SetProperty(scene.Property);
  renderer->AddVolume(volume);
  double bounds[6];
  volume->GetBounds(bounds);
  ArrangeCamera(o, renderer, bounds);

  vtkNew<RenderErrors> errors;
  errors->Start();
  auto imageOurs = Capture(window);
  const GLInfo gl = QueryGLInfo(window);
  volume->SetMapper(theirs);
  auto imageVTK = Capture(window);
  errors->Stop();
  if (!errors->First.empty())
  {
    throw RuntimeError("rendering failed: " + errors->First);
  }

  const auto m = vtkRayMarchImageMetrics::Compare(imageOurs, imageVTK);
  if (!m.Valid)
  {
    throw RuntimeError("cannot compare the images: " + m.Error);
  }
  const VTKDifference vd = ImageDifference(imageOurs, imageVTK);

  // Thresholds.
  const bool havePSNR = !std::isnan(o.MinPSNR), haveWithin2 = !std::isnan(o.MinWithin2);
  const bool checked = havePSNR || haveWithin2;
  const bool psnrOK = !havePSNR || m.PSNR >= o.MinPSNR;
  const bool within2OK = !haveWithin2 || m.Within2 >= o.MinWithin2;
  const bool coverageOK = !checked || m.Coverage >= o.MinCoverage;
  const bool pass = psnrOK && within2OK && coverageOK;

  // Images.
  const std::string prefix = o.OutputPrefix;
  PrepareOutput(prefix + "-raymarch.png");
  const bool writeImages = o.WriteImages == "always" || (o.WriteImages == "on-failure" && !pass);
  std::vector<std::string> written;
  if (writeImages)
  {
    Write(imageOurs, prefix + "-raymarch.png");
    Write(imageVTK, prefix + "-vtk.png");
    auto heat = vtkRayMarchImageMetrics::HeatMap(imageOurs, imageVTK, o.HeatScale);
    if (!heat)
    {
      throw RuntimeError("cannot make the heat map");
    }
    Write(heat, prefix + "-diff.png");
    written = { prefix + "-raymarch.png", prefix + "-vtk.png", prefix + "-diff.png" };
  }

  // Text.
  vtkCamera* camera = renderer->GetActiveCamera();
  std::ostringstream settings;
  settings << "sample distance " << scene.SampleDistance << ", " << o.Interpolation << ", tf "
           << o.TransferFunction << ", shade " << OnOff(o.Shade) << ", blend " << o.Blend;
  if (!scene.Planes.empty())
  {
    settings << ", " << scene.Planes.size() << " clipping plane(s) ("
             << (o.VTKCompatibleClipping ? "VTK-compatible" : "exact") << " placement)";
  }
  if (o.Jitter)
  {
    settings << ", jitter on (the noises differ: not a parity scene)";
  }
  std::ostringstream oursOnly;
  oursOnly << "classification " << o.Classification << ", compositing " << o.Compositing
           << ", clip mode " << o.ClipMode << ", iso model " << o.IsoModel << ", gradient step "
           << o.GradientStep;
  std::ostringstream cameraText;
  cameraText << (camera->GetParallelProjection() ? "parallel" : "perspective") << ", position "
             << Join3(camera->GetPosition()) << ", focal point " << Join3(camera->GetFocalPoint())
             << ", view up " << Join3(camera->GetViewUp()) << ", view angle "
             << camera->GetViewAngle() << ", clipping range " << camera->GetClippingRange()[0]
             << " " << camera->GetClippingRange()[1];

  std::cout << "scene: " << o.Name << (o.SceneFile.empty() ? "" : " (" + o.SceneFile + ")") << "\n"
            << "volume: " << scene.VolumeText << ", range " << scene.Range[0] << ".."
            << scene.Range[1] << "\n"
            << "settings: " << settings.str() << ", " << o.Width << "x" << o.Height << "\n"
            << "raymarch only: " << oursOnly.str() << "\n"
            << "camera: " << cameraText.str() << "\n"
            << "OpenGL: " << gl.Renderer << " | " << gl.Version << "\n"
            << "PSNR:            " << FormatPSNR(m.PSNR) << " dB\n"
            << std::fixed << std::setprecision(4) << "RMSE:            " << m.RMSE << " levels\n"
            << "max difference:  " << m.MaxDifference << " levels\n"
            << std::setprecision(3) << "within 1/255:    " << 100.0 * m.Within1 << " %\n"
            << "within 2/255:    " << 100.0 * m.Within2 << " %\n"
            << std::setprecision(5) << "SSIM:            " << m.SSIM << "\n"
            << std::setprecision(1) << "coverage:        " << 100.0 * m.Coverage << " %\n"
            << std::setprecision(4) << "vtkImageDifference (threshold " << vd.Threshold
            << "): thresholded error " << vd.ThresholdedError << ", error " << vd.Error
            << " (vtkRegressionTestImage passes at <= " << VTKRegressionThreshold << ")\n";
  if (checked)
  {
    std::cout << std::defaultfloat << std::setprecision(6) << "thresholds:";
    if (havePSNR)
    {
      std::cout << " PSNR >= " << o.MinPSNR << " dB (" << (psnrOK ? "met" : "MISSED") << ")";
    }
    if (haveWithin2)
    {
      std::cout << " within 2/255 >= " << 100.0 * o.MinWithin2 << " % ("
                << (within2OK ? "met" : "MISSED") << ")";
    }
    std::cout << " coverage >= " << 100.0 * o.MinCoverage << " % ("
              << (coverageOK ? "met" : "MISSED") << ")\n";
  }
  for (const std::string& path : written)
  {
    std::cout << "wrote: " << path << "\n";
  }

  // JSON.
  PrepareOutput(o.Json);
  std::ofstream json(o.Json);
  json << "{\n"
       << "  \"scene\": " << JsonString(o.Name) << ",\n"
       << "  \"scene_file\": " << JsonString(o.SceneFile) << ",\n"
       << "  \"description\": " << JsonString(o.Description) << ",\n"
       << "  \"note\": " << JsonString(o.Note) << ",\n"
       << "  \"volume\": " << JsonString(scene.VolumeText) << ",\n"
       << "  \"scalar_range\": [" << JsonNumber(scene.Range[0]) << ", "
       << JsonNumber(scene.Range[1]) << "],\n"
       << "  \"settings\": " << JsonString(settings.str()) << ",\n"
       << "  \"raymarch_only\": " << JsonString(oursOnly.str()) << ",\n"
       << "  \"camera\": " << JsonString(cameraText.str()) << ",\n"
       << "  \"image_size\": [" << o.Width << ", " << o.Height << "],\n"
       << "  \"sample_distance\": " << JsonNumber(scene.SampleDistance) << ",\n"
       << "  \"jitter\": " << (o.Jitter ? "true" : "false") << ",\n"
       << "  \"gl_vendor\": " << JsonString(gl.Vendor) << ",\n"
       << "  \"gl_renderer\": " << JsonString(gl.Renderer) << ",\n"
       << "  \"gl_version\": " << JsonString(gl.Version) << ",\n"
       << "  \"vtk_version\": " << JsonString(vtkVersion::GetVTKVersion()) << ",\n"
       << "  \"psnr\": " << JsonNumber(m.PSNR) << ",\n"
       << "  \"rmse\": " << JsonNumber(m.RMSE) << ",\n"
       << "  \"max_difference\": " << m.MaxDifference << ",\n"
       << "  \"within1\": " << JsonNumber(m.Within1) << ",\n"
       << "  \"within2\": " << JsonNumber(m.Within2) << ",\n"
       << "  \"ssim\": " << JsonNumber(m.SSIM) << ",\n"
       << "  \"coverage\": " << JsonNumber(m.Coverage) << ",\n"
       << "  \"vtk_image_difference\": {\"threshold\": " << vd.Threshold
       << ", \"thresholded_error\": " << JsonNumber(vd.ThresholdedError)
       << ", \"error\": " << JsonNumber(vd.Error) << ", \"regression_test_passes\": "
       << (vd.ThresholdedError <= VTKRegressionThreshold ? "true" : "false") << "},\n"
       << "  \"min_psnr\": " << JsonNumber(o.MinPSNR) << ",\n"
       << "  \"min_within2\": " << JsonNumber(o.MinWithin2) << ",\n"
       << "  \"min_coverage\": " << JsonNumber(checked ? o.MinCoverage : std::nan("")) << ",\n"
       << "  \"checked\": " << (checked ? "true" : "false") << ",\n"
       << "  \"pass\": " << (pass ? "true" : "false") << ",\n"
       << "  \"images\": [";
  for (size_t i = 0; i < written.size(); ++i)
  {
    json << (i ? ", " : "") << JsonString(fs::absolute(written[i]).lexically_normal().string());
  }
  json << "]\n}\n";
  json.close();
  if (!json)
  {
    throw RuntimeError("writing '" + o.Json + "' failed");
  }
  std::cout << "wrote: " << o.Json << "\n";

  if (!pass)
  {
    std::cout << "result: FAILED (images under " << prefix << "-*.png)\n";
    return ExitThresholdMissed;
  }
  std::cout << "result: " << (checked ? "passed" : "done (no thresholds)") << "\n";
  return 0;
}

int PrintGLInfo()
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(16, 16);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  CheckDisplay(window);
  window->Render();
  const GLInfo gl = QueryGLInfo(window);
  std::cout << "GL_VENDOR: " << gl.Vendor << "\n"
            << "GL_RENDERER: " << gl.Renderer << "\n"
            << "GL_VERSION: " << gl.Version << "\n"
            << "VTK: " << vtkVersion::GetVTKVersion() << "\n";
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  return RunProgram(
    Program,
    [&] { return ParseArguments(argc, argv); },
    PrintUsage,
    [](const Options& options)
    {
      try
      {
        return options.PrintGLInfo ? PrintGLInfo() : Run(options);
      }
      catch (const Skipped& e)
      {
        std::cout << "skipped: " << e.what() << "\n";
        return ExitSkipped;
      }
    });
}
