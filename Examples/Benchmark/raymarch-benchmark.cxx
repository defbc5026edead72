// raymarch-benchmark: speed versus accuracy of vtkRayMarchVolumeMapper ("raymarch") and
// vtkGPUVolumeRayCastMapper ("vtk"), every image measured against the CPU reference
// vtkRayMarchReferenceRenderer (double precision, 1/32-voxel segments, exact exponentials).
//
// What it measures, in one process and one render window:
// - sweeps of the sample distance (4, 2, 1, 1/2, 1/4, 1/8 voxel), jitter off/on, both
//   compositing models (ours: opacity-corrected and first-order; VTK: corrected only) and,
//   on the isosurface scene, the gradient step h (ours: 0.5, 1, 2; VTK: 1);
// - how the cost grows with the volume size (phantom 64^3 .. 256^3, 512^3 on request) and the
//   image size;
// - a ceiling: millions of samples per second of our mapper in its cheapest configuration
//   against a minimal GLSL ray marcher drawn with VTK's shader cache in the same context.
// - the cost of each feature of ours alone (--features: phantom, 1/2 voxel, our mapper only):
//   classification, compositing, jitter, clipping, shading, isosurfaces, hit refinement,
//   opaque geometry, empty-space skipping, pre-integration, over the bare composite shader.
// Frame times are medians of N finished frames (glFinish before the clock stops; GL timer
// queries too when the context has them), the two mappers alternating A B A B, each timed
// frame after an untimed one of the same mapper and setting; in the sweeps the settings
// take turns (round robin), so that a drifting load on a shared machine shifts them alike.
// Run with --help for the options.
//
// Output (in --output, default ./benchmark-results): results.csv, results.json, summary.md,
// performance-<scene>.png (error versus frame time, one curve per mapper and setting) and
// performance-scaling.png. Exit codes: 0 success, 1 runtime error, 2 usage error.

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchRaySetup.h"
#include "vtkRayMarchReferenceRenderer.h"
#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>
#include <vtk_glew.h>

#ifdef RAYMARCH_BENCHMARK_PLOTS
#include <vtkAxis.h>
#include <vtkChart.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#endif

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace
{
using Clock = std::chrono::steady_clock;
const double NaN = std::numeric_limits<double>::quiet_NaN();

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

//------------------------------------------------------------------------------
// Options
struct Options
{
  bool Quick = false;
  std::vector<std::string> Scenes;
  std::vector<double> Steps{ 4, 2, 1, 0.5, 0.25, 0.125 }; // voxels
  std::vector<double> IsoSteps{ 2, 1, 0.5, 0.25, 0.125 };
  std::vector<double> GradientSteps{ 0.5, 1, 2 };
  std::vector<int> PhantomSizes{ 64, 128, 256 };
  std::vector<int> ImageSizes{ 128, 256, 512 };
  int SweepPhantomSize = 128;
  int Image = 256;
  int Frames = 5;
  double ReferenceStep = 1.0 / 32;
  double ScalingReferenceStep = 1.0 / 8;
  std::string CT = RAYMARCH_BENCHMARK_DEFAULT_CT;
  std::string Output = "benchmark-results";
  bool WithVTK = true;
  bool KeepImages = false;
  std::string Replot; // a results.csv to draw the plots from, without rendering
};

const char* const AllScenes[] = { "phantom",
  "phantom-lab",
  "trunk-lab",
  "trunk-ct",
  "iso",
  "scaling",
  "ceiling",
  "features" };

void PrintUsage(std::ostream& os)
{
  os << "Usage: raymarch-benchmark [options]\n"
        "\n"
        "Speed versus accuracy of vtkRayMarchVolumeMapper and vtkGPUVolumeRayCastMapper, every\n"
        "image compared with vtkRayMarchReferenceRenderer. Run under a display (xvfb-run).\n"
        "\n"
        "  --quick               a short run (under 2 minutes on 2 cores with llvmpipe)\n"
        "  --scenes LIST         comma-separated, from: phantom, phantom-lab, trunk-lab,\n"
        "                        trunk-ct, iso, scaling, ceiling, features (default: all)\n"
        "  --features            only the per-feature cost (phantom, 1/2 voxel, ours alone:\n"
        "                        each feature over the bare composite shader); with --scenes,\n"
        "                        added to them\n"
        "  --steps LIST          sample distances in voxels (default 4,2,1,0.5,0.25,0.125)\n"
        "  --iso-steps LIST      sample distances of the isosurface scene (default\n"
        "                        2,1,0.5,0.25,0.125)\n"
        "  --gradient-steps LIST gradient steps h in voxels, isosurface scene (default 0.5,1,2)\n"
        "  --phantom N           phantom size of the sweeps (default 128)\n"
        "  --sizes LIST          phantom sizes of the scaling run (default 64,128,256; 512 fits\n"
        "                        in memory but takes minutes)\n"
        "  --images LIST         image sizes of the scaling run (default 128,256,512)\n"
        "  --image N             image size of the sweeps (default 256)\n"
        "  --frames N            timed frames per mapper and setting (default 5)\n"
        "  --reference-step S    reference segment length in voxels (default 1/32)\n"
        "  --ct PATH             the trunk CT (default ../shared/data/ct-trunk-totalsegmentator"
        ".nii.gz)\n"
        "  --no-vtk              only our mapper\n"
        "  --keep-images         write every rendered and reference image as PNG\n"
        "  --output DIR          where results go (default ./benchmark-results)\n"
        "  --replot CSV          only draw the plots again from a results.csv (into --output)\n"
        "  --help                this text\n";
}

std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

double ParseNumber(const std::string& text, const std::string& option)
{
  // Fractions such as 1/32 are accepted.
  const auto slash = text.find('/');
  try
  {
    size_t used = 0;
    if (slash != std::string::npos)
    {
      const double a = std::stod(text.substr(0, slash), &used);
      const double b = std::stod(text.substr(slash + 1));
      if (b == 0.0)
      {
        throw UsageError(option + ": division by zero in '" + text + "'");
      }
      return a / b;
    }
    const double v = std::stod(text, &used);
    if (used != text.size())
    {
      throw UsageError(option + ": not a number: '" + text + "'");
    }
    return v;
  }
  catch (const std::invalid_argument&)
  {
    throw UsageError(option + ": not a number: '" + text + "'");
  }
  catch (const std::out_of_range&)
  {
    throw UsageError(option + ": out of range: '" + text + "'");
  }
}

std::vector<double> ParsePositiveList(const std::string& text, const std::string& option)
{
  std::vector<double> values;
  for (const std::string& item : SplitList(text))
  {
    const double v = ParseNumber(item, option);
    if (!(v > 0.0) || !std::isfinite(v))
    {
      throw UsageError(option + ": values must be > 0, got '" + item + "'");
    }
    values.push_back(v);
  }
  if (values.empty())
  {
    throw UsageError(option + ": empty list");
  }
  return values;
}

std::vector<int> ParseSizeList(const std::string& text, const std::string& option, int lo, int hi)
{
  std::vector<int> sizes;
  for (double v : ParsePositiveList(text, option))
  {
    if (v != std::floor(v) || v < lo || v > hi)
    {
      throw UsageError(option + ": sizes must be integers in [" + std::to_string(lo) + ", " +
        std::to_string(hi) + "]");
    }
    sizes.push_back(static_cast<int>(v));
  }
  return sizes;
}

Options ParseOptions(int argc, char* argv[], bool& help)
{
  Options o;
  help = false;
  std::map<std::string, std::string> given;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      help = true;
      return o;
    }
    if (arg == "--quick" || arg == "--no-vtk" || arg == "--keep-images" || arg == "--features")
    {
      given[arg] = "1";
      continue;
    }
    static const char* const valued[] = { "--scenes",
      "--steps",
      "--iso-steps",
      "--gradient-steps",
      "--phantom",
      "--sizes",
      "--images",
      "--image",
      "--frames",
      "--reference-step",
      "--ct",
      "--output",
      "--replot" };
    if (std::find(std::begin(valued), std::end(valued), arg) == std::end(valued))
    {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
    if (i + 1 >= argc)
    {
      throw UsageError(arg + " needs a value");
    }
    given[arg] = argv[++i];
  }
  if (given.count("--quick"))
  {
    // Small enough for < 2 minutes on 2 cores: smaller phantom, image and frame count,
    // fewer steps, a coarser (1/16 voxel) reference.
    o.Quick = true;
    o.Steps = { 4, 1, 0.25 };
    o.IsoSteps = { 1, 0.25 };
    o.GradientSteps = { 0.5, 1 };
    o.PhantomSizes = { 64, 128 };
    o.ImageSizes = { 128, 256 };
    o.SweepPhantomSize = 64;
    o.Image = 128;
    o.Frames = 3;
    o.ReferenceStep = 1.0 / 16;
    o.ScalingReferenceStep = 1.0 / 4;
  }
  o.WithVTK = given.count("--no-vtk") == 0;
  o.KeepImages = given.count("--keep-images") != 0;
  if (given.count("--scenes"))
  {
    for (const std::string& s : SplitList(given["--scenes"]))
    {
      if (std::find(std::begin(AllScenes), std::end(AllScenes), s) == std::end(AllScenes))
      {
        throw UsageError("--scenes: unknown scene '" + s + "'");
      }
      o.Scenes.push_back(s);
    }
  }
  else if (given.count("--features"))
  {
    o.Scenes = { "features" };
  }
  else
  {
    o.Scenes.assign(std::begin(AllScenes), std::end(AllScenes));
  }
  if (given.count("--features") &&
    std::find(o.Scenes.begin(), o.Scenes.end(), "features") == o.Scenes.end())
  {
    o.Scenes.push_back("features");
  }
  if (given.count("--steps"))
  {
    o.Steps = ParsePositiveList(given["--steps"], "--steps");
  }
  if (given.count("--iso-steps"))
  {
    o.IsoSteps = ParsePositiveList(given["--iso-steps"], "--iso-steps");
  }
  if (given.count("--gradient-steps"))
  {
    o.GradientSteps = ParsePositiveList(given["--gradient-steps"], "--gradient-steps");
  }
  if (given.count("--phantom"))
  {
    o.SweepPhantomSize = ParseSizeList(given["--phantom"], "--phantom", 8, 1024)[0];
  }
  if (given.count("--sizes"))
  {
    o.PhantomSizes = ParseSizeList(given["--sizes"], "--sizes", 8, 1024);
  }
  if (given.count("--images"))
  {
    o.ImageSizes = ParseSizeList(given["--images"], "--images", 16, 2048);
  }
  if (given.count("--image"))
  {
    o.Image = ParseSizeList(given["--image"], "--image", 16, 2048)[0];
  }
  if (given.count("--frames"))
  {
    o.Frames = ParseSizeList(given["--frames"], "--frames", 1, 1000)[0];
  }
  if (given.count("--reference-step"))
  {
    o.ReferenceStep = ParsePositiveList(given["--reference-step"], "--reference-step")[0];
    o.ScalingReferenceStep = std::max(o.ScalingReferenceStep, o.ReferenceStep);
  }
  if (given.count("--ct"))
  {
    o.CT = given["--ct"];
  }
  if (given.count("--replot"))
  {
    o.Replot = given["--replot"];
  }
  if (given.count("--output"))
  {
    o.Output = given["--output"];
  }
  return o;
}

//------------------------------------------------------------------------------
// Scenes
struct Scene
{
  std::string Name;
  std::string Description;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  bool Iso = false;
  std::function<void(vtkRenderer*)> Camera; // after ResetCamera
};

vtkSmartPointer<vtkImageData> Phantom(int n, int type)
{
  vtkNew<vtkRayMarchPhantomSource> source;
  source->SetDimensions(n, n, n);
  source->SetOutputScalarType(type);
  source->Update();
  return source->GetOutput();
}

