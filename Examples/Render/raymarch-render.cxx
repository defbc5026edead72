// raymarch-render: render one volume to a PNG, with vtkRayMarchVolumeMapper or with VTK's
// vtkGPUVolumeRayCastMapper, off screen. Run with --help for the options.
//
// Exit codes: 0 success, 1 runtime error (input, output, rendering), 2 usage error.

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include "vtkRayMarchVolumeMapper.h"

#include <vtkDataArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <unistd.h> // access

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const char* const Program = "raymarch-render";
constexpr int MaxProgressiveFrames = 4096;

// The whole number `value` of option `arg`, in [low, high] (of `unit`); a usage error
// otherwise.
int WholeNumber(const std::string& arg,
  const std::string& value,
  long long low,
  long long high = std::numeric_limits<int>::max(),
  const std::string& unit = "")
{
  long long number = 0;
  if (!ParseInt(value, number))
  {
    throw UsageError(arg + ": '" + value + "' is not a whole number");
  }
  if (number < low || number > high)
  {
    throw UsageError(arg + ": " + value + " is out of range (" + std::to_string(low) + ".." +
      std::to_string(high) + unit + ")");
  }
  return static_cast<int>(number);
}

struct Options
{
  std::string Input;
  std::string Output;
  int Width = 512;
  int Height = 512;
  double Step = 0.0; // 0: half the smallest spacing
  std::string Camera = "front";
  std::string Mapper = "raymarch";
  std::string Preset = "ct-bone-shaded";
  std::string Classification = "tf";
  int MaxSamples = 0;
  bool MaxSamplesGiven = false;
  bool Jitter = false;
  bool SkipEmptySpace = false;   // --skip-empty-space: the default, said
  bool NoSkipEmptySpace = false; // --no-skip-empty-space
  bool PreIntegration = false;
  int Progressive = 0;  // 0: one frame; N: the mean of N progressive frames
  int MaxBrickSize = 0; // 0: bricks only past one texture; N: bricks of at most N points
  bool MaxBrickSizeGiven = false;
  bool Help = false;
};

void PrintUsage(std::ostream& os)
{
  os << "Usage: " << Program
     << " --input PATH --output OUT.png [options]\n"
        "\n"
        "Render a volume (one scalar component) to a PNG image, off screen.\n"
        "\n"
        "  --input PATH            the volume: "
     << ReadVolumeSupportedFormats()
     << "\n"
        "  --output OUT.png        the image to write (its folder must exist)\n"
        "  --size WxH | N          image size in pixels, each side in "
     << MinImageSize << ".." << MaxImageSize
     << " (default 512x512)\n"
        "  --step S                sample distance along the rays, in the volume's physical\n"
        "                          units (> 0; default: half the smallest voxel spacing)\n"
        "  --camera NAME           "
     << JoinPresetNames(CameraPresetNames())
     << " (default front)\n"
        "  --mapper NAME           raymarch (vtkRayMarchVolumeMapper, default) or vtk\n"
        "                          (vtkGPUVolumeRayCastMapper, no automatic step adjustment)\n"
        "  --preset NAME           transfer function: "
     << JoinPresetNames(TransferFunctionPresetNames())
     << "\n"
        "                          (default ct-bone-shaded: bone, lit; ct-bone-skin: bone\n"
        "                          and faint skin, unlit)\n"
        "  --classification NAME   tf (the preset's transfer function, default) or grayscale\n"
        "                          (colour = opacity = normalized density; raymarch only)\n"
        "  --max-samples N         most samples per ray, >= 0; 0 = as many as the ray needs\n"
        "                          (default 0; raymarch only)\n"
        "  --max-brick-size N      draw the volume in bricks of at most N points a side (>= 0;\n"
        "                          default 0: bricks only past one 3D texture; raymarch only)\n"
        "  --jitter                offset each ray's first sample by a random fraction of a step\n"
        "  --no-skip-empty-space   march the transparent blocks at both ends of each ray too\n"
        "                          (the same image, later; skipping them is the default,\n"
        "                          --skip-empty-space says so; raymarch only)\n"
        "  --pre-integration       classify each step as a whole (pre-integrated table; thin\n"
        "                          bands of the transfer function survive large steps;\n"
        "                          raymarch only)\n"
        "  --progressive N         render N frames of progressive refinement (each jittered by\n"
        "                          the next rotation of the golden-ratio sequence) and write\n"
        "                          their mean, N in 1.."
     << MaxProgressiveFrames
     << " (raymarch only)\n"
        "  --help                  print this help and exit\n"
        "\n"
        "Options take their value as the next argument or after '=' (--size=800x600).\n"
        "Needs an X display for OpenGL; without one run it under 'xvfb-run -a'.\n"
        "Exit status: 0 success, 1 runtime error, 2 usage error.\n";
}

