// raymarch-benchmark's bench: one off-screen render window with both mappers, finished frames
// timed (glFinish, GL timer queries), and the CPU reference renderer's image of a scene.

#include "BenchmarkBench.h"

#include "raymarchCommandLine.h"

#include <vtkCamera.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkVolumeMapper.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace raymarchBenchmark
{
namespace
{
// Keeps the first error message a mapper reports in Bench::MapperError.
void KeepMapperError(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* bench = static_cast<Bench*>(clientData);
  if (bench->MapperError.empty())
  {
    bench->MapperError = std::string(caller ? caller->GetClassName() : "a mapper") + ": " +
      (callData ? static_cast<const char*>(callData) : "an error");
  }
}

// VTK 9.1's warning when a transfer-function table of vtkGPUVolumeRayCastMapper
// (vtkOpenGLVolumeLookupTable::GetMaximumSupportedTextureWidth) wants more entries than the
// context's largest texture: its width is the next power of two of the range over the
// smallest gap between the function's nodes (EstimateMinNumberOfSamples).
const char* const TableSizeWarning = "does not support the required texture size of ";

/**
 * Says once, in our words, what VTK's table-size warning means for the figures. The lab's
 * tissue preset (vtkRayMarchTissuePreset::ApplyToProperty) puts each band edge's two nodes
 * 1e-6 of the range apart: VTK asks for 2^20 entries, gets the context's maximum, and samples
 * the functions that many times over the range (linear interpolation between entries).
 */
void ExplainTableSizeWarning(const std::string& text, const double range[2])
{
  static bool explained = false;
  long ideal = 0;
  long allowed = 0;
  const char* at = std::strstr(text.c_str(), TableSizeWarning);
  if (explained || !at ||
    std::sscanf(at + std::strlen(TableSizeWarning),
      "%ld, falling back to maximum allowed, %ld",
      &ideal,
      &allowed) != 2 ||
    allowed < 2)
  {
    return;
  }
  explained = true;
  const double entry = (range[1] - range[0]) / static_cast<double>(allowed - 1);
  std::cout << "   note: vtkGPUVolumeRayCastMapper asks for a " << ideal
            << "-entry transfer-function table (the lab's tissue preset has its band edges "
               "1e-6 of the scalar range wide) and this OpenGL allows "
            << allowed << ": VTK samples its functions " << allowed
            << " times over the range instead, so each band edge of VTK's images is a ramp one "
               "entry wide ("
            << entry << " on this scene's range " << range[0] << ".." << range[1]
            << ") rather than a step. The VTK rows' images and errors are those of that table; "
               "its timings are not affected (the table is built once per mapper). VTK's "
               "warning about it is not repeated.\n";
}

/**
 * While it lives (a frame of VTK's mapper @p theirs; nothing when it is null or has no
 * input), VTK's warnings reach stderr through it: the logger's stderr sink takes errors only
 * and the output window's warnings are kept, then passed on as they were, but VTK's
 * table-size warning, which ExplainTableSizeWarning replaces.
 */
class VtkWarningFilter
{
public:
  explicit VtkWarningFilter(vtkGPUVolumeRayCastMapper* theirs)
    : Active(theirs && theirs->GetInput())
    , Cutoff(vtkLogger::GetCurrentVerbosityCutoff())
  {
    if (!this->Active)
    {
      return;
    }
    theirs->GetInput()->GetScalarRange(this->Range);
    this->Observer->SetCallback(&VtkWarningFilter::Keep);
    this->Observer->SetClientData(this);
    this->Tag =
      vtkOutputWindow::GetInstance()->AddObserver(vtkCommand::WarningEvent, this->Observer);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_ERROR);
  }

  ~VtkWarningFilter()
  {
    if (!this->Active)
    {
      return;
    }
    vtkLogger::SetStderrVerbosity(this->Cutoff);
    vtkOutputWindow::GetInstance()->RemoveObserver(this->Tag);
    for (const std::string& warning : this->Warnings)
    {
      if (warning.find(TableSizeWarning) != std::string::npos)
      {
        ExplainTableSizeWarning(warning, this->Range);
      }
      else
      {
        vtkLogF(WARNING, "%s", warning.c_str());
      }
    }
  }

  VtkWarningFilter(const VtkWarningFilter&) = delete;
  VtkWarningFilter& operator=(const VtkWarningFilter&) = delete;

private:
  static void Keep(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    if (callData)
    {
      static_cast<VtkWarningFilter*>(clientData)
        ->Warnings.emplace_back(static_cast<const char*>(callData));
    }
  }

  bool Active;
  double Range[2] = { 0.0, 1.0 };
  vtkLogger::Verbosity Cutoff;
  vtkNew<vtkCallbackCommand> Observer;
  unsigned long Tag = 0;
  std::vector<std::string> Warnings;
};
} // namespace

