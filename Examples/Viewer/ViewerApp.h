/**
 * @file ViewerApp.h
 * @brief raymarch-viewer's window: the scene, the two mappers, the panel, the frame loop.
 *
 * One vtkRenderWindow (multisampling off, two layers) holds four renderers:
 * - Left (layer 0): the 3D view right of the panel; ours or VTK's volume, the plane widgets;
 * - Right (layer 0): VTK's volume in side-by-side mode (the same camera as Left);
 * - Heat (layer 0): the difference heat map (a vtkImageMapper / vtkActor2D);
 * - Overlay (layer 1, not interactive): draws nothing itself; the panel is drawn at its
 *   EndEvent (ViewerImGui), after every layer-0 renderer.
 *
 * Every frame goes through RenderFrame(): the interactor's own renders (style, widgets,
 * expose) arrive as its RenderEvent (EnableRender is off); the panel's requests come from
 * ViewerImGui. RenderFrame runs the panel's frame, applies the settings, and draws the scene
 * only when something in it changed (an MTime over the scene's objects, the layout, the window
 * size): a frame where only the panel changed blits the last scene image (kept in a
 * framebuffer object at the overlay's StartEvent) and draws the panel over it, so that hovering
 * the panel does not re-march every ray. In difference mode a scene frame first renders ours,
 * then VTK's, into the back buffer without swapping (SwapBuffers off), reads both back, and
 * shows vtkRayMarchImageMetrics::HeatMap of the two.
 */
#ifndef ViewerApp_h
#define ViewerApp_h

#include "ViewerImGui.h"
#include "ViewerSettings.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkActor2D.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkImageMapper.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkPlane.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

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
  /// Width of the panel, in pixels, at the window's left edge.
  static constexpr int PanelWidth = 300;
  /// The strip at the top of the view where the panel writes which mapper draws.
  static constexpr int ViewLabelHeight = 22;

  ViewerApp();
  ~ViewerApp();
  ViewerApp(const ViewerApp&) = delete;
  ViewerApp& operator=(const ViewerApp&) = delete;

  /// Open the window, load the volume, then run the script, write the screenshot or start
  /// the event loop. Returns the process's exit status.
  int Run(const ViewerOptions& options);

  /// What a frame draws: the scene when it changed (Auto), the scene always, or the panel only.
  enum class FrameKind
  {
    Auto,
    Full,
    PanelOnly
  };
  void RenderFrame(FrameKind kind = FrameKind::Auto);

  ///@{
  /** For the scripted session (ViewerScript). */
  vtkRenderWindowInteractor* GetInteractor();
  vtkRenderWindow* GetWindow();
  /// The window's pixels as last drawn (RGB, rows bottom to top).
  vtkSmartPointer<vtkImageData> Capture();
  /// A value of the viewer's state by name (see ViewerApp.cxx); false when the name is unknown.
  bool GetState(const std::string& key, std::string& value);
  /// A panel item's rectangle (x, y, width, height; pixels from the top-left) in the last frame.
  bool GetItemRect(const std::string& label, std::array<float, 4>& rect) const;
  const std::map<std::string, std::array<float, 4>>& GetItemRects() const { return this->Items; }
  /// Items whose text changes from run to run (timings): masked in baseline comparisons.
  const std::set<std::string>& GetDynamicItems() const { return this->DynamicItems; }
  /// Window pixel (from the top-left) of clipping plane @p index's "origin" handle (the
  /// sphere) or of a point of its "surface" (its polygon, drawn while it is selected).
  bool GetPlaneHandle(int index, const std::string& part, double xy[2]);
  /// The 3D view's rectangle (x, y, width, height; pixels from the top-left).
  std::array<int, 4> GetViewRect() const;
  bool SaveVolume(const std::string& path, std::string& error);
  ///@}

  /// Load @p path (progress in the panel); on failure the panel says why and the current
  /// volume stays. Returns whether it loaded.
  bool Open(const std::string& path);

