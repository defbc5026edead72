// raymarch-benchmark's bricks run (--scenes bricks, never in the default run: minutes): an
// 8-bit synthetic volume of n^3 points (n = 512, 1024; --quick 128, 256) drawn in 2 x 2 x 2
// bricks by ours (MaximumBrickSize) and by vtkGPUVolumeRayCastMapper (SetPartitions 2 2 2),
// in one window: the time to the first frame (upload and bricking included) and the
// resident memory it added (VmRSS, /proc/self/status), then the median frame time of
// alternating frames. Ours draws first, so VTK's memory figure is what its own first frame
// added on top of ours.
#include "BenchmarkBench.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

namespace raymarchBenchmark
{
namespace
{
// VmRSS of this process in MiB (NaN without /proc).
double ResidentMiB()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmRSS:")
    {
      double kB = NaN;
      status >> kB;
      return kB / 1024.0;
    }
    status.ignore(1 << 16, '\n');
  }
  return NaN;
}

// n^3 unsigned char points: nested shells (a density that rises towards the centre in
// rings), so that every brick has something to draw and the rays cross several surfaces.
Scene BrickScene(int n)
{
  Scene scene;
  scene.Name = "bricks-" + std::to_string(n);
  scene.Description = std::to_string(n) + "^3 8-bit synthetic shells";
  scene.Image = vtkSmartPointer<vtkImageData>::New();
  scene.Image->SetDimensions(n, n, n);
  scene.Image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(scene.Image->GetScalarPointer());
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++p)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c)) / c;
        *p = static_cast<unsigned char>(r < 1.0 ? 128.0 + 100.0 * std::cos(12.0 * r) : 0.0);
      }
    }
  }
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(128.0, 0.9, 0.5, 0.3);
  colour->AddRGBPoint(255.0, 1.0, 1.0, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(150.0, 0.0);
  opacity->AddPoint(255.0, 0.05);
  scene.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  scene.Property->SetColor(colour);
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetInterpolationTypeToLinear();
  scene.Camera = [](vtkRenderer* renderer)
  {
    renderer->GetActiveCamera()->Azimuth(30.0);
    renderer->GetActiveCamera()->Elevation(20.0);
  };
  return scene;
}
}

//------------------------------------------------------------------------------
void RunBricks(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const int image = 256;
  std::cout << "\n== bricks: 8-bit synthetic n^3 in 2 x 2 x 2 bricks, " << image << "^2, step "
            << "1 voxel, first frame then " << o.Frames << " alternating frames (median)\n";
  for (int n : o.Quick ? std::vector<int>{ 128, 256 } : std::vector<int>{ 512, 1024 })
  {
    const Scene scene = BrickScene(n);
    bench.Window->SetSize(image, image);
    bench.SetScene(scene);
    // Two bricks a side: n / 2 cells and an overlap of 3 points each side, plus one.
    bench.Ours->SetMaximumBrickSize(n / 2 + 8);
    auto* theirs = vtkOpenGLGPUVolumeRayCastMapper::SafeDownCast(bench.Theirs);
    if (!theirs)
    {
      throw std::runtime_error("vtkGPUVolumeRayCastMapper is not the OpenGL one: no partitions");
    }
    theirs->SetPartitions(2, 2, 2);
    double gpuMs = NaN;
    double firstMs[2], addedMiB[2];
    for (int m = 0; m < 2; ++m)
    {
      const double before = ResidentMiB();
      firstMs[m] = bench.Frame(m == 0, gpuMs);
      addedMiB[m] = ResidentMiB() - before;
      bench.ThrowOnMapperError();
    }
    const int bricks = bench.Ours->GetNumberOfBricks();
    Timing ours, vtk;
    TimeFrames(bench, true, o.Frames, ours, vtk);
    for (int m = 0; m < 2; ++m)
    {
      const bool isOurs = m == 0;
      Record r;
      r.Kind = "bricks";
      r.Scene = scene.Name;
      r.Mapper = isOurs ? "raymarch" : "vtk";
      r.Series = isOurs ? "ours MaximumBrickSize" : "VTK SetPartitions(2, 2, 2)";
      r.SampleDistanceInVoxels = 1.0;
      r.VolumeSize = n;
      r.ImageSize = image;
      r.Frames = o.Frames;
      SetTiming(r, isOurs ? ours : vtk);
      r.RatioToVTK = ours.Median / vtk.Median;
      records.push_back(r);
      std::cout << "   " << std::setw(4) << n << "^3 " << std::left << std::setw(5)
                << (isOurs ? "ours" : "VTK") << std::right << " bricks " << (isOurs ? bricks : 8)
                << "  first frame " << std::setw(8) << Fixed(firstMs[m] / 1000.0, 2) << " s (+"
                << Fixed(addedMiB[m], 0) << " MiB resident)  frame " << std::setw(8)
                << Fixed(r.MedianMs, 0) << " ms median"
                << (isOurs ? "  (ours / VTK " + Fixed(r.RatioToVTK, 2) + ")" : "") << "\n";
    }
    bench.ReleaseMappers();
  }
}
} // namespace raymarchBenchmark
