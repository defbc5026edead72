#include "ViewerPanel.h"

#include "ViewerScene.h"

#include "raymarchPresets.h"
#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

/** A combo box of names; each entry is tracked as "<id>:<name>" while the list is open. */
template<typename Track>
bool NamedCombo(const char* id, int& current, const char* const* names, int count, Track track)
{
  bool changed = false;
  if (ImGui::BeginCombo(id, names[current]))
  {
    for (int i = 0; i < count; ++i)
    {
      if (ImGui::Selectable(names[i], i == current))
      {
        current = i;
        changed = true;
      }
      track(std::string(id) + ":" + names[i]);
    }
    ImGui::EndCombo();
  }
  else
  {
    track(id);
  }
  return changed;
}

/** A tooltip on the last item for the settings only vtkRayMarchVolumeMapper has. */
void OursOnly(const char* what)
{
  if (ImGui::IsItemHovered())
  {
    ImGui::SetTooltip("%s\n(vtkRayMarchVolumeMapper only: VTK's mapper ignores it)", what);
  }
}

/**
 * Select a tissue preset with the lab's settings: the lab's tissue table brings the lab's
 * sample cap (vtkRayMarchTissuePreset::LabMaximumNumberOfSamples, 1000); leaving it puts
 * VTK's (no cap, 0) back unless the cap was changed since.
 */
void SelectTissuePreset(ViewerSettings& s, TissuePreset preset)
{
  const int labCap = vtkRayMarchTissuePreset::LabMaximumNumberOfSamples;
  if (preset == TissuePreset::LabTissue && s.Preset != TissuePreset::LabTissue)
  {
    s.MaxSamples = labCap;
  }
  else if (preset != TissuePreset::LabTissue && s.Preset == TissuePreset::LabTissue &&
    s.MaxSamples == labCap)
  {
    s.MaxSamples = 0;
  }
  s.Preset = preset;
}

double Length3(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

} // namespace

ViewerPanel::ViewerPanel(ViewerSettings& settings,
  ViewerScene& scene,
  const ViewerVolume& volume,
  ViewerStatus& status,
  const ViewerFrameStats& stats)
  : Settings(settings)
  , Scene(scene)
  , Volume(volume)
  , Status(status)
  , Stats(stats)
{
}

void ViewerPanel::SetPath(const std::string& path)
{
  std::snprintf(this->PathBuffer, sizeof(this->PathBuffer), "%s", path.c_str());
}

bool ViewerPanel::TakeOpenRequest()
{
  const bool requested = this->OpenRequested;
  this->OpenRequested = false;
  return requested;
}

bool ViewerPanel::GetItemRect(const std::string& label, std::array<float, 4>& rect) const
{
  auto it = this->Items.find(label);
  if (it == this->Items.end())
  {
    return false;
  }
  rect = it->second;
  return true;
}

void ViewerPanel::Track(const std::string& key, bool dynamic)
{
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  this->Items[key] = { a.x, a.y, b.x - a.x, b.y - a.y };
  if (dynamic)
  {
    this->DynamicItems.insert(key);
  }
}

void ViewerPanel::TrackField(const std::string& key)
{
  // A slider's or a drag's frame (ImGui writes the label to its right, where a click does
  // nothing): the item width that was in force, from the item's left edge.
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  this->Items[key] = { a.x, a.y, ImGui::CalcItemWidth(), b.y - a.y };
}

void ViewerPanel::Build()
{
  this->Items.clear();
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(ViewerScene::PanelWidth), io.DisplaySize.y));
  ImGui::Begin("raymarch-viewer: lab panel",
    nullptr,
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PushItemWidth(150.0f);
  this->BuildFileSection();
  this->BuildMapperSection();
  this->BuildEntities();
  ImGui::PopItemWidth();
  ImGui::End();
  this->BuildViewLabels();
}

