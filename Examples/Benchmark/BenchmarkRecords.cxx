// raymarch-benchmark's records: number formatting (Fixed, VoxelsLabel), results.csv
// and results.json written, and results.csv read back for --replot.

#include "BenchmarkCommon.h"

#include "raymarchJson.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace raymarchBenchmark
{
namespace
{
/// The numbers of results.csv and results.json: 8 significant digits (raymarchJson.h: NaN is
/// null and an infinity 1e999 in the JSON; the CSV leaves both empty, but for PSNR's "inf").
std::string Number(double v)
{
  return JsonNumber(v, 8);
}

const char* const CsvHeader =
  "kind,scene,mapper,series,jitter,compositing,step_voxels,sample_distance,gradient_step,"
  "volume_size,image_size,frames,median_ms,min_ms,max_ms,gl_median_ms,rmse,psnr_db,ssim,"
  "max_difference,within1,within2,coverage,outlier_share,outlier_error_share,"
  "rmse_without_outliers,ours_over_vtk,samples_per_frame,msamples_per_s";

// One CSV line into fields (fields may be quoted, with "" for a quote).
std::vector<std::string> CsvFields(const std::string& line)
{
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      {
        fields.back() += '"';
        ++i;
      }
      else if (c == '"')
      {
        quoted = false;
      }
      else
      {
        fields.back() += c;
      }
    }
    else if (c == '"')
    {
      quoted = true;
    }
    else if (c == ',')
    {
      fields.emplace_back();
    }
    else
    {
      fields.back() += c;
    }
  }
  return fields;
}
} // namespace

