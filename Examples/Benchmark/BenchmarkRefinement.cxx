// raymarch-benchmark's refinement run (--scenes refinement): the error against the reference
// versus the wall time since the view stopped. Ours refines progressively at a step s: at
// time t the window shows the mean of the frames finished by t. VTK has one image to give: the
// finest step whose single frame fits in t. Both on the CT scenes, one window, one process.

#include "BenchmarkBench.h"

#include "raymarchCommandLine.h"
#include "vtkRayMarchImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
/// Our refinement's settings, one series each: a step (voxels) and its halvings
/// (ProgressiveHalvings, with FramesPerLevel frames a level). Without halvings the mean of
/// jittered frames keeps the compositing's bias at its step: coarse steps are fast and stop
/// at a larger error, fine ones are slow to start.
struct OurSetting
{
  double StepInVoxels;
  int Halvings;
};
const OurSetting OurSettings[] = { { 1.0, 0 }, { 0.5, 0 }, { 2.0, 3 } };
constexpr int FramesPerLevel = 8;
/// How long after the view stops the run follows the images (seconds).
constexpr double HorizonSeconds = 10.0;
/// The times at which the summary compares the two (seconds since the view stopped).
const double CheckpointSeconds[] = { 0.5, 1.0, 2.0, 5.0, 10.0 };
/// Rounds of (VTK's steps, then ours' sequences); times are the rounds' medians.
constexpr int Rounds = 2;
/// More frames than fit in the horizon at any step here (a frame takes over 10 ms).
constexpr int MaximumFrames = 1000;

const std::string Kind = "refinement";

std::string OurSeries(const OurSetting& s)
{
  return "ours progressive, step " + VoxelsLabel(s.StepInVoxels) +
    (s.Halvings > 0 ? " halved " + std::to_string(s.Halvings) + "x (" +
          std::to_string(FramesPerLevel) + " frames a level)"
                    : std::string());
}

Record NewRecord(const Scene& scene,
  const std::string& mapper,
  double stepInVoxels,
  int size,
  const std::string& series)
{
  Record r;
  r.Kind = Kind;
  r.Scene = scene.Name;
  r.Mapper = mapper;
  r.Series = series;
  r.Jitter = mapper != "vtk";
  r.SampleDistanceInVoxels = stepInVoxels;
  r.SampleDistance = stepInVoxels * SmallestSpacing(scene.Image);
  r.VolumeSize = LargestDimension(scene.Image);
  r.ImageSize = size;
  return r;
}

/// VTK at each step of --steps: the median of --frames frames, and its image's error.
void TimeVTK(Bench& bench,
  const Scene& scene,
  const Options& o,
  const Reference& reference,
  std::map<double, std::vector<double>>& times,
  std::map<double, vtkRayMarchImageMetrics::Result>& metrics)
{
  const double voxel = SmallestSpacing(scene.Image);
  for (double step : o.SampleDistancesInVoxels)
  {
    bench.Theirs->SetSampleDistance(static_cast<float>(step * voxel));
    double gpu = NaN;
    bench.Frame(false, gpu); // the new step's first frame (tables, the texture's first use)
    std::vector<double> ms;
    for (int f = 0; f < o.Frames; ++f)
    {
      ms.push_back(bench.Frame(false, gpu));
    }
    times[step].push_back(Median(ms));
    if (!metrics.count(step))
    {
      metrics[step] = vtkRayMarchImageMetrics::Compare(CaptureImage(bench.Window), reference.RGB);
    }
  }
}

/// Ours refining with @p setting from a restart until it converges or the horizon ends: the
/// cumulative wall time after each frame, and (when @p measure) the error of what it shows.
void RefineOurs(Bench& bench,
  const Scene& scene,
  const Reference& reference,
  const OurSetting& setting,
  bool measure,
  std::vector<double>& cumulativeMs,
  std::vector<vtkRayMarchImageMetrics::Result>& metrics)
{
  vtkRayMarchVolumeMapper* ours = bench.Ours;
  ours->SetSampleDistance(setting.StepInVoxels * SmallestSpacing(scene.Image));
  ours->SetProgressiveHalvings(setting.Halvings);
  ours->SetProgressiveFrames(setting.Halvings > 0 ? FramesPerLevel : MaximumFrames);
  ours->Modified(); // the view "stops" here: the mean restarts
  cumulativeMs.clear();
  double total = 0.0;
  for (int k = 1; k <= MaximumFrames && total < 1000.0 * HorizonSeconds; ++k)
  {
    double gpu = NaN;
    total += bench.Frame(true, gpu);
    cumulativeMs.push_back(total);
    if (measure)
    {
      metrics.push_back(
        vtkRayMarchImageMetrics::Compare(CaptureImage(bench.Window), reference.RGB));
    }
    if (ours->GetProgressiveRefinementConverged())
    {
      break; // what it shows from now on is this mean
    }
  }
}

