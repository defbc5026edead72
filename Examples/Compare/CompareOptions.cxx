// raymarch-compare's options: --help, the command line and the scene file (its lines, the
// ${NAME} expansion, relative paths), and the checks on the whole scene.

#include "CompareCommon.h"

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace raymarchCompare
{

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
        "  --transfer-function-2d none|ramp  TF_2D with a 2D function of the density and the\n"
        "                                 gradient magnitude (default none: TF_1D)\n"
        "  --mask none|sphere|labels      SetMaskInput on both mappers: 1 inside the ball of\n"
        "                                 radius 0.3 (axis fractions) about the centre;\n"
        "                                 labels: also 2 where x > 0.2, 3 where y < -0.25\n"
        "  --mask-type binary|label-map   the mask's MaskType (default binary)\n"
        "  --mask-blend-factor F          both mappers' MaskBlendFactor, in [0, 1] (default 1)\n"
        "  --label-functions none|colours|gradient  the property's label functions: label 1\n"
        "                                 turned colours, 0.6 opacity; label 2 turned twice;\n"
        "                                 gradient: label 1 also a gradient opacity\n"
        "  --scalars points|cells         cells: the values as cell scalars of an image one\n"
        "                                 point larger per axis (default points)\n"
        "  --components N                 1..4 components built from the volume: the volume,\n"
        "                                 then mirrored along x, y, z (4 dependent: RGBA =\n"
        "                                 volume, range mirror, x mirror, volume) (default 1)\n"
        "  --independent-components on|off  each component its own functions (component c:\n"
        "                                 component 0's colours turned c times) (default on)\n"
        "  --component-weights W0,W1,W2,W3  vtkVolumeProperty::SetComponentWeight (default 1s)\n"
        "  --transfer-function NAME       phantom (TestParity's smooth TF on the normalized\n"
        "                                 density), phantom-iso (its isosurface opacity),\n"
        "                                 ct-bone-skin, grayscale-ramp, tissue (the lab's\n"
        "                                 bands, vtkRayMarchTissuePreset::ApplyToProperty),\n"
        "                                 faint (opacities <= 1e-4: VTK skips their\n"
        "                                 correction), ct-fat-lung (CT windows one HU wide:\n"
        "                                 lung 0 at -600 HU, 0.1 at -599; fat 0 at -100 HU,\n"
        "                                 0.15 at -99) (default phantom)\n"
        "  --interpolation nearest|linear volume and table interpolation (default linear)\n"
        "  --scalar-opacity-unit-distance D  (> 0, default 1)\n"
        "  --shade on|off                 shading (default off); --ambient A, --diffuse D,\n"
        "                                 --specular S (>= 0), --specular-power P (0..128)\n"
        "  --blend composite|isosurface|maximum|minimum|average|additive   blend mode\n"
        "                                 (default composite)\n"
        "  --iso V                        an iso value in scalar units (repeatable)\n"
        "  --iso-normalized F             an iso value as a fraction of the scalar range\n"
        "  --average-range 'LO HI'        AverageIPScalarRange of blend average, scalar\n"
        "                                 units (default VTK's: every value)\n"
        "  --gradient-opacity 'G0 A0 G1 A1 ...'  the property's gradient-opacity function:\n"
        "                                 G in VTK's gradient-magnitude units (scalar units\n"
        "                                 per mean spacing; VTK's table covers 0 to\n"
        "                                 (max - min) / 4), A the opacity factor 0..1\n"
        "  --clip 'OX OY OZ NX NY NZ'     a clipping plane in world units, keeping the side\n"
        "                                 the normal points to (repeatable, at most 8; 'none'\n"
        "                                 clears the list)\n"
        "  --clip-relative 'FX FY FZ NX NY NZ'  the same, origin in fractions of the bounds\n"
        "  --cropping on|off              vtkVolumeMapper's Cropping (default off)\n"
        "  --cropping-planes 'X0 X1 Y0 Y1 Z0 Z1'  CroppingRegionPlanes in fractions of the\n"
        "                                 bounds (default 1/3 2/3 on each axis)\n"
        "  --cropping-flags subvolume|fence|inverted-fence|cross|inverted-cross|0xHEX\n"
        "                                 CroppingRegionFlags (default subvolume)\n"
        "  --vtk-compatible on|off  ours renders as VTK 9.1 where the two differ (8-bit scale, "
        "faint\n"
        "                       opacities, first sample, plane placement; default on)\n"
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
        "Beside the volume (the same for both mappers):\n"
        "  --actor none|outline|plane|translucent  another object in the renderer: the\n"
        "                                 volume's outline (opaque lines), an opaque plane\n"
        "                                 through its middle at an angle, or a translucent\n"
        "                                 sphere (opacity 0.4) inside it (default none)\n"
        "  --lights headlight|positional|none  the renderer's lights: VTK's headlight\n"
        "                                 (default); two positional spot lights (cone,\n"
        "                                 attenuation) and a directional scene light; or\n"
        "                                 none (AutomaticLightCreation off)\n"
        "  --multisamples N               the window's multisampling, 0..32 (default 0: off;\n"
        "                                 VTK's default window has 8)\n"
        "  --depth-peeling on|off         the renderer's UseDepthPeeling and\n"
        "                                 UseDepthPeelingForVolumes (default off)\n"
        "  --defaults on|off              both mappers with every setting at its default, as\n"
        "                                 a plain VTK program leaves them: no sample distance\n"
        "                                 (AutoAdjustSampleDistances), no cap, jitter off, no\n"
        "                                 VTKCompatible call unless vtk-compatible is given,\n"
        "                                 the window's multisampling unless multisamples is\n"
        "                                 given, actor outline unless actor is given; the\n"
        "                                 settings only ours has are ignored (default off)\n"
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
        "  --min-psnr DB|none             fail (exit 3) below this PSNR (none: no threshold)\n"
        "  --min-within2 F|none           fail (exit 3) when fewer than this fraction (0..1)\n"
        "                                 of the pixels are within 2/255\n"
        "  --min-coverage F               with a threshold, also fail when less than this\n"
        "                                 fraction of the image shows the volume (0.05)\n"
        "  --expect-error REGEX           ours must refuse the scene with an error (the\n"
        "                                 matrix matches the message): rendering it without\n"
        "                                 one fails (exit 3)\n"
        "  --print-gl-info                print GL_VENDOR, GL_RENDERER, GL_VERSION and exit\n"
        "  --help                         print this help and exit\n"
        "\n"
        "Options take their value as the next argument or after '='; on|off options given\n"
        "without a value mean on. Needs an X display (run it under 'xvfb-run -a').\n"
        "Exit status: 0 success, 1 runtime error, 2 usage error, 3 threshold missed,\n"
        "77 skipped.\n";
}

