// raymarch-first-frame: how long a user waits for the first image of a large volume, and how
// long each frame takes after it, with vtkRayMarchVolumeMapper and vtkGPUVolumeRayCastMapper
// in one process and one window, taking turns (issue #21's first-frame figures).
//
// For each size N, a synthetic N^3 volume (a ball of CT-like values in air, spacing 1) is made
// once; then each trial gives a fresh mapper the volume (its scalars marked modified, so that
// both mappers compute the range again), times the first finished frame (everything a user
// waits for: range, conversion, upload, shader compilation, the rays) and the next frames,
// and releases the mapper's GL resources. Trials alternate which mapper goes first. Both
// mappers march at the same explicit step (AutoAdjustSampleDistances off).
#include "raymarchCommandLine.h"
#include "raymarchStatistics.h"

#include "vtkRayMarchVolumeMapper.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  bool Help = false;
  std::vector<int> Sizes = { 512, 1024 };
  std::string Type = "uchar";
  int Frames = 5;
  int Repeats = 2;
  int Window = 512;
  double SampleDistance = 1.0;
  bool Skipping = false; // ours with EmptySpaceSkipping (its block ranges in the first frame)
};

void PrintUsage(std::ostream& os)
{
  os
    << "Usage: raymarch-first-frame [options]\n"
       "Time to the first frame of a large volume and the next frames' median, for\n"
       "vtkRayMarchVolumeMapper and vtkGPUVolumeRayCastMapper in one window, taking turns.\n"
       "  --sizes N,N,...        volume sides in voxels (default 512,1024: 1024^3 uchar is 1 GiB)\n"
       "  --type uchar|short|float  scalar type of the volume (default uchar)\n"
       "  --frames K             frames timed after the first (default 5)\n"
       "  --repeats R            trials per mapper and size (default 2)\n"
       "  --window W             window side in pixels (default 512)\n"
       "  --sample-distance D    step of both mappers, spacing units (default 1: one voxel)\n"
       "  --skipping             ours with EmptySpaceSkipping on (its block ranges and\n"
       "                         occupancy are part of its first frame)\n"
       "  --help                 this text\n";
}

Options Parse(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      o.Help = true;
      continue;
    }
    if (arg == "--skipping")
    {
      o.Skipping = true;
      continue;
    }
    if (i + 1 >= argc)
    {
      throw UsageError("unknown option or missing value: " + arg);
    }
    const std::string value = argv[++i];
    long long n = 0;
    if (arg == "--sizes")
    {
      o.Sizes.clear();
      std::istringstream list(value);
      std::string item;
      while (std::getline(list, item, ','))
      {
        if (!ParseInt(item, n) || n < 2 || n > 2048)
        {
          throw UsageError("--sizes: each size a whole number in 2..2048, not '" + item + "'");
        }
        o.Sizes.push_back(static_cast<int>(n));
      }
    }
    else if (arg == "--type")
    {
      o.Type = CheckChoice(arg, value, { "uchar", "short", "float" });
    }
    else if (arg == "--frames" || arg == "--repeats")
    {
      if (!ParseInt(value, n) || n < 1 || n > 1000)
      {
        throw UsageError(arg + ": a whole number in 1..1000, not '" + value + "'");
      }
      (arg == "--frames" ? o.Frames : o.Repeats) = static_cast<int>(n);
    }
    else if (arg == "--window")
    {
      o.Window = ParseSide(arg, value, value, MinImageSize, MaxImageSize, "W");
    }
    else if (arg == "--sample-distance")
    {
      if (!ParseDouble(value, o.SampleDistance) || !(o.SampleDistance > 0.0) ||
        o.SampleDistance > 1e6)
      {
        throw UsageError("--sample-distance: a positive number, not '" + value + "'");
      }
    }
    else
    {
      throw UsageError("unknown option: " + arg);
    }
  }
  if (o.Sizes.empty())
  {
    throw UsageError("--sizes: at least one size");
  }
  return o;
}

int ScalarType(const std::string& name)
{
  return name == "float" ? VTK_FLOAT : (name == "short" ? VTK_SHORT : VTK_UNSIGNED_CHAR);
}

// A ball of radius 0.45 N in air: inside, "tissue" 100..163 varying from voxel to voxel (so
// that no block is uniform), outside 0. Written through the raw pointer (1e9 voxels).
template<typename T>
void FillBall(T* out, int n)
{
  const double centre = 0.5 * (n - 1);
  const double r2 = (0.45 * n) * (0.45 * n);
  size_t i = 0;
  for (int z = 0; z < n; ++z)
  {
    const double dz2 = (z - centre) * (z - centre);
    for (int y = 0; y < n; ++y)
    {
      const double dyz2 = dz2 + (y - centre) * (y - centre);
      for (int x = 0; x < n; ++x, ++i)
      {
        const bool inside = dyz2 + (x - centre) * (x - centre) < r2;
        out[i] = static_cast<T>(inside ? 100 + ((x ^ y ^ z) & 63) : 0);
      }
    }
  }
}

