/**
 * @file BenchmarkCommon.h
 * @brief What every part of raymarch-benchmark shares: the clock and NaN, the options, the
 * records (one row of results.csv each) with their number formatting, and the output: CSV,
 * JSON, the summary and the plots.
 *
 * Everything of the program lives in the namespace raymarchBenchmark; raymarch-benchmark.cxx
 * lists which file holds what. Names: a SampleDistance is in physical units (the input's
 * spacing units, as vtkVolumeMapper::SetSampleDistance); a quantity in voxels says so
 * (SampleDistanceInVoxels); the command line's --steps and the CSV's step_voxels keep their names.
 * The scenes are in BenchmarkScenes.h, the render window, its timing and the runs in
 * BenchmarkBench.h.
 */
#ifndef BenchmarkCommon_h
#define BenchmarkCommon_h

#include "raymarchStatistics.h" // Median
#include "vtkRayMarchImageMetrics.h"

#include <chrono>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
const double NaN = std::numeric_limits<double>::quiet_NaN();

/// Seconds from @p since to now.
inline double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

//------------------------------------------------------------------------------
// Options (BenchmarkOptions.cxx)
struct Options
{
  bool Quick = false;
  std::vector<std::string> Scenes;
  std::vector<double> SampleDistancesInVoxels{ 4, 2, 1, 0.5, 0.25, 0.125 }; // --steps
  std::vector<double> IsoSampleDistancesInVoxels{ 2, 1, 0.5, 0.25, 0.125 }; // --iso-steps
  std::vector<double> GradientStepsInVoxels{ 0.5, 1, 2 };                   // --gradient-steps (h)
  std::vector<int> PhantomSizes{ 64, 128, 256 };
  std::vector<int> ImageSizes{ 128, 256, 512 };
  int SweepPhantomSize = 128;
  int Image = 256;
  int Frames = 5;
  double ReferenceSampleDistanceInVoxels = 1.0 / 32; // --reference-step
  double ScalingReferenceSampleDistanceInVoxels = 1.0 / 8;
  std::string CT = RAYMARCH_BENCHMARK_DEFAULT_CT;
  std::string HeadCT = RAYMARCH_BENCHMARK_DEFAULT_HEAD_CT; // --head-ct
  std::string Output = "benchmark-results";
  bool WithVTK = true;
  bool KeepImages = false;
  bool EqualErrorOnly = false; // --equal-error: the sweeps' settings the targets compare
  std::vector<std::string> FeatureScenes{ "phantom", "trunk-ct" };    // --feature-scenes
  std::vector<std::string> RefinementScenes{ "trunk-ct", "head-ct" }; // the CTs of "refinement"
  bool FeaturesBareOnly = false; // --bare-only: the bare shader both ways and the control
  std::string Replot;            // a results.csv to draw the plots from, without rendering
};

/// The --help text.
void PrintUsage(std::ostream& os);

/// The options of the command line; @p help is set (and nothing else parsed) on --help or -h.
/// Throws UsageError (raymarchCommandLine.h) on a bad command line.
Options ParseOptions(int argc, char* argv[], bool& help);

//------------------------------------------------------------------------------
// Records (BenchmarkRecords.cxx): one measurement each, one row of results.csv.
struct Record
{
  std::string Kind; // sweep, reference-check, pre-integration-bound, scaling, ceiling, features
  std::string Scene;
  std::string Mapper; // raymarch, vtk, minimal
  std::string Series; // the curve: mapper and setting without the step
  bool Jitter = false;
  std::string Compositing = "corrected";
  double SampleDistanceInVoxels = 0.0; // results.csv: step_voxels
  double SampleDistance = 0.0;         // physical units (the input's spacing)
  double GradientStepInVoxels = 1.0;   // h; results.csv: gradient_step
  int VolumeSize = 0;
  int ImageSize = 0;
  int Frames = 0;
  double MedianMs = NaN, MinMs = NaN, MaxMs = NaN, GpuMedianMs = NaN;
  bool HaveMetrics = false;
  vtkRayMarchImageMetrics::Result Metrics;
  double RatioToVTK = NaN;
  double Samples = NaN; // per frame, ceiling only
  double MSamplesPerSecond = NaN;
};

/// @p v with @p digits decimals; "-" for NaN, "inf" for an infinity.
std::string Fixed(double v, int digits);

/// A quantity in voxels (a sample distance, a reference's segment) as the tables write it:
/// "2", "1.50", "1/8", or 3 decimals.
std::string VoxelsLabel(double voxels);

/// The machine a run measured, for results.json and summary.md.
struct Machine
{
  std::string CPU, System, GLRenderer, GLVersion, GLVendor, Date;
  unsigned int Threads = 0;
  bool TimerQueries = false;
};

/// The CPU's model name from /proc/cpuinfo ("unknown" without).
std::string CpuModel();

/// results.csv: one line a record.
void WriteCSV(const fs::path& path, const std::vector<Record>& records);

/// results.json: the machine, the options, the notes and the records (NaN as null, an
/// infinity as 1e999: raymarchJson.h).
void WriteJSON(const fs::path& path,
  const Machine& machine,
  const Options& o,
  const std::vector<std::string>& notes,
  const std::vector<Record>& records,
  double totalSeconds);

/// The records a results.csv holds (what the plots need); throws std::runtime_error.
std::vector<Record> ReadCSV(const std::string& path);

//------------------------------------------------------------------------------
// The summary (BenchmarkSummary.cxx) and the plots (BenchmarkPlots.cxx)

/// summary.md's tables (Markdown): the sweeps, the reference's convergence, pre-integration's
/// bound, the scaling, the ceiling, the targets and the per-feature cost.
std::string Summary(const std::vector<Record>& records);

/// The refinement run's table: at 0.5 to 10 s after the view stopped, ours' error against
/// VTK's best single frame (BenchmarkRefinement.cxx); empty without its records.
std::string RefinementSummary(const std::vector<Record>& records);

/// The PNG plots of @p records into @p dir; a note for each plot written (or one saying the
/// program was built without plots).
void PlotAll(const fs::path& dir,
  const std::vector<Record>& records,
  std::vector<std::string>& notes);
} // namespace raymarchBenchmark

#endif
