// raymarch-benchmark's skipping run: empty-space skipping (the ray's bounds only, and with
// interior leaps) against no skipping on every composite scene, at every step of --steps.
// The images are the same (Skipping.* tests it), so only time is measured, and as ratios
// within one round: each round takes one frame of every setting of a scene in turn, so the
// frames of a ratio lie a few hundred milliseconds apart and share the machine's load; the
// figure is the median of the rounds' ratios. A second frame without skipping, last in each
// round, gives the control ratio: how far two frames of the same setting drift apart.

#include "BenchmarkBench.h"

#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
struct SkipSetting
{
  const char* Name;
  bool Skipping;
  bool Interior;
};

const SkipSetting SkipSettings[] = { { "no skipping", false, false },
  { "skipping, the ray's bounds", true, false },
  { "skipping, interior leaps too", true, true },
  { "no skipping again (control)", false, false } };

void RunSkippingScene(Bench& bench,
  const Scene& scene,
  const Options& o,
  std::vector<Record>& records)
{
  const auto sceneStart = Clock::now();
  bench.SetSceneAndRender(scene, o.Image);
  const double spacing = SmallestSpacing(scene.Image);
  std::cout << "\n== skipping, " << scene.Name << ": " << scene.Description << ", " << o.Image
            << "x" << o.Image << "; medians of " << o.Frames
            << " rounds' ratios over no skipping\n";
  const size_t count = std::size(SkipSettings);
  auto apply = [&](double step, const SkipSetting& s)
  {
    bench.Ours->SetSampleDistance(step * spacing);
    bench.Ours->SetUseJittering(0);
    bench.Ours->SetEmptySpaceSkipping(s.Skipping);
    bench.Ours->SetInteriorEmptySpaceSkipping(s.Interior);
  };
  // times[step][setting][round]
  std::vector<std::vector<std::vector<double>>> times(
    o.SampleDistancesInVoxels.size(), std::vector<std::vector<double>>(count));
  double gl = NaN;
  for (int round = -1; round < o.Frames; ++round) // round -1: untimed (shaders, tables)
  {
    for (size_t k = 0; k < o.SampleDistancesInVoxels.size(); ++k)
    {
      apply(o.SampleDistancesInVoxels[k], SkipSettings[0]);
      bench.Frame(true, gl); // untimed: whatever a new step costs the first frame
      for (size_t i = 0; i < count; ++i)
      {
        apply(o.SampleDistancesInVoxels[k], SkipSettings[i]);
        const double ms = bench.Frame(true, gl);
        if (round >= 0)
        {
          times[k][i].push_back(ms);
        }
      }
    }
  }
  apply(o.SampleDistancesInVoxels[0], SkipSettings[1]);
  bench.Frame(true, gl);
  std::cout << "   blocks the classification leaves empty: "
            << Fixed(100.0 * bench.Ours->GetEmptyBlockShare(), 1) << " %\n";
  for (size_t k = 0; k < o.SampleDistancesInVoxels.size(); ++k)
  {
    const double step = o.SampleDistancesInVoxels[k];
    std::cout << "   step " << std::setw(5) << VoxelsLabel(step) << ": no skipping "
              << Fixed(Median(times[k][0]), 1) << " ms;";
    for (size_t i = 0; i < count; ++i)
    {
      std::vector<double> ratios;
      for (int round = 0; round < o.Frames; ++round)
      {
        ratios.push_back(times[k][i][round] / times[k][0][round]);
      }
      Record r;
      r.Kind = "skipping";
      r.Scene = scene.Name;
      r.Mapper = "raymarch";
      r.Series = SkipSettings[i].Name;
      r.SampleDistanceInVoxels = step;
      r.SampleDistance = step * spacing;
      r.VolumeSize = LargestDimension(scene.Image);
      r.ImageSize = o.Image;
      r.Frames = o.Frames;
      Timing t;
      FillTiming(t, times[k][i], {});
      SetTiming(r, t);
      records.push_back(r);
      if (i > 0)
      {
        std::cout << "  " << SkipSettings[i].Name << " " << Fixed(Median(ratios), 3);
      }
    }
    std::cout << "\n";
  }
  std::cout << "   (skipping, " << scene.Name << ": " << Fixed(Seconds(sceneStart), 0) << " s)\n";
}
} // namespace

void RunSkipping(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const char* const scenes[] = { "phantom",
    "phantom-lab",
    "trunk-lab",
    "trunk-ct",
    "head-ct",
    "trunk-ct-shaded",
    "head-ct-shaded" };
  for (const char* name : scenes)
  {
    Scene scene;
    std::string message;
    const std::string n = name;
    if (n == "phantom" || n == "phantom-lab")
    {
      scene =
        n == "phantom" ? PhantomScene(o.SweepPhantomSize) : PhantomLabScene(o.SweepPhantomSize);
    }
    else if (!CTScene(name, o, scene, message))
    {
      std::cout << "\n== skipping: " << message << "\n";
      continue;
    }
    RunSkippingScene(bench, scene, o, records);
  }
}
} // namespace raymarchBenchmark