void ViewerPanel::BuildFileSection()
{
  // The volume, the file field, the progress, the status.
  const bool image = this->Volume.Image != nullptr;
  ImGui::TextUnformatted(image ? this->Volume.Label.c_str() : "no volume");
  Track("volume");
  if (image)
  {
    ImGui::TextDisabled("%s", this->Volume.Info.c_str());
  }
  ImGui::SetNextItemWidth(-56.0f);
  if (ImGui::InputTextWithHint("##path",
        "path of a volume (.nii.gz, .mhd, .vti, ...)",
        this->PathBuffer,
        sizeof(this->PathBuffer),
        ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
  {
    this->OpenRequested = true;
  }
  Track("path");
  ImGui::SameLine();
  if (ImGui::Button("Open", ImVec2(-1.0f, 0.0f)))
  {
    this->OpenRequested = true;
  }
  Track("Open");
  const ViewerStatus& status = this->Status;
  if (status.Progress >= 0.0)
  {
    char overlay[32];
    std::snprintf(overlay, sizeof(overlay), "%.0f%%", 100.0 * status.Progress);
    ImGui::ProgressBar(static_cast<float>(status.Progress), ImVec2(-1.0f, 0.0f), overlay);
    Track("progress");
    ImGui::TextWrapped("%s", status.LoadStage.c_str());
    Track("stage");
  }
  if (!status.Text.empty())
  {
    if (status.IsError)
    {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.42f, 0.35f, 1.0f));
    }
    ImGui::TextWrapped("%s", status.Text.c_str());
    if (status.IsError)
    {
      ImGui::PopStyleColor();
    }
    Track("status", !status.IsError); // "read in 12 ms" changes from run to run
  }
}

void ViewerPanel::BuildMapperSection()
{
  // Which mapper draws, and how long a frame takes.
  ViewerSettings& s = this->Settings;
  const ViewerFrameStats& stats = this->Stats;
  ImGui::Separator();
  ImGui::TextUnformatted("Mapper");
  int mode = static_cast<int>(s.Mode);
  ImGui::RadioButton("ours", &mode, 0);
  Track("ours");
  ImGui::SameLine(140.0f);
  ImGui::RadioButton("VTK", &mode, 1);
  Track("VTK");
  ImGui::RadioButton("side by side", &mode, 2);
  Track("side by side");
  ImGui::SameLine(140.0f);
  ImGui::RadioButton("difference", &mode, 3);
  Track("difference");
  s.Mode = static_cast<MapperMode>(mode);
  if (s.Mode == MapperMode::Difference)
  {
    ImGui::Text("Frame %.1f ms (ours %.1f, VTK %.1f)", stats.FrameMs, stats.OurMs, stats.VtkMs);
    Track("frame-time", true);
    if (stats.Difference.Valid)
    {
      ImGui::TextWrapped("PSNR %.1f dB, max %d, %.1f%% within 2/255",
        stats.Difference.PSNR,
        stats.Difference.MaxDifference,
        100.0 * stats.Difference.Within2);
      Track("metrics");
    }
  }
  else
  {
    ImGui::Text("Frame %.1f ms (%.1f fps)",
      stats.FrameMs,
      stats.FrameMs > 0.0 ? 1000.0 / stats.FrameMs : 0.0);
    Track("frame-time", true);
    if (ImGui::IsItemHovered())
    {
      ImGui::SetTooltip("the last frame that drew the scene (GPU work included);\n"
                        "a frame where only the panel changed: %.1f ms",
        stats.PanelMs);
    }
  }
}