void RunScene(Bench& bench, const Scene& scene, const Options& o, std::vector<Record>& records)
{
  const int size = bench.Window->GetSize()[0];
  std::cout << "\n== refinement: " << scene.Name << " (" << scene.Description << "), " << size
            << "^2, reference step " << VoxelsLabel(o.ReferenceSampleDistanceInVoxels)
            << " voxel, horizon " << HorizonSeconds << " s, " << Rounds << " rounds\n";
  bench.SetScene(scene);
  bench.Ours->SetAutoAdjustSampleDistances(0);
  bench.Theirs->SetAutoAdjustSampleDistances(0);
  bench.Ours->SetProgressiveRefinement(1);
  const Reference reference = RenderReference(bench, scene, o.ReferenceSampleDistanceInVoxels, 1.0);
  std::cout << "  reference: " << Fixed(reference.Seconds, 1) << " s\n";

  // Warm-up: ours' variant compiled and its sum allocated before anything is timed.
  for (const OurSetting& setting : OurSettings)
  {
    bench.Ours->SetSampleDistance(setting.StepInVoxels * SmallestSpacing(scene.Image));
    double gpu = NaN;
    bench.Frame(true, gpu);
    bench.Frame(true, gpu);
  }

  std::map<double, std::vector<double>> vtkTimes;
  std::map<double, vtkRayMarchImageMetrics::Result> vtkMetrics;
  std::map<std::string, std::vector<std::vector<double>>> ourTimes; // rounds x frames
  std::map<std::string, std::vector<vtkRayMarchImageMetrics::Result>> ourMetrics;
  for (int round = 0; round < Rounds; ++round)
  {
    TimeVTK(bench, scene, o, reference, vtkTimes, vtkMetrics);
    for (const OurSetting& setting : OurSettings)
    {
      const std::string series = OurSeries(setting);
      std::vector<double> cumulative;
      RefineOurs(bench, scene, reference, setting, round == 0, cumulative, ourMetrics[series]);
      ourTimes[series].push_back(cumulative);
    }
  }
  bench.Ours->SetProgressiveRefinement(0);
  bench.Ours->SetProgressiveHalvings(0);

  for (const auto& entry : vtkTimes)
  {
    Record r = NewRecord(scene, "vtk", entry.first, size, "VTK, one frame");
    r.Frames = 1;
    r.MedianMs = Median(entry.second);
    r.HaveMetrics = true;
    r.Metrics = vtkMetrics[entry.first];
    records.push_back(r);
    std::cout << "  VTK step " << VoxelsLabel(entry.first) << ": " << Fixed(r.MedianMs, 1)
              << " ms, RMSE " << Fixed(r.Metrics.RMSE, 2) << "\n";
  }
  for (const OurSetting& setting : OurSettings)
  {
    const std::string series = OurSeries(setting);
    const auto& rounds = ourTimes[series];
    const auto& metrics = ourMetrics[series];
    size_t frames = metrics.size();
    for (const auto& round : rounds)
    {
      frames = std::min(frames, round.size());
    }
    for (size_t k = 0; k < frames; ++k)
    {
      std::vector<double> at;
      for (const auto& round : rounds)
      {
        at.push_back(round[k]);
      }
      Record r = NewRecord(scene, "raymarch", setting.StepInVoxels, size, series);
      r.Frames = static_cast<int>(k + 1);
      r.MedianMs = Median(at);
      r.HaveMetrics = true;
      r.Metrics = metrics[k];
      records.push_back(r);
    }
    if (frames > 0)
    {
      std::cout << "  " << series << ": " << frames << " frames in "
                << Fixed(records.back().MedianMs / 1000.0, 2) << " s, RMSE "
                << Fixed(metrics[0].RMSE, 2) << " (1 frame) -> "
                << Fixed(records.back().Metrics.RMSE, 2) << "\n";
    }
  }
}
} // namespace

