#include "ViewerStateTable.h"

#include "ViewerApp.h"

#include "raymarchCommandLine.h"
#include "raymarchStatistics.h"

#include <vtkCamera.h>
#include <vtkPlaneCollection.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace
{

/** A value as a default std::ostream writes it. */
template<typename T>
std::string Text(const T& value)
{
  std::ostringstream os;
  os << value;
  return os.str();
}

std::string Flag(bool on)
{
  return on ? "1" : "0";
}

const char* ModeName(MapperMode mode)
{
  switch (mode)
  {
    case MapperMode::Vtk:
      return "vtk";
    case MapperMode::SideBySide:
      return "side";
    case MapperMode::Difference:
      return "difference";
    default:
      return "ours";
  }
}

const char* PresetName(TissuePreset preset)
{
  switch (preset)
  {
    case TissuePreset::LabTissue:
      return "lab-tissue";
    case TissuePreset::Grayscale:
      return "grayscale";
    default:
      return "ct-bone-skin";
  }
}

/** vtkVolumeMapper's blend mode @p mode (ViewerBlend's values) by the panel's name. */
std::string BlendName(int mode)
{
  const char* names[] = { "composite", "maximum", "minimum", "average", "additive", "isosurface" };
  return mode >= 0 && mode < 6 ? names[mode] : "other (" + std::to_string(mode) + ")";
}

/** A cropping preset's name, or the flags as 0xHEX when they are none of the presets. */
std::string CropFlagsName(int flags)
{
  const char* names[] = { "subvolume", "fence", "inverted-fence", "cross", "inverted-cross" };
  for (int i = 0; i < 5; ++i)
  {
    if (ViewerScene::CropRegionFlags(static_cast<ViewerCropFlags>(i)) == flags)
    {
      return names[i];
    }
  }
  std::ostringstream os;
  os << "0x" << std::hex << flags;
  return os.str();
}

/** Six numbers as "a b c d e f". */
std::string Join6(const double v[6])
{
  return Join3(v) + " " + Join3(v + 3);
}

const char* EntityName(ViewerEntity entity)
{
  const char* names[] = { "volume", "camera", "plane1", "plane2" };
  return names[static_cast<int>(entity)];
}

/// One field of each recorded scene frame.
std::vector<double> Column(const std::vector<ViewerSceneFrame>& frames,
  double ViewerSceneFrame::*field)
{
  std::vector<double> values;
  values.reserve(frames.size());
  for (const ViewerSceneFrame& frame : frames)
  {
    values.push_back(frame.*field);
  }
  return values;
}

/// The smallest of @p values (NaN when empty).
double Smallest(const std::vector<double>& values)
{
  return values.empty() ? std::numeric_limits<double>::quiet_NaN()
                        : *std::min_element(values.begin(), values.end());
}

/** Whether our mapper's last fragment shader holds @p declaration (a feature's code). */
bool ShaderHas(ViewerApp& app, const char* declaration)
{
  const char* source = app.GetScene().GetOurMapper()->GetLastFragmentShaderSource();
  const std::string text = source ? source : "";
  return text.find(declaration) != std::string::npos;
}

} // namespace

ViewerStateTable::ViewerStateTable(ViewerApp& app)
{
  this->AddSettings(app);
  this->AddPlanes(app);
  this->AddBlendAndCropping(app);
  this->AddCamera(app);
  this->AddVolumeAndStatus(app);
  this->AddFrames(app);
}

bool ViewerStateTable::Get(const std::string& key, std::string& value) const
{
  auto it = this->Getters.find(key);
  if (it == this->Getters.end())
  {
    return false;
  }
  value = it->second();
  return true;
}