void ViewerPanel::BuildFrameDial()
{
  // The trade as a dial: VTK's frame budget while the mouse drags, our refinement once the
  // view is still (a repeating interactor timer draws the frames: ViewerApp::OnRefineTimer).
  ViewerSettings& s = this->Settings;
  ImGui::Separator();
  ImGui::TextUnformatted("While moving / once still");
  ImGui::Checkbox("Frame budget", &s.FrameBudget);
  Track("Frame budget");
  if (ImGui::IsItemHovered())
  {
    ImGui::SetTooltip("both mappers: VTK's AutoAdjustSampleDistances (the step from the\n"
                      "spacing, coarser and smaller images while dragging at the rate)");
  }
  ImGui::SameLine(140.0f);
  ImGui::PushItemWidth(90.0f);
  const double rateRange[2] = { 1.0, 60.0 };
  ImGui::SliderScalar(
    "fps", ImGuiDataType_Double, &s.UpdateRate, &rateRange[0], &rateRange[1], "%.0f fps");
  TrackField("fps");
  ImGui::PopItemWidth();
  ImGui::Checkbox("Continuous reduction", &s.ContinuousReduction);
  Track("Continuous reduction");
  OursOnly("the reduction factor is not rounded to VTK's 1, 0.5, 0.2, 0.1: frames near the budget");
  ImGui::Checkbox("Refine when still", &s.Refine);
  Track("Refine when still");
  OursOnly("progressive refinement: each still frame adds a jittered march to the mean");
  ImGui::SameLine(180.0f);
  ImGui::PushItemWidth(110.0f);
  ImGui::SliderInt("##refine-frames", &s.RefineFrames, 1, 64, "%d frames");
  TrackField("refine frames");
  ImGui::PopItemWidth();
  ImGui::SliderInt("Halvings", &s.RefineHalvings, 0, 4);
  TrackField("Halvings");
  OursOnly("after each level's frames the step halves and a new mean starts: the mean of\n"
           "jittered frames stops at its step's bias, a finer step goes below it");
  vtkRayMarchVolumeMapper* ours = this->Scene.GetOurMapper();
  if (s.Mode != MapperMode::Vtk && (s.Refine || s.FrameBudget))
  {
    ImGui::Text("ours: %d of %d frames, level %d, reduction %.2f",
      s.Refine ? ours->GetProgressiveFrameCount() : 0,
      s.Refine ? s.RefineFrames : 0,
      s.Refine ? ours->GetProgressiveLevel() : 0,
      ours->GetReductionFactor());
    Track("refine-state", true);
  }
}

void ViewerPanel::BuildEntities()
{
  // The scene's nodes, and the selected one's inspector.
  ImGui::Separator();
  ImGui::TextUnformatted("Entities");
  const char* entities[] = { "Volume", "Camera", "Clip plane 1", "Clip plane 2" };
  for (int i = 0; i < 4; ++i)
  {
    if (i % 2 == 1)
    {
      ImGui::SameLine(140.0f);
    }
    if (ImGui::Selectable(
          entities[i], static_cast<int>(this->Settings.Entity) == i, 0, ImVec2(125.0f, 0.0f)))
    {
      this->Settings.Entity = static_cast<ViewerEntity>(i);
    }
    Track(entities[i]);
  }
  ImGui::Separator();
  switch (this->Settings.Entity)
  {
    case ViewerEntity::Camera:
      this->BuildCameraPanel();
      break;
    case ViewerEntity::Plane1:
      this->BuildPlanePanel(0);
      break;
    case ViewerEntity::Plane2:
      this->BuildPlanePanel(1);
      break;
    default:
      this->BuildVolumePanel();
      break;
  }
}

void ViewerPanel::BuildVolumePanel()
{
  if (!this->Volume.Image)
  {
    ImGui::TextDisabled("Open a volume first.");
    return;
  }
  double bounds[6];
  this->Volume.Image->GetBounds(bounds);
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-6 });
  this->BuildTransform(size);
  this->BuildMaterial();
  this->BuildBeyondVtk();
  this->BuildClipping();
  this->BuildBlendAndCropping();
}

void ViewerPanel::BuildTransform(double size)
{
  ViewerSettings& s = this->Settings;
  const bool transformOpen = ImGui::TreeNode("Transform");
  Track("Transform");
  if (!transformOpen)
  {
    return;
  }
  ImGui::DragScalarN("Translate",
    ImGuiDataType_Double,
    s.Translate,
    3,
    static_cast<float>(size / 200.0),
    nullptr,
    nullptr,
    "%.1f");
  TrackField("Translate");
  const double angle[2] = { -180.0, 180.0 };
  ImGui::DragScalarN(
    "Rotate", ImGuiDataType_Double, s.Rotate, 3, 0.5f, &angle[0], &angle[1], "%.0f");
  TrackField("Rotate");
  const double scale[2] = { 0.05, 20.0 };
  ImGui::DragScalarN(
    "Scale", ImGuiDataType_Double, s.Scale, 3, 0.005f, &scale[0], &scale[1], "%.2f");
  TrackField("Scale");
  if (ImGui::Button("Reset transform"))
  {
    std::fill(s.Translate, s.Translate + 3, 0.0);
    std::fill(s.Rotate, s.Rotate + 3, 0.0);
    std::fill(s.Scale, s.Scale + 3, 1.0);
  }
  Track("Reset transform");
  ImGui::TreePop();
}