int Side(const std::string& option, const std::string& text, const std::string& whole)
{
  return ParseSide(option, text, whole, MinImageSize, MaxImageSize, "WxH or N");
}

void ParseSize(const std::string& option, const std::string& text, Options& options)
{
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    options.Width = options.Height = Side(option, text, text);
  }
  else
  {
    options.Width = Side(option, text.substr(0, x), text);
    options.Height = Side(option, text.substr(x + 1), text);
  }
}

Options ParseArguments(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--")
    {
      throw UsageError("unexpected argument '" + arg + "' (options start with --)");
    }
    std::string value;
    bool hasInlineValue = false;
    const auto eq = arg.find('=');
    if (eq != std::string::npos)
    {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      hasInlineValue = true;
    }

    bool* flag = arg == "--help"       ? &options.Help
      : arg == "--jitter"              ? &options.Jitter
      : arg == "--skip-empty-space"    ? &options.SkipEmptySpace
      : arg == "--no-skip-empty-space" ? &options.NoSkipEmptySpace
      : arg == "--pre-integration"     ? &options.PreIntegration
                                       : nullptr;
    if (flag)
    {
      if (hasInlineValue)
      {
        throw UsageError(arg + " takes no value");
      }
      *flag = true;
      continue;
    }

    static const char* const valued[] = { "--input",
      "--output",
      "--size",
      "--step",
      "--camera",
      "--mapper",
      "--preset",
      "--classification",
      "--max-samples",
      "--max-brick-size",
      "--progressive" };
    if (std::find(std::begin(valued), std::end(valued), arg) == std::end(valued))
    {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
    if (!hasInlineValue)
    {
      if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)
      {
        throw UsageError(arg + " needs a value");
      }
      value = argv[++i];
    }
    if (value.empty())
    {
      throw UsageError(arg + " needs a non-empty value");
    }

    if (arg == "--input")
    {
      options.Input = value;
    }
    else if (arg == "--output")
    {
      options.Output = value;
    }
    else if (arg == "--size")
    {
      ParseSize(arg, value, options);
    }
    else if (arg == "--step")
    {
      double step = 0.0;
      if (!ParseDouble(value, step))
      {
        throw UsageError("--step: '" + value + "' is not a number");
      }
      if (!std::isfinite(step) || step <= 0.0)
      {
        throw UsageError("--step: " + value + " is out of range (must be > 0 and finite)");
      }
      options.Step = step;
    }
    else if (arg == "--camera")
    {
      options.Camera = CheckChoice(arg, value, CameraPresetNames());
    }
    else if (arg == "--mapper")
    {
      options.Mapper = CheckChoice(arg, value, { "raymarch", "vtk" });
    }
    else if (arg == "--preset")
    {
      options.Preset = CheckChoice(arg, value, TransferFunctionPresetNames());
    }
    else if (arg == "--classification")
    {
      options.Classification = CheckChoice(arg, value, { "tf", "grayscale" });
    }
    else if (arg == "--max-samples")
    {
      options.MaxSamples = WholeNumber(arg, value, 0);
      options.MaxSamplesGiven = true;
    }
    else if (arg == "--max-brick-size")
    {
      options.MaxBrickSize = WholeNumber(arg, value, 0);
      options.MaxBrickSizeGiven = true;
    }
    else if (arg == "--progressive")
    {
      options.Progressive = WholeNumber(arg, value, 1, MaxProgressiveFrames, " frames");
    }
  }
  if (options.Help)
  {
    return options;
  }
  if (options.Input.empty())
  {
    throw UsageError("--input is required (see --help)");
  }
  if (options.Output.empty())
  {
    throw UsageError("--output is required (see --help)");
  }
  if (Lower(fs::path(options.Output).extension().string()) != ".png")
  {
    throw UsageError("--output: '" + options.Output + "' must end with .png");
  }
  if (options.Mapper == "vtk" && options.Classification == "grayscale")
  {
    throw UsageError("--classification grayscale needs --mapper raymarch "
                     "(with --mapper vtk use --preset grayscale-ramp)");
  }
  if (options.Mapper == "vtk" && options.MaxSamplesGiven)
  {
    throw UsageError("--max-samples needs --mapper raymarch");
  }
  if (options.Mapper == "vtk" && options.MaxBrickSizeGiven)
  {
    throw UsageError("--max-brick-size needs --mapper raymarch");
  }
  if (options.Mapper == "vtk" && options.Progressive > 0)
  {
    throw UsageError("--progressive needs --mapper raymarch "
                     "(vtkGPUVolumeRayCastMapper has no progressive refinement)");
  }
  if (options.SkipEmptySpace && options.NoSkipEmptySpace)
  {
    throw UsageError("--skip-empty-space and --no-skip-empty-space contradict each other");
  }
  if (options.Mapper == "vtk" &&
    (options.SkipEmptySpace || options.NoSkipEmptySpace || options.PreIntegration))
  {
    throw UsageError(std::string(options.SkipEmptySpace ? "--skip-empty-space"
                         : options.NoSkipEmptySpace     ? "--no-skip-empty-space"
                                                        : "--pre-integration") +
      " needs --mapper raymarch (vtkGPUVolumeRayCastMapper has no such option)");
  }
  return options;
}

