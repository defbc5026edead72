// raymarch-compare: render one scene with vtkRayMarchVolumeMapper and with VTK's
// vtkGPUVolumeRayCastMapper, in the same window, with the same camera, and compare the two
// images pixel by pixel. Writes both PNGs, a difference heat map, and the figures (stdout and
// JSON). Run with --help for the options and the scene-file format.
//
// Both mappers are set up as the parity tests set them up (Testing/Cxx/TestParity.cxx):
// automatic sample distance off, the same SampleDistance, jitter off unless asked for, no
// sample cap for ours (SetMaximumNumberOfSamples(0)), and ours VTK-compatible
// (SetVTKCompatible(1), its default) unless asked otherwise: "matched settings". With
// --defaults on, both mappers keep every setting at its default instead, in the window's
// default multisampling with an outline beside the volume, as a plain VTK program has them.
//
// Exit codes: 0 success (thresholds, if any, met), 1 runtime error (a mapper's error
// included: ours refusing a scene it cannot render), 2 usage error, 3 a threshold was missed
// (or ours rendered a scene it should refuse), 77 skipped (skip-if-missing and the volume
// file is absent).
//
// The sources (Examples/Compare, namespace raymarchCompare):
// - raymarch-compare.cxx: main() and Run(): the scene, the comparison, the output, the exit;
// - CompareCommon.h: Options, Scene, Comparison and the functions of each part;
// - CompareOptions.cxx: --help, the command line and the scene file;
// - CompareSettings.cxx: the table of keys (scene-file keys and options) and their values;
// - CompareScene.cxx: the volume, the sample distance, the property, the planes, the camera;
// - CompareActors.cxx: the other object beside the volume (--actor);
// - CompareRun.cxx: both mappers in one window, the renders and their figures;
// - CompareOutput.cxx: the PNGs, the report on stdout and the JSON (raymarchJson.h).

#include "CompareCommon.h"

#include "raymarchCommandLine.h"

#include <iostream>
#include <string>
#include <vector>

namespace raymarchCompare
{
namespace
{

int Run(const Options& o)
{
  const Scene scene = MakeScene(o);
  const Comparison c = Compare(o, scene);
  const std::vector<std::string> written = WriteImages(o, c);
  PrintReport(o, scene, c, written);
  WriteJsonReport(o, scene, c, written);
  if (!c.Pass)
  {
    std::cout << "result: FAILED (images under " << o.OutputPrefix << "-*.png)\n";
    return ExitThresholdMissed;
  }
  std::cout << "result: " << (c.Checked ? "passed" : "done (no thresholds)") << "\n";
  return 0;
}

} // namespace
} // namespace raymarchCompare

int main(int argc, char* argv[])
{
  using namespace raymarchCompare;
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
      catch (const ExpectationMissed& e)
      {
        std::cout << "result: FAILED: " << e.what() << "\n";
        return ExitThresholdMissed;
      }
    });
}