void ViewerPanel::BuildMaterial()
{
  ViewerSettings& s = this->Settings;
  double spacing[3];
  this->Volume.Image->GetSpacing(spacing);
  const double smallest =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  const double largest =
    std::max({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });

  ImGui::TextUnformatted("Material");
  // The threshold is the isosurface blend (also in "Blend and cropping"'s list).
  bool threshold = s.Blend == ViewerBlend::IsoSurface;
  if (ImGui::Checkbox("Threshold", &threshold))
  {
    s.Blend = threshold ? ViewerBlend::IsoSurface : ViewerBlend::Composite;
  }
  Track("Threshold");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  const double unit[2] = { 0.0, 1.0 };
  ImGui::SliderScalar(
    "##threshold", ImGuiDataType_Double, &s.ThresholdValue, &unit[0], &unit[1], "%.3f");
  Track("threshold-value");
  int model = s.LabIsoSurface ? 1 : 0;
  ImGui::Indent();
  ImGui::RadioButton("lab model", &model, 1);
  Track("lab model");
  OursOnly("the lab's isosurface: composite up to the threshold, then the shaded hit");
  ImGui::SameLine();
  ImGui::RadioButton("VTK model", &model, 0);
  Track("VTK model");
  ImGui::Unindent();
  s.LabIsoSurface = model == 1;
  const double sampleDistanceRange[2] = { 0.1 * smallest, 4.0 * largest };
  ImGui::SliderScalar("Step length",
    ImGuiDataType_Double,
    &s.SampleDistance,
    &sampleDistanceRange[0],
    &sampleDistanceRange[1],
    "%.3f",
    ImGuiSliderFlags_Logarithmic);
  TrackField("Step length");
  const double hRange[2] = { 0.1, 4.0 };
  ImGui::SliderScalar("h (gradient step)",
    ImGuiDataType_Double,
    &s.GradientStepInVoxels,
    &hRange[0],
    &hRange[1],
    "%.2f",
    ImGuiSliderFlags_Logarithmic);
  TrackField("h (gradient step)");
  OursOnly("central differences' step, in voxels");

  ImGui::Checkbox("Jitter", &s.Jitter);
  Track("Jitter");
  ImGui::SameLine(160.0f);
  ImGui::SetNextItemWidth(-1.0f);
  const char* noises[] = { "blue noise", "white noise" };
  int noise = s.Noise == 1 ? 1 : 0;
  NamedCombo("##noise", noise, noises, 2, [this](const std::string& key) { this->Track(key); });
  s.Noise = noise;

  ImGui::Checkbox("Transfer function", &s.TransferFunction);
  Track("Transfer function");
  ImGui::SameLine(160.0f);
  ImGui::SetNextItemWidth(-1.0f);
  const char* presets[] = { "lab tissue", "ct-bone-skin", "grayscale" };
  int preset = static_cast<int>(s.Preset);
  if (NamedCombo(
        "##preset", preset, presets, 3, [this](const std::string& key) { this->Track(key); }))
  {
    SelectTissuePreset(s, static_cast<TissuePreset>(preset));
  }

  ImGui::Checkbox("Shade", &s.Shade);
  Track("Shade");
  ImGui::SameLine(140.0f);
  ImGui::Checkbox("First order", &s.FirstOrder);
  Track("First order");
  OursOnly("the lab's first-order compositing, C += ds (1 - A) c");
  ImGui::DragInt(
    "Max samples", &s.MaxSamples, 10.0f, 0, 1 << 20, s.MaxSamples == 0 ? "as needed" : "%d");
  TrackField("Max samples");
}

