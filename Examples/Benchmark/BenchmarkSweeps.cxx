// raymarch-benchmark's sweeps (sample distance x jitter x compositing, or x gradient step on
// the isosurface scene; both mappers, round robin, each image against the reference, the
// reference's own convergence, pre-integration's exact bound) and the scaling run (phantom
// sizes x image sizes).

#include "BenchmarkBench.h"

#include "vtkRayMarchImageMetrics.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
bool WritePNG(vtkImageData* image, const fs::path& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

//------------------------------------------------------------------------------
// Sweeps: sample distance x jitter x compositing (composite scenes), sample distance x
// gradient step (isosurface scene).
struct Setting
{
  double SampleDistanceInVoxels = 1.0;
  bool Jitter = false;
  bool FirstOrder = false;
  double GradientStepInVoxels = 1.0;
  bool VTKToo = true;
  // Our mapper's own options (VTK has none of them): empty-space skipping, pre-integration,
  // isosurface refinement.
  bool Skipping = false;
  bool InteriorSkipping = true; // with Skipping: leaps inside the ray too, else its bounds only
  bool PreIntegrated = false;
  int Refinement = 0;
  bool PrecomputedGradients = false; // shaded scenes
};

std::string SeriesName(const std::string& mapper, const Setting& s, bool iso)
{
  std::string name = mapper == "raymarch" ? "ours" : "VTK";
  if (iso)
  {
    name += " h=" +
      Fixed(s.GradientStepInVoxels,
        s.GradientStepInVoxels == std::floor(s.GradientStepInVoxels) ? 0 : 1);
    return name + (s.Refinement > 0 ? " refined " + std::to_string(s.Refinement) : "");
  }
  if (s.PreIntegrated)
  {
    return name + " pre-integrated";
  }
  name += s.FirstOrder ? " first-order" : " corrected";
  name += s.Skipping ? (s.InteriorSkipping ? " skipping" : " skipping-bounds") : "";
  name += s.PrecomputedGradients ? " precomputed-gradients" : "";
  name += s.Jitter ? " jitter" : "";
  return name;
}

// A record of the reference renderer's own: its image @p rendered, timed, and @p metrics.
Record ReferenceRecord(const std::string& kind,
  const std::string& series,
  const Scene& scene,
  const Options& o,
  double sampleDistanceInVoxels,
  const Reference& rendered,
  const vtkRayMarchImageMetrics::Result& metrics)
{
  Record r;
  r.Kind = kind;
  r.Scene = scene.Name;
  r.Mapper = "reference";
  r.Series = series;
  r.SampleDistanceInVoxels = sampleDistanceInVoxels;
  r.VolumeSize = LargestDimension(scene.Image);
  r.ImageSize = o.Image;
  r.MedianMs = 1000.0 * rendered.Seconds;
  r.Metrics = metrics;
  r.HaveMetrics = metrics.Valid;
  r.Samples = rendered.Samples;
  return r;
}
} // namespace