std::string Fixed(double v, int digits)
{
  if (std::isnan(v))
  {
    return "-";
  }
  if (std::isinf(v))
  {
    return "inf";
  }
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string VoxelsLabel(double voxels)
{
  if (voxels >= 1.0)
  {
    return Fixed(voxels, voxels == std::floor(voxels) ? 0 : 2);
  }
  const double inverse = 1.0 / voxels;
  if (std::abs(inverse - std::round(inverse)) < 1e-9)
  {
    return "1/" + std::to_string(static_cast<int>(std::round(inverse)));
  }
  return Fixed(voxels, 3);
}

std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

void WriteCSV(const fs::path& path, const std::vector<Record>& records)
{
  std::ofstream out(path);
  out << CsvHeader << "\n";
  auto num = [](double v) { return std::isfinite(v) ? Number(v) : std::string(); };
  for (const Record& r : records)
  {
    const auto& m = r.Metrics;
    out << r.Kind << "," << r.Scene << "," << r.Mapper << ",\"" << r.Series << "\","
        << (r.Jitter ? 1 : 0) << "," << r.Compositing << "," << num(r.SampleDistanceInVoxels) << ","
        << num(r.SampleDistance) << "," << num(r.GradientStepInVoxels) << "," << r.VolumeSize << ","
        << r.ImageSize << "," << r.Frames << "," << num(r.MedianMs) << "," << num(r.MinMs) << ","
        << num(r.MaxMs) << "," << num(r.GpuMedianMs) << "," << (r.HaveMetrics ? num(m.RMSE) : "")
        << "," << (r.HaveMetrics ? (std::isinf(m.PSNR) ? std::string("inf") : num(m.PSNR)) : "")
        << "," << (r.HaveMetrics ? num(m.SSIM) : "") << ","
        << (r.HaveMetrics ? std::to_string(m.MaxDifference) : "") << ","
        << (r.HaveMetrics ? num(m.Within1) : "") << "," << (r.HaveMetrics ? num(m.Within2) : "")
        << "," << (r.HaveMetrics ? num(m.Coverage) : "") << ","
        << (r.HaveMetrics ? num(m.OutlierShare) : "") << ","
        << (r.HaveMetrics ? num(m.OutlierErrorShare) : "") << ","
        << (r.HaveMetrics ? num(m.RMSEWithoutOutliers) : "") << "," << num(r.RatioToVTK) << ","
        << num(r.Samples) << "," << num(r.MSamplesPerSecond) << "\n";
  }
}

void WriteJSON(const fs::path& path,
  const Machine& machine,
  const Options& o,
  const std::vector<std::string>& notes,
  const std::vector<Record>& records,
  double totalSeconds)
{
  std::ofstream out(path);
  out << "{\n  \"machine\": {\"cpu\": " << JsonString(machine.CPU)
      << ", \"threads\": " << machine.Threads << ", \"system\": " << JsonString(machine.System)
      << ",\n    \"gl_renderer\": " << JsonString(machine.GLRenderer)
      << ", \"gl_version\": " << JsonString(machine.GLVersion)
      << ", \"gl_vendor\": " << JsonString(machine.GLVendor)
      << ", \"gl_timer_queries\": " << JsonBool(machine.TimerQueries) << "},\n";
  out << "  \"date\": " << JsonString(machine.Date) << ",\n";
  out << "  \"options\": {\"quick\": " << JsonBool(o.Quick) << ", \"image\": " << o.Image
      << ", \"phantom\": " << o.SweepPhantomSize << ", \"frames\": " << o.Frames
      << ", \"reference_step_voxels\": " << Number(o.ReferenceSampleDistanceInVoxels)
      << ", \"scaling_reference_step_voxels\": " << Number(o.ScalingReferenceSampleDistanceInVoxels)
      << ", \"with_vtk\": " << JsonBool(o.WithVTK) << "},\n";
  out << "  \"total_seconds\": " << Number(totalSeconds) << ",\n";
  out << "  \"notes\": [";
  for (size_t i = 0; i < notes.size(); ++i)
  {
    out << (i ? ", " : "") << JsonString(notes[i]);
  }
  out << "],\n  \"results\": [\n";
  for (size_t i = 0; i < records.size(); ++i)
  {
    const Record& r = records[i];
    const auto& m = r.Metrics;
    out << "    {\"kind\": " << JsonString(r.Kind) << ", \"scene\": " << JsonString(r.Scene)
        << ", \"mapper\": " << JsonString(r.Mapper) << ", \"series\": " << JsonString(r.Series)
        << ", \"jitter\": " << JsonBool(r.Jitter)
        << ", \"compositing\": " << JsonString(r.Compositing)
        << ", \"step_voxels\": " << Number(r.SampleDistanceInVoxels)
        << ", \"sample_distance\": " << Number(r.SampleDistance)
        << ", \"gradient_step\": " << Number(r.GradientStepInVoxels)
        << ", \"volume_size\": " << r.VolumeSize << ", \"image_size\": " << r.ImageSize
        << ", \"frames\": " << r.Frames << ", \"median_ms\": " << Number(r.MedianMs)
        << ", \"min_ms\": " << Number(r.MinMs) << ", \"max_ms\": " << Number(r.MaxMs)
        << ", \"gl_median_ms\": " << Number(r.GpuMedianMs);
    if (r.HaveMetrics)
    {
      out << ", \"rmse\": " << Number(m.RMSE) << ", \"psnr_db\": " << Number(m.PSNR)
          << ", \"ssim\": " << Number(m.SSIM) << ", \"max_difference\": " << m.MaxDifference
          << ", \"within1\": " << Number(m.Within1) << ", \"within2\": " << Number(m.Within2)
          << ", \"coverage\": " << Number(m.Coverage)
          << ", \"outlier_share\": " << Number(m.OutlierShare)
          << ", \"outlier_error_share\": " << Number(m.OutlierErrorShare)
          << ", \"rmse_without_outliers\": " << Number(m.RMSEWithoutOutliers);
    }
    out << ", \"ours_over_vtk\": " << Number(r.RatioToVTK)
        << ", \"samples_per_frame\": " << Number(r.Samples)
        << ", \"msamples_per_s\": " << Number(r.MSamplesPerSecond) << "}"
        << (i + 1 < records.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

// The records a results.csv holds (what the plots need).
std::vector<Record> ReadCSV(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = CsvFields(line);
  auto column = [&](const char* name)
  {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
    {
      throw std::runtime_error(path + " has no column " + name);
    }
    return static_cast<size_t>(it - header.begin());
  };
  const size_t kind = column("kind"), scene = column("scene"), mapper = column("mapper"),
               series = column("series"), inVoxels = column("step_voxels"),
               volume = column("volume_size"), median = column("median_ms"), rmse = column("rmse");
  auto number = [](const std::string& s) { return s.empty() ? NaN : std::stod(s); };
  std::vector<Record> records;
  while (std::getline(in, line))
  {
    const std::vector<std::string> f = CsvFields(line);
    if (f.size() != header.size())
    {
      continue;
    }
    Record r;
    r.Kind = f[kind];
    r.Scene = f[scene];
    r.Mapper = f[mapper];
    r.Series = f[series];
    r.SampleDistanceInVoxels = number(f[inVoxels]);
    r.VolumeSize = static_cast<int>(number(f[volume]));
    r.MedianMs = number(f[median]);
    r.Metrics.RMSE = number(f[rmse]);
    r.HaveMetrics = !std::isnan(r.Metrics.RMSE);
    records.push_back(r);
  }
  return records;
}
} // namespace raymarchBenchmark