// The phantom's smooth CT-like transfer function (vtkRayMarchPhantomSource, as the parity
// scene), linear: air transparent.
vtkSmartPointer<vtkVolumeProperty> PhantomProperty(const double range[2])
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkRayMarchPhantomSource::ApplyTransferFunction(property, range);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

void ObliqueCamera(vtkRenderer* ren)
{
  ren->GetActiveCamera()->Azimuth(30);
  ren->GetActiveCamera()->Elevation(20);
  ren->GetActiveCamera()->OrthogonalizeViewUp();
}

void TrunkCamera(vtkRenderer* ren)
{
  ren->GetActiveCamera()->Elevation(-80);
  ren->GetActiveCamera()->OrthogonalizeViewUp();
  ren->GetActiveCamera()->Azimuth(20);
}

double SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

int LargestDimension(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  return std::max({ d[0], d[1], d[2] });
}

Scene PhantomScene(int n)
{
  Scene scene;
  scene.Name = "phantom";
  scene.Image = Phantom(n, VTK_SHORT);
  scene.Description = "analytic phantom " + std::to_string(n) + "^3 (int16), smooth CT-like TF";
  scene.Property = PhantomProperty(scene.Image->GetScalarRange());
  scene.Camera = ObliqueCamera;
  return scene;
}

// The lab's tissue preset on the phantom, whose densities fall in the preset's bands (air and
// tissue skin, the shell muscle, the rest bone), opacity per 50 voxels as trunk-lab's 150 mm.
Scene PhantomLabScene(int n)
{
  Scene scene = PhantomScene(n);
  scene.Name = "phantom-lab";
  scene.Description = "analytic phantom " + std::to_string(n) +
    "^3 (int16), the lab's tissue preset (opacity per 50 voxels)";
  scene.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  scene.Property->SetInterpolationTypeToLinear();
  vtkRayMarchTissuePreset::ApplyToProperty(scene.Property, scene.Image->GetScalarRange());
  scene.Property->SetScalarOpacityUnitDistance(50.0 * SmallestSpacing(scene.Image));
  return scene;
}

Scene IsoScene(int n)
{
  // The parity isosurface scene: bone surface of the phantom, shaded (VTK's model).
  Scene scene = PhantomScene(n);
  scene.Name = "iso";
  scene.Description = "phantom " + std::to_string(n) +
    "^3, isosurface d = 0.45 (bone), Phong ka 0.15 kd 0.75 ks 0.25 p 16";
  scene.Iso = true;
  const double* range = scene.Image->GetScalarRange();
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.15);
  scene.Property->SetDiffuse(0.75);
  scene.Property->SetSpecular(0.25);
  scene.Property->SetSpecularPower(16);
  vtkRayMarchPhantomSource::ApplyTransferFunction(scene.Property, range, true);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, s(0.45));
  return scene;
}

bool TrunkScene(const std::string& name, const Options& o, Scene& scene, std::string& message)
{
  if (!fs::exists(o.CT))
  {
    message = "skipped " + name + ": the trunk CT is not at " + o.CT + " (use --ct PATH)";
    return false;
  }
  std::string error;
  auto image = ReadVolume(o.CT, error);
  if (!image)
  {
    message = "skipped " + name + ": " + error;
    return false;
  }
  scene.Name = name;
  scene.Image = image;
  scene.Camera = TrunkCamera;
  scene.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  scene.Property->SetInterpolationTypeToLinear();
  int dims[3];
  image->GetDimensions(dims);
  const std::string size =
    std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
  if (name == "trunk-lab")
  {
    vtkRayMarchTissuePreset::ApplyToProperty(scene.Property, image->GetScalarRange());
    // Opacity per 150 mm, as the lab uses its table (docs/gallery.md); per 1 mm the skin
    // band (air included) would be an opaque red fog at the box's faces.
    scene.Property->SetScalarOpacityUnitDistance(150.0);
    scene.Description =
      "trunk CT " + size + ", the lab's tissue preset (skin/muscle/bone steps, opacity per 150 mm)";
  }
  else
  {
    if (!ApplyTransferFunctionPreset("ct-bone-skin", image, scene.Property, error))
    {
      message = "skipped " + name + ": " + error;
      return false;
    }
    scene.Description = "trunk CT " + size + ", ct-bone-skin (air transparent)";
  }
  return true;
}

