// raymarch-compare's output: the two renders and their heat map as PNGs, the figures as text
// (stdout) and as JSON (one key a line: Testing/generate-parity-report.sh reads it so).

#include "CompareCommon.h"

#include "raymarchCommandLine.h"
#include "raymarchJson.h"

#include <vtkVersion.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace raymarchCompare
{
namespace
{

/// The JSON's numbers: 10 significant digits.
std::string Number(double v)
{
  return JsonNumber(v, 10);
}

void Write(vtkImageData* image, const std::string& path)
{
  if (!WritePNG(image, path))
  {
    throw RuntimeError("writing '" + path + "' failed");
  }
}

/** The prefix's folder, created when missing. */
void PrepareOutput(const std::string& path)
{
  const fs::path folder = fs::absolute(path).parent_path();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
  {
    throw RuntimeError("cannot create the output folder '" + folder.string() +
      "': " + (ec ? ec.message() : std::string("not a folder")));
  }
}

std::string FormatPSNR(double psnr)
{
  if (std::isinf(psnr))
  {
    return "inf";
  }
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << psnr;
  return os.str();
}

std::string OnOff(bool on)
{
  return on ? "on" : "off";
}

/** What both mappers were given, for the report. */
std::string SettingsText(const Options& o, const Scene& scene, const Comparison& c)
{
  std::ostringstream settings;
  if (o.Defaults)
  {
    settings << "defaults mode (every mapper setting at its default: each mapper's own step)";
  }
  else
  {
    settings << "sample distance " << scene.SampleDistance;
  }
  settings << ", " << o.Interpolation << ", tf " << o.TransferFunction << ", shade "
           << OnOff(o.Shade) << ", blend " << o.Blend;
  if (o.AverageRangeGiven)
  {
    settings << " (range " << o.AverageRange[0] << " " << o.AverageRange[1] << ")";
  }
  if (!o.GradientOpacity.empty())
  {
    settings << ", gradient opacity (" << o.GradientOpacity.size() / 2 << " points)";
  }
  if (o.Cropping)
  {
    settings << ", cropping 0x" << std::hex << o.CroppingFlags << std::dec << " at "
             << scene.CroppingPlanes[0] << " " << scene.CroppingPlanes[1] << " "
             << scene.CroppingPlanes[2] << " " << scene.CroppingPlanes[3] << " "
             << scene.CroppingPlanes[4] << " " << scene.CroppingPlanes[5];
  }
  if (!scene.Planes.empty())
  {
    settings << ", " << scene.Planes.size() << " clipping plane(s)";
  }
  settings << ", ours " << (c.OursVTKCompatible ? "VTK-compatible" : "exact")
           << (o.Defaults && !o.VTKCompatibleGiven ? " (its default)" : "");
  if (o.Jitter && !o.Defaults)
  {
    settings << ", jitter on (the noises differ: not a parity scene)";
  }
  return settings.str();
}

/** The window and what is beside the volume, for the report. */
std::string WindowText(const Options& o, const Comparison& c)
{
  std::ostringstream window;
  window << o.Width << "x" << o.Height << ", multisamples " << c.MultiSamples
         << (o.Defaults && !o.MultiSamplesGiven ? " (the window's default)" : "") << ", actor "
         << o.Actor << ", depth peeling " << OnOff(o.DepthPeeling);
  return window.str();
}

/** What only our mapper was given (in the defaults mode: what is ignored), for the report. */
std::string OursOnlyText(const Options& o)
{
  if (o.Defaults)
  {
    const std::string ignored = IgnoredByDefaults(o);
    return "none (defaults mode); ignored: " + (ignored.empty() ? "nothing" : ignored);
  }
  std::ostringstream oursOnly;
  oursOnly << "classification " << o.Classification << ", compositing " << o.Compositing
           << ", clip mode " << o.ClipMode << ", iso model " << o.IsoModel << ", gradient step "
           << o.GradientStepInVoxels;
  return oursOnly.str();
}

} // namespace

std::vector<std::string> WriteImages(const Options& o, const Comparison& c)
{
  const std::string prefix = o.OutputPrefix;
  PrepareOutput(prefix + "-raymarch.png");
  const bool writeImages = o.WriteImages == "always" || (o.WriteImages == "on-failure" && !c.Pass);
  if (!writeImages)
  {
    return {};
  }
  Write(c.Ours, prefix + "-raymarch.png");
  Write(c.Theirs, prefix + "-vtk.png");
  auto heat = vtkRayMarchImageMetrics::HeatMap(c.Ours, c.Theirs, o.HeatScale);
  if (!heat)
  {
    throw RuntimeError("cannot make the heat map");
  }
  Write(heat, prefix + "-diff.png");
  return { prefix + "-raymarch.png", prefix + "-vtk.png", prefix + "-diff.png" };
}

void PrintReport(const Options& o,
  const Scene& scene,
  const Comparison& c,
  const std::vector<std::string>& written)
{
  const vtkRayMarchImageMetrics::Result& m = c.Metrics;
  const VTKDifference& vd = c.Difference;
  std::cout << "scene: " << o.Name << (o.SceneFile.empty() ? "" : " (" + o.SceneFile + ")") << "\n"
            << "volume: " << scene.VolumeText << ", range " << scene.Range[0] << ".."
            << scene.Range[1] << "\n"
            << "settings: " << SettingsText(o, scene, c) << "\n"
            << "window: " << WindowText(o, c) << "\n"
            << "raymarch only: " << OursOnlyText(o) << "\n"
            << "camera: " << c.CameraText << "\n"
            << "OpenGL: " << c.GL.Renderer << " | " << c.GL.Version << "\n"
            << "PSNR:            " << FormatPSNR(m.PSNR) << " dB\n"
            << std::fixed << std::setprecision(4) << "RMSE:            " << m.RMSE << " levels\n"
            << "max difference:  " << m.MaxDifference << " levels\n"
            << std::setprecision(3) << "within 1/255:    " << 100.0 * m.Within1 << " %\n"
            << "within 2/255:    " << 100.0 * m.Within2 << " %\n"
            << std::setprecision(5) << "SSIM:            " << m.SSIM << "\n"
            << std::setprecision(1) << "coverage:        " << 100.0 * m.Coverage << " %\n"
            << std::setprecision(4) << "vtkImageDifference (threshold " << vd.Threshold
            << "): thresholded error " << vd.ThresholdedError << ", error " << vd.Error
            << " (vtkRegressionTestImage passes at <= " << VTKRegressionThreshold << ")\n";
  if (c.Checked)
  {
    std::cout << std::defaultfloat << std::setprecision(6) << "thresholds:";
    if (c.HavePSNR)
    {
      std::cout << " PSNR >= " << o.MinPSNR << " dB (" << (c.PSNROK ? "met" : "MISSED") << ")";
    }
    if (c.HaveWithin2)
    {
      std::cout << " within 2/255 >= " << 100.0 * o.MinWithin2 << " % ("
                << (c.Within2OK ? "met" : "MISSED") << ")";
    }
    std::cout << " coverage >= " << 100.0 * o.MinCoverage << " % ("
              << (c.CoverageOK ? "met" : "MISSED") << ")\n";
  }
  for (const std::string& path : written)
  {
    std::cout << "wrote: " << path << "\n";
  }
}

void WriteJsonReport(const Options& o,
  const Scene& scene,
  const Comparison& c,
  const std::vector<std::string>& written)
{
  const vtkRayMarchImageMetrics::Result& m = c.Metrics;
  const VTKDifference& vd = c.Difference;
  PrepareOutput(o.Json);
  std::ofstream json(o.Json);
  json << "{\n"
       << "  \"scene\": " << JsonString(o.Name) << ",\n"
       << "  \"scene_file\": " << JsonString(o.SceneFile) << ",\n"
       << "  \"description\": " << JsonString(o.Description) << ",\n"
       << "  \"note\": " << JsonString(o.Note) << ",\n"
       << "  \"volume\": " << JsonString(scene.VolumeText) << ",\n"
       << "  \"scalar_range\": [" << Number(scene.Range[0]) << ", " << Number(scene.Range[1])
       << "],\n"
       << "  \"settings\": " << JsonString(SettingsText(o, scene, c)) << ",\n"
       << "  \"window\": " << JsonString(WindowText(o, c)) << ",\n"
       << "  \"defaults\": " << JsonBool(o.Defaults) << ",\n"
       << "  \"vtk_compatible\": " << JsonBool(c.OursVTKCompatible) << ",\n"
       << "  \"multisamples\": " << c.MultiSamples << ",\n"
       << "  \"actor\": " << JsonString(o.Actor) << ",\n"
       << "  \"depth_peeling\": " << JsonBool(o.DepthPeeling) << ",\n"
       << "  \"raymarch_only\": " << JsonString(OursOnlyText(o)) << ",\n"
       << "  \"camera\": " << JsonString(c.CameraText) << ",\n"
       << "  \"image_size\": [" << o.Width << ", " << o.Height << "],\n"
       << "  \"sample_distance\": " << Number(o.Defaults ? std::nan("") : scene.SampleDistance)
       << ",\n"
       << "  \"jitter\": " << JsonBool(o.Jitter && !o.Defaults) << ",\n"
       << "  \"gl_vendor\": " << JsonString(c.GL.Vendor) << ",\n"
       << "  \"gl_renderer\": " << JsonString(c.GL.Renderer) << ",\n"
       << "  \"gl_version\": " << JsonString(c.GL.Version) << ",\n"
       << "  \"vtk_version\": " << JsonString(vtkVersion::GetVTKVersion()) << ",\n"
       << "  \"psnr\": " << Number(m.PSNR) << ",\n"
       << "  \"rmse\": " << Number(m.RMSE) << ",\n"
       << "  \"max_difference\": " << m.MaxDifference << ",\n"
       << "  \"within1\": " << Number(m.Within1) << ",\n"
       << "  \"within2\": " << Number(m.Within2) << ",\n"
       << "  \"ssim\": " << Number(m.SSIM) << ",\n"
       << "  \"coverage\": " << Number(m.Coverage) << ",\n"
       << "  \"vtk_image_difference\": {\"threshold\": " << vd.Threshold
       << ", \"thresholded_error\": " << Number(vd.ThresholdedError)
       << ", \"error\": " << Number(vd.Error) << ", \"regression_test_passes\": "
       << JsonBool(vd.ThresholdedError <= VTKRegressionThreshold) << "},\n"
       << "  \"min_psnr\": " << Number(o.MinPSNR) << ",\n"
       << "  \"min_within2\": " << Number(o.MinWithin2) << ",\n"
       << "  \"min_coverage\": " << Number(c.Checked ? o.MinCoverage : std::nan("")) << ",\n"
       << "  \"checked\": " << JsonBool(c.Checked) << ",\n"
       << "  \"pass\": " << JsonBool(c.Pass) << ",\n"
       << "  \"images\": [";
  for (size_t i = 0; i < written.size(); ++i)
  {
    json << (i ? ", " : "") << JsonString(fs::absolute(written[i]).lexically_normal().string());
  }
  json << "]\n}\n";
  json.close();
  if (!json)
  {
    throw RuntimeError("writing '" + o.Json + "' failed");
  }
  std::cout << "wrote: " << o.Json << "\n";
}

} // namespace raymarchCompare
