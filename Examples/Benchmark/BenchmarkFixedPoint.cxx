// raymarch-benchmark's fixed-point run: vtkFixedPointVolumeRayCastMapper (VTK's CPU ray
// caster) at its own default sample distance against ours at every step of --steps, on the
// two CTs, every image against the reference; the summary line is our fastest setting whose
// error is at most the fixed-point mapper's, and the ratio of the two times.

#include "BenchmarkBench.h"

#include "vtkRayMarchImageMetrics.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkNew.h>

#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
// One setting of ours: the step and the skipping (off, the ray's bounds, interior leaps too).
struct OursSetting
{
  double SampleDistanceInVoxels = 1.0;
  bool Skipping = false;
  bool InteriorSkipping = false;
};

std::string OursName(const OursSetting& s)
{
  return std::string("ours corrected") +
    (s.Skipping ? (s.InteriorSkipping ? " skipping" : " skipping-bounds") : "");
}

Record FixedPointRecord(const Scene& scene, const Options& o, const std::string& mapper)
{
  Record r;
  r.Kind = "fixed-point";
  r.Scene = scene.Name;
  r.Mapper = mapper;
  r.VolumeSize = LargestDimension(scene.Image);
  r.ImageSize = o.Image;
  r.Frames = o.Frames;
  return r;
}