void ViewerStateTable::AddSettings(ViewerApp& app)
{
  const ViewerSettings& s = app.GetSettings();
  std::map<std::string, Getter>& g = this->Getters;
  g["mapper"] = [&s] { return std::string(ModeName(s.Mode)); };
  g["jitter"] = [&s] { return Flag(s.Jitter); };
  g["noise"] = [&s]
  { return std::string(s.Noise == vtkRayMarchVolumeMapper::WHITE_NOISE ? "white" : "blue"); };
  g["threshold"] = [&s] { return Flag(s.Blend == ViewerBlend::IsoSurface); };
  g["threshold.value"] = [&s] { return Text(s.ThresholdValue); };
  g["iso.model"] = [&s] { return std::string(s.LabIsoSurface ? "lab" : "vtk"); };
  g["step"] = [&s] { return Text(s.SampleDistance); };
  g["h"] = [&s] { return Text(s.GradientStepInVoxels); };
  g["tf"] = [&s] { return Flag(s.TransferFunction); };
  g["preset"] = [&s] { return std::string(PresetName(s.Preset)); };
  g["shade"] = [&s] { return Flag(s.Shade); };
  g["skipping"] = [&s] { return Flag(s.EmptySpaceSkipping); };
  g["budget"] = [&s] { return Flag(s.FrameBudget); };
  g["update-rate"] = [&s] { return Text(s.UpdateRate); };
  g["continuous"] = [&s] { return Flag(s.ContinuousReduction); };
  g["refine"] = [&s] { return Flag(s.Refine); };
  g["refine.target"] = [&s] { return Text(s.RefineFrames); };
  g["refine.halvings"] = [&s] { return Text(s.RefineHalvings); };
  g["refine.level"] = [&app] { return Text(app.GetScene().GetOurMapper()->GetProgressiveLevel()); };
  g["refine.frames"] = [&app]
  { return Text(app.GetScene().GetOurMapper()->GetProgressiveFrameCount()); };
  g["refine.pending"] = [&app] { return Flag(app.IsRefinementPending()); };
  g["reduction.ours"] = [&app]
  { return Text(app.GetScene().GetOurMapper()->GetReductionFactor()); };
  g["desired-rate"] = [&app] { return Text(app.GetWindow()->GetDesiredUpdateRate()); };
  g["preintegration"] = [&s] { return Flag(s.PreIntegration); };
  g["refinement"] = [&s] { return Text(s.RefinementSteps); };
  g["shader.skipping"] = [&app] { return Flag(ShaderHas(app, "uniform sampler3D in_occupancy")); };
  g["shader.preintegration"] = [&app]
  { return Flag(ShaderHas(app, "uniform sampler2D in_preIntegrated")); };
  g["clipping"] = [&s] { return Flag(s.Clipping); };
  g["clip.mode"] = [&s] { return std::string(s.Wedge ? "wedge" : "planes"); };
  g["clip.planes"] = [&app]
  {
    vtkPlaneCollection* planes = app.GetScene().GetOurMapper()->GetClippingPlanes();
    return Text(planes ? planes->GetNumberOfItems() : 0); // none set: no collection
  };
  g["translate"] = [&s] { return Join3(s.Translate); };
  g["rotate"] = [&s] { return Join3(s.Rotate); };
  g["scale"] = [&s] { return Join3(s.Scale); };
  g["entity"] = [&s] { return std::string(EntityName(s.Entity)); };
}

void ViewerStateTable::AddPlanes(ViewerApp& app)
{
  std::map<std::string, Getter>& g = this->Getters;
  for (int i = 0; i < 2; ++i)
  {
    const ViewerPlane& plane = app.GetSettings().Planes[i];
    const std::string prefix = "plane" + std::to_string(i + 1) + ".";
    g[prefix + "origin"] = [&plane] { return Join3(plane.Origin); };
    for (int axis = 0; axis < 3; ++axis)
    {
      g[prefix + "origin." + std::string(1, static_cast<char>('x' + axis))] = [&plane, axis]
      { return Text(plane.Origin[axis]); };
    }
    g[prefix + "normal"] = [&plane] { return Join3(plane.Normal); };
    g[prefix + "offset"] = [&plane] // where the plane cuts along its normal
    {
      return Text(plane.Origin[0] * plane.Normal[0] + plane.Origin[1] * plane.Normal[1] +
        plane.Origin[2] * plane.Normal[2]);
    };
    g[prefix + "enabled"] = [&plane] { return Flag(plane.Enabled); };
    g[prefix + "widget"] = [&app, i] { return Flag(app.GetScene().IsWidgetShown(i)); };
  }
}

void ViewerStateTable::AddBlendAndCropping(ViewerApp& app)
{
  // The settings, and what each mapper was given (both must hold the same).
  std::map<std::string, Getter>& g = this->Getters;
  const ViewerSettings& s = app.GetSettings();
  ViewerScene& scene = app.GetScene();
  const std::pair<std::string, vtkVolumeMapper*> mappers[2] = { { "ours", scene.GetOurMapper() },
    { "vtk", scene.GetVtkMapper() } };
  g["blend"] = [&s] { return BlendName(static_cast<int>(s.Blend)); };
  g["average.range"] = [&s] { return Text(s.AverageRange[0]) + " " + Text(s.AverageRange[1]); };
  g["cropping"] = [&s] { return Flag(s.Cropping); };
  g["crop.planes"] = [&s] { return Join6(s.CropPlanes); };
  g["crop.flags"] = [&s] { return CropFlagsName(ViewerScene::CropRegionFlags(s.CropFlags)); };
  g["max.samples"] = [&s] { return Text(s.MaxSamples); };
  g["max.samples.ours"] = [&scene]
  { return Text(scene.GetOurMapper()->GetMaximumNumberOfSamples()); };
  for (const auto& named : mappers)
  {
    vtkVolumeMapper* mapper = named.second;
    const std::string suffix = "." + named.first;
    g["blend" + suffix] = [mapper] { return BlendName(mapper->GetBlendMode()); };
    g["average.scalars" + suffix] = [mapper]
    {
      const double* range = mapper->GetAverageIPScalarRange();
      return Text(range[0]) + " " + Text(range[1]);
    };
    g["cropping" + suffix] = [mapper] { return Flag(mapper->GetCropping() != 0); };
    g["crop.region" + suffix] = [mapper] { return Join6(mapper->GetCroppingRegionPlanes()); };
    g["crop.flags" + suffix] = [mapper] { return CropFlagsName(mapper->GetCroppingRegionFlags()); };
  }
  g["auto-adjust.ours"] = [&scene]
  { return Flag(scene.GetOurMapper()->GetAutoAdjustSampleDistances() != 0); };
  g["auto-adjust.vtk"] = [&scene]
  { return Flag(scene.GetVtkMapper()->GetAutoAdjustSampleDistances() != 0); };
}