vtkSmartPointer<vtkImageData> MakeVolume(int n, int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, 1);
  void* p = image->GetScalarPointer();
  switch (type)
  {
    case VTK_FLOAT:
      FillBall(static_cast<float*>(p), n);
      break;
    case VTK_SHORT:
      FillBall(static_cast<short*>(p), n);
      break;
    default:
      FillBall(static_cast<unsigned char*>(p), n);
      break;
  }
  return image;
}

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// One finished frame, in seconds (glFinish: llvmpipe draws when the frame is flushed).
double TimedFrame(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  glFinish();
  return Seconds(start);
}

struct Trial
{
  double First = 0.0;
  double Next = 0.0; // median of the frames after the first
  double Lit = 0.0;  // share of the last frame's pixels that are not black (a drawn volume)
};

double LitShare(vtkImageData* rgb)
{
  const auto* p = static_cast<const unsigned char*>(rgb->GetScalarPointer());
  const vtkIdType n = rgb->GetNumberOfPoints();
  vtkIdType lit = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    lit += (p[3 * i] | p[3 * i + 1] | p[3 * i + 2]) != 0;
  }
  return n > 0 ? static_cast<double>(lit) / n : 0.0;
}

// A fresh mapper (ours or VTK's) on `image`: its first frame and the next ones.
Trial RunTrial(bool ours,
  vtkImageData* image,
  vtkRenderWindow* window,
  vtkRenderer* renderer,
  vtkVolumeProperty* property,
  const Options& o)
{
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (ours)
  {
    auto m = vtkSmartPointer<vtkRayMarchVolumeMapper>::New();
    m->SetAutoAdjustSampleDistances(0);
    m->SetSampleDistance(o.SampleDistance);
    m->SetEmptySpaceSkipping(o.Skipping);
    mapper = m;
  }
  else
  {
    auto m = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
    m->SetAutoAdjustSampleDistances(0);
    m->SetSampleDistance(static_cast<float>(o.SampleDistance));
    mapper = m;
  }
  image->GetPointData()->GetScalars()->Modified(); // the range is computed again
  mapper->SetInputData(image);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  Trial t;
  t.First = TimedFrame(window);
  std::vector<double> next;
  for (int k = 0; k < o.Frames; ++k)
  {
    next.push_back(TimedFrame(window));
  }
  t.Next = Median(next);
  t.Lit = LitShare(CaptureImage(window));
  renderer->RemoveVolume(volume);
  mapper->ReleaseGraphicsResources(window);
  return t;
}

int Run(const Options& o)
{
  vtkNew<vtkRenderWindow> window;
  CheckDisplay(window);
  window->SetSize(o.Window, o.Window);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 0);
  color->AddRGBPoint(255, 1, 0.9, 0.8);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(50, 0);
  opacity->AddPoint(255, 0.1);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();

  window->Render();
  std::printf("# %s, %s; window %d^2, step %g voxel, %d next frames, %d trials per mapper%s\n",
    reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
    reinterpret_cast<const char*>(glGetString(GL_VERSION)),
    o.Window,
    o.SampleDistance,
    o.Frames,
    o.Repeats,
    o.Skipping ? "; ours with EmptySpaceSkipping" : "");
  std::printf("%-6s %-6s %-10s %5s %10s %10s %6s\n",
    "size",
    "type",
    "mapper",
    "trial",
    "first_s",
    "next_s",
    "lit");
  for (int n : o.Sizes)
  {
    const auto made = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkImageData> image = MakeVolume(n, ScalarType(o.Type));
    std::printf("# %d^3 %s made in %.1f s (%s)\n",
      n,
      o.Type.c_str(),
      Seconds(made),
      DescribeBytes(static_cast<double>(image->GetPointData()->GetScalars()->GetDataSize()) *
        image->GetPointData()->GetScalars()->GetDataTypeSize())
        .c_str());
    std::fflush(stdout);
    renderer->ResetCamera(image->GetBounds());
    std::vector<double> first[2], next[2];
    for (int r = 0; r < o.Repeats; ++r)
    {
      for (int turn = 0; turn < 2; ++turn)
      {
        const bool ours = (r + turn) % 2 == 0; // ours first in even trials, VTK's in odd ones
        const Trial t = RunTrial(ours, image, window, renderer, property, o);
        first[ours].push_back(t.First);
        next[ours].push_back(t.Next);
        std::printf("%-6d %-6s %-10s %5d %10.3f %10.3f %6.3f\n",
          n,
          o.Type.c_str(),
          ours ? "raymarch" : "vtk",
          r + 1,
          t.First,
          t.Next,
          t.Lit);
        std::fflush(stdout);
      }
    }
    for (int ours : { 1, 0 })
    {
      std::printf("%-6d %-6s %-10s %5s %10.3f %10.3f\n",
        n,
        o.Type.c_str(),
        ours ? "raymarch" : "vtk",
        "med",
        Median(first[ours]),
        Median(next[ours]));
    }
    std::fflush(stdout);
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  return RunProgram(
    "raymarch-first-frame", [&] { return Parse(argc, argv); }, PrintUsage, Run);
}