void Bench::Initialize(int size)
{
  this->ErrorObserver->SetCallback(KeepMapperError);
  this->ErrorObserver->SetClientData(this);
  this->Window->SetSize(size, size);
  this->Window->SetMultiSamples(0);
  this->Window->SetOffScreenRendering(1);
  this->Renderer->SetBackground(0, 0, 0);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->AddVolume(this->VolumeOurs);
  this->Renderer->AddVolume(this->VolumeTheirs);
  this->Renderer->AddVolume(this->VolumeOther);
  this->NewMappers();
  // No input yet: render an empty frame, only to have a context to ask about.
  this->VolumeOurs->SetVisibility(0);
  this->VolumeTheirs->SetVisibility(0);
  this->VolumeOther->SetVisibility(0);
  this->Window->Render();
  this->Window->MakeCurrent();
  auto text = [](GLenum name)
  {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("unknown");
  };
  this->GLRenderer = text(GL_RENDERER);
  this->GLVersion = text(GL_VERSION);
  this->GLVendor = text(GL_VENDOR);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  this->TimerQueries = major > 3 || (major == 3 && minor >= 3);
  if (this->TimerQueries)
  {
    glGenQueries(1, &this->Query);
    glGetError();
  }
}

Bench::~Bench()
{
  if (this->Query)
  {
    this->Window->MakeCurrent();
    glDeleteQueries(1, &this->Query);
  }
  this->ReleaseMappers();
}

void Bench::ReleaseMappers()
{
  if (this->Ours)
  {
    this->Ours->ReleaseGraphicsResources(this->Window);
  }
  if (this->Theirs)
  {
    this->Theirs->ReleaseGraphicsResources(this->Window);
  }
}

void Bench::NewMappers()
{
  this->ReleaseMappers();
  this->Ours = vtkSmartPointer<vtkRayMarchVolumeMapper>::New();
  this->Theirs = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  this->Ours->SetAutoAdjustSampleDistances(0); // the step each sweep sets
  this->Theirs->SetAutoAdjustSampleDistances(0);
  this->Theirs->SetLockSampleDistanceToInputSpacing(0);
  this->VolumeOurs->SetMapper(this->Ours);
  this->VolumeTheirs->SetMapper(this->Theirs);
  this->Ours->AddObserver(vtkCommand::ErrorEvent, this->ErrorObserver);
  this->Theirs->AddObserver(vtkCommand::ErrorEvent, this->ErrorObserver);
}

void Bench::ThrowOnMapperError() const
{
  if (!this->MapperError.empty())
  {
    throw std::runtime_error(this->MapperError);
  }
}

void Bench::SetScene(const Scene& scene)
{
  this->NewMappers();
  this->Ours->SetInputData(scene.Image);
  this->Theirs->SetInputData(scene.Image);
  this->VolumeOurs->SetProperty(scene.Property);
  this->VolumeTheirs->SetProperty(scene.Property);
  const int blend =
    scene.Iso ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND;
  this->Ours->SetBlendMode(blend);
  this->Theirs->SetBlendMode(blend);
  this->Renderer->GetActiveCamera()->SetPosition(0, 0, 1);
  this->Renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  this->Renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
  this->Renderer->GetActiveCamera()->SetParallelProjection(0);
  this->Show(true);
  this->Renderer->ResetCamera();
  if (scene.Camera)
  {
    scene.Camera(this->Renderer);
  }
  this->Renderer->ResetCameraClippingRange();
}

void Bench::SetSceneAndRender(const Scene& scene, int size)
{
  this->Window->SetSize(size, size);
  this->SetScene(scene);
  this->Window->Render();
}

void Bench::Show(bool ours)
{
  this->ShowOnly(ours ? this->VolumeOurs.Get() : this->VolumeTheirs.Get());
}

void Bench::ShowOnly(vtkVolume* volume)
{
  for (vtkVolume* v : { this->VolumeOurs.Get(), this->VolumeTheirs.Get(), this->VolumeOther.Get() })
  {
    v->SetVisibility(v == volume ? 1 : 0);
  }
}