private:
  void BuildPanel(); // ViewerPanel.cxx
  void BuildVolumePanel();
  void BuildCameraPanel();
  void BuildPlanePanel(int index);
  void BuildViewLabels();
  void Track(const std::string& key, bool dynamic = false);
  void TrackField(const std::string& key);

  void CreateScene();
  void SetVolume(vtkImageData* image, const std::string& label, const std::string& path);
  void ResetPlanes();
  void ApplySettings();
  void ApplyLayout(bool forCapture);
  void ApplyCameraPreset(const std::string& name);
  double SceneSize(); ///< the largest side of the volume's bounds (1 without a volume)
  void ComputeDifference();
  vtkSmartPointer<vtkImageData> ReadView();
  unsigned long long SceneToken();
  void OnOverlayStart();
  void OnPlaneInteraction(int index);
  void SetStatus(const std::string& status, bool error = false);
  std::string DefaultVolume(const char* argv0, std::string& tried) const;

  static void OnRenderEvent(vtkObject*, unsigned long, void* clientData, void*);
  static void OnVtkError(vtkObject*, unsigned long, void* clientData, void* callData);
  static void OnOverlayStartEvent(vtkObject*, unsigned long, void* clientData, void*);
  static void OnWidgetEvent(vtkObject* caller, unsigned long, void* clientData, void*);

  // The scene.
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  vtkNew<vtkRenderer> Left;
  vtkNew<vtkRenderer> Right;
  vtkNew<vtkRenderer> Heat;
  vtkNew<vtkRenderer> Overlay;
  vtkNew<vtkRayMarchVolumeMapper> OurMapper;
  vtkNew<vtkGPUVolumeRayCastMapper> VtkMapper;
  vtkNew<vtkVolume> OurVolume;
  vtkNew<vtkVolume> VtkVolume;      // in Left (VTK mode)
  vtkNew<vtkVolume> VtkVolumeRight; // in Right (side by side), same mapper and property
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPlane> Planes[2];
  vtkNew<vtkImplicitPlaneRepresentation> PlaneReps[2];
  vtkNew<vtkImplicitPlaneWidget2> PlaneWidgets[2];
  vtkNew<vtkImageData> HeatImage;
  vtkNew<vtkImageMapper> HeatMapper;
  vtkNew<vtkActor2D> HeatActor;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Cache;
  int CacheSize[2] = { 0, 0 };
  bool CacheValid = false;
  bool PanelOnlyFrame = false;

  // The volume.
  vtkSmartPointer<vtkImageData> Image;
  std::string VolumeLabel;
  std::string VolumePath;
  std::string VolumeInfo;
  double Range[2] = { 0.0, 1.0 };
  double Center[3] = { 0.0, 0.0, 0.0 };
  bool UploadedOurs = false;
  bool UploadedVtk = false;

  // The panel's state.
  ViewerImGui Ui;
  ViewerSettings Settings;
  ViewerSettings Applied;
  bool AppliedOnce = false;
  int Entity = 0; // 0 volume, 1 camera, 2 and 3 the planes
  bool AutoClippingRange = true;
  char PathBuffer[1024] = { 0 };
  bool OpenRequested = false;
  std::string Status;
  bool StatusIsError = false;
  std::string LoadStage;
  double Progress = -1.0; // [0, 1] while loading; < 0 otherwise
  bool ProgressKnown = true;
  int ProgressEvents = 0;
  bool ReaderReportsProgress = false;
  std::map<std::string, std::array<float, 4>> Items;
  std::set<std::string> DynamicItems;

  // Frames.
  bool InFrame = false;
  unsigned long long LastToken = 0;
  double FrameMs = 0.0; // the last frame that drew the scene
  double PanelMs = 0.0; // the last frame that only drew the panel (over the kept image)
  double OurMs = 0.0;
  double VtkMs = 0.0;
  int FullFrames = 0;
  int PanelFrames = 0;
  vtkRayMarchImageMetrics::Result Difference;
  bool Scripted = false;
  unsigned long ErrorTag = 0;
  bool ErrorArrived = false;
  std::string CameraPreset;
};

#endif