/** The absolute, normalized output path; throws when its folder cannot take the file. */
fs::path CheckOutput(const std::string& output)
{
  std::error_code ec;
  fs::path path = fs::absolute(output, ec);
  if (ec)
  {
    throw RuntimeError("--output: cannot resolve '" + output + "': " + ec.message());
  }
  path = path.lexically_normal();
  const fs::path folder = path.parent_path();
  if (!fs::is_directory(folder, ec))
  {
    throw RuntimeError("--output: the folder '" + folder.string() + "' does not exist");
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
  {
    throw RuntimeError("--output: the folder '" + folder.string() + "' is not writable");
  }
  if (fs::is_directory(path, ec))
  {
    throw RuntimeError("--output: '" + path.string() + "' is a folder");
  }
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
  {
    throw RuntimeError("--output: '" + path.string() + "' exists and is not writable");
  }
  return path;
}

int Run(const Options& options)
{
  const fs::path output = CheckOutput(options.Output);

  // The volume.
  std::string error;
  vtkSmartPointer<vtkImageData> image = ReadVolume(options.Input, error);
  if (!image)
  {
    throw RuntimeError(error);
  }
  const std::string tooThin = CheckRenderableExtent(image);
  if (!tooThin.empty())
  {
    throw RuntimeError("cannot render volume '" + options.Input + "': " + tooThin);
  }
  int dims[3];
  double spacing[3];
  double range[2];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  double step = options.Step;
  if (step <= 0.0)
  {
    step = 0.5 * std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
    if (!(step > 0.0) || !std::isfinite(step))
    {
      throw RuntimeError(
        "the volume's spacing (" + Join3(spacing) + ") gives no default step: give --step");
    }
  }

  // VTK's mapper has no cap on the samples per ray: refuse a step that would stall it.
  if (options.Mapper == "vtk")
  {
    const double low[3] = { 0.0, 0.0, 0.0 };
    double high[3];
    for (int i = 0; i < 3; ++i)
    {
      high[i] = std::abs(spacing[i]) * (dims[i] > 1 ? dims[i] - 1 : 1);
    }
    const double samples = std::sqrt(vtkMath::Distance2BetweenPoints(low, high)) / step;
    if (samples > vtkRayMarchVolumeMapper::HardSampleLimit)
    {
      std::ostringstream os;
      os << "--step " << step << " is too small for this volume with --mapper vtk: a ray would "
         << "take up to " << static_cast<long long>(samples) << " samples (at most "
         << vtkRayMarchVolumeMapper::HardSampleLimit << ")";
      throw RuntimeError(os.str());
    }
  }

  // The scene.
  vtkNew<vtkVolumeProperty> property;
  if (!ApplyTransferFunctionPreset(options.Preset, range, property, error))
  {
    throw RuntimeError(error);
  }

  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (options.Mapper == "raymarch")
  {
    vtkNew<vtkRayMarchVolumeMapper> rayMarch;
    rayMarch->SetAutoAdjustSampleDistances(0);
    rayMarch->SetSampleDistance(step);
    rayMarch->SetMaximumNumberOfSamples(options.MaxSamples);
    rayMarch->SetMaximumBrickSize(options.MaxBrickSize);
    rayMarch->SetUseJittering(options.Jitter ? 1 : 0);
    rayMarch->SetEmptySpaceSkipping(options.NoSkipEmptySpace ? 0 : 1);
    rayMarch->SetPreIntegration(options.PreIntegration ? 1 : 0);
    if (options.Progressive > 0)
    {
      rayMarch->ProgressiveRefinementOn();
      rayMarch->SetProgressiveFrames(options.Progressive);
    }
    rayMarch->SetClassification(options.Classification == "grayscale"
        ? vtkRayMarchVolumeMapper::GRAYSCALE
        : vtkRayMarchVolumeMapper::TRANSFER_FUNCTION);
    mapper = rayMarch;
  }
  else
  {
    vtkNew<vtkGPUVolumeRayCastMapper> gpu;
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetLockSampleDistanceToInputSpacing(0);
    gpu->SetSampleDistance(static_cast<float>(step));
    gpu->SetUseJittering(options.Jitter ? 1 : 0);
    mapper = gpu;
  }
  mapper->SetInputData(image);
  mapper->SetBlendModeToComposite();

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);

  double bounds[6];
  volume->GetBounds(bounds);
  if (!ApplyCameraPreset(options.Camera, renderer, bounds, error))
  {
    throw RuntimeError(error);
  }

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);
  CheckDisplay(window);

  vtkNew<RenderErrors> errors;
  errors->Start();

  std::cout << "input: " << fs::absolute(options.Input).lexically_normal().string() << " ("
            << dims[0] << "x" << dims[1] << "x" << dims[2] << ", spacing " << Join3(spacing)
            << ", range " << range[0] << ".." << range[1] << ")\n"
            << "settings: mapper " << options.Mapper << ", step " << step << ", camera "
            << options.Camera << ", preset " << options.Preset << " (shade "
            << (property->GetShade() ? "on" : "off") << "), classification "
            << options.Classification << ", max-samples " << options.MaxSamples
            << ", max-brick-size " << options.MaxBrickSize << ", jitter "
            << (options.Jitter || options.Progressive > 0 ? "on" : "off") << ", skip-empty-space "
            << (options.Mapper == "raymarch" && !options.NoSkipEmptySpace ? "on" : "off")
            << ", pre-integration " << (options.PreIntegration ? "on" : "off") << ", progressive "
            << (options.Progressive > 0 ? std::to_string(options.Progressive) + " frames" : "off")
            << ", size " << options.Width << "x" << options.Height << "\n"
            << std::flush;

  // Render (timed; progressive: every frame of the mean), then read the frame back and
  // write it.
  const auto start = std::chrono::steady_clock::now();
  const int frames = std::max(options.Progressive, 1);
  for (int frame = 0; frame < frames && errors->First.empty(); ++frame)
  {
    window->Render();
  }
  const auto stop = std::chrono::steady_clock::now();
  if (!errors->First.empty())
  {
    errors->Stop();
    throw RuntimeError("rendering failed: " + errors->First);
  }
  auto* rayMarch = vtkRayMarchVolumeMapper::SafeDownCast(mapper);
  if (options.Progressive > 0 && rayMarch->GetProgressiveFrameCount() != options.Progressive)
  {
    errors->Stop();
    throw RuntimeError("progressive refinement accumulated " +
      std::to_string(rayMarch->GetProgressiveFrameCount()) + " frames, not " +
      std::to_string(options.Progressive));
  }

  const bool written = WritePNG(CaptureImage(window), output.string());
  errors->Stop();
  if (!errors->First.empty())
  {
    throw RuntimeError("writing '" + output.string() + "' failed: " + errors->First);
  }
  if (!written)
  {
    throw RuntimeError("writing '" + output.string() + "' failed");
  }

  const double ms = std::chrono::duration<double, std::milli>(stop - start).count();
  std::cout << "output: " << output.string() << "\n"
            << "render time: " << std::fixed << std::setprecision(1) << ms
            << (frames > 1 ? " ms for " + std::to_string(frames) + " frames (the first"
                           : " ms (first frame")
            << ": includes upload and shader compilation)\n";
  if (auto* rayMarch = vtkRayMarchVolumeMapper::SafeDownCast(mapper))
  {
    std::cout << "bricks: " << rayMarch->GetNumberOfBricks() << "\n";
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  return RunProgram(
    Program, [&] { return ParseArguments(argc, argv); }, PrintUsage, Run);
}