double Bench::Frame(bool ours, double& gpuMs)
{
  const VtkWarningFilter filter(ours ? nullptr : this->Theirs.Get());
  return this->Frame(ours ? this->VolumeOurs.Get() : this->VolumeTheirs.Get(), gpuMs);
}

double Bench::Frame(vtkVolume* volume, double& gpuMs)
{
  this->ShowOnly(volume);
  this->Window->MakeCurrent();
  glFinish();
  const auto start = Clock::now();
  if (this->TimerQueries)
  {
    glBeginQuery(GL_TIME_ELAPSED, this->Query);
  }
  this->Window->Render();
  this->Window->MakeCurrent();
  if (this->TimerQueries)
  {
    glEndQuery(GL_TIME_ELAPSED);
  }
  glFinish();
  const double ms = 1000.0 * Seconds(start);
  gpuMs = NaN;
  if (this->TimerQueries)
  {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(this->Query, GL_QUERY_RESULT, &ns);
    gpuMs = glGetError() == GL_NO_ERROR ? ns * 1e-6 : NaN;
  }
  this->ThrowOnMapperError();
  return ms;
}

vtkSmartPointer<vtkImageData> Bench::Capture(bool ours)
{
  const VtkWarningFilter filter(ours ? nullptr : this->Theirs.Get());
  return this->Capture(ours ? this->VolumeOurs.Get() : this->VolumeTheirs.Get());
}

vtkSmartPointer<vtkImageData> Bench::Capture(vtkVolume* volume)
{
  this->ShowOnly(volume);
  this->Window->Render();
  this->ThrowOnMapperError();
  return CaptureImage(this->Window);
}

// A record's times from the frames' timing.
void SetTiming(Record& r, const Timing& t)
{
  r.MedianMs = t.Median;
  r.MinMs = t.Min;
  r.MaxMs = t.Max;
  r.GpuMedianMs = t.GpuMedian;
}

void FillTiming(Timing& t, const std::vector<double>& wall, const std::vector<double>& gl)
{
  if (wall.empty())
  {
    return;
  }
  t.Median = Median(wall);
  t.Min = *std::min_element(wall.begin(), wall.end());
  t.Max = *std::max_element(wall.begin(), wall.end());
  if (std::none_of(gl.begin(), gl.end(), [](double v) { return std::isnan(v); }))
  {
    t.GpuMedian = Median(gl);
  }
}

void TimeFrames(Bench& bench, bool withVTK, int frames, Timing& ours, Timing& theirs)
{
  double gpu = 0.0;
  bench.Frame(true, gpu); // warm-up: shader compilation, uploads, tables
  if (withVTK)
  {
    bench.Frame(false, gpu);
  }
  std::vector<double> a, b, ga, gb;
  for (int i = 0; i < frames; ++i)
  {
    a.push_back(bench.Frame(true, gpu));
    ga.push_back(gpu);
    if (withVTK)
    {
      b.push_back(bench.Frame(false, gpu));
      gb.push_back(gpu);
    }
  }
  FillTiming(ours, a, ga);
  FillTiming(theirs, b, gb);
}

Reference RenderReference(Bench& bench,
  const Scene& scene,
  double sampleDistanceInVoxels,
  double gradientStepInVoxels,
  int classification,
  double linearScalarStepInVoxels)
{
  vtkNew<vtkRayMarchReferenceRenderer> reference;
  reference->SetLinearScalarStepInVoxels(linearScalarStepInVoxels);
  reference->SetInputData(scene.Image);
  reference->SetProperty(scene.Property);
  reference->SetCamera(bench.Renderer->GetActiveCamera());
  reference->SetVolumeMatrix(bench.VolumeOurs->GetMatrix());
  const int* size = bench.Window->GetSize();
  reference->SetImageSize(size[0], size[1]);
  reference->SetAspect(bench.Renderer->GetTiledAspectRatio());
  reference->SetBlendMode(
    scene.Iso ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND);
  reference->SetClassification(classification);
  reference->SetSampleDistanceInVoxels(sampleDistanceInVoxels);
  reference->SetGradientStep(gradientStepInVoxels);
  const auto start = Clock::now();
  Reference out;
  if (!reference->Render())
  {
    throw std::runtime_error("the reference renderer failed on scene " + scene.Name);
  }
  out.Seconds = Seconds(start);
  out.Samples = reference->GetNumberOfSamples();
  out.RGB = reference->GetRGBImage();
  out.Lengths = reference->GetRayLengths();
  return out;
}
} // namespace raymarchBenchmark