void RunSweep(Bench& bench, const Scene& scene, const Options& o, std::vector<Record>& records)
{
  const auto sceneStart = Clock::now();
  bench.SetSceneAndRender(scene, o.Image);
  std::cout << "\n== " << scene.Name << ": " << scene.Description << ", " << o.Image << "x"
            << o.Image << "\n";

  // The references: one per gradient step on the isosurface scene, else one.
  std::map<double, Reference> references;
  const std::vector<double> hs = scene.Iso ? o.GradientStepsInVoxels : std::vector<double>{ 1.0 };
  for (double h : hs)
  {
    references[h] = RenderReference(bench, scene, o.ReferenceSampleDistanceInVoxels, h);
    if (o.KeepImages)
    {
      WritePNG(references[h].RGB,
        fs::path(o.Output) / ("reference-" + scene.Name + "-h" + Fixed(h, 1) + ".png"));
    }
    if (o.EqualErrorOnly)
    {
      std::cout << "   reference (" << VoxelsLabel(o.ReferenceSampleDistanceInVoxels)
                << " voxel): " << Fixed(references[h].Seconds, 1) << " s\n";
      continue;
    }
    // How far the reference itself is from converged: against one at twice its step.
    const Reference coarser =
      RenderReference(bench, scene, 2.0 * o.ReferenceSampleDistanceInVoxels, h);
    const auto self = vtkRayMarchImageMetrics::Compare(coarser.RGB, references[h].RGB);
    std::cout << "   reference (" << VoxelsLabel(o.ReferenceSampleDistanceInVoxels) << " voxel"
              << (scene.Iso ? ", h " + Fixed(h, 1) : std::string())
              << "): " << Fixed(references[h].Seconds, 1) << " s, "
              << Fixed(references[h].Samples / 1e6, 0)
              << " M samples; at twice the step: " << vtkRayMarchImageMetrics::Format(self) << "\n";
    Record check = ReferenceRecord("reference-check",
      "reference " + VoxelsLabel(2.0 * o.ReferenceSampleDistanceInVoxels) + " vs " +
        VoxelsLabel(o.ReferenceSampleDistanceInVoxels),
      scene,
      o,
      2.0 * o.ReferenceSampleDistanceInVoxels,
      references[h],
      self);
    check.GradientStepInVoxels = h;
    records.push_back(check);
  }

  // What pre-integration can reach at each step: the reference with the scalar taken as
  // linear between samples one step apart (LinearScalarStepInVoxels), which is the integral an
  // exact table over (front, back) computes. Its distance from the reference is the part of the
  // error that no such table removes.
  if (!scene.Iso && !o.EqualErrorOnly)
  {
    for (double sampleDistanceInVoxels : o.SampleDistancesInVoxels)
    {
      const Reference line = RenderReference(bench,
        scene,
        o.ReferenceSampleDistanceInVoxels,
        1.0,
        vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION,
        sampleDistanceInVoxels);
      Record bound = ReferenceRecord("pre-integration-bound",
        "exact pre-integration",
        scene,
        o,
        sampleDistanceInVoxels,
        line,
        vtkRayMarchImageMetrics::Compare(line.RGB, references[1.0].RGB));
      bound.Compositing = "pre-integrated";
      bound.SampleDistance = sampleDistanceInVoxels * SmallestSpacing(scene.Image);
      records.push_back(bound);
      if (o.KeepImages)
      {
        WritePNG(line.RGB,
          fs::path(o.Output) /
            ("reference-" + scene.Name + "-linear-step" + Fixed(sampleDistanceInVoxels, 3) +
              ".png"));
      }
    }
  }

  std::vector<Setting> settings;
  if (scene.Iso)
  {
    for (double sampleDistanceInVoxels : o.IsoSampleDistancesInVoxels)
    {
      for (double h : o.GradientStepsInVoxels)
      {
        Setting s;
        s.SampleDistanceInVoxels = sampleDistanceInVoxels;
        s.GradientStepInVoxels = h;
        s.VTKToo = h == 1.0; // VTK's gradient step is one voxel, fixed
        settings.push_back(s);
        if (h == 1.0)
        {
          s.VTKToo = false;
          s.Refinement = 4; // bisections of the bracketing step (ours only)
          settings.push_back(s);
        }
      }
    }
  }
  else
  {
    for (double sampleDistanceInVoxels : o.SampleDistancesInVoxels)
    {
      for (bool jitter : { false, true })
      {
        for (bool firstOrder : { false, true })
        {
          if (o.EqualErrorOnly && (jitter || firstOrder))
          {
            continue; // the targets compare neither
          }
          Setting s;
          s.SampleDistanceInVoxels = sampleDistanceInVoxels;
          s.Jitter = jitter;
          s.FirstOrder = firstOrder;
          s.VTKToo = !firstOrder; // VTK has only opacity correction
          settings.push_back(s);
        }
      }
      // Ours only, without jitter: empty-space skipping (with interior leaps and the ray's
      // bounds only), and pre-integration (unshaded) or precomputed gradients, without and
      // with skipping both ways (shaded).
      Setting skip;
      skip.SampleDistanceInVoxels = sampleDistanceInVoxels;
      skip.Skipping = true;
      skip.VTKToo = false;
      settings.push_back(skip);
      skip.InteriorSkipping = false;
      settings.push_back(skip);
      Setting other = skip;
      other.Skipping = false;
      if (scene.Property->GetShade(0))
      {
        other.PrecomputedGradients = true;
        settings.push_back(other);
        other.Skipping = true;
        other.InteriorSkipping = false;
        settings.push_back(other);
        other.InteriorSkipping = true;
      }
      else
      {
        other.PreIntegrated = true;
      }
      settings.push_back(other);
    }
  }

  const double spacing = SmallestSpacing(scene.Image);
  auto apply = [&](const Setting& s)
  {
    const double distance = s.SampleDistanceInVoxels * spacing;
    bench.Ours->SetSampleDistance(distance);
    bench.Ours->SetUseJittering(s.Jitter);
    bench.Ours->SetJitterRotation(0.0);
    bench.Ours->SetCompositing(s.FirstOrder ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                            : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
    bench.Ours->SetGradientStep(s.GradientStepInVoxels);
    bench.Ours->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
    bench.Ours->SetEmptySpaceSkipping(s.Skipping);
    bench.Ours->SetInteriorEmptySpaceSkipping(s.InteriorSkipping);
    bench.Ours->SetPreIntegration(s.PreIntegrated);
    bench.Ours->SetPrecomputedGradients(s.PrecomputedGradients);
    bench.Ours->SetIsoSurfaceRefinementSteps(s.Refinement);
    bench.Theirs->SetSampleDistance(static_cast<float>(distance));
    bench.Theirs->SetUseJittering(s.Jitter);
  };

  // Round robin: each round takes one frame of every setting, ours then VTK's, so that a
  // machine whose load drifts (a shared one) shifts all settings alike. Each timed frame
  // follows an untimed one of the same mapper and setting (tables, shader variant, noise).
  std::vector<std::vector<double>> timesOurs(settings.size()), timesTheirs(settings.size());
  std::vector<std::vector<double>> glOurs(settings.size()), glTheirs(settings.size());
  for (int round = 0; round < o.Frames; ++round)
  {
    for (size_t i = 0; i < settings.size(); ++i)
    {
      apply(settings[i]);
      double gl = NaN;
      bench.Frame(true, gl);
      timesOurs[i].push_back(bench.Frame(true, gl));
      glOurs[i].push_back(gl);
      if (o.WithVTK && settings[i].VTKToo)
      {
        bench.Frame(false, gl);
        timesTheirs[i].push_back(bench.Frame(false, gl));
        glTheirs[i].push_back(gl);
      }
    }
  }

  for (size_t i = 0; i < settings.size(); ++i)
  {
    const Setting& s = settings[i];
    const double distance = s.SampleDistanceInVoxels * spacing;
    apply(s);
    const bool withVTK = o.WithVTK && s.VTKToo;
    Timing ours, theirs;
    FillTiming(ours, timesOurs[i], glOurs[i]);
    FillTiming(theirs, timesTheirs[i], glTheirs[i]);
    const Reference& reference = references[scene.Iso ? s.GradientStepInVoxels : 1.0];

    for (int m = 0; m < (withVTK ? 2 : 1); ++m)
    {
      const bool isOurs = m == 0;
      const Timing& t = isOurs ? ours : theirs;
      Record r;
      r.Kind = "sweep";
      r.Scene = scene.Name;
      r.Mapper = isOurs ? "raymarch" : "vtk";
      r.Series = SeriesName(r.Mapper, s, scene.Iso);
      r.Jitter = s.Jitter;
      r.Compositing =
        s.FirstOrder ? "first-order" : (s.PreIntegrated ? "pre-integrated" : "corrected");
      r.SampleDistanceInVoxels = s.SampleDistanceInVoxels;
      r.SampleDistance = distance;
      r.GradientStepInVoxels = s.GradientStepInVoxels;
      r.VolumeSize = LargestDimension(scene.Image);
      r.ImageSize = o.Image;
      r.Frames = o.Frames;
      SetTiming(r, t);
      auto image = bench.Capture(isOurs);
      r.Metrics = vtkRayMarchImageMetrics::Compare(image, reference.RGB);
      r.HaveMetrics = r.Metrics.Valid;
      if (withVTK)
      {
        r.RatioToVTK = ours.Median / theirs.Median;
      }
      if (o.KeepImages)
      {
        WritePNG(image,
          fs::path(o.Output) /
            (scene.Name + "-" + r.Mapper + "-step" + Fixed(s.SampleDistanceInVoxels, 3) +
              (s.Jitter ? "-j" : "") + (s.FirstOrder ? "-fo" : "") +
              (s.Skipping ? (s.InteriorSkipping ? "-skip" : "-bounds") : "") +
              (s.PreIntegrated ? "-pre" : "") + (s.PrecomputedGradients ? "-pg" : "") + "-h" +
              Fixed(s.GradientStepInVoxels, 1) +
              (s.Refinement ? "-r" + std::to_string(s.Refinement) : "") + ".png"));
      }
      std::cout << "   " << std::left << std::setw(26) << r.Series << std::right << " step "
                << std::setw(5) << VoxelsLabel(s.SampleDistanceInVoxels) << "  " << std::setw(8)
                << Fixed(r.MedianMs, 1) << " ms";
      if (!std::isnan(r.GpuMedianMs))
      {
        std::cout << " (gl " << Fixed(r.GpuMedianMs, 1) << ")";
      }
      std::cout << "  PSNR " << Fixed(r.Metrics.PSNR, 1) << " RMSE " << Fixed(r.Metrics.RMSE, 2)
                << " SSIM " << Fixed(r.Metrics.SSIM, 4) << " max " << r.Metrics.MaxDifference;
      if (withVTK && isOurs)
      {
        std::cout << "  ours/VTK " << Fixed(r.RatioToVTK, 2);
      }
      std::cout << "\n";
      records.push_back(r);
    }
  }
  std::cout << "   (" << scene.Name << ": " << Fixed(Seconds(sceneStart), 0) << " s)\n";
}

//------------------------------------------------------------------------------
// Scaling: one setting (1 voxel, corrected, no jitter), phantom sizes x image sizes.
void RunScaling(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  std::cout << "\n== scaling: phantom sizes";
  for (int n : o.PhantomSizes)
  {
    std::cout << " " << n;
  }
  std::cout << " x images";
  for (int s : o.ImageSizes)
  {
    std::cout << " " << s;
  }
  std::cout << "; sample distance 1 voxel, corrected, no jitter; reference at "
            << VoxelsLabel(o.ScalingReferenceSampleDistanceInVoxels) << " voxel\n";
  for (int n : o.PhantomSizes)
  {
    Scene scene = PhantomScene(n);
    for (int size : o.ImageSizes)
    {
      bench.Window->SetSize(size, size);
      bench.SetScene(scene);
      bench.Window->Render();
      bench.Ours->SetSampleDistance(1.0);
      bench.Ours->SetUseJittering(0);
      bench.Ours->SetCompositing(vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
      bench.Theirs->SetSampleDistance(1.0f);
      bench.Theirs->SetUseJittering(0);
      Timing ours, theirs;
      TimeFrames(bench, o.WithVTK, o.Frames, ours, theirs);
      const Reference reference =
        RenderReference(bench, scene, o.ScalingReferenceSampleDistanceInVoxels, 1.0);
      for (int m = 0; m < (o.WithVTK ? 2 : 1); ++m)
      {
        const bool isOurs = m == 0;
        const Timing& t = isOurs ? ours : theirs;
        Record r;
        r.Kind = "scaling";
        r.Scene = "phantom";
        r.Mapper = isOurs ? "raymarch" : "vtk";
        r.Series = (isOurs ? std::string("ours ") : std::string("VTK ")) + std::to_string(size) +
          "x" + std::to_string(size);
        r.SampleDistanceInVoxels = 1.0;
        r.SampleDistance = 1.0;
        r.VolumeSize = n;
        r.ImageSize = size;
        r.Frames = o.Frames;
        SetTiming(r, t);
        r.Metrics = vtkRayMarchImageMetrics::Compare(bench.Capture(isOurs), reference.RGB);
        r.HaveMetrics = r.Metrics.Valid;
        if (o.WithVTK)
        {
          r.RatioToVTK = ours.Median / theirs.Median;
        }
        std::cout << "   " << std::setw(4) << n << "^3 " << std::setw(4) << size << "^2 "
                  << std::left << std::setw(6) << (isOurs ? "ours" : "VTK") << std::right
                  << std::setw(9) << Fixed(r.MedianMs, 1) << " ms  PSNR "
                  << Fixed(r.Metrics.PSNR, 1) << "  (reference " << Fixed(reference.Seconds, 1)
                  << " s)\n";
        records.push_back(r);
      }
    }
  }
  std::cout << "   (scaling: " << Fixed(Seconds(start), 0) << " s)\n";
}
} // namespace raymarchBenchmark