void ViewerStateTable::AddCamera(ViewerApp& app)
{
  std::map<std::string, Getter>& g = this->Getters;
  ViewerScene& scene = app.GetScene();
  g["camera.parallel"] = [&scene] { return Flag(scene.GetCamera()->GetParallelProjection() != 0); };
  g["camera.position"] = [&scene] { return Join3(scene.GetCamera()->GetPosition()); };
  g["camera.focal"] = [&scene] { return Join3(scene.GetCamera()->GetFocalPoint()); };
  g["camera.fov"] = [&scene] { return Text(scene.GetCamera()->GetViewAngle()); };
  g["camera.near"] = [&scene] { return Text(scene.GetCamera()->GetClippingRange()[0]); };
  g["camera.far"] = [&scene] { return Text(scene.GetCamera()->GetClippingRange()[1]); };
  const ViewerSettings& s = app.GetSettings();
  g["camera.auto"] = [&s] { return Flag(s.AutoClippingRange); };
}

void ViewerStateTable::AddVolumeAndStatus(ViewerApp& app)
{
  std::map<std::string, Getter>& g = this->Getters;
  const ViewerVolume& volume = app.GetVolume();
  g["volume.loaded"] = [&volume] { return Flag(volume.Image != nullptr); };
  g["volume.label"] = [&volume] { return volume.Label; };
  g["volume.path"] = [&volume] { return volume.Path; };
  g["volume.dims"] = [&volume]
  {
    int dims[3] = { 0, 0, 0 };
    if (volume.Image)
    {
      volume.Image->GetDimensions(dims);
    }
    return Text(dims[0]) + " " + Text(dims[1]) + " " + Text(dims[2]);
  };
  g["uploaded.ours"] = [&volume] { return Flag(volume.UploadedOurs); };
  g["uploaded.vtk"] = [&volume] { return Flag(volume.UploadedVtk); };
  const ViewerStatus& status = app.GetStatus();
  g["status"] = [&status] { return status.Text; };
  g["status.error"] = [&status] { return Flag(status.IsError); };
  g["progress.events"] = [&status] { return Text(status.ProgressEvents); };
  g["progress.reported"] = [&status] { return Flag(status.ReaderReportsProgress); };
}

void ViewerStateTable::AddFrames(ViewerApp& app)
{
  std::map<std::string, Getter>& g = this->Getters;
  const ViewerFrameStats& stats = app.GetFrameStats();
  g["frames.full"] = [&stats] { return Text(stats.FullFrames); };
  g["frames.panel"] = [&stats] { return Text(stats.PanelFrames); };
  g["frame.ms"] = [&stats] { return Text(stats.FrameMs); };
  const std::vector<ViewerSceneFrame>& frames = stats.SceneFrames;
  g["frame-times.count"] = [&frames] { return Text(frames.size()); };
  g["frame-times.median"] = [&frames]
  { return Text(Median(Column(frames, &ViewerSceneFrame::Ms))); };
  g["frame-times.min-allocated-ms"] = [&frames]
  { return Text(Smallest(Column(frames, &ViewerSceneFrame::AllocatedMsOurs))); };
  g["frame-times.min-reduction"] = [&frames]
  { return Text(Smallest(Column(frames, &ViewerSceneFrame::ReductionOurs))); };
  g["panel.ms"] = [&stats] { return Text(stats.PanelMs); };
  g["difference.psnr"] = [&stats] { return Text(stats.Difference.PSNR); };
  g["difference.max"] = [&stats] { return Text(stats.Difference.MaxDifference); };
  g["difference.within2"] = [&stats] { return Text(stats.Difference.Within2); };
  g["imgui.captured"] = [&app] { return Text(app.GetCapturedEventCount()); };
  g["window.size"] = [&app]
  {
    const int* size = app.GetWindow()->GetSize();
    return Text(size[0]) + " " + Text(size[1]);
  };
}
