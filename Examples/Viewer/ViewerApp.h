/**
 * @file ViewerApp.h
 * @brief raymarch-viewer's window: the scene, the panel, the volume and the frame loop.
 *
 * ViewerApp owns the render window, its interactor and style, the scene (ViewerScene: the
 * renderers, both mappers, the planes), the panel (ViewerPanel over the ViewerSettings) and
 * Dear ImGui's bridge (ViewerImGui), and holds what they show (ViewerState.h).
 *
 * Every frame goes through RenderFrame(): the interactor's own renders (style, widgets,
 * expose) arrive as its RenderEvent (EnableRender is off); the panel's requests come from
 * ViewerImGui. RenderFrame runs the panel's frame, applies the settings, and draws the scene
 * only when something in it changed (ViewerScene::Token): a frame where only the panel changed
 * puts back the last scene image (ViewerFrameCache) and draws the panel over it, so that
 * hovering the panel does not re-march every ray. In difference mode a scene frame first
 * renders ours, then VTK's, and shows vtkRayMarchImageMetrics::HeatMap of the two.
 */
#ifndef ViewerApp_h
#define ViewerApp_h

#include "ViewerFrameCache.h"
#include "ViewerImGui.h"
#include "ViewerPanel.h"
#include "ViewerScene.h"
#include "ViewerSettings.h"
#include "ViewerState.h"

#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include <string>

struct ViewerOptions
{
  std::string File; ///< the volume; empty: --phantom, or the default CT
  int Phantom = 0;  ///< > 0: a vtkRayMarchPhantomSource of Phantom^3 points
  int Width = 1280;
  int Height = 800;
  std::string Camera = "oblique"; ///< raymarchPresets camera preset
  std::string Script;             ///< scripted session (ViewerScript.h)
  std::string Screenshot;         ///< PNG written after the startup (and the script)
  bool Help = false;
};

class ViewerApp
{
public:
  ViewerApp();
  ~ViewerApp();
  ViewerApp(const ViewerApp&) = delete;
  ViewerApp& operator=(const ViewerApp&) = delete;

  /// Open the window and the panel, load the volume and draw the first frame; false (with
  /// the reason on stderr) when the window or the panel cannot start.
  bool Start(const ViewerOptions& options);

  /// Write the window (panel included) as a PNG; false (with the reason on stderr) on failure.
  bool WriteScreenshot(const std::string& path);

  /// What a frame draws: the scene when it changed (Auto), the scene always, or the panel only.
  enum class FrameKind
  {
    Auto,
    Full,
    PanelOnly
  };
  void RenderFrame(FrameKind kind = FrameKind::Auto);

  /// Load @p path (progress in the panel); on failure the panel says why and the current
  /// volume stays. Returns whether it loaded.
  bool Open(const std::string& path);

  ///@{
  /** For the scripted session (ViewerScript) and its state table. */
  vtkRenderWindowInteractor* GetInteractor() { return this->Interactor; }
  vtkRenderWindow* GetWindow() { return this->Window; }
  /// The window's pixels as last drawn (RGB, rows bottom to top).
  vtkSmartPointer<vtkImageData> Capture();
  ViewerScene& GetScene() { return this->Scene; }
  const ViewerPanel& GetPanel() const { return this->Panel; }
  const ViewerSettings& GetSettings() const { return this->Settings; }
  const ViewerVolume& GetVolume() const { return this->Volume; }
  const ViewerStatus& GetStatus() const { return this->Status; }
  const ViewerFrameStats& GetFrameStats() const { return this->Stats; }
  /// The refinement timer's tick (a repeating interactor timer, every RefineTimerMs): one more
  /// frame while ours refines and the mouse is still; true when it drew one.
  bool OnRefineTimer();
  /// Whether ours still has frames to add to its mean (not converged).
  bool IsRefinementPending();
  int GetRefineTimerId() const { return this->RefineTimerId; }
  /// Forget the recorded scene frames (GetFrameStats().SceneFrames), e.g. before a rotation,
  /// and record from now on.
  void ResetFrameTimes()
  {
    this->Stats.SceneFrames.clear();
    this->Stats.RecordSceneFrames = true;
  }
  static constexpr unsigned long RefineTimerMs = 20;
  /// How many events ImGui took from the interactor.
  int GetCapturedEventCount() const { return this->Ui.GetCapturedEventCount(); }
  ///@}

private:
  void LoadFirstVolume(const ViewerOptions& options);
  void SetVolume(vtkImageData* image, const std::string& label, const std::string& path);
  void ApplySettings();
  void ApplyCameraPreset(const std::string& name);
  void DrawWindow(bool scene, double start);
  bool DrawFirstUpload();
  void OnOverlayStart();

  static void OnRenderEvent(vtkObject*, unsigned long, void* clientData, void*);
  static void OnVtkError(vtkObject*, unsigned long, void* clientData, void* callData);
  static void OnOverlayStartEvent(vtkObject*, unsigned long, void* clientData, void*);
  static void OnTimerEvent(vtkObject*, unsigned long, void* clientData, void* callData);

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;

  ViewerSettings Settings;
  ViewerVolume Volume;
  ViewerStatus Status;
  ViewerFrameStats Stats;
  ViewerScene Scene;
  ViewerFrameCache Cache;
  ViewerImGui Ui;
  ViewerPanel Panel;

  // Frames.
  bool InFrame = false;
  bool PanelOnlyFrame = false;
  unsigned long long LastToken = 0;
  bool Scripted = false;
  unsigned long ErrorTag = 0;
  bool ErrorArrived = false;
  std::string CameraPreset;
  int RefineTimerId = 0;
  int RefineStalls = 0; ///< refinement frames in a row that added nothing
  unsigned long long RefineStalledToken = 0;
};

#endif
