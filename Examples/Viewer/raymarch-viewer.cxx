// raymarch-viewer: open a volume in a VTK window, rendered by vtkRayMarchVolumeMapper, with the
// lab's control panel (Dear ImGui) drawn in the same window. Run with --help for the options.
//
// Exit codes: 0 success, 1 runtime error (display, script failure, screenshot), 2 usage error.

#include "ViewerApp.h"
#include "ViewerScript.h"

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include <cerrno>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;

namespace
{

constexpr int MinSize = 320;
constexpr int MaxSize = 4096;
const char* const Program = "raymarch-viewer";

void PrintUsage(std::ostream& os)
{
  os << "Usage: " << Program
     << " [options] [FILE]\n"
        "\n"
        "Open a volume in a window, rendered by vtkRayMarchVolumeMapper, with the lab's control\n"
        "panel (camera, entities: volume transform and material, clipping planes, which mapper\n"
        "draws, frame time, file field). Without FILE: the default CT\n"
        "(<build>/Data/cranium/cranium.mhd, made by ./setup.sh).\n"
        "\n"
        "  FILE                  "
     << ReadVolumeSupportedFormats()
     << "\n"
        "  --phantom N           the analytic phantom (vtkRayMarchPhantomSource), N^3 points,\n"
        "                        N in 8..512, instead of a file\n"
        "  --size WxH | N        window size, each side in "
     << MinSize << ".." << MaxSize
     << " (default 1280x800)\n"
        "  --camera NAME         "
     << JoinPresetNames(CameraPresetNames())
     << " (default oblique)\n"
        "  --script FILE         run a scripted session (synthetic events and checks, see\n"
        "                        Examples/Viewer/ViewerScript.h), then exit with its status\n"
        "  --screenshot OUT.png  write the window (panel included) and exit\n"
        "  --help                print this help and exit\n"
        "\n"
        "In the window: left drag rotates, middle drag (or shift + left) pans, wheel or right\n"
        "drag zooms; the panel takes the mouse and the keyboard when it is under the mouse or\n"
        "a text field is active. Keys of VTK's style work elsewhere (r resets the camera, q\n"
        "quits). Needs an X display for OpenGL; without one run it under 'xvfb-run -a'.\n";
}

// The viewer's whole numbers: strtoll as it is, leading blanks allowed (raymarchCommandLine's
// ParseInt, for the other tools, refuses them).
bool ParseInt(const std::string& text, long long& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end && *end == '\0';
}

void ParseSize(const std::string& text, ViewerOptions& options)
{
  const std::string lower = Lower(text);
  const auto x = lower.find('x');
  long long w = 0;
  long long h = 0;
  const bool ok = x == std::string::npos
    ? (ParseInt(lower, w) && (h = w, true))
    : (ParseInt(lower.substr(0, x), w) && ParseInt(lower.substr(x + 1), h));
  if (!ok || w < MinSize || w > MaxSize || h < MinSize || h > MaxSize)
  {
    throw UsageError("--size: '" + text + "' is not WxH or N with sides in " +
      std::to_string(MinSize) + ".." + std::to_string(MaxSize));
  }
  options.Width = static_cast<int>(w);
  options.Height = static_cast<int>(h);
}

ViewerOptions ParseArguments(int argc, char* argv[])
{
  ViewerOptions options;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    std::string value;
    bool hasValue = false;
    if (arg.rfind("--", 0) == 0)
    {
      const auto eq = arg.find('=');
      if (eq != std::string::npos)
      {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        hasValue = true;
      }
    }
    auto next = [&]() -> std::string
    {
      if (hasValue)
      {
        return value;
      }
      if (i + 1 >= argc)
      {
        throw UsageError(arg + " needs a value");
      }
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h")
    {
      options.Help = true;
    }
    else if (arg == "--phantom")
    {
      long long n = 0;
      const std::string text = next();
      if (!ParseInt(text, n) || n < 8 || n > 512)
      {
        throw UsageError("--phantom: '" + text + "' is not an integer in 8..512");
      }
      options.Phantom = static_cast<int>(n);
    }
    else if (arg == "--size")
    {
      ParseSize(next(), options);
    }
    else if (arg == "--camera")
    {
      options.Camera = next();
      if (!IsCameraPreset(options.Camera))
      {
        throw UsageError("--camera: unknown preset '" + options.Camera +
          "' (known: " + JoinPresetNames(CameraPresetNames(), ", ") + ")");
      }
    }
    else if (arg == "--script")
    {
      options.Script = next();
      std::error_code ec;
      if (!fs::is_regular_file(options.Script, ec))
      {
        throw UsageError("--script: '" + options.Script + "' is not a file");
      }
    }
    else if (arg == "--screenshot")
    {
      options.Screenshot = next();
      if (Lower(fs::path(options.Screenshot).extension().string()) != ".png")
      {
        throw UsageError("--screenshot: '" + options.Screenshot + "' must end with .png");
      }
    }
    else if (arg.rfind("-", 0) == 0 && arg.size() > 1)
    {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
    else if (options.File.empty())
    {
      options.File = arg;
    }
    else
    {
      throw UsageError("one volume at a time: '" + options.File + "' and '" + arg + "'");
    }
  }
  if (options.Phantom > 0 && !options.File.empty())
  {
    throw UsageError("--phantom and a FILE: give one of them");
  }
  return options;
}

/**
 * Open the window on the volume, then run the script, write the screenshot, or (with
 * neither) hand the window to the user. Returns the exit status.
 */
int RunViewer(const ViewerOptions& options)
{
  ViewerApp app;
  if (!app.Start(options))
  {
    return 1;
  }
  const bool loaded = app.GetVolume().Image != nullptr;
  int status = 0;
  if (!options.Script.empty())
  {
    ViewerScript script(app);
    status = script.RunFile(options.Script);
  }
  if (!options.Screenshot.empty())
  {
    if (!app.WriteScreenshot(options.Screenshot))
    {
      status = 1;
    }
    if (!loaded && options.Script.empty())
    {
      status = 1; // a screenshot of nothing: the volume did not load
    }
  }
  if (options.Script.empty() && options.Screenshot.empty())
  {
    app.GetInteractor()->Start();
  }
  return status;
}

} // namespace

int main(int argc, char* argv[])
{
  return RunProgram(
    Program, [&] { return ParseArguments(argc, argv); }, PrintUsage, RunViewer);
}