void ViewerPanel::BuildBeyondVtk()
{
  ViewerSettings& s = this->Settings;
  ImGui::Checkbox("Skip empty space", &s.EmptySpaceSkipping);
  Track("Skip empty space");
  OursOnly("leaps the transparent 8^3 blocks at both ends of each ray: the same image, sooner");
  ImGui::SameLine(140.0f);
  ImGui::Checkbox("Pre-integration", &s.PreIntegration);
  Track("Pre-integration");
  OursOnly("each step classified as a whole, so thin bands survive large steps (unshaded)");
  ImGui::SliderInt("Hit refinement", &s.RefinementSteps, 0, 8);
  TrackField("Hit refinement");
  OursOnly("bisections of each isosurface hit (threshold on): within step / 2^(n + 1)");
}

void ViewerPanel::BuildClipping()
{
  ViewerSettings& s = this->Settings;
  ImGui::Checkbox("Clipping", &s.Clipping);
  Track("Clipping");
  int wedge = s.Wedge ? 1 : 0;
  ImGui::SameLine(100.0f);
  ImGui::RadioButton("VTK planes", &wedge, 0);
  Track("VTK planes");
  ImGui::SameLine();
  ImGui::RadioButton("wedge", &wedge, 1);
  Track("wedge");
  OursOnly("the lab's wedge: removes what lies behind both planes (VTK's mapper keeps what "
           "lies in front of both)");
  s.Wedge = wedge == 1;
  ImGui::Checkbox("VTK-compatible", &s.VtkCompatible);
  Track("VTK-compatible");
  OursOnly("render as VTK 9.1 where the exact model differs: 8-bit scale, faint opacities, "
           "first sample, plane placement");
}

void ViewerPanel::BuildBlendAndCropping()
{
  ViewerSettings& s = this->Settings;
  const bool open = ImGui::TreeNode("Blend and cropping");
  Track("Blend and cropping");
  if (!open)
  {
    return;
  }
  auto track = [this](const std::string& key) { this->Track(key); };
  const double unit[2] = { 0.0, 1.0 };
  // vtkVolumeMapper's blend modes, in ViewerBlend's order (both mappers).
  const char* blends[] = { "composite", "maximum", "minimum", "average", "additive", "isosurface" };
  int blend = static_cast<int>(s.Blend);
  NamedCombo("##blend", blend, blends, 6, track);
  s.Blend = static_cast<ViewerBlend>(blend);
  if (s.Blend == ViewerBlend::Average)
  {
    // AverageIPScalarRange, as fractions of the data's range: the values outside are skipped.
    ImGui::SliderScalar(
      "Average from", ImGuiDataType_Double, &s.AverageRange[0], &unit[0], &unit[1], "%.3f");
    TrackField("Average from");
    ImGui::SliderScalar(
      "Average to", ImGuiDataType_Double, &s.AverageRange[1], &unit[0], &unit[1], "%.3f");
    TrackField("Average to");
    s.AverageRange[1] = std::max(s.AverageRange[0], s.AverageRange[1]);
  }

  ImGui::Checkbox("Cropping", &s.Cropping);
  Track("Cropping");
  ImGui::SameLine(140.0f);
  ImGui::SetNextItemWidth(-1.0f);
  const char* flags[] = { "subvolume", "fence", "inverted fence", "cross", "inverted cross" };
  int preset = static_cast<int>(s.CropFlags);
  NamedCombo("##crop-flags", preset, flags, 5, track);
  s.CropFlags = static_cast<ViewerCropFlags>(preset);
  if (s.Cropping && s.Clipping && s.Wedge)
  {
    ImGui::TextDisabled("ours refuses cropping with the wedge");
  }
  // CroppingRegionPlanes, as fractions of the data's bounds: low and high on each axis.
  const char* planes[] = { "crop x0", "crop x1", "crop y0", "crop y1", "crop z0", "crop z1" };
  for (int i = 0; i < 6; ++i)
  {
    ImGui::SliderScalar(
      planes[i], ImGuiDataType_Double, &s.CropPlanes[i], &unit[0], &unit[1], "%.3f");
    TrackField(planes[i]);
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    s.CropPlanes[2 * axis + 1] = std::max(s.CropPlanes[2 * axis], s.CropPlanes[2 * axis + 1]);
  }
  ImGui::TreePop();
}

