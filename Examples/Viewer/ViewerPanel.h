/**
 * @file ViewerPanel.h
 * @brief The lab's control panel: the Dear ImGui widgets over the ViewerSettings.
 *
 * Build() makes one frame of widgets (ViewerImGui calls it between ImGui::NewFrame and
 * ImGui::Render): the file field, the mapper mode and the frame time, the entities and the
 * selected one's inspector (volume, camera, clip planes), and the label line of the view. The
 * widgets write the ViewerSettings; the camera's are applied to the scene's vtkCamera at once.
 *
 * The layout is fixed, so that a scripted session can click at known places and a screenshot
 * can be compared with a baseline: the window sits at (0, 0), ViewerScene::PanelWidth wide and
 * as high as the render window, with ImGui's default font (ProggyClean, 13 px) and style;
 * nothing is loaded from or saved to imgui.ini. Each widget's rectangle is recorded under its
 * label (Track), for the scripts' "click LABEL" and for masking the texts that change every run.
 */
#ifndef ViewerPanel_h
#define ViewerPanel_h

#include "ViewerSettings.h"
#include "ViewerState.h"

#include <array>
#include <map>
#include <set>
#include <string>

class ViewerScene;

class ViewerPanel
{
public:
  /// The strip at the top of the view where the panel writes which mapper draws.
  static constexpr int ViewLabelHeight = 22;

  /// The panel edits @p settings, shows @p volume, @p status and @p stats, moves the
  /// camera of @p scene, and writes a camera preset's error to @p status.
  ViewerPanel(ViewerSettings& settings,
    ViewerScene& scene,
    const ViewerVolume& volume,
    ViewerStatus& status,
    const ViewerFrameStats& stats);
  ViewerPanel(const ViewerPanel&) = delete;
  ViewerPanel& operator=(const ViewerPanel&) = delete;

  /// One frame of the panel's widgets.
  void Build();

  /// The path field's text, and setting it (a volume opened from elsewhere).
  const char* GetPath() const { return this->PathBuffer; }
  void SetPath(const std::string& path);
  /// Whether Open (or Enter in the path field) was pressed since the last call.
  bool TakeOpenRequest();

  /// A panel item's rectangle (x, y, width, height; pixels from the top-left) in the last frame.
  bool GetItemRect(const std::string& label, std::array<float, 4>& rect) const;
  const std::map<std::string, std::array<float, 4>>& GetItemRects() const { return this->Items; }
  /// Items whose text changes from run to run (timings): masked in baseline comparisons.
  const std::set<std::string>& GetDynamicItems() const { return this->DynamicItems; }

private:
  void BuildFileSection();
  void BuildMapperSection();
  void BuildFrameDial();
  void BuildEntities();
  void BuildVolumePanel();
  void BuildTransform(double size);
  void BuildMaterial();
  void BuildBeyondVtk();
  void BuildClipping();
  void BuildBlendAndCropping();
  void BuildCameraPanel();
  bool BuildCameraPlacement(double size);
  bool BuildClippingRange(double size);
  void BuildCameraPresets();
  void BuildPlanePanel(int index);
  void BuildViewLabels();
  void Track(const std::string& key, bool dynamic = false);
  void TrackField(const std::string& key);

  ViewerSettings& Settings;
  ViewerScene& Scene;
  const ViewerVolume& Volume;
  ViewerStatus& Status;
  const ViewerFrameStats& Stats;
  char PathBuffer[1024] = { 0 };
  bool OpenRequested = false;
  std::map<std::string, std::array<float, 4>> Items;
  std::set<std::string> DynamicItems;
};

#endif
