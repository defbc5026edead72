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
// - the dial once the view stops (--scenes refinement, the CTs): the error against the
//   reference versus the wall time since then, ours refining progressively against VTK's
//   finest single frame that fits in that time.
// Frame times are medians of N finished frames (glFinish before the clock stops; GL timer
// queries too when the context has them), the two mappers alternating A B A B, each timed
// frame after an untimed one of the same mapper and setting; in the sweeps the settings
// take turns (round robin), so that a drifting load on a shared machine shifts them alike.
// Run with --help for the options.
//
// Output (in --output, default ./benchmark-results): results.csv, results.json, summary.md,
// performance-<scene>.png (error versus frame time, one curve per mapper and setting),
// pre-integration-<scene>.png (error versus step: post-classified, pre-integrated and
// pre-integration's exact integral), performance-scaling.png and
// refinement-<scene>.png (error versus wall time since the view stopped). Exit codes: 0 success,
// 1 runtime error, 2 usage error.
//
// The sources (Examples/Benchmark, namespace raymarchBenchmark):
// - raymarch-benchmark.cxx: main() and Run(), which scenes and runs in which order;
// - BenchmarkCommon.h: the clock, Options, Record, Machine and the output functions;
// - BenchmarkOptions.cxx: --help and the command line;
// - BenchmarkScenes.h/.cxx: the scenes (phantom, phantom-lab, trunk-lab, trunk-ct, head-ct,
//   their -shaded twins, iso);
// - BenchmarkBench.h/.cxx: the window with both mappers, frame timing, the reference;
// - BenchmarkSweeps.cxx: the sweeps and the scaling run;
// - BenchmarkCeiling.cxx: the ceiling (MinimalMarcher);
// - BenchmarkFeatures.cxx: the per-feature cost;
// - BenchmarkRefinement.cxx: the refinement run and its table;
// - BenchmarkFixedPoint.cxx: vtkFixedPointVolumeRayCastMapper against ours at its error;
// - BenchmarkSkipping.cxx: empty-space skipping against none, ratios within rounds;
// - BenchmarkRecords.cxx: formatting, results.csv and results.json, reading results.csv;
// - BenchmarkSummary.cxx: summary.md and the targets;
// - BenchmarkPlots.cxx: the PNG plots.

#include "BenchmarkBench.h"
#include "BenchmarkCommon.h"
#include "BenchmarkScenes.h"

#include "raymarchCommandLine.h"

#include <sys/utsname.h>

#include <algorithm>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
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
            << VoxelsLabel(o.ReferenceSampleDistanceInVoxels) << " voxel\n";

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
  for (const char* ct : { "trunk-lab", "trunk-ct", "trunk-ct-shaded", "head-ct", "head-ct-shaded" })
  {
    if (!wanted(ct))
    {
      continue;
    }
    Scene scene;
    std::string message;
    if (CTScene(ct, o, scene, message))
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
  if (wanted("refinement"))
  {
    RunRefinement(bench, o, records);
  }
  if (wanted("bricks"))
  {
    RunBricks(bench, o, records);
  }
  if (wanted("fixed-point"))
  {
    RunFixedPoint(bench, o, records);
  }
  if (wanted("skipping"))
  {
    RunSkipping(bench, o, records);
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
} // namespace
} // namespace raymarchBenchmark

int main(int argc, char* argv[])
{
  try
  {
    bool help = false;
    const raymarchBenchmark::Options options = raymarchBenchmark::ParseOptions(argc, argv, help);
    if (help)
    {
      raymarchBenchmark::PrintUsage(std::cout);
      return 0;
    }
    return raymarchBenchmark::Run(options);
  }
  catch (const UsageError& e)
  {
    std::cerr << "raymarch-benchmark: " << e.what() << "\n";
    raymarchBenchmark::PrintUsage(std::cerr);
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "raymarch-benchmark: " << e.what() << "\n";
    return 1;
  }
}