void RunFixedPointScene(Bench& bench,
  const Scene& scene,
  const Options& o,
  std::vector<Record>& records)
{
  const auto sceneStart = Clock::now();
  bench.SetSceneAndRender(scene, o.Image);
  // VTK's defaults (SampleDistance 1 in world units, ImageSampleDistance 1, intermixed
  // geometry on) but AutoAdjustSampleDistances, which would change the image sample distance
  // from frame to frame with the time each took.
  vtkNew<vtkFixedPointVolumeRayCastMapper> fixedPoint;
  fixedPoint->SetInputData(scene.Image);
  fixedPoint->SetBlendModeToComposite();
  fixedPoint->SetAutoAdjustSampleDistances(0);
  fixedPoint->AddObserver(vtkCommand::ErrorEvent, bench.ErrorObserver);
  bench.VolumeOther->SetMapper(fixedPoint);
  bench.VolumeOther->SetProperty(scene.Property);
  const double spacing = SmallestSpacing(scene.Image);
  std::cout << "\n== fixed-point, " << scene.Name << ": " << scene.Description << ", " << o.Image
            << "x" << o.Image << "; vtkFixedPointVolumeRayCastMapper at its default sample "
            << "distance " << fixedPoint->GetSampleDistance() << " ("
            << VoxelsLabel(fixedPoint->GetSampleDistance() / spacing) << " voxel)\n";
  const Reference reference = RenderReference(bench, scene, o.ReferenceSampleDistanceInVoxels, 1.0);
  std::cout << "   reference (" << VoxelsLabel(o.ReferenceSampleDistanceInVoxels)
            << " voxel): " << Fixed(reference.Seconds, 1) << " s\n";

  std::vector<OursSetting> settings;
  for (double step : o.SampleDistancesInVoxels)
  {
    for (int skipping : { 0, 1, 2 })
    {
      settings.push_back({ step, skipping > 0, skipping == 2 });
    }
  }
  auto apply = [&](const OursSetting& s)
  {
    bench.Ours->SetSampleDistance(s.SampleDistanceInVoxels * spacing);
    bench.Ours->SetUseJittering(0);
    bench.Ours->SetEmptySpaceSkipping(s.Skipping);
    bench.Ours->SetInteriorEmptySpaceSkipping(s.InteriorSkipping);
  };

  // Round robin, as the sweeps: each round one frame of the fixed-point mapper, then one of
  // every setting of ours, each timed frame after an untimed one of the same.
  std::vector<double> timesFixed;
  std::vector<std::vector<double>> timesOurs(settings.size());
  double gl = NaN;
  for (int round = 0; round < o.Frames; ++round)
  {
    bench.Frame(bench.VolumeOther.Get(), gl);
    timesFixed.push_back(bench.Frame(bench.VolumeOther.Get(), gl));
    for (size_t i = 0; i < settings.size(); ++i)
    {
      apply(settings[i]);
      bench.Frame(true, gl);
      timesOurs[i].push_back(bench.Frame(true, gl));
    }
  }

  Record fixedRecord = FixedPointRecord(scene, o, "fixed-point");
  fixedRecord.Series = "fixed-point default";
  fixedRecord.SampleDistance = fixedPoint->GetSampleDistance();
  fixedRecord.SampleDistanceInVoxels = fixedRecord.SampleDistance / spacing;
  Timing fixedTiming;
  FillTiming(fixedTiming, timesFixed, {});
  SetTiming(fixedRecord, fixedTiming);
  fixedRecord.Metrics =
    vtkRayMarchImageMetrics::Compare(bench.Capture(bench.VolumeOther.Get()), reference.RGB);
  fixedRecord.HaveMetrics = fixedRecord.Metrics.Valid;
  std::cout << "   " << std::left << std::setw(30) << "fixed-point (VTK's CPU mapper)" << std::right
            << std::setw(8) << Fixed(fixedRecord.MedianMs, 1) << " ms  RMSE "
            << Fixed(fixedRecord.Metrics.RMSE, 2) << " PSNR " << Fixed(fixedRecord.Metrics.PSNR, 1)
            << "\n";
  records.push_back(fixedRecord);

  const Record* best = nullptr;
  const size_t first = records.size();
  for (size_t i = 0; i < settings.size(); ++i)
  {
    apply(settings[i]);
    Record r = FixedPointRecord(scene, o, "raymarch");
    r.Series = OursName(settings[i]);
    r.SampleDistanceInVoxels = settings[i].SampleDistanceInVoxels;
    r.SampleDistance = settings[i].SampleDistanceInVoxels * spacing;
    Timing t;
    FillTiming(t, timesOurs[i], {});
    SetTiming(r, t);
    r.Metrics = vtkRayMarchImageMetrics::Compare(bench.Capture(true), reference.RGB);
    r.HaveMetrics = r.Metrics.Valid;
    std::cout << "   " << std::left << std::setw(30) << r.Series << std::right << " step "
              << std::setw(5) << VoxelsLabel(r.SampleDistanceInVoxels) << std::setw(8)
              << Fixed(r.MedianMs, 1) << " ms  RMSE " << Fixed(r.Metrics.RMSE, 2)
              << "  ours/fixed-point " << Fixed(r.MedianMs / fixedRecord.MedianMs, 2) << "\n";
    records.push_back(r);
  }
  bench.VolumeOther->SetMapper(nullptr);
  bench.Show(true);
  // The fastest of ours at most the fixed-point mapper's error (0.5 % slack, as the sweeps'
  // targets).
  for (size_t i = first; i < records.size(); ++i)
  {
    const Record& r = records[i];
    if (r.HaveMetrics && r.Metrics.RMSE <= 1.005 * fixedRecord.Metrics.RMSE &&
      (!best || r.MedianMs < best->MedianMs))
    {
      best = &r;
    }
  }
  std::cout << "   at the fixed-point mapper's error (RMSE " << Fixed(fixedRecord.Metrics.RMSE, 2)
            << "): ";
  if (best)
  {
    std::cout << best->Series << ", step " << VoxelsLabel(best->SampleDistanceInVoxels) << ", "
              << Fixed(best->MedianMs, 1) << " ms (RMSE " << Fixed(best->Metrics.RMSE, 2)
              << "): " << Fixed(fixedRecord.MedianMs / best->MedianMs, 2)
              << " x the fixed-point mapper's speed\n";
  }
  else
  {
    std::cout << "no setting of ours reached it\n";
  }
  std::cout << "   (fixed-point, " << scene.Name << ": " << Fixed(Seconds(sceneStart), 0)
            << " s)\n";
}
} // namespace

void RunFixedPoint(Bench& bench, const Options& o, std::vector<Record>& records)
{
  for (const char* name : { "trunk-ct", "head-ct" })
  {
    Scene scene;
    std::string message;
    if (CTScene(name, o, scene, message))
    {
      RunFixedPointScene(bench, scene, o, records);
    }
    else
    {
      std::cout << "\n== fixed-point: " << message << "\n";
    }
  }
}
} // namespace raymarchBenchmark