//------------------------------------------------------------------------------
// Records
struct Record
{
  std::string Kind; // sweep, scaling, ceiling
  std::string Scene;
  std::string Mapper; // raymarch, vtk, minimal
  std::string Series; // the curve: mapper and setting without the step
  bool Jitter = false;
  std::string Compositing = "corrected";
  double StepVoxels = 0.0;
  double SampleDistance = 0.0;
  double GradientStep = 1.0;
  int VolumeSize = 0;
  int ImageSize = 0;
  int Frames = 0;
  double MedianMs = NaN, MinMs = NaN, MaxMs = NaN, GpuMedianMs = NaN;
  bool HaveMetrics = false;
  vtkRayMarchImageMetrics::Result Metrics;
  double RatioToVTK = NaN;
  double Samples = NaN; // per frame, ceiling only
  double MSamplesPerSecond = NaN;
};

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return NaN;
  }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Fixed(double v, int digits)
{
  if (std::isnan(v))
  {
    return "-";
  }
  if (std::isinf(v))
  {
    return "inf";
  }
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string StepLabel(double voxels)
{
  if (voxels >= 1.0)
  {
    return Fixed(voxels, voxels == std::floor(voxels) ? 0 : 2);
  }
  const double inverse = 1.0 / voxels;
  if (std::abs(inverse - std::round(inverse)) < 1e-9)
  {
    return "1/" + std::to_string(static_cast<int>(std::round(inverse)));
  }
  return Fixed(voxels, 3);
}

//------------------------------------------------------------------------------
// One window, both mappers, frames timed.
class Bench
{
public:
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRayMarchVolumeMapper> Ours;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> Theirs;
  vtkNew<vtkVolume> VolumeOurs;
  vtkNew<vtkVolume> VolumeTheirs;
  bool TimerQueries = false;
  GLuint Query = 0;
  std::string GLRenderer, GLVersion, GLVendor;

  void Initialize(int size)
  {
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Renderer->SetBackground(0, 0, 0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->AddVolume(this->VolumeOurs);
    this->Renderer->AddVolume(this->VolumeTheirs);
    this->NewMappers();
    // No input yet: render an empty frame, only to have a context to ask about.
    this->VolumeOurs->SetVisibility(0);
    this->VolumeTheirs->SetVisibility(0);
    this->Window->Render();
    this->Window->MakeCurrent();
    auto text = [](GLenum name)
    {
      const GLubyte* s = glGetString(name);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("unknown");
    };
    this->GLRenderer = text(GL_RENDERER);
    this->GLVersion = text(GL_VERSION);
    this->GLVendor = text(GL_VENDOR);
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    this->TimerQueries = major > 3 || (major == 3 && minor >= 3);
    if (this->TimerQueries)
    {
      glGenQueries(1, &this->Query);
      glGetError();
    }
  }

  ~Bench()
  {
    if (this->Query)
    {
      this->Window->MakeCurrent();
      glDeleteQueries(1, &this->Query);
    }
    this->ReleaseMappers();
  }

  void ReleaseMappers()
  {
    if (this->Ours)
    {
      this->Ours->ReleaseGraphicsResources(this->Window);
    }
    if (this->Theirs)
    {
      this->Theirs->ReleaseGraphicsResources(this->Window);
    }
  }

  /**
   * A fresh pair of mappers. Each scene gets its own: vtkRayMarchVolumeMapper renders garbage
   * when one instance is given a volume of another storage type (int16 -> int32, say) after
   * it rendered one, because vtkTextureObject keeps the GL data type of its first upload
   * (vtkRayMarchVolumeTexture::Update does not reset it); see docs/performance.md.
   */
  void NewMappers()
  {
    this->ReleaseMappers();
    this->Ours = vtkSmartPointer<vtkRayMarchVolumeMapper>::New();
    this->Theirs = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
    this->Ours->SetMaximumNumberOfSamples(0); // march every ray to its end, as VTK
    this->Theirs->SetAutoAdjustSampleDistances(0);
    this->Theirs->SetLockSampleDistanceToInputSpacing(0);
    this->VolumeOurs->SetMapper(this->Ours);
    this->VolumeTheirs->SetMapper(this->Theirs);
  }

  void SetScene(const Scene& scene)
  {
    this->NewMappers();
    this->Ours->SetInputData(scene.Image);
    this->Theirs->SetInputData(scene.Image);
    this->VolumeOurs->SetProperty(scene.Property);
    this->VolumeTheirs->SetProperty(scene.Property);
    const int blend =
      scene.Iso ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND;
    this->Ours->SetBlendMode(blend);
    this->Theirs->SetBlendMode(blend);
    this->Renderer->GetActiveCamera()->SetPosition(0, 0, 1);
    this->Renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    this->Renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
    this->Renderer->GetActiveCamera()->SetParallelProjection(0);
    this->VolumeOurs->SetVisibility(1);
    this->VolumeTheirs->SetVisibility(0);
    this->Renderer->ResetCamera();
    if (scene.Camera)
    {
      scene.Camera(this->Renderer);
    }
    this->Renderer->ResetCameraClippingRange();
  }

  void Show(bool ours)
  {
    this->VolumeOurs->SetVisibility(ours ? 1 : 0);
    this->VolumeTheirs->SetVisibility(ours ? 0 : 1);
  }

  /// One finished frame with one mapper: wall milliseconds (and GPU ones, NaN without).
  double Frame(bool ours, double& gpuMs)
  {
    this->Show(ours);
    this->Window->MakeCurrent();
    glFinish();
    const auto start = Clock::now();
    if (this->TimerQueries)
    {
      glBeginQuery(GL_TIME_ELAPSED, this->Query);
    }
    this->Window->Render();
    this->Window->MakeCurrent();
    if (this->TimerQueries)
    {
      glEndQuery(GL_TIME_ELAPSED);
    }
    glFinish();
    const double ms = 1000.0 * Seconds(start);
    gpuMs = NaN;
    if (this->TimerQueries)
    {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(this->Query, GL_QUERY_RESULT, &ns);
      gpuMs = glGetError() == GL_NO_ERROR ? ns * 1e-6 : NaN;
    }
    return ms;
  }

  vtkSmartPointer<vtkImageData> Capture(bool ours)
  {
    this->Show(ours);
    this->Window->Render();
    return CaptureImage(this->Window);
  }
};

/// Median frame times of one or two mappers, alternating A B A B after a warm-up.
struct Timing
{
  double Median = NaN, Min = NaN, Max = NaN, GpuMedian = NaN;
};

// A record's times from the frames' timing.
void SetTiming(Record& r, const Timing& t)
{
  r.MedianMs = t.Median;
  r.MinMs = t.Min;
  r.MaxMs = t.Max;
  r.GpuMedianMs = t.GpuMedian;
}

void FillTiming(Timing& t, const std::vector<double>& wall, const std::vector<double>& gl)
{
  if (wall.empty())
  {
    return;
  }
  t.Median = Median(wall);
  t.Min = *std::min_element(wall.begin(), wall.end());
  t.Max = *std::max_element(wall.begin(), wall.end());
  if (std::none_of(gl.begin(), gl.end(), [](double v) { return std::isnan(v); }))
  {
    t.GpuMedian = Median(gl);
  }
}

void TimeFrames(Bench& bench, bool withVTK, int frames, Timing& ours, Timing& theirs)
{
  double gpu = 0.0;
  bench.Frame(true, gpu); // warm-up: shader compilation, uploads, tables
  if (withVTK)
  {
    bench.Frame(false, gpu);
  }
  std::vector<double> a, b, ga, gb;
  for (int i = 0; i < frames; ++i)
  {
    a.push_back(bench.Frame(true, gpu));
    ga.push_back(gpu);
    if (withVTK)
    {
      b.push_back(bench.Frame(false, gpu));
      gb.push_back(gpu);
    }
  }
  FillTiming(ours, a, ga);
  FillTiming(theirs, b, gb);
}

//------------------------------------------------------------------------------
// The reference
struct Reference
{
  vtkSmartPointer<vtkImageData> RGB;
  double Seconds = 0.0;
  double Samples = 0.0;
  std::vector<double> Lengths;
};

Reference RenderReference(Bench& bench,
  const Scene& scene,
  double stepVoxels,
  double gradientStep,
  int classification = vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION,
  double linearScalarStep = 0.0)
{
  vtkNew<vtkRayMarchReferenceRenderer> reference;
  reference->SetLinearScalarStep(linearScalarStep);
  reference->SetInputData(scene.Image);
  reference->SetProperty(scene.Property);
  reference->SetCamera(bench.Renderer->GetActiveCamera());
  reference->SetVolumeMatrix(bench.VolumeOurs->GetMatrix());
  const int* size = bench.Window->GetSize();
  reference->SetImageSize(size[0], size[1]);
  reference->SetAspect(bench.Renderer->GetTiledAspectRatio());
  reference->SetBlendMode(
    scene.Iso ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND);
  reference->SetClassification(classification);
  reference->SetStepSize(stepVoxels);
  reference->SetGradientStep(gradientStep);
  const auto start = Clock::now();
  Reference out;
  if (!reference->Render())
  {
    throw std::runtime_error("the reference renderer failed on scene " + scene.Name);
  }
  out.Seconds = Seconds(start);
  out.Samples = reference->GetNumberOfSamples();
  out.RGB = reference->GetRGBImage();
  out.Lengths = reference->GetRayLengths();
  return out;
}

bool WritePNG(vtkImageData* image, const fs::path& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

//------------------------------------------------------------------------------
// Sweeps: sample distance x jitter x compositing (composite scenes), sample distance x
// gradient step (isosurface scene).
struct Setting
{
  double StepVoxels = 1.0;
  bool Jitter = false;
  bool FirstOrder = false;
  double GradientStep = 1.0;
  bool VTKToo = true;
  // Our mapper's own options (VTK has none of them): empty-space skipping, pre-integration,
  // isosurface refinement.
  bool Skipping = false;
  bool PreIntegrated = false;
  int Refinement = 0;
};

std::string SeriesName(const std::string& mapper, const Setting& s, bool iso)
{
  std::string name = mapper == "raymarch" ? "ours" : "VTK";
  if (iso)
  {
    name += " h=" + Fixed(s.GradientStep, s.GradientStep == std::floor(s.GradientStep) ? 0 : 1);
    return name + (s.Refinement > 0 ? " refined " + std::to_string(s.Refinement) : "");
  }
  if (s.PreIntegrated)
  {
    return name + " pre-integrated";
  }
  name += s.FirstOrder ? " first-order" : " corrected";
  name += s.Skipping ? " skipping" : "";
  name += s.Jitter ? " jitter" : "";
  return name;
}

std::string SettingName(const Record& r)
{
  const std::string prefix = r.Mapper == "raymarch" ? "ours" : "VTK";
  return r.Series.size() > prefix.size() + 1 ? r.Series.substr(prefix.size() + 1) : r.Series;
}

void RunSweep(Bench& bench, const Scene& scene, const Options& o, std::vector<Record>& records)
{
  const auto sceneStart = Clock::now();
  bench.Window->SetSize(o.Image, o.Image);
  bench.SetScene(scene);
  bench.Window->Render(); // the clipping range, the context, the textures
  std::cout << "\n== " << scene.Name << ": " << scene.Description << ", " << o.Image << "x"
            << o.Image << "\n";

  // The references: one per gradient step on the isosurface scene, else one.
  std::map<double, Reference> references;
  const std::vector<double> hs = scene.Iso ? o.GradientSteps : std::vector<double>{ 1.0 };
  for (double h : hs)
  {
    references[h] = RenderReference(bench, scene, o.ReferenceStep, h);
    // How far the reference itself is from converged: against one at twice its step.
    const Reference coarser = RenderReference(bench, scene, 2.0 * o.ReferenceStep, h);
    const auto self = vtkRayMarchImageMetrics::Compare(coarser.RGB, references[h].RGB);
    std::cout << "   reference (" << StepLabel(o.ReferenceStep) << " voxel"
              << (scene.Iso ? ", h " + Fixed(h, 1) : std::string())
              << "): " << Fixed(references[h].Seconds, 1) << " s, "
              << Fixed(references[h].Samples / 1e6, 0)
              << " M samples; at twice the step: " << vtkRayMarchImageMetrics::Format(self) << "\n";
    Record check;
    check.Kind = "reference-check";
    check.Scene = scene.Name;
    check.Mapper = "reference";
    check.Series =
      "reference " + StepLabel(2.0 * o.ReferenceStep) + " vs " + StepLabel(o.ReferenceStep);
    check.StepVoxels = 2.0 * o.ReferenceStep;
    check.GradientStep = h;
    check.VolumeSize = LargestDimension(scene.Image);
    check.ImageSize = o.Image;
    check.MedianMs = 1000.0 * references[h].Seconds;
    check.Metrics = self;
    check.HaveMetrics = self.Valid;
    check.Samples = references[h].Samples;
    records.push_back(check);
    if (o.KeepImages)
    {
      WritePNG(references[h].RGB,
        fs::path(o.Output) / ("reference-" + scene.Name + "-h" + Fixed(h, 1) + ".png"));
    }
  }

  // What pre-integration can reach at each step: the reference with the scalar taken as
  // linear between samples one step apart (LinearScalarStep), which is the integral an exact
  // table over (front, back) computes. Its distance from the reference is the part of the
  // error that no such table removes.
  if (!scene.Iso)
  {
    for (double step : o.Steps)
    {
      const Reference line = RenderReference(
        bench, scene, o.ReferenceStep, 1.0, vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION, step);
      Record bound;
      bound.Kind = "pre-integration-bound";
      bound.Scene = scene.Name;
      bound.Mapper = "reference";
      bound.Series = "exact pre-integration";
      bound.Compositing = "pre-integrated";
      bound.StepVoxels = step;
      bound.SampleDistance = step * SmallestSpacing(scene.Image);
      bound.VolumeSize = LargestDimension(scene.Image);
      bound.ImageSize = o.Image;
      bound.MedianMs = 1000.0 * line.Seconds;
      bound.Metrics = vtkRayMarchImageMetrics::Compare(line.RGB, references[1.0].RGB);
      bound.HaveMetrics = bound.Metrics.Valid;
      bound.Samples = line.Samples;
      records.push_back(bound);
      if (o.KeepImages)
      {
        WritePNG(line.RGB,
          fs::path(o.Output) /
            ("reference-" + scene.Name + "-linear-step" + Fixed(step, 3) + ".png"));
      }
    }
  }

  std::vector<Setting> settings;
  if (scene.Iso)
  {
    for (double step : o.IsoSteps)
    {
      for (double h : o.GradientSteps)
      {
        Setting s;
        s.StepVoxels = step;
        s.GradientStep = h;
        s.VTKToo = h == 1.0; // VTK's gradient step is one voxel, fixed
        settings.push_back(s);
        if (h == 1.0)
        {
          s.VTKToo = false;
          s.Refinement = 4; // bisections of the bracketing step (ours only)
          settings.push_back(s);
        }
      }
    }
  }
  else
  {
    for (double step : o.Steps)
    {
      for (bool jitter : { false, true })
      {
        for (bool firstOrder : { false, true })
        {
          Setting s;
          s.StepVoxels = step;
          s.Jitter = jitter;
          s.FirstOrder = firstOrder;
          s.VTKToo = !firstOrder; // VTK has only opacity correction
          settings.push_back(s);
        }
      }
      // Ours only, without jitter: empty-space skipping, and pre-integration.
      Setting skip;
      skip.StepVoxels = step;
      skip.Skipping = true;
      skip.VTKToo = false;
      settings.push_back(skip);
      Setting pre = skip;
      pre.Skipping = false;
      pre.PreIntegrated = true;
      settings.push_back(pre);
    }
  }

  const double spacing = SmallestSpacing(scene.Image);
  auto apply = [&](const Setting& s)
  {
    const double distance = s.StepVoxels * spacing;
    bench.Ours->SetSampleDistance(distance);
    bench.Ours->SetUseJittering(s.Jitter);
    bench.Ours->SetJitterRotation(0.0);
    bench.Ours->SetCompositing(s.FirstOrder ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                            : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
    bench.Ours->SetGradientStep(s.GradientStep);
    bench.Ours->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
    bench.Ours->SetEmptySpaceSkipping(s.Skipping);
    bench.Ours->SetPreIntegration(s.PreIntegrated);
    bench.Ours->SetIsoSurfaceRefinementSteps(s.Refinement);
    bench.Theirs->SetSampleDistance(static_cast<float>(distance));
    bench.Theirs->SetUseJittering(s.Jitter);
  };

  // Round robin: each round takes one frame of every setting, ours then VTK's, so that a
  // machine whose load drifts (a shared one) shifts all settings alike. Each timed frame
  // follows an untimed one of the same mapper and setting (tables, shader variant, noise).
  std::vector<std::vector<double>> timesOurs(settings.size()), timesTheirs(settings.size());
  std::vector<std::vector<double>> glOurs(settings.size()), glTheirs(settings.size());
  for (int round = 0; round < o.Frames; ++round)
  {
    for (size_t i = 0; i < settings.size(); ++i)
    {
      apply(settings[i]);
      double gl = NaN;
      bench.Frame(true, gl);
      timesOurs[i].push_back(bench.Frame(true, gl));
      glOurs[i].push_back(gl);
      if (o.WithVTK && settings[i].VTKToo)
      {
        bench.Frame(false, gl);
        timesTheirs[i].push_back(bench.Frame(false, gl));
        glTheirs[i].push_back(gl);
      }
    }
  }

  for (size_t i = 0; i < settings.size(); ++i)
  {
    const Setting& s = settings[i];
    const double distance = s.StepVoxels * spacing;
    apply(s);
    const bool withVTK = o.WithVTK && s.VTKToo;
    Timing ours, theirs;
    FillTiming(ours, timesOurs[i], glOurs[i]);
    FillTiming(theirs, timesTheirs[i], glTheirs[i]);
    const Reference& reference = references[scene.Iso ? s.GradientStep : 1.0];

    for (int m = 0; m < (withVTK ? 2 : 1); ++m)
    {
      const bool isOurs = m == 0;
      const Timing& t = isOurs ? ours : theirs;
      Record r;
      r.Kind = "sweep";
      r.Scene = scene.Name;
      r.Mapper = isOurs ? "raymarch" : "vtk";
      r.Series = SeriesName(r.Mapper, s, scene.Iso);
      r.Jitter = s.Jitter;
      r.Compositing =
        s.FirstOrder ? "first-order" : (s.PreIntegrated ? "pre-integrated" : "corrected");
      r.StepVoxels = s.StepVoxels;
      r.SampleDistance = distance;
      r.GradientStep = s.GradientStep;
      r.VolumeSize = LargestDimension(scene.Image);
      r.ImageSize = o.Image;
      r.Frames = o.Frames;
      SetTiming(r, t);
      auto image = bench.Capture(isOurs);
      r.Metrics = vtkRayMarchImageMetrics::Compare(image, reference.RGB);
      r.HaveMetrics = r.Metrics.Valid;
      if (withVTK)
      {
        r.RatioToVTK = ours.Median / theirs.Median;
      }
      if (o.KeepImages)
      {
        WritePNG(image,
          fs::path(o.Output) /
            (scene.Name + "-" + r.Mapper + "-step" + Fixed(s.StepVoxels, 3) +
              (s.Jitter ? "-j" : "") + (s.FirstOrder ? "-fo" : "") + (s.Skipping ? "-skip" : "") +
              (s.PreIntegrated ? "-pre" : "") + "-h" + Fixed(s.GradientStep, 1) +
              (s.Refinement ? "-r" + std::to_string(s.Refinement) : "") + ".png"));
      }
      std::cout << "   " << std::left << std::setw(26) << r.Series << std::right << " step "
                << std::setw(5) << StepLabel(s.StepVoxels) << "  " << std::setw(8)
                << Fixed(r.MedianMs, 1) << " ms";
      if (!std::isnan(r.GpuMedianMs))
      {
        std::cout << " (gl " << Fixed(r.GpuMedianMs, 1) << ")";
      }
      std::cout << "  PSNR " << Fixed(r.Metrics.PSNR, 1) << " RMSE " << Fixed(r.Metrics.RMSE, 2)
                << " SSIM " << Fixed(r.Metrics.SSIM, 4) << " max " << r.Metrics.MaxDifference;
      if (withVTK && isOurs)
      {
        std::cout << "  ours/VTK " << Fixed(r.RatioToVTK, 2);
      }
      std::cout << "\n";
      records.push_back(r);
    }
  }
  std::cout << "   (" << scene.Name << ": " << Fixed(Seconds(sceneStart), 0) << " s)\n";
}

//------------------------------------------------------------------------------
// Scaling: one setting (1 voxel, corrected, no jitter), phantom sizes x image sizes.
void RunScaling(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  std::cout << "\n== scaling: phantom sizes";
  for (int n : o.PhantomSizes)
  {
    std::cout << " " << n;
  }
  std::cout << " x images";
  for (int s : o.ImageSizes)
  {
    std::cout << " " << s;
  }
  std::cout << "; sample distance 1 voxel, corrected, no jitter; reference at "
            << StepLabel(o.ScalingReferenceStep) << " voxel\n";
  for (int n : o.PhantomSizes)
  {
    Scene scene = PhantomScene(n);
    for (int size : o.ImageSizes)
    {
      bench.Window->SetSize(size, size);
      bench.SetScene(scene);
      bench.Window->Render();
      bench.Ours->SetSampleDistance(1.0);
      bench.Ours->SetUseJittering(0);
      bench.Ours->SetCompositing(vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
      bench.Theirs->SetSampleDistance(1.0f);
      bench.Theirs->SetUseJittering(0);
      Timing ours, theirs;
      TimeFrames(bench, o.WithVTK, o.Frames, ours, theirs);
      const Reference reference = RenderReference(bench, scene, o.ScalingReferenceStep, 1.0);
      for (int m = 0; m < (o.WithVTK ? 2 : 1); ++m)
      {
        const bool isOurs = m == 0;
        const Timing& t = isOurs ? ours : theirs;
        Record r;
        r.Kind = "scaling";
        r.Scene = "phantom";
        r.Mapper = isOurs ? "raymarch" : "vtk";
        r.Series = (isOurs ? std::string("ours ") : std::string("VTK ")) + std::to_string(size) +
          "x" + std::to_string(size);
        r.StepVoxels = 1.0;
        r.SampleDistance = 1.0;
        r.VolumeSize = n;
        r.ImageSize = size;
        r.Frames = o.Frames;
        SetTiming(r, t);
        r.Metrics = vtkRayMarchImageMetrics::Compare(bench.Capture(isOurs), reference.RGB);
        r.HaveMetrics = r.Metrics.Valid;
        if (o.WithVTK)
        {
          r.RatioToVTK = ours.Median / theirs.Median;
        }
        std::cout << "   " << std::setw(4) << n << "^3 " << std::setw(4) << size << "^2 "
                  << std::left << std::setw(6) << (isOurs ? "ours" : "VTK") << std::right
                  << std::setw(9) << Fixed(r.MedianMs, 1) << " ms  PSNR "
                  << Fixed(r.Metrics.PSNR, 1) << "  (reference " << Fixed(reference.Seconds, 1)
                  << " s)\n";
        records.push_back(r);
      }
    }
  }
  std::cout << "   (scaling: " << Fixed(Seconds(start), 0) << " s)\n";
}

//------------------------------------------------------------------------------
// Ceiling: samples per second of our mapper in its cheapest and its shaded configuration
// against a minimal ray marcher with the same ray set-up, the same sample positions and the
// same 32-bit float 3D texture, drawn with VTK's shader cache in the same context, both timed
// as bare draw calls into the same framebuffer object.
const char* const MinimalVertexShader = R"(//VTK::System::Dec
in vec2 vertexNDC;
void main()
{
  gl_Position = vec4(vertexNDC, 0.0, 1.0);
}
)";

// Samples at tEnter + (1 + i) step while inside the box, as our mapper; first-order
// grayscale compositing; no jitter, clipping, depth or early termination. With
// MINIMAL_SHADED, 6-tap central differences and a diffuse headlight per sample.
const char* const MinimalFragmentShader = R"(//VTK::System::Dec
//VTK::Output::Dec
uniform mat4 in_ndcToTC;
uniform mat3 in_tcToMC;
uniform vec4 in_viewport;
uniform vec3 in_boxMinTC;
uniform vec3 in_boxMaxTC;
uniform float in_step;
uniform float in_weight;
uniform int in_maxSamples;
uniform vec3 in_gradientStepTC;
uniform vec3 in_lightTC;
uniform sampler3D in_volume;
void main()
{
  vec2 ndc = 2.0 * (gl_FragCoord.xy - in_viewport.xy) / in_viewport.zw - 1.0;
  vec4 nearTC = in_ndcToTC * vec4(ndc, -1.0, 1.0);
  vec4 farTC = in_ndcToTC * vec4(ndc, 1.0, 1.0);
  vec3 origin = nearTC.xyz / nearTC.w;
  vec3 segment = farTC.xyz / farTC.w - origin;
  float lengthMC = length(in_tcToMC * segment);
  vec3 dir = segment / lengthMC;
  vec3 safeDir = mix(dir, vec3(1e-30), lessThan(abs(dir), vec3(1e-30)));
  vec3 t0 = (in_boxMinTC - origin) / safeDir;
  vec3 t1 = (in_boxMaxTC - origin) / safeDir;
  vec3 tn = min(t0, t1);
  vec3 tf = max(t0, t1);
  float tEnter = max(max(tn.x, tn.y), tn.z);
  float tExit = min(min(tf.x, tf.y), tf.z);
  if (tEnter > tExit)
  {
    discard;
  }
  vec4 acc = vec4(0.0);
  float t = tEnter + in_step;
  for (int i = 0; i < in_maxSamples && t <= tExit; ++i)
  {
    vec3 p = origin + t * dir;
    float d = texture(in_volume, p).r;
#ifdef MINIMAL_SHADED
    vec3 g = vec3(
      texture(in_volume, p + vec3(in_gradientStepTC.x, 0, 0)).r -
        texture(in_volume, p - vec3(in_gradientStepTC.x, 0, 0)).r,
      texture(in_volume, p + vec3(0, in_gradientStepTC.y, 0)).r -
        texture(in_volume, p - vec3(0, in_gradientStepTC.y, 0)).r,
      texture(in_volume, p + vec3(0, 0, in_gradientStepTC.z)).r -
        texture(in_volume, p - vec3(0, 0, in_gradientStepTC.z)).r);
    float len = length(g);
    float lit = len > 0.0 ? abs(dot(g / len, in_lightTC)) : 0.0;
    float w = min(in_weight * d, 1.0);
    acc += (1.0 - acc.a) * w * vec4(vec3(d * lit), 1.0);
#else
    float w = min(in_weight * d, 1.0);
    acc += (1.0 - acc.a) * w * vec4(vec3(d), 1.0);
#endif
    t += in_step;
  }
  gl_FragData[0] = acc;
}
)";

struct MinimalMarcher
{
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Quad;
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkShaderProgram* BoundTo = nullptr;

  void Upload(vtkOpenGLRenderWindow* gl, vtkImageData* image)
  {
    int dims[3];
    image->GetDimensions(dims);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    double range[2];
    scalars->GetRange(range, 0);
    const double width = range[1] > range[0] ? range[1] - range[0] : 1.0;
    std::vector<float> density(static_cast<size_t>(scalars->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      density[i] = static_cast<float>((scalars->GetComponent(i, 0) - range[0]) / width);
    }
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(gl);
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Texture->SetInternalFormat(GL_R32F);
    this->Texture->SetFormat(GL_RED);
    this->Texture->SetDataType(GL_FLOAT);
    this->Texture->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, density.data());
  }

  void Draw(vtkOpenGLRenderWindow* gl,
    vtkRenderer* ren,
    vtkVolume* volume,
    vtkImageData* image,
    double step,
    double weight,
    bool shaded)
  {
    std::string fs = MinimalFragmentShader;
    if (shaded)
    {
      fs.insert(fs.find("uniform mat4"), "#define MINIMAL_SHADED\n");
    }
    vtkShaderProgram* program =
      gl->GetShaderCache()->ReadyShaderProgram(MinimalVertexShader, fs.c_str(), "");
    if (!program)
    {
      throw std::runtime_error("the minimal ray marcher did not compile");
    }
    vtkRayMarchRaySetup rays;
    rays.Compute(
      image, volume->GetMatrix(), ren->GetActiveCamera(), ren->GetTiledAspectRatio(), nullptr);
    int width, height, x0, y0;
    ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
    float ndcToTC[16], tcToMC[9];
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        ndcToTC[c * 4 + r] = static_cast<float>(rays.NDCToTC[4 * r + c]);
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        tcToMC[c * 3 + r] = static_cast<float>(rays.TCToMC[3 * r + c]);
      }
    }
    program->SetUniformMatrix4x4("in_ndcToTC", ndcToTC);
    program->SetUniformMatrix3x3("in_tcToMC", tcToMC);
    const float viewport[4] = { static_cast<float>(x0),
      static_cast<float>(y0),
      static_cast<float>(width),
      static_cast<float>(height) };
    program->SetUniform4f("in_viewport", viewport);
    program->SetUniform3f("in_boxMinTC", rays.BoxMinTC.data());
    program->SetUniform3f("in_boxMaxTC", rays.BoxMaxTC.data());
    program->SetUniformf("in_step", static_cast<float>(step));
    program->SetUniformf("in_weight", static_cast<float>(weight));
    program->SetUniformi("in_maxSamples", vtkRayMarchVolumeMapper::HardSampleLimit);
    int dims[3];
    image->GetDimensions(dims);
    const float gradientStep[3] = { 1.0f / dims[0], 1.0f / dims[1], 1.0f / dims[2] };
    program->SetUniform3f("in_gradientStepTC", gradientStep);
    const double* eye = rays.CameraPositionTC.data();
    double toEye[3] = { eye[0] - 0.5, eye[1] - 0.5, eye[2] - 0.5 };
    vtkMath::Normalize(toEye);
    const float light[3] = {
      static_cast<float>(toEye[0]), static_cast<float>(toEye[1]), static_cast<float>(toEye[2])
    };
    program->SetUniform3f("in_lightTC", light);
    this->Texture->Activate();
    program->SetUniformi("in_volume", this->Texture->GetTextureUnit());

    if (!this->Quad)
    {
      this->Quad = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
      this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      this->Buffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    }
    const float xa = static_cast<float>(rays.ScreenRectNDC[0]);
    const float ya = static_cast<float>(rays.ScreenRectNDC[1]);
    const float xb = static_cast<float>(rays.ScreenRectNDC[2]);
    const float yb = static_cast<float>(rays.ScreenRectNDC[3]);
    const float quad[12] = { xa, ya, xb, ya, xb, yb, xa, ya, xb, yb, xa, yb };
    this->Quad->Bind();
    this->Buffer->Upload(quad, 12, vtkOpenGLBufferObject::ArrayBuffer);
    if (this->BoundTo != program)
    {
      this->Quad->ReleaseGraphicsResources();
      this->Quad->Bind();
      this->Quad->AddAttributeArray(
        program, this->Buffer, "vertexNDC", 0, 2 * sizeof(float), VTK_FLOAT, 2, false);
      this->BoundTo = program;
    }
    vtkOpenGLState* state = gl->GetState();
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    this->Quad->Release();
    this->Texture->Deactivate();
  }

  void Release(vtkWindow* window)
  {
    if (this->Texture)
    {
      this->Texture->ReleaseGraphicsResources(window);
    }
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources();
    }
    if (this->Buffer)
    {
      this->Buffer->ReleaseGraphicsResources();
    }
  }
};