void ViewerPanel::BuildCameraPanel()
{
  vtkCamera* camera = this->Scene.GetCamera();
  const double size = this->Scene.SceneSize();
  bool moved = false;

  int parallel = camera->GetParallelProjection() ? 1 : 0;
  ImGui::RadioButton("Perspective", &parallel, 0);
  Track("Perspective");
  ImGui::SameLine(140.0f);
  ImGui::RadioButton("Orthographic", &parallel, 1);
  Track("Orthographic");
  if (parallel != camera->GetParallelProjection())
  {
    camera->SetParallelProjection(parallel);
    moved = true;
  }
  moved |= this->BuildCameraPlacement(size);
  moved |= this->BuildClippingRange(size);
  this->BuildCameraPresets();
  this->BuildFrameDial();
  if (moved && this->Settings.AutoClippingRange)
  {
    this->Scene.GetView()->ResetCameraClippingRange();
  }
}

bool ViewerPanel::BuildCameraPlacement(double size)
{
  vtkCamera* camera = this->Scene.GetCamera();
  bool moved = false;
  double position[3];
  camera->GetPosition(position);
  if (ImGui::DragScalarN("Position",
        ImGuiDataType_Double,
        position,
        3,
        static_cast<float>(size / 200.0),
        nullptr,
        nullptr,
        "%.1f"))
  {
    camera->SetPosition(position);
    camera->OrthogonalizeViewUp();
    moved = true;
  }
  TrackField("Position");
  double focal[3];
  camera->GetFocalPoint(focal);
  if (ImGui::DragScalarN("Focal point",
        ImGuiDataType_Double,
        focal,
        3,
        static_cast<float>(size / 200.0),
        nullptr,
        nullptr,
        "%.1f"))
  {
    camera->SetFocalPoint(focal);
    camera->OrthogonalizeViewUp();
    moved = true;
  }
  TrackField("Focal point");
  if (!camera->GetParallelProjection())
  {
    double angle = camera->GetViewAngle();
    const double range[2] = { 1.0, 150.0 };
    if (ImGui::SliderScalar(
          "Field of view", ImGuiDataType_Double, &angle, &range[0], &range[1], "%.1f deg"))
    {
      camera->SetViewAngle(angle);
    }
    TrackField("Field of view");
  }
  else
  {
    double scale = camera->GetParallelScale();
    const double range[2] = { 1e-3 * size, 10.0 * size };
    if (ImGui::DragScalar("Parallel scale",
          ImGuiDataType_Double,
          &scale,
          static_cast<float>(size / 200.0),
          &range[0],
          &range[1],
          "%.1f"))
    {
      camera->SetParallelScale(scale);
    }
    TrackField("Parallel scale");
  }
  return moved;
}

bool ViewerPanel::BuildClippingRange(double size)
{
  vtkCamera* camera = this->Scene.GetCamera();
  bool& automatic = this->Settings.AutoClippingRange;
  const bool moved = ImGui::Checkbox("Auto near/far", &automatic) && automatic;
  Track("Auto near/far");
  double clip[2];
  camera->GetClippingRange(clip);
  const double nearRange[2] = { 1e-6 * size, clip[1] };
  const double farRange[2] = { clip[0], 1000.0 * size };
  bool clipEdited = ImGui::DragScalar("Near",
    ImGuiDataType_Double,
    &clip[0],
    static_cast<float>(size / 500.0),
    &nearRange[0],
    &nearRange[1],
    "%.2f");
  TrackField("Near");
  clipEdited |= ImGui::DragScalar("Far",
    ImGuiDataType_Double,
    &clip[1],
    static_cast<float>(size / 500.0),
    &farRange[0],
    &farRange[1],
    "%.2f");
  TrackField("Far");
  if (clipEdited)
  {
    automatic = false; // the style would reset them at the next rotation
    camera->SetClippingRange(clip[0], std::max(clip[1], clip[0] * 1.0001));
  }
  return moved;
}

void ViewerPanel::BuildCameraPresets()
{
  ImGui::TextUnformatted("Presets");
  const std::vector<std::string> presets = CameraPresetNames();
  for (size_t i = 0; i < presets.size(); ++i)
  {
    if (i % 3 != 0)
    {
      ImGui::SameLine();
    }
    if (ImGui::Button(presets[i].c_str(), ImVec2(86.0f, 0.0f)))
    {
      std::string error;
      if (!this->Scene.ApplyCameraPreset(presets[i], error))
      {
        this->Status.Set(error, true);
      }
    }
    Track("camera:" + presets[i]);
  }
}