namespace
{

bool IsKnownKey(const std::string& key)
{
  KeyKind kind = KeyKind::Value;
  return FindKey(key, kind);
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

bool IsRepeatable(const std::string& key)
{
  KeyKind kind = KeyKind::Value;
  return FindKey(key, kind) && kind == KeyKind::Repeatable;
}

/**
 * The command line's settings, in order ("--key value", "--key=value", or a boolean "--key"
 * alone); --help, --print-gl-info and --scene-file go to @p options.
 */
std::vector<Setting> ReadCommandLine(int argc, char* argv[], Options& options)
{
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
    KeyKind kind = KeyKind::Value;
    if (key != "scene-file" && !FindKey(key, kind))
    {
      throw UsageError("unknown option '--" + key + "' (see --help)");
    }
    if (!hasValue)
    {
      const bool next = i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0;
      if (kind == KeyKind::Boolean)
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
  return commandLine;
}

/**
 * The scene file's settings (expanded), minus the repeatable lists that the command line
 * replaces, then the command line's.
 */
std::vector<Setting> MergeSettings(const Options& options, const std::vector<Setting>& commandLine)
{
  std::vector<Setting> settings;
  if (!options.SceneFile.empty())
  {
    for (Setting& s : ReadSceneFile(options.SceneFile))
    {
      const bool replaced = IsRepeatable(s.Key) &&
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
  return settings;
}

/** Apply @p s to @p options; a UsageError says where the setting came from. */
void ApplyFrom(Options& options, const Setting& s, const fs::path& base)
{
  const bool fromFile = s.Where.rfind("--", 0) != 0;
  try
  {
    std::string value = s.Value;
    // Relative paths in a scene file are relative to the file.
    if (fromFile && s.Key == "volume" && value != "phantom" && fs::path(value).is_relative())
    {
      value = (base / value).lexically_normal().string();
    }
    ApplySetting(options, s.Key, value);
  }
  catch (const UsageError& e)
  {
    // ApplySetting names the key ("size: ..."): on the command line say "--size: ...", in a
    // file "scene.scene:12: size: ...".
    std::string message = e.what();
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

/** The defaults that follow from other settings, and the checks on the whole scene. */
void CompleteScene(Options& options)
{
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
  if (options.AverageRangeGiven && options.Blend != "average")
  {
    throw UsageError("average-range needs blend = average");
  }
  if (options.CroppingDetailsGiven && !options.Cropping)
  {
    throw UsageError("cropping-planes and cropping-flags need cropping = on");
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
  if (options.Defaults && !options.ActorGiven)
  {
    options.Actor = "outline"; // the defaults mode's scene: a VTK program's outline
  }
}

} // namespace

std::string IgnoredByDefaults(const Options& o)
{
  const Options defaults;
  auto number = [](double v)
  {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  std::ostringstream ignored;
  auto add = [&ignored](bool differs, const std::string& key, const std::string& value)
  {
    if (differs)
    {
      ignored << (ignored.tellp() > 0 ? ", " : "") << key << " " << value;
    }
  };
  add(o.SampleDistance > 0.0, "sample-distance", number(o.SampleDistance));
  add(o.SampleDistance <= 0.0, "sample-distance-voxels", number(o.SampleDistanceInVoxels));
  add(o.Jitter, "jitter", "on");
  add(o.Classification != defaults.Classification, "classification", o.Classification);
  add(o.Compositing != defaults.Compositing, "compositing", o.Compositing);
  add(o.ClipMode != defaults.ClipMode, "clip-mode", o.ClipMode);
  add(o.IsoModel != defaults.IsoModel, "iso-model", o.IsoModel);
  add(o.GradientStepInVoxels != defaults.GradientStepInVoxels,
    "gradient-step",
    number(o.GradientStepInVoxels));
  return ignored.str();
}

Options ParseArguments(int argc, char* argv[])
{
  Options options;
  const std::vector<Setting> commandLine = ReadCommandLine(argc, argv, options);
  if (options.Help || options.PrintGLInfo)
  {
    return options;
  }
  // Defines first (the scene file's values may use them).
  for (const Setting& s : commandLine)
  {
    if (s.Key == "define")
    {
      ApplySetting(options, s.Key, s.Value);
    }
  }
  const fs::path base =
    options.SceneFile.empty() ? fs::path() : fs::path(options.SceneFile).parent_path();
  for (const Setting& s : MergeSettings(options, commandLine))
  {
    ApplyFrom(options, s, base);
  }
  CompleteScene(options);
  return options;
}

} // namespace raymarchCompare