void RunRefinement(Bench& bench, const Options& o, std::vector<Record>& records)
{
  for (const std::string& name : o.RefinementScenes)
  {
    Scene scene;
    std::string message;
    if (CTScene(name, o, scene, message))
    {
      RunScene(bench, scene, o, records);
    }
    else
    {
      std::cout << "\n== " << message << "\n";
    }
  }
}

std::string RefinementSummary(const std::vector<Record>& records)
{
  // At each checkpoint t: each of our steps shows the last mean finished by t; VTK the finest
  // of its single frames that fits in t. Met when the best of ours <= VTK's / 2; the last
  // line says which of our steps alone meets it at every checkpoint.
  std::vector<std::string> scenes;
  for (const Record& r : records)
  {
    if (r.Kind == Kind && std::find(scenes.begin(), scenes.end(), r.Scene) == scenes.end())
    {
      scenes.push_back(r.Scene);
    }
  }
  if (scenes.empty())
  {
    return std::string();
  }
  std::ostringstream os;
  os << "\nError against the reference (RMSE, 8-bit levels) versus wall time since the view "
        "stopped. Ours: the mean of the progressive frames finished by then (frames in "
        "brackets), one column per setting; VTK: its finest single frame that fits (step in "
        "brackets). Target: the best of ours <= VTK / 2.\n\n| scene | t (s) | VTK |";
  for (const OurSetting& setting : OurSettings)
  {
    os << " " << OurSeries(setting) << " |";
  }
  os << " best ours / VTK | met |\n|---|---|---|";
  for (size_t i = 0; i < std::size(OurSettings); ++i)
  {
    os << "---|";
  }
  os << "---|---|\n";
  for (const std::string& scene : scenes)
  {
    std::map<std::string, bool> meetsAll; // per series of ours
    for (const OurSetting& setting : OurSettings)
    {
      meetsAll[OurSeries(setting)] = true;
    }
    for (double t : CheckpointSeconds)
    {
      const Record* theirs = nullptr;
      std::map<std::string, const Record*> ours; // per series: the last mean finished by t
      for (const Record& r : records)
      {
        if (r.Kind != Kind || r.Scene != scene || r.MedianMs > 1000.0 * t)
        {
          continue;
        }
        if (r.Mapper == "vtk")
        {
          theirs = !theirs || r.Metrics.RMSE < theirs->Metrics.RMSE ? &r : theirs;
        }
        else
        {
          ours[r.Series] = &r; // a series' records are in frame order
        }
      }
      os << "| " << scene << " | " << Fixed(t, 1) << " | "
         << (theirs ? Fixed(theirs->Metrics.RMSE, 2) + " (" +
                  VoxelsLabel(theirs->SampleDistanceInVoxels) + ")"
                    : std::string("none fits"))
         << " |";
      double best = NaN;
      for (const OurSetting& setting : OurSettings)
      {
        const std::string series = OurSeries(setting);
        const auto it = ours.find(series);
        if (it == ours.end())
        {
          os << " none finished |";
          meetsAll[series] = false;
          continue;
        }
        const double rmse = it->second->Metrics.RMSE;
        os << " " << Fixed(rmse, 2) << " (" << it->second->Frames << ") |";
        best = std::isnan(best) ? rmse : std::min(best, rmse);
        if (theirs && rmse > 0.5 * theirs->Metrics.RMSE)
        {
          meetsAll[series] = false;
        }
      }
      const double ratio = theirs ? best / theirs->Metrics.RMSE : NaN;
      const bool met = !std::isnan(best) && (!theirs || ratio <= 0.5);
      os << " " << Fixed(ratio, 2) << " | " << (met ? "yes" : "no") << " |\n";
    }
    std::string alone;
    for (const auto& entry : meetsAll)
    {
      if (entry.second)
      {
        alone += (alone.empty() ? "" : "; ") + entry.first;
      }
    }
    os << "\n"
       << scene << ": settings of ours meeting the target at every checkpoint alone: "
       << (alone.empty() ? std::string("none") : alone) << ".\n\n";
  }
  return os.str();
}
} // namespace raymarchBenchmark
