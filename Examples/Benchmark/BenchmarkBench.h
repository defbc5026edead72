/**
 * @file BenchmarkBench.h
 * @brief The bench (BenchmarkBench.cxx): one render window with both mappers, finished
 * frames timed, the CPU reference; and the runs that use it: the sweeps and the scaling
 * (BenchmarkSweeps.cxx), the ceiling (BenchmarkCeiling.cxx), the per-feature cost
 * (BenchmarkFeatures.cxx).
 */
#ifndef BenchmarkBench_h
#define BenchmarkBench_h

#include "BenchmarkCommon.h"
#include "BenchmarkScenes.h"

#include "vtkRayMarchReferenceRenderer.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <string>
#include <vector>

namespace raymarchBenchmark
{
//------------------------------------------------------------------------------
// One window, both mappers, frames timed.
class Bench
{
public:
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRayMarchVolumeMapper> Ours;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> Theirs;
  vtkNew<vtkVolume> VolumeOurs;
  vtkNew<vtkVolume> VolumeTheirs;
  /// A third volume, hidden but where a run gives it a mapper and shows it
  /// (RunFixedPoint: vtkFixedPointVolumeRayCastMapper's).
  vtkNew<vtkVolume> VolumeOther;
  bool TimerQueries = false;
  unsigned int Query = 0; // the GL_TIME_ELAPSED query (a GLuint)
  std::string GLRenderer, GLVersion, GLVendor;
  /// The first error a mapper reported (vtkErrorMacro), e.g. a shader that did not compile.
  std::string MapperError;
  vtkNew<vtkCallbackCommand> ErrorObserver;

  /// The window (off screen, @p size^2), the mappers, and what the context is (GL_RENDERER,
  /// timer queries).
  void Initialize(int size);

  ~Bench();

  void ReleaseMappers();

  /**
   * A fresh pair of mappers. Each scene gets its own, so that nothing one scene left in a
   * mapper (textures, tables, compiled variants) is timed in the next. (A mapper given a
   * volume of another scalar type uploads it as such:
   * MapperBehaviour.ANewScalarTypeIsUploadedAsSuch.)
   */
  void NewMappers();

  /// New mappers with the scene's image, property and blend mode; the scene's camera.
  void SetScene(const Scene& scene);

  /// The window at @p size^2, SetScene, and a first frame (the clipping range, the context,
  /// the textures).
  void SetSceneAndRender(const Scene& scene, int size);

  /// Our volume visible (@p ours) or VTK's.
  void Show(bool ours);

  /// @p volume visible (one of the three), the others hidden.
  void ShowOnly(vtkVolume* volume);

  /// One finished frame with one mapper: wall milliseconds (and GPU ones, NaN without).
  double Frame(bool ours, double& gpuMs);

  /// The same with @p volume alone visible.
  double Frame(vtkVolume* volume, double& gpuMs);

  /// A frame of one mapper, read back as RGB.
  vtkSmartPointer<vtkImageData> Capture(bool ours);

  /// The same with @p volume alone visible.
  vtkSmartPointer<vtkImageData> Capture(vtkVolume* volume);

  /// Throws std::runtime_error when a mapper reported an error: the frame it drew (if any)
  /// is not the scene's, and neither its time nor its image may enter the results.
  void ThrowOnMapperError() const;
};

/// Median frame times of one or two mappers, alternating A B A B after a warm-up.
struct Timing
{
  double Median = NaN, Min = NaN, Max = NaN, GpuMedian = NaN;
};

/// A record's times from the frames' timing.
void SetTiming(Record& r, const Timing& t);

/// @p t from the frames' wall times and GL times (no GPU median when one of them is NaN).
void FillTiming(Timing& t, const std::vector<double>& wall, const std::vector<double>& gl);

/// @p frames timed frames of ours (and VTK's, @p withVTK), alternating, after a warm-up.
void TimeFrames(Bench& bench, bool withVTK, int frames, Timing& ours, Timing& theirs);

//------------------------------------------------------------------------------
// The reference
struct Reference
{
  vtkSmartPointer<vtkImageData> RGB;
  double Seconds = 0.0;
  double Samples = 0.0;
  std::vector<double> Lengths;
};

/// vtkRayMarchReferenceRenderer's image of the scene as the bench's camera sees it, at
/// @p sampleDistanceInVoxels; throws std::runtime_error when it fails.
Reference RenderReference(Bench& bench,
  const Scene& scene,
  double sampleDistanceInVoxels,
  double gradientStepInVoxels,
  int classification = vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION,
  double linearScalarStepInVoxels = 0.0);

//------------------------------------------------------------------------------
// The runs: each appends its records and prints its lines.

/// Sample distance x jitter x compositing (composite scenes), sample distance x gradient step
/// (isosurface scene), both mappers, each image against the reference (BenchmarkSweeps.cxx).
void RunSweep(Bench& bench, const Scene& scene, const Options& o, std::vector<Record>& records);

/// One setting (1 voxel, corrected, no jitter), phantom sizes x image sizes
/// (BenchmarkSweeps.cxx).
void RunScaling(Bench& bench, const Options& o, std::vector<Record>& records);

/// Samples per second of our mapper against a minimal GLSL ray marcher (BenchmarkCeiling.cxx).
void RunCeiling(Bench& bench, const Options& o, std::vector<Record>& records);

/// The cost of each feature of ours alone over the bare composite shader
/// (BenchmarkFeatures.cxx).
void RunFeatures(Bench& bench, const Options& o, std::vector<Record>& records);

/// vtkFixedPointVolumeRayCastMapper at its default sample distance against ours at every
/// step, on trunk-ct and head-ct: our fastest setting at its error (BenchmarkFixedPoint.cxx).
void RunFixedPoint(Bench& bench, const Options& o, std::vector<Record>& records);

/// Empty-space skipping both ways over no skipping on every composite scene, medians of
/// each round's ratios (BenchmarkSkipping.cxx).
void RunSkipping(Bench& bench, const Options& o, std::vector<Record>& records);

/// Error against the reference versus wall time since the view stopped: ours refining
/// progressively, VTK's single frames at each step (BenchmarkRefinement.cxx).
void RunRefinement(Bench& bench, const Options& o, std::vector<Record>& records);
/// Bricked volumes, ours (MaximumBrickSize) against VTK's SetPartitions at the same brick
/// count: first frame, resident memory, frame time (BenchmarkBricks.cxx).
void RunBricks(Bench& bench, const Options& o, std::vector<Record>& records);
} // namespace raymarchBenchmark

#endif
