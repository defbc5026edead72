// raymarch-benchmark's command line: the --help text and the parsing of the options
// (lists, fractions such as 1/32, the --quick defaults) into Options.

#include "BenchmarkCommon.h"

#include "raymarchCommandLine.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
const char* const AllScenes[] = { "phantom",
  "phantom-lab",
  "trunk-lab",
  "trunk-ct",
  "trunk-ct-shaded",
  "head-ct",
  "head-ct-shaded",
  "iso",
  "scaling",
  "ceiling",
  "features",
  "refinement",
  "fixed-point",
  "skipping",
  "bricks" };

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
} // namespace

void PrintUsage(std::ostream& os)
{
  os << "Usage: raymarch-benchmark [options]\n"
        "\n"
        "Speed versus accuracy of vtkRayMarchVolumeMapper and vtkGPUVolumeRayCastMapper, every\n"
        "image compared with vtkRayMarchReferenceRenderer. Run under a display (xvfb-run).\n"
        "\n"
        "  --quick               a short run (under 2 minutes on 2 cores with llvmpipe)\n"
        "  --scenes LIST         comma-separated, from: phantom, phantom-lab, trunk-lab,\n"
        "                        trunk-ct, trunk-ct-shaded, head-ct, head-ct-shaded, iso,\n"
        "                        scaling, ceiling, features, refinement, fixed-point,\n"
        "                        skipping, bricks (default: all but bricks; refinement:\n"
        "                        error versus wall time since the view stopped, ours\n"
        "                        progressive against VTK's single frames, on trunk-ct and\n"
        "                        head-ct; use --image 512; fixed-point:\n"
        "                        vtkFixedPointVolumeRayCastMapper at its default sample\n"
        "                        distance against ours at every step, on trunk-ct and\n"
        "                        head-ct; skipping: empty-space skipping both ways\n"
        "                        against none on every composite scene, medians of\n"
        "                        ratios within rounds of --frames; bricks: 512^3 and\n"
        "                        1024^3 8-bit in 2 x 2 x 2 bricks against VTK's\n"
        "                        SetPartitions, only when named)\n"
        "  --equal-error         the sweeps' settings that the equal-error targets compare\n"
        "                        only: jitter and first-order off, no pre-integration bound\n"
        "                        and no reference at twice the step (a 512^2 run in less\n"
        "                        time)\n"
        "  --features            only the per-feature cost (1/2 voxel, ours alone: each\n"
        "                        feature over the bare composite shader); with --scenes,\n"
        "                        added to them\n"
        "  --feature-scenes LIST the per-feature cost's scenes, from: phantom, trunk-ct,\n"
        "                        head-ct (default: phantom, trunk-ct; trunk-ct needs --ct,\n"
        "                        head-ct --head-ct)\n"
        "  --bare-only           the per-feature cost of the bare shader only: VTKCompatible\n"
        "                        on (the default) and off, and the control row\n"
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
        "  --ct PATH             the trunk CT (default Data/ct-trunk-totalsegmentator.nii.gz of\n"
        "                        the source tree)\n"
        "  --head-ct PATH        the head CT, scene head-ct (default: RAYMARCH_CRANIUM_CT, the\n"
        "                        setup's conversion; skipped with a message when absent)\n"
        "  --no-vtk              only our mapper\n"
        "  --keep-images         write every rendered and reference image as PNG\n"
        "  --output DIR          where results go (default ./benchmark-results)\n"
        "  --replot CSV          only draw the plots again from a results.csv (into --output)\n"
        "  --help                this text\n";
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
    if (arg == "--quick" || arg == "--no-vtk" || arg == "--keep-images" || arg == "--features" ||
      arg == "--bare-only" || arg == "--equal-error")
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
      "--head-ct",
      "--feature-scenes",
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
    o.SampleDistancesInVoxels = { 4, 1, 0.25 };
    o.IsoSampleDistancesInVoxels = { 1, 0.25 };
    o.GradientStepsInVoxels = { 0.5, 1 };
    o.PhantomSizes = { 64, 128 };
    o.ImageSizes = { 128, 256 };
    o.SweepPhantomSize = 64;
    o.Image = 128;
    o.Frames = 3;
    o.ReferenceSampleDistanceInVoxels = 1.0 / 16;
    o.ScalingReferenceSampleDistanceInVoxels = 1.0 / 4;
  }
  o.WithVTK = given.count("--no-vtk") == 0;
  o.KeepImages = given.count("--keep-images") != 0;
  o.EqualErrorOnly = given.count("--equal-error") != 0;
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
    o.Scenes.pop_back(); // "bricks" only when asked: minutes at 1024^3
  }
  if (given.count("--features") &&
    std::find(o.Scenes.begin(), o.Scenes.end(), "features") == o.Scenes.end())
  {
    o.Scenes.push_back("features");
  }
  o.FeaturesBareOnly = given.count("--bare-only") != 0;
  if (given.count("--feature-scenes"))
  {
    o.FeatureScenes = SplitList(given["--feature-scenes"]);
    for (const std::string& s : o.FeatureScenes)
    {
      if (s != "phantom" && s != "trunk-ct" && s != "head-ct")
      {
        throw UsageError(
          "--feature-scenes: unknown scene '" + s + "' (phantom, trunk-ct, head-ct)");
      }
    }
    if (o.FeatureScenes.empty())
    {
      throw UsageError("--feature-scenes: empty list");
    }
  }
  if (given.count("--steps"))
  {
    o.SampleDistancesInVoxels = ParsePositiveList(given["--steps"], "--steps");
  }
  if (given.count("--iso-steps"))
  {
    o.IsoSampleDistancesInVoxels = ParsePositiveList(given["--iso-steps"], "--iso-steps");
  }
  if (given.count("--gradient-steps"))
  {
    o.GradientStepsInVoxels = ParsePositiveList(given["--gradient-steps"], "--gradient-steps");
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
    o.ReferenceSampleDistanceInVoxels =
      ParsePositiveList(given["--reference-step"], "--reference-step")[0];
    o.ScalingReferenceSampleDistanceInVoxels =
      std::max(o.ScalingReferenceSampleDistanceInVoxels, o.ReferenceSampleDistanceInVoxels);
  }
  if (given.count("--ct"))
  {
    o.CT = given["--ct"];
  }
  if (given.count("--head-ct"))
  {
    o.HeadCT = given["--head-ct"];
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
} // namespace raymarchBenchmark
