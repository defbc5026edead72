// raymarch-benchmark's summary.md: the Markdown tables of the records (WriteSection) and
// the targets of the "ahead of VTK" issue (WriteTargets).

#include "BenchmarkCommon.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
std::string SettingName(const Record& r)
{
  const std::string prefix = r.Mapper == "raymarch" ? "ours" : "VTK";
  return r.Series.size() > prefix.size() + 1 ? r.Series.substr(prefix.size() + 1) : r.Series;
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
  // Issue #19: 3 x on both CTs (it was 2 x on trunk-ct, issue #13).
  const std::pair<const char*, double> speedTargets[] = { { "trunk-ct", 3.0 },
    { "trunk-ct-shaded", 3.0 },
    { "head-ct", 3.0 },
    { "head-ct-shaded", 3.0 },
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
        missed.push_back(VoxelsLabel(vtk.SampleDistanceInVoxels));
      }
      rows << "| " << VoxelsLabel(vtk.SampleDistanceInVoxels) << " | " << Fixed(vtk.MedianMs, 1)
           << " | " << Fixed(vtk.Metrics.RMSE, 2) << " | "
           << (best ? SettingName(*best) + ", " + VoxelsLabel(best->SampleDistanceInVoxels)
                    : std::string("none"))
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
    if (sweep(r, "trunk-lab") && r.Mapper == "raymarch" && r.SampleDistanceInVoxels == 2.0)
    {
      post = r.Series == "ours corrected" ? &r : post;
      pre = r.Series == "ours pre-integrated" ? &r : pre;
    }
    if (r.Kind == "pre-integration-bound" && r.Scene == "trunk-lab" &&
      r.SampleDistanceInVoxels == 2.0 && r.HaveMetrics)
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

// The per-feature cost: one row a feature, for each scene its median and its ratio to the
// scene's bare shader (the scene's first features record).
void WriteFeatures(std::ostream& os, const std::vector<Record>& records)
{
  std::vector<std::string> scenes, series;
  std::map<std::pair<std::string, std::string>, const Record*> cell;
  std::map<std::string, double> bareMs;
  for (const Record& r : records)
  {
    if (r.Kind != "features")
    {
      continue;
    }
    if (!bareMs.count(r.Scene))
    {
      bareMs[r.Scene] = r.MedianMs;
      scenes.push_back(r.Scene);
    }
    if (std::find(series.begin(), series.end(), r.Series) == series.end())
    {
      series.push_back(r.Series);
    }
    cell[{ r.Scene, r.Series }] = &r;
  }
  if (scenes.empty())
  {
    return;
  }
  const Record& first = *cell[{ scenes[0], series[0] }];
  os << "\nPer-feature cost (ours, " << first.ImageSize << "^2, "
     << VoxelsLabel(first.SampleDistanceInVoxels) << " voxel, median of " << first.Frames
     << " frames, round robin; ratio to the scene's bare shader):\n\n| feature |";
  for (const std::string& scene : scenes)
  {
    os << " " << scene << " ms | ratio |";
  }
  os << "\n|---|";
  for (size_t i = 0; i < scenes.size(); ++i)
  {
    os << "---|---|";
  }
  os << "\n";
  for (const std::string& name : series)
  {
    os << "| " << name << " |";
    for (const std::string& scene : scenes)
    {
      const auto it = cell.find({ scene, name });
      if (it == cell.end())
      {
        os << " - | - |";
        continue;
      }
      os << " " << Fixed(it->second->MedianMs, 1) << " | "
         << Fixed(it->second->MedianMs / bareMs[scene], 2) << " |";
    }
    os << "\n";
  }
}
} // namespace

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
       << SettingName(r) << " | " << VoxelsLabel(r.SampleDistanceInVoxels) << " | "
       << Fixed(r.MedianMs, 1) << " | "
       << (r.Mapper == "raymarch" ? Fixed(r.RatioToVTK, 2) : std::string("")) << " | "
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
      os << "| " << r.Scene << " | " << Fixed(r.GradientStepInVoxels, 1) << " | " << r.Series
         << " | " << Fixed(r.MedianMs / 1000.0, 1) << " | " << Fixed(r.Metrics.PSNR, 1) << " | "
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
          q.SampleDistanceInVoxels == r.SampleDistanceInVoxels && q.HaveMetrics)
        {
          pre = q.Series == "ours pre-integrated" ? q.Metrics.RMSE : pre;
          post = q.Series == "ours corrected" ? q.Metrics.RMSE : post;
        }
      }
      os << "| " << r.Scene << " | " << VoxelsLabel(r.SampleDistanceInVoxels) << " | "
         << Fixed(r.Metrics.RMSE, 2) << " | " << Fixed(pre, 2) << " | " << Fixed(post, 2) << " | "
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
  WriteFeatures(os, records);
  os << RefinementSummary(records);
  return os.str();
}
} // namespace raymarchBenchmark