void ViewerPanel::BuildPlanePanel(int index)
{
  ViewerSettings& s = this->Settings;
  ViewerPlane& plane = s.Planes[index];
  const std::string prefix = "plane" + std::to_string(index + 1) + "/";
  if (!this->Volume.Image)
  {
    ImGui::TextDisabled("Open a volume first.");
    return;
  }
  ImGui::PushID(index);
  const double size = this->Scene.SceneSize();

  ImGui::Checkbox("Clipping", &s.Clipping);
  Track(prefix + "Clipping");
  ImGui::SameLine(140.0f);
  ImGui::TextDisabled(s.Wedge ? "mode: wedge" : "mode: VTK planes");
  ImGui::Checkbox("Enabled", &plane.Enabled);
  Track(prefix + "Enabled");
  ImGui::SameLine(140.0f);
  ImGui::Checkbox("Widget", &plane.ShowWidget);
  Track(prefix + "Widget");
  if (s.Wedge)
  {
    ImGui::TextDisabled("The wedge always uses both planes.");
  }
  ImGui::DragScalarN("Origin",
    ImGuiDataType_Double,
    plane.Origin,
    3,
    static_cast<float>(size / 200.0),
    nullptr,
    nullptr,
    "%.1f");
  TrackField(prefix + "Origin");
  double normal[3] = { plane.Normal[0], plane.Normal[1], plane.Normal[2] };
  const double unit[2] = { -1.0, 1.0 };
  if (ImGui::DragScalarN(
        "Normal", ImGuiDataType_Double, normal, 3, 0.01f, &unit[0], &unit[1], "%.2f"))
  {
    const double length = Length3(normal);
    if (length > 1e-6)
    {
      for (int i = 0; i < 3; ++i)
      {
        plane.Normal[i] = normal[i] / length;
      }
    }
  }
  TrackField(prefix + "Normal");
  const char* axes[] = { "x", "y", "z" };
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis > 0)
    {
      ImGui::SameLine();
    }
    const std::string label = std::string("normal ") + axes[axis];
    if (ImGui::Button(label.c_str()))
    {
      const double sign = plane.Normal[axis] > 0.0 ? -1.0 : 1.0; // again: flips it
      std::fill(plane.Normal, plane.Normal + 3, 0.0);
      plane.Normal[axis] = sign;
    }
    Track(prefix + label);
  }
  if (ImGui::Button("Reset both planes"))
  {
    this->Scene.ResetPlanes();
  }
  Track(prefix + "Reset both planes");
  ImGui::TextDisabled(
    "In the view: drag the faint plane to push\nit along its normal, the arrow to turn\n"
    "it, the sphere to slide its origin.");
  ImGui::PopID();
}

void ViewerPanel::BuildViewLabels()
{
  const std::array<int, 4> view = this->Scene.GetViewRect();
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImU32 color = IM_COL32(255, 255, 255, 200);
  const float x = static_cast<float>(view[0]) + 8.0f;
  switch (this->Settings.Mode)
  {
    case MapperMode::SideBySide:
      draw->AddText(ImVec2(x, 6.0f), color, "ours");
      draw->AddText(ImVec2(static_cast<float>(view[0] + view[2] / 2) + 8.0f, 6.0f), color, "VTK");
      break;
    case MapperMode::Difference:
      draw->AddText(ImVec2(x, 6.0f), color, "|ours - VTK| (full scale: 8/255)");
      break;
    case MapperMode::Vtk:
      draw->AddText(ImVec2(x, 6.0f), color, "VTK: vtkGPUVolumeRayCastMapper");
      break;
    default:
      draw->AddText(ImVec2(x, 6.0f), color, "ours: vtkRayMarchVolumeMapper");
      break;
  }
  if (!this->Volume.Image)
  {
    draw->AddText(
      ImVec2(x, static_cast<float>(view[3]) * 0.5f), color, "no volume: open one in the panel");
  }
}