void RunCeiling(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  const int n = o.SweepPhantomSize;
  Scene scene = PhantomScene(n);
  scene.Name = "ceiling";
  // Float data: both marchers then read the same R32F texture.
  scene.Image = Phantom(n, VTK_FLOAT);
  // A weak medium (unit distance 1000 voxels): no ray reaches the early termination.
  scene.Property->SetScalarOpacityUnitDistance(1000.0);
  const double step = 0.5;
  bench.Window->SetSize(o.Image, o.Image);
  bench.SetScene(scene);
  bench.Ours->SetClassification(vtkRayMarchVolumeMapper::GRAYSCALE);
  bench.Ours->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  bench.Ours->SetSampleDistance(step);
  bench.Ours->SetUseJittering(0);
  bench.Show(true);
  bench.Window->Render();

  // Samples per frame: floor(L / step) per pixel, L the ray's length in the box.
  const Reference lengths =
    RenderReference(bench, scene, 8.0, 1.0, vtkRayMarchReferenceRenderer::GRAYSCALE);
  double samples = 0.0;
  for (double length : lengths.Lengths)
  {
    samples += length > 0.0 ? std::floor(length / step) : 0.0;
  }
  std::cout << "\n== ceiling: phantom " << n << "^3 (float), " << o.Image << "x" << o.Image
            << ", step 1/2 voxel, " << Fixed(samples / 1e6, 2) << " M samples a frame\n";

  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(bench.Window);
  gl->MakeCurrent();
  MinimalMarcher minimal;
  minimal.Upload(gl, scene.Image);
  const int* size = bench.Window->GetSize();
  vtkNew<vtkOpenGLFramebufferObject> target;
  target->SetContext(gl);
  vtkOpenGLState* state = gl->GetState();
  state->PushFramebufferBindings();
  target->PopulateFramebuffer(size[0], size[1], true, 1, VTK_UNSIGNED_CHAR, true, 32, 0);
  target->Bind();
  target->ActivateDrawBuffer(0);
  state->vtkglViewport(0, 0, size[0], size[1]);

  const double weight = step / 1000.0;
  auto drawOnce = [&](int which, bool shaded) -> double
  {
    state->vtkglClearColor(0, 0, 0, 0);
    state->vtkglClearDepth(1.0);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    const auto t0 = Clock::now();
    if (which == 0)
    {
      scene.Property->SetShade(0, shaded ? 1 : 0);
      bench.Ours->Render(bench.Renderer, bench.VolumeOurs);
    }
    else
    {
      minimal.Draw(gl, bench.Renderer, bench.VolumeOurs, scene.Image, step, weight, shaded);
    }
    glFinish();
    return 1000.0 * Seconds(t0);
  };
  for (bool shaded : { false, true })
  {
    drawOnce(0, shaded); // warm-up: compile both shaders
    drawOnce(1, shaded);
    std::vector<double> a, b;
    for (int i = 0; i < std::max(3 * o.Frames, 9); ++i) // cheap: many frames, alternating
    {
      a.push_back(drawOnce(0, shaded));
      b.push_back(drawOnce(1, shaded));
    }
    for (int m = 0; m < 2; ++m)
    {
      Record r;
      r.Kind = "ceiling";
      r.Scene = shaded ? "ceiling-shaded" : "ceiling";
      r.Mapper = m == 0 ? "raymarch" : "minimal";
      r.Series = m == 0
        ? (shaded ? "ours grayscale first-order, shaded (VTK Phong)" : "ours grayscale first-order")
        : (shaded ? "minimal + 6-tap gradient, diffuse" : "minimal");
      r.Compositing = "first-order";
      r.StepVoxels = step;
      r.SampleDistance = step;
      r.VolumeSize = n;
      r.ImageSize = o.Image;
      r.Frames = static_cast<int>(a.size());
      const std::vector<double>& t = m == 0 ? a : b;
      r.MedianMs = Median(t);
      r.MinMs = *std::min_element(t.begin(), t.end());
      r.MaxMs = *std::max_element(t.begin(), t.end());
      r.Samples = samples;
      r.MSamplesPerSecond = samples / (r.MedianMs * 1e-3) / 1e6;
      r.RatioToVTK = NaN;
      records.push_back(r);
      std::cout << "   " << std::left << std::setw(48) << r.Series << std::right << std::setw(8)
                << Fixed(r.MedianMs, 1) << " ms  " << std::setw(7) << Fixed(r.MSamplesPerSecond, 1)
                << " M samples/s\n";
    }
  }
  scene.Property->SetShade(0, 0);
  state->PopFramebufferBindings();
  minimal.Release(bench.Window);
  bench.Ours->SetClassification(vtkRayMarchVolumeMapper::TRANSFER_FUNCTION);
  bench.Ours->SetCompositing(vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  std::cout << "   (ceiling: " << Fixed(Seconds(start), 0) << " s)\n";
}

//------------------------------------------------------------------------------
// Per-feature cost: our mapper alone on the phantom at 1/2 voxel, each feature switched on
// by itself over the bare composite shader (transfer function, opacity-corrected, no jitter,
// clipping, shading or skipping), the settings taking turns (round robin) after a warm-up.
struct Feature
{
  std::string Name;
  int Classification = vtkRayMarchVolumeMapper::TRANSFER_FUNCTION;
  bool FirstOrder = false;
  bool Jitter = false;
  int Planes = 0;       // clipping planes
  bool Cutting = false; // planes that cut the volume (else far outside it, cutting nothing)
  bool Wedge = false;
  bool Shade = false;
  int Iso = -1; // -1: composite; else the isosurface model
  int Refinement = 0;
  bool Geometry = false; // an opaque actor in the scene
  bool Skipping = false;
  bool PreIntegrated = false;
};

std::vector<Feature> Features()
{
  std::vector<Feature> f;
  auto add = [&](const std::string& name, const std::function<void(Feature&)>& set)
  {
    Feature x;
    x.Name = name;
    set(x);
    f.push_back(x);
  };
  add("bare (transfer function, opacity-corrected)", [](Feature&) {});
  add("grayscale classification",
    [](Feature& x) { x.Classification = vtkRayMarchVolumeMapper::GRAYSCALE; });
  add("lookup-table classification (256 entries, nearest)",
    [](Feature& x) { x.Classification = vtkRayMarchVolumeMapper::LOOKUP_TABLE; });
  add("first-order compositing", [](Feature& x) { x.FirstOrder = true; });
  add("jitter (blue noise)", [](Feature& x) { x.Jitter = true; });
  add("1 clipping plane, cutting nothing", [](Feature& x) { x.Planes = 1; });
  add("8 clipping planes, cutting nothing", [](Feature& x) { x.Planes = 8; });
  add("1 clipping plane, cutting half", [](Feature& x) { x.Planes = x.Cutting = 1; });
  add("8 clipping planes, cutting the corners", [](Feature& x) { x.Planes = 8, x.Cutting = true; });
  add("wedge clip (2 planes, a quarter removed)", [](Feature& x) { x.Planes = 2, x.Wedge = true; });
  add("shading (composite, VTK Phong)", [](Feature& x) { x.Shade = true; });
  add("isosurface, VTK model (unshaded)",
    [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE; });
  add("isosurface, VTK model, shaded",
    [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Shade = true; });
  add("isosurface, lab model", [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::LAB_ISOSURFACE; });
  add("isosurface, VTK model (unshaded) + 4 bisections",
    [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Refinement = 4; });
  add("isosurface, VTK model, shaded + 4 bisections",
    [](Feature& x)
    { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Shade = true, x.Refinement = 4; });
  add("opaque geometry (an actor behind the volume)", [](Feature& x) { x.Geometry = true; });
  add("empty-space skipping", [](Feature& x) { x.Skipping = true; });
  add("pre-integration", [](Feature& x) { x.PreIntegrated = true; });
  // The bare shader again, last in each round: how far the order and the machine's drift
  // move a setting by themselves.
  add("bare again (control, last in each round)", [](Feature&) {});
  return f;
}

void RunFeatures(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  const int n = o.SweepPhantomSize;
  Scene scene = PhantomScene(n);
  const double* range = scene.Image->GetScalarRange();
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  // The isosurface settings: the iso scene's bone surface and lighting.
  scene.Property->SetAmbient(0.15);
  scene.Property->SetDiffuse(0.75);
  scene.Property->SetSpecular(0.25);
  scene.Property->SetSpecularPower(16);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, s(0.45));
  bench.Window->SetSize(o.Image, o.Image);
  bench.SetScene(scene);
  bench.Show(true);
  std::cout << "\n== features: " << scene.Description << ", " << o.Image << "x" << o.Image
            << ", 1/2 voxel, ours only\n";

  // The lookup table: the phantom's transfer function sampled at 256 densities.
  vtkNew<vtkFloatArray> table;
  table->SetNumberOfComponents(4);
  table->SetNumberOfTuples(256);
  for (int i = 0; i < 256; ++i)
  {
    double rgb[3];
    const double x = s((i + 0.5) / 256.0);
    scene.Property->GetRGBTransferFunction()->GetColor(x, rgb);
    const double a = scene.Property->GetScalarOpacity()->GetValue(x);
    table->SetTuple4(i, rgb[0], rgb[1], rgb[2], a);
  }
  bench.Ours->SetLookupTable(table);

  // The planes, in world coordinates (the volume's matrix is the identity).
  double b[6];
  scene.Image->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double half = 0.5 * (b[1] - b[0]);
  const double normals[8][3] = { { 1, 0, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { -1, 0, 0 },
    { 0, -1, 0 },
    { 0, 0, -1 },
    { 1, 1, 1 },
    { -1, -1, -1 } };
  auto planes = [&](const Feature& f)
  {
    vtkNew<vtkPlaneCollection> collection;
    for (int i = 0; i < f.Planes; ++i)
    {
      double nrm[3] = { normals[i][0], normals[i][1], normals[i][2] };
      vtkMath::Normalize(nrm);
      // Keep the side the normal points to. Far: the plane lies 10 half-sides behind the
      // centre, cutting nothing. Cutting: one plane through the centre (half removed), or
      // eight that cut the box's faces and corners (at 0.8 of the half side, 1.2 diagonal).
      double offset = -10.0 * half;
      if (f.Cutting)
      {
        offset = f.Planes == 1 ? 0.0 : (i < 6 ? -0.8 * half : -1.2 * half);
      }
      if (f.Wedge)
      {
        offset = 0.0; // both through the centre: the wedge removes the quadrant x < c, y < c
      }
      vtkNew<vtkPlane> plane;
      plane->SetNormal(nrm);
      plane->SetOrigin(c[0] + offset * nrm[0], c[1] + offset * nrm[1], c[2] + offset * nrm[2]);
      collection->AddItem(plane);
    }
    return collection;
  };
  std::vector<vtkSmartPointer<vtkPlaneCollection>> collections;

  // The opaque actor: a quad behind the volume, facing the camera, filling the view, so the
  // mapper copies the depth buffer and tests against it without a ray being cut short.
  vtkCamera* camera = bench.Renderer->GetActiveCamera();
  double eye[3], focal[3], up[3], direction[3], right[3];
  camera->GetPosition(eye);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  vtkMath::Normalize(right);
  const double radius = std::sqrt(3.0) * half;
  double centre[3];
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = c[k] + 1.5 * radius * direction[k];
  }
  vtkNew<vtkPoints> points;
  const double corners[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  for (const auto& q : corners)
  {
    const double e = 4.0 * radius;
    points->InsertNextPoint(centre[0] + e * (q[0] * right[0] + q[1] * up[0]),
      centre[1] + e * (q[0] * right[1] + q[1] * up[1]),
      centre[2] + e * (q[0] * right[2] + q[1] * up[2]));
  }
  vtkNew<vtkCellArray> quads;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  quads->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> wall;
  wall->SetPoints(points);
  wall->SetPolys(quads);
  vtkNew<vtkPolyDataMapper> wallMapper;
  wallMapper->SetInputData(wall);
  vtkNew<vtkActor> actor;
  actor->SetMapper(wallMapper);
  actor->GetProperty()->SetColor(0.2, 0.2, 0.6);
  actor->VisibilityOff();
  bench.Renderer->AddActor(actor);
  bench.Renderer->ResetCameraClippingRange();

  const std::vector<Feature> features = Features();
  for (const Feature& f : features)
  {
    collections.push_back(planes(f));
  }
  const double step = 0.5;
  const double spacing = SmallestSpacing(scene.Image);
  auto apply = [&](size_t i)
  {
    const Feature& f = features[i];
    vtkRayMarchVolumeMapper* m = bench.Ours;
    m->SetSampleDistance(step * spacing);
    m->SetClassification(f.Classification);
    m->SetCompositing(f.FirstOrder ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                   : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
    m->SetUseJittering(f.Jitter);
    m->SetJitterRotation(0.0);
    m->SetJitterNoise(vtkRayMarchVolumeMapper::BLUE_NOISE);
    m->SetClippingPlanes(
      f.Planes > 0 ? collections[i].Get() : static_cast<vtkPlaneCollection*>(nullptr));
    m->SetClipMode(
      f.Wedge ? vtkRayMarchVolumeMapper::CLIP_WEDGE : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
    scene.Property->SetShade(f.Shade ? 1 : 0);
    m->SetBlendMode(
      f.Iso >= 0 ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND);
    m->SetIsoSurfaceModel(f.Iso >= 0 ? f.Iso : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
    m->SetIsoSurfaceRefinementSteps(f.Refinement);
    m->SetGradientStep(1.0);
    m->SetEmptySpaceSkipping(f.Skipping);
    m->SetPreIntegration(f.PreIntegrated);
    actor->SetVisibility(f.Geometry ? 1 : 0);
  };

  // Warm-up: every setting twice (shader variants, tables, noise, occupancy grid).
  double gl = NaN;
  for (size_t i = 0; i < features.size(); ++i)
  {
    apply(i);
    bench.Frame(true, gl);
    bench.Frame(true, gl);
  }
  std::vector<std::vector<double>> times(features.size()), gls(features.size());
  for (int round = 0; round < o.Frames; ++round)
  {
    for (size_t i = 0; i < features.size(); ++i)
    {
      apply(i);
      bench.Frame(true, gl); // untimed: the switch of variant
      times[i].push_back(bench.Frame(true, gl));
      gls[i].push_back(gl);
    }
  }
  Timing bare;
  FillTiming(bare, times[0], gls[0]);
  for (size_t i = 0; i < features.size(); ++i)
  {
    Timing t;
    FillTiming(t, times[i], gls[i]);
    Record r;
    r.Kind = "features";
    r.Scene = "features";
    r.Mapper = "raymarch";
    r.Series = features[i].Name;
    r.Jitter = features[i].Jitter;
    r.Compositing = features[i].FirstOrder
      ? "first-order"
      : (features[i].PreIntegrated ? "pre-integrated" : "corrected");
    r.StepVoxels = step;
    r.SampleDistance = step * spacing;
    r.GradientStep = 1.0;
    r.VolumeSize = n;
    r.ImageSize = o.Image;
    r.Frames = o.Frames;
    SetTiming(r, t);
    records.push_back(r);
    std::cout << "   " << std::left << std::setw(52) << r.Series << std::right << std::setw(8)
              << Fixed(r.MedianMs, 1) << " ms  " << Fixed(r.MedianMs / bare.Median, 2)
              << " x bare\n";
  }
  apply(0);
  bench.Renderer->RemoveActor(actor);
  bench.Ours->SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));
  std::cout << "   (features: " << Fixed(Seconds(start), 0) << " s)\n";
}

//------------------------------------------------------------------------------
// Output
std::string JsonString(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        }
        else
        {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonNumber(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  std::ostringstream os;
  os << std::setprecision(8) << v;
  return os.str();
}

std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

struct Machine
{
  std::string CPU, System, GLRenderer, GLVersion, GLVendor, Date;
  unsigned int Threads = 0;
  bool TimerQueries = false;
};

const char* const CsvHeader =
  "kind,scene,mapper,series,jitter,compositing,step_voxels,sample_distance,gradient_step,"
  "volume_size,image_size,frames,median_ms,min_ms,max_ms,gl_median_ms,rmse,psnr_db,ssim,"
  "max_difference,within1,within2,coverage,outlier_share,outlier_error_share,"
  "rmse_without_outliers,ours_over_vtk,samples_per_frame,msamples_per_s";

void WriteCSV(const fs::path& path, const std::vector<Record>& records)
{
  std::ofstream out(path);
  out << CsvHeader << "\n";
  auto num = [](double v) { return std::isfinite(v) ? JsonNumber(v) : std::string(); };
  for (const Record& r : records)
  {
    const auto& m = r.Metrics;
    out << r.Kind << "," << r.Scene << "," << r.Mapper << ",\"" << r.Series << "\","
        << (r.Jitter ? 1 : 0) << "," << r.Compositing << "," << num(r.StepVoxels) << ","
        << num(r.SampleDistance) << "," << num(r.GradientStep) << "," << r.VolumeSize << ","
        << r.ImageSize << "," << r.Frames << "," << num(r.MedianMs) << "," << num(r.MinMs) << ","
        << num(r.MaxMs) << "," << num(r.GpuMedianMs) << "," << (r.HaveMetrics ? num(m.RMSE) : "")
        << "," << (r.HaveMetrics ? (std::isinf(m.PSNR) ? std::string("inf") : num(m.PSNR)) : "")
        << "," << (r.HaveMetrics ? num(m.SSIM) : "") << ","
        << (r.HaveMetrics ? std::to_string(m.MaxDifference) : "") << ","
        << (r.HaveMetrics ? num(m.Within1) : "") << "," << (r.HaveMetrics ? num(m.Within2) : "")
        << "," << (r.HaveMetrics ? num(m.Coverage) : "") << ","
        << (r.HaveMetrics ? num(m.OutlierShare) : "") << ","
        << (r.HaveMetrics ? num(m.OutlierErrorShare) : "") << ","
        << (r.HaveMetrics ? num(m.RMSEWithoutOutliers) : "") << "," << num(r.RatioToVTK) << ","
        << num(r.Samples) << "," << num(r.MSamplesPerSecond) << "\n";
  }
}

void WriteJSON(const fs::path& path,
  const Machine& machine,
  const Options& o,
  const std::vector<std::string>& notes,
  const std::vector<Record>& records,
  double totalSeconds)
{
  std::ofstream out(path);
  out << "{\n  \"machine\": {\"cpu\": " << JsonString(machine.CPU)
      << ", \"threads\": " << machine.Threads << ", \"system\": " << JsonString(machine.System)
      << ",\n    \"gl_renderer\": " << JsonString(machine.GLRenderer)
      << ", \"gl_version\": " << JsonString(machine.GLVersion)
      << ", \"gl_vendor\": " << JsonString(machine.GLVendor)
      << ", \"gl_timer_queries\": " << (machine.TimerQueries ? "true" : "false") << "},\n";
  out << "  \"date\": " << JsonString(machine.Date) << ",\n";
  out << "  \"options\": {\"quick\": " << (o.Quick ? "true" : "false") << ", \"image\": " << o.Image
      << ", \"phantom\": " << o.SweepPhantomSize << ", \"frames\": " << o.Frames
      << ", \"reference_step_voxels\": " << JsonNumber(o.ReferenceStep)
      << ", \"scaling_reference_step_voxels\": " << JsonNumber(o.ScalingReferenceStep)
      << ", \"with_vtk\": " << (o.WithVTK ? "true" : "false") << "},\n";
  out << "  \"total_seconds\": " << JsonNumber(totalSeconds) << ",\n";
  out << "  \"notes\": [";
  for (size_t i = 0; i < notes.size(); ++i)
  {
    out << (i ? ", " : "") << JsonString(notes[i]);
  }
  out << "],\n  \"results\": [\n";
  for (size_t i = 0; i < records.size(); ++i)
  {
    const Record& r = records[i];
    const auto& m = r.Metrics;
    out << "    {\"kind\": " << JsonString(r.Kind) << ", \"scene\": " << JsonString(r.Scene)
        << ", \"mapper\": " << JsonString(r.Mapper) << ", \"series\": " << JsonString(r.Series)
        << ", \"jitter\": " << (r.Jitter ? "true" : "false")
        << ", \"compositing\": " << JsonString(r.Compositing)
        << ", \"step_voxels\": " << JsonNumber(r.StepVoxels)
        << ", \"sample_distance\": " << JsonNumber(r.SampleDistance)
        << ", \"gradient_step\": " << JsonNumber(r.GradientStep)
        << ", \"volume_size\": " << r.VolumeSize << ", \"image_size\": " << r.ImageSize
        << ", \"frames\": " << r.Frames << ", \"median_ms\": " << JsonNumber(r.MedianMs)
        << ", \"min_ms\": " << JsonNumber(r.MinMs) << ", \"max_ms\": " << JsonNumber(r.MaxMs)
        << ", \"gl_median_ms\": " << JsonNumber(r.GpuMedianMs);
    if (r.HaveMetrics)
    {
      out << ", \"rmse\": " << JsonNumber(m.RMSE)
          << ", \"psnr_db\": " << (std::isinf(m.PSNR) ? std::string("\"inf\"") : JsonNumber(m.PSNR))
          << ", \"ssim\": " << JsonNumber(m.SSIM) << ", \"max_difference\": " << m.MaxDifference
          << ", \"within1\": " << JsonNumber(m.Within1)
          << ", \"within2\": " << JsonNumber(m.Within2)
          << ", \"coverage\": " << JsonNumber(m.Coverage)
          << ", \"outlier_share\": " << JsonNumber(m.OutlierShare)
          << ", \"outlier_error_share\": " << JsonNumber(m.OutlierErrorShare)
          << ", \"rmse_without_outliers\": " << JsonNumber(m.RMSEWithoutOutliers);
    }
    out << ", \"ours_over_vtk\": " << JsonNumber(r.RatioToVTK)
        << ", \"samples_per_frame\": " << JsonNumber(r.Samples)
        << ", \"msamples_per_s\": " << JsonNumber(r.MSamplesPerSecond) << "}"
        << (i + 1 < records.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

// One section of the summary: `header` before the first record `selected` keeps (nothing
// when it keeps none), then one row a kept record.
template<typename Select, typename Row>
void WriteSection(std::ostream& os,
  const std::vector<Record>& records,
  const std::string& header,
  Select selected,
  Row row)
{
  bool first = true;
  for (const Record& r : records)
  {
    if (!selected(r))
    {
      continue;
    }
    if (first)
    {
      os << header;
      first = false;
    }
    row(r);
  }
}

// The targets of the "ahead of VTK" issue, from the sweep rows (jitter off). Speed: for each
// of VTK's steps, the fastest of our settings (plain, skipping, pre-integrated; first-order
// converges to another integral and is left out) whose RMSE against the reference is at most
// VTK's (0.5 % relative slack: the two take the same samples at the same step and differ by
// float rounding). Accuracy: pre-integrated against post-classified RMSE at a 2-voxel step.
void WriteTargets(std::ostream& os, const std::vector<Record>& records)
{
  auto sweep = [](const Record& r, const std::string& scene)
  { return r.Kind == "sweep" && r.Scene == scene && !r.Jitter && r.HaveMetrics; };
  const std::pair<const char*, double> speedTargets[] = { { "trunk-ct", 2.0 },
    { "trunk-lab", 1.1 } };
  for (const auto& [scene, target] : speedTargets)
  {
    std::ostringstream rows;
    std::vector<std::string> missed;
    double lowest = NaN;
    for (const Record& vtk : records)
    {
      if (!sweep(vtk, scene) || vtk.Mapper != "vtk")
      {
        continue;
      }
      const Record* best = nullptr;
      for (const Record& ours : records)
      {
        if (sweep(ours, scene) && ours.Mapper == "raymarch" && ours.Compositing != "first-order" &&
          ours.Metrics.RMSE <= 1.005 * vtk.Metrics.RMSE &&
          (!best || ours.MedianMs < best->MedianMs))
        {
          best = &ours;
        }
      }
      const double speedUp = best ? vtk.MedianMs / best->MedianMs : NaN;
      if (best && (std::isnan(lowest) || speedUp < lowest))
      {
        lowest = speedUp; // over the steps where some setting of ours reached VTK's error
      }
      if (!(speedUp >= target))
      {
        missed.push_back(StepLabel(vtk.StepVoxels));
      }
      rows << "| " << StepLabel(vtk.StepVoxels) << " | " << Fixed(vtk.MedianMs, 1) << " | "
           << Fixed(vtk.Metrics.RMSE, 2) << " | "
           << (best ? SettingName(*best) + ", " + StepLabel(best->StepVoxels) : std::string("none"))
           << " | " << (best ? Fixed(best->MedianMs, 1) : "-") << " | "
           << (best ? Fixed(best->Metrics.RMSE, 2) : "-") << " | " << Fixed(speedUp, 2) << " x |\n";
    }
    if (rows.str().empty())
    {
      continue;
    }
    os << "\nTarget: at least " << Fixed(target, 1) << " x VTK's speed on " << scene
       << " at the same error: " << (missed.empty() ? "met" : "missed") << " (lowest "
       << Fixed(lowest, 2) << " x";
    for (size_t i = 0; i < missed.size(); ++i)
    {
      os << (i ? ", " : "; below at ") << missed[i] << (i + 1 == missed.size() ? " voxel" : "");
    }
    os << ")\n\n| VTK step (voxel) | VTK ms | VTK RMSE | ours: fastest at <= that RMSE | ours ms "
          "| ours RMSE | speed-up |\n|---|---|---|---|---|---|---|\n"
       << rows.str();
  }
  const Record* post = nullptr;
  const Record* pre = nullptr;
  const Record* exact = nullptr;
  for (const Record& r : records)
  {
    if (sweep(r, "trunk-lab") && r.Mapper == "raymarch" && r.StepVoxels == 2.0)
    {
      post = r.Series == "ours corrected" ? &r : post;
      pre = r.Series == "ours pre-integrated" ? &r : pre;
    }
    if (r.Kind == "pre-integration-bound" && r.Scene == "trunk-lab" && r.StepVoxels == 2.0 &&
      r.HaveMetrics)
    {
      exact = &r;
    }
  }
  if (post && pre)
  {
    const double ratio = post->Metrics.RMSE > 0 ? pre->Metrics.RMSE / post->Metrics.RMSE : NaN;
    os << "\nTarget: on trunk-lab at a 2-voxel step, pre-integrated RMSE at most half of "
          "post-classified: "
       << (ratio <= 0.5 ? "met" : "missed") << " (ratio " << Fixed(ratio, 2) << ")\n\n"
       << "| trunk-lab, 2 voxels | RMSE | outliers (> " << vtkRayMarchImageMetrics::OutlierLevels
       << " levels): pixels | their share of the squared error | RMSE without them |\n"
          "|---|---|---|---|---|\n";
    for (const Record* r : { post, pre })
    {
      os << "| " << SettingName(*r) << " | " << Fixed(r->Metrics.RMSE, 2) << " | "
         << Fixed(100.0 * r->Metrics.OutlierShare, 2) << " % | "
         << Fixed(100.0 * r->Metrics.OutlierErrorShare, 1) << " % | "
         << Fixed(r->Metrics.RMSEWithoutOutliers, 2) << " |\n";
    }
    os << "| ratio | " << Fixed(ratio, 2) << " | | | "
       << (post->Metrics.RMSEWithoutOutliers > 0
              ? Fixed(pre->Metrics.RMSEWithoutOutliers / post->Metrics.RMSEWithoutOutliers, 2)
              : std::string("-"))
       << " |\n";
    if (exact)
    {
      os << "\nExact pre-integration at 2 voxels (the reference with the scalar linear between "
            "samples 2 voxels apart): RMSE "
         << Fixed(exact->Metrics.RMSE, 2) << ", "
         << Fixed(exact->Metrics.RMSE / post->Metrics.RMSE, 2)
         << " of post-classified: pre-integration computed exactly misses the target too; what is "
            "left is the straight line between samples, not the table.\n";
    }
  }
}

// The summary: the sweeps (jitter off, then on), the reference's own convergence, the
// scaling, the ceiling and the per-feature cost.
std::string Summary(const std::vector<Record>& records)
{
  std::ostringstream os;
  const std::string sweepColumns =
    "| scene | mapper | setting | step (voxel) | median ms | ours / VTK | PSNR dB | RMSE "
    "| SSIM | max |\n|---|---|---|---|---|---|---|---|---|---|\n";
  auto sweepRow = [&os](const Record& r)
  {
    os << "| " << r.Scene << " | " << (r.Mapper == "raymarch" ? "ours" : "VTK") << " | "
       << SettingName(r) << " | " << StepLabel(r.StepVoxels) << " | " << Fixed(r.MedianMs, 1)
       << " | " << (r.Mapper == "raymarch" ? Fixed(r.RatioToVTK, 2) : std::string("")) << " | "
       << Fixed(r.Metrics.PSNR, 1) << " | " << Fixed(r.Metrics.RMSE, 2) << " | "
       << Fixed(r.Metrics.SSIM, 4) << " | " << r.Metrics.MaxDifference << " |\n";
  };
  os << sweepColumns;
  for (const Record& r : records)
  {
    if (r.Kind == "sweep" && !r.Jitter)
    {
      sweepRow(r);
    }
  }
  WriteSection(
    os,
    records,
    "\nWith jitter (one frame, JitterRotation 0):\n\n" + sweepColumns,
    [](const Record& r) { return r.Kind == "sweep" && r.Jitter; },
    sweepRow);
  WriteSection(
    os,
    records,
    "\nThe reference against itself at twice its step (how converged it is):\n\n"
    "| scene | h | compared | seconds | PSNR dB | RMSE | max |\n|---|---|---|---|---|---|---|\n",
    [](const Record& r) { return r.Kind == "reference-check"; },
    [&os](const Record& r)
    {
      os << "| " << r.Scene << " | " << Fixed(r.GradientStep, 1) << " | " << r.Series << " | "
         << Fixed(r.MedianMs / 1000.0, 1) << " | " << Fixed(r.Metrics.PSNR, 1) << " | "
         << Fixed(r.Metrics.RMSE, 3) << " | " << r.Metrics.MaxDifference << " |\n";
    });
  WriteSection(
    os,
    records,
    "\nPre-integration against its exact integral (the reference with the scalar linear "
    "between samples one step apart; RMSE against the reference):\n\n"
    "| scene | step (voxel) | exact pre-integration RMSE | ours pre-integrated RMSE | ours "
    "post-classified RMSE | exact / post-classified |\n|---|---|---|---|---|---|\n",
    [](const Record& r) { return r.Kind == "pre-integration-bound"; },
    [&os, &records](const Record& r)
    {
      double pre = NaN, post = NaN;
      for (const Record& q : records)
      {
        if (q.Kind == "sweep" && q.Scene == r.Scene && q.Mapper == "raymarch" &&
          q.StepVoxels == r.StepVoxels && q.HaveMetrics)
        {
          pre = q.Series == "ours pre-integrated" ? q.Metrics.RMSE : pre;
          post = q.Series == "ours corrected" ? q.Metrics.RMSE : post;
        }
      }
      os << "| " << r.Scene << " | " << StepLabel(r.StepVoxels) << " | " << Fixed(r.Metrics.RMSE, 2)
         << " | " << Fixed(pre, 2) << " | " << Fixed(post, 2) << " | "
         << Fixed(r.Metrics.RMSE / post, 2) << " |\n";
    });
  WriteSection(
    os,
    records,
    "\nScaling (phantom, 1 voxel, corrected, no jitter):\n\n"
    "| volume | image | mapper | median ms | ours / VTK | PSNR dB |\n|---|---|---|---|---|---|\n",
    [](const Record& r) { return r.Kind == "scaling"; },
    [&os](const Record& r)
    {
      os << "| " << r.VolumeSize << "^3 | " << r.ImageSize << "^2 | "
         << (r.Mapper == "raymarch" ? "ours" : "VTK") << " | " << Fixed(r.MedianMs, 1) << " | "
         << (r.Mapper == "raymarch" ? Fixed(r.RatioToVTK, 2) : std::string("")) << " | "
         << Fixed(r.Metrics.PSNR, 1) << " |\n";
    });
  WriteSection(
    os,
    records,
    "\nCeiling (same context, bare draw calls into one framebuffer object):\n\n"
    "| marcher | median ms | M samples/s |\n|---|---|---|\n",
    [](const Record& r) { return r.Kind == "ceiling"; },
    [&os](const Record& r)
    {
      os << "| " << r.Series << " | " << Fixed(r.MedianMs, 1) << " | "
         << Fixed(r.MSamplesPerSecond, 1) << " |\n";
    });
  WriteTargets(os, records);
  double bareMs = NaN;
  for (const Record& r : records)
  {
    if (r.Kind != "features")
    {
      continue;
    }
    if (std::isnan(bareMs))
    {
      bareMs = r.MedianMs; // the first row is the bare shader
      os << "\nPer-feature cost (ours, phantom " << r.VolumeSize << "^3, " << r.ImageSize << "^2, "
         << StepLabel(r.StepVoxels) << " voxel, median of " << r.Frames
         << " frames, round robin):\n\n| feature | ms | ratio to bare |\n|---|---|---|\n";
    }
    os << "| " << r.Series << " | " << Fixed(r.MedianMs, 1) << " | "
       << Fixed(r.MedianMs / bareMs, 2) << " |\n";
  }
  return os.str();
}

#ifdef RAYMARCH_BENCHMARK_PLOTS
// Colours and line styles of the series.
void StyleFor(const std::string& series, unsigned char rgb[3], int& lineType)
{
  const bool vtk = series.rfind("VTK", 0) == 0;
  lineType = series.find("jitter") != std::string::npos ? vtkPen::DASH_LINE : vtkPen::SOLID_LINE;
  if (vtk)
  {
    rgb[0] = 214, rgb[1] = 39, rgb[2] = 40;
  }
  else if (series.find("first-order") != std::string::npos)
  {
    rgb[0] = 44, rgb[1] = 160, rgb[2] = 44;
  }
  else if (series.find("skipping") != std::string::npos)
  {
    rgb[0] = 148, rgb[1] = 103, rgb[2] = 189;
  }
  else if (series.find("exact") != std::string::npos)
  {
    rgb[0] = 96, rgb[1] = 96, rgb[2] = 96;
    lineType = vtkPen::DASH_LINE;
  }
  else if (series.find("pre-integrated") != std::string::npos ||
    series.find("refined") != std::string::npos)
  {
    rgb[0] = 255, rgb[1] = 127, rgb[2] = 14;
  }
  else
  {
    rgb[0] = 31, rgb[1] = 119, rgb[2] = 180;
  }
  // The gradient steps and image sizes of one mapper: lighter for smaller h or images.
  if (series.find("h=0.5") != std::string::npos || series.find(" 128x") != std::string::npos)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = static_cast<unsigned char>(rgb[c] + (255 - rgb[c]) / 2);
    }
  }
  if (series.find("h=2") != std::string::npos || series.find(" 512x") != std::string::npos)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = static_cast<unsigned char>(rgb[c] / 2);
    }
    lineType = vtkPen::DOT_LINE;
  }
}

bool Plot(const fs::path& path,
  const std::string& title,
  const std::string& xTitle,
  const std::string& yTitle,
  const std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>& series,
  bool legendLeft = false)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(960, 640);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(
    legendLeft ? vtkChartLegend::LEFT : vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (const auto& s : series)
  {
    if (s.second.empty())
    {
      continue;
    }
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(xTitle.c_str());
    y->SetName(s.first.c_str());
    for (const auto& p : s.second)
    {
      x->InsertNextValue(p.first);
      y->InsertNextValue(p.second);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetLabel(s.first);
    unsigned char rgb[3];
    int lineType;
    StyleFor(s.first, rgb, lineType);
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(2.0);
    line->GetPen()->SetLineType(lineType);
    if (auto* points = vtkPlotPoints::SafeDownCast(line))
    {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(7);
    }
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0;
}
#endif

void PlotAll(const fs::path& dir,
  const std::vector<Record>& records,
  std::vector<std::string>& notes)
{
#ifdef RAYMARCH_BENCHMARK_PLOTS
  using Points = std::vector<std::pair<double, double>>;
  using Series = std::vector<std::pair<std::string, Points>>;
  // The points of the curve named `name`, a new curve at the end when there is none yet.
  auto curve = [](Series& series, const std::string& name) -> Points&
  {
    auto it =
      std::find_if(series.begin(), series.end(), [&](const auto& s) { return s.first == name; });
    if (it == series.end())
    {
      series.push_back({ name, {} });
      it = series.end() - 1;
    }
    return it->second;
  };
  std::vector<std::string> scenes;
  for (const Record& r : records)
  {
    if (r.Kind == "sweep" && std::find(scenes.begin(), scenes.end(), r.Scene) == scenes.end())
    {
      scenes.push_back(r.Scene);
    }
  }
  for (const std::string& scene : scenes)
  {
    Series series;
    for (const Record& r : records)
    {
      if (r.Kind != "sweep" || r.Scene != scene || !r.HaveMetrics)
      {
        continue;
      }
      // RMSE 0 cannot go on a log axis: floor at 0.01 levels.
      curve(series, r.Series).push_back({ r.MedianMs, std::max(r.Metrics.RMSE, 0.01) });
    }
    double largest = 0.0, smallest = VTK_DOUBLE_MAX;
    for (const Record& r : records)
    {
      if (r.Kind == "sweep" && r.Scene == scene)
      {
        largest = std::max(largest, r.StepVoxels);
        smallest = std::min(smallest, r.StepVoxels);
      }
    }
    const fs::path path = dir / ("performance-" + scene + ".png");
    if (Plot(path,
          "Error versus frame time: " + scene + " (step " + StepLabel(largest) + " .. " +
            StepLabel(smallest) + " voxel along each curve)",
          "median frame time (ms)",
          "RMSE against the reference (8-bit levels)",
          series))
    {
      notes.push_back("plot " + path.string());
    }
  }
  // Per composite scene: error versus step, post-classified, pre-integrated and
  // pre-integration's exact integral.
  for (const std::string& scene : scenes)
  {
    Series steps;
    for (const Record& r : records)
    {
      if (r.Scene != scene || !r.HaveMetrics)
      {
        continue;
      }
      const bool sweep = r.Kind == "sweep" && r.Mapper == "raymarch";
      const char* name = r.Kind == "pre-integration-bound" ? "exact pre-integration"
        : sweep && r.Series == "ours pre-integrated"       ? "pre-integrated (ours)"
        : sweep && r.Series == "ours corrected"            ? "post-classified (ours)"
                                                           : nullptr;
      if (name)
      {
        curve(steps, name).push_back({ r.StepVoxels, std::max(r.Metrics.RMSE, 0.01) });
      }
    }
    if (steps.size() < 3)
    {
      continue; // the isosurface scene, or a run without the bound
    }
    const fs::path path = dir / ("pre-integration-" + scene + ".png");
    if (Plot(path,
          "Error versus step: " + scene +
            ", post-classified, pre-integrated and pre-integration's exact integral",
          "step (voxels)",
          "RMSE against the reference (8-bit levels)",
          steps,
          true))
    {
      notes.push_back("plot " + path.string());
    }
  }
  Series scaling;
  for (const Record& r : records)
  {
    if (r.Kind != "scaling")
    {
      continue;
    }
    curve(scaling, r.Series).push_back({ static_cast<double>(r.VolumeSize), r.MedianMs });
  }
  if (!scaling.empty())
  {
    const fs::path path = dir / "performance-scaling.png";
    if (Plot(path,
          "Cost versus volume size (phantom, 1 voxel step), one curve per image size",
          "voxels along each axis",
          "median frame time (ms)",
          scaling,
          true))
    {
      notes.push_back("plot " + path.string());
    }
  }
#else
  (void)dir;
  (void)records;
  notes.push_back("no plots: built without VTK's chart modules");
#endif
}

// One CSV line into fields (fields may be quoted, with "" for a quote).
std::vector<std::string> CsvFields(const std::string& line)
{
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      {
        fields.back() += '"';
        ++i;
      }
      else if (c == '"')
      {
        quoted = false;
      }
      else
      {
        fields.back() += c;
      }
    }
    else if (c == '"')
    {
      quoted = true;
    }
    else if (c == ',')
    {
      fields.emplace_back();
    }
    else
    {
      fields.back() += c;
    }
  }
  return fields;
}

// The records a results.csv holds (what the plots need).
std::vector<Record> ReadCSV(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = CsvFields(line);
  auto column = [&](const char* name)
  {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
    {
      throw std::runtime_error(path + " has no column " + name);
    }
    return static_cast<size_t>(it - header.begin());
  };
  const size_t kind = column("kind"), scene = column("scene"), mapper = column("mapper"),
               series = column("series"), step = column("step_voxels"),
               volume = column("volume_size"), median = column("median_ms"), rmse = column("rmse");
  auto number = [](const std::string& s) { return s.empty() ? NaN : std::stod(s); };
  std::vector<Record> records;
  while (std::getline(in, line))
  {
    const std::vector<std::string> f = CsvFields(line);
    if (f.size() != header.size())
    {
      continue;
    }
    Record r;
    r.Kind = f[kind];
    r.Scene = f[scene];
    r.Mapper = f[mapper];
    r.Series = f[series];
    r.StepVoxels = number(f[step]);
    r.VolumeSize = static_cast<int>(number(f[volume]));
    r.MedianMs = number(f[median]);
    r.Metrics.RMSE = number(f[rmse]);
    r.HaveMetrics = !std::isnan(r.Metrics.RMSE);
    records.push_back(r);
  }
  return records;
}

int Run(const Options& o)
{
  if (!o.Replot.empty())
  {
    fs::create_directories(o.Output);
    std::vector<std::string> notes;
    PlotAll(fs::path(o.Output), ReadCSV(o.Replot), notes);
    for (const std::string& note : notes)
    {
      std::cout << note << "\n";
    }
    return 0;
  }
  const auto start = Clock::now();
  fs::create_directories(o.Output);
  Bench bench;
  bench.Initialize(o.Image);
  Machine machine;
  machine.CPU = CpuModel();
  machine.Threads = std::thread::hardware_concurrency();
  struct utsname name;
  if (uname(&name) == 0)
  {
    machine.System = std::string(name.sysname) + " " + name.release + " " + name.machine;
  }
  machine.GLRenderer = bench.GLRenderer;
  machine.GLVersion = bench.GLVersion;
  machine.GLVendor = bench.GLVendor;
  machine.TimerQueries = bench.TimerQueries;
  {
    std::time_t now = std::time(nullptr);
    char buffer[64];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    machine.Date = buffer;
  }
  std::cout << "raymarch-benchmark" << (o.Quick ? " --quick" : "") << "\n"
            << "  CPU: " << machine.CPU << " (" << machine.Threads << " threads)\n"
            << "  GL_RENDERER: " << machine.GLRenderer << "\n"
            << "  GL_VERSION: " << machine.GLVersion << "\n"
            << "  GL timer queries: " << (machine.TimerQueries ? "yes" : "no") << "\n"
            << "  frames per setting: " << o.Frames << " (median), reference step "
            << StepLabel(o.ReferenceStep) << " voxel\n";

  std::vector<Record> records;
  std::vector<std::string> notes;
  auto wanted = [&](const char* s)
  { return std::find(o.Scenes.begin(), o.Scenes.end(), s) != o.Scenes.end(); };
  if (wanted("phantom"))
  {
    RunSweep(bench, PhantomScene(o.SweepPhantomSize), o, records);
  }
  if (wanted("phantom-lab"))
  {
    RunSweep(bench, PhantomLabScene(o.SweepPhantomSize), o, records);
  }
  for (const char* trunk : { "trunk-lab", "trunk-ct" })
  {
    if (!wanted(trunk))
    {
      continue;
    }
    Scene scene;
    std::string message;
    if (TrunkScene(trunk, o, scene, message))
    {
      RunSweep(bench, scene, o, records);
    }
    else
    {
      std::cout << "\n== " << message << "\n";
      notes.push_back(message);
    }
  }
  if (wanted("iso"))
  {
    RunSweep(bench, IsoScene(o.SweepPhantomSize), o, records);
  }
  if (wanted("ceiling"))
  {
    RunCeiling(bench, o, records);
  }
  if (wanted("scaling"))
  {
    RunScaling(bench, o, records);
  }
  if (wanted("features"))
  {
    RunFeatures(bench, o, records);
  }

  const fs::path dir(o.Output);
  PlotAll(dir, records, notes);
  const double total = Seconds(start);
  WriteCSV(dir / "results.csv", records);
  WriteJSON(dir / "results.json", machine, o, notes, records, total);
  const std::string summary = Summary(records);
  {
    std::ofstream md(dir / "summary.md");
    md << "Machine: " << machine.CPU << ", " << machine.Threads << " threads; GL_RENDERER "
       << machine.GLRenderer << "; GL_VERSION " << machine.GLVersion << "\n\n"
       << summary;
  }
  std::cout << "\n" << summary << "\n";
  for (const std::string& note : notes)
  {
    std::cout << note << "\n";
  }
  std::cout << "results: " << (dir / "results.csv").string() << ", "
            << (dir / "results.json").string() << ", " << (dir / "summary.md").string() << "\n"
            << "total: " << Fixed(total, 0) << " s\n";
  return 0;
}
}

int main(int argc, char* argv[])
{
  try
  {
    bool help = false;
    const Options options = ParseOptions(argc, argv, help);
    if (help)
    {
      PrintUsage(std::cout);
      return 0;
    }
    return Run(options);
  }
  catch (const UsageError& e)
  {
    std::cerr << "raymarch-benchmark: " << e.what() << "\n";
    PrintUsage(std::cerr);
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "raymarch-benchmark: " << e.what() << "\n";
    return 1;
  }
}
