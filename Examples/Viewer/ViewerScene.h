/**
 * @file ViewerScene.h
 * @brief raymarch-viewer's scene: the renderers, the two mappers, the planes and their widgets.
 *
 * Four renderers in one vtkRenderWindow (multisampling off, two layers):
 * - View (layer 0): the 3D view right of the panel; ours or VTK's volume, the plane widgets;
 * - Right (layer 0): VTK's volume in side-by-side mode (the same camera as View);
 * - Heat (layer 0): the difference heat map (a vtkImageMapper / vtkActor2D);
 * - Overlay (layer 1, not interactive): draws nothing itself; the panel is drawn at its
 *   EndEvent (ViewerImGui), after every layer-0 renderer.
 *
 * Apply() pushes the ViewerSettings to these objects, only what changed since the last call
 * (the setters that mark a change only when there is one are called every time).
 */
#ifndef ViewerScene_h
#define ViewerScene_h

#include "ViewerSettings.h"
#include "ViewerState.h"

#include "vtkRayMarchVolumeMapper.h"

#include <vtkActor2D.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkImageMapper.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <string>

class vtkCamera;
class vtkInteractorStyle;
class vtkObject;
class vtkRenderWindow;
class vtkRenderWindowInteractor;

class ViewerScene
{
public:
  /// Width of the panel, in pixels, at the window's left edge (no renderer covers it).
  static constexpr int PanelWidth = 300;

  /// The scene reads @p volume and pushes @p settings; a plane widget's drag writes the
  /// plane back into @p settings.
  ViewerScene(ViewerSettings& settings, const ViewerVolume& volume);
  ViewerScene(const ViewerScene&) = delete;
  ViewerScene& operator=(const ViewerScene&) = delete;

  /// Add the renderers to @p window and the plane widgets to @p interactor; @p style is the
  /// interactor's, whose automatic clipping range follows the settings.
  void Attach(vtkRenderWindow* window,
    vtkRenderWindowInteractor* interactor,
    vtkInteractorStyle* style);
  /// Turn the plane widgets off (before the interactor goes).
  void DisableWidgets();

  /// A new volume for both mappers; the next Apply() pushes every setting.
  void SetInput(vtkImageData* image);

  /// Push the settings; @p error: a transfer-function preset that could not be applied.
  void Apply(std::string& error);

  /// The renderers' viewports for the settings' mode; with @p forCapture only the viewports
  /// (not what each renderer draws).
  void ApplyLayout(bool forCapture);

  /// The views' share of the window's DesiredUpdateRate while the frame budget is on (before
  /// each window render: the style sets the rate as interaction starts and ends): the frame
  /// less @p panelSeconds, what drawing the panel takes.
  void ApplyFrameBudget(double panelSeconds);

  /// Changes whenever the scene image would: the objects' MTimes, the layout, the window size.
  unsigned long long Token();

  /// Render ours, then VTK's, into the back buffer without swapping, and show the heat map
  /// of their difference; the render times and the metrics go to @p stats.
  void ComputeDifference(ViewerFrameStats& stats);

  /// Turn the three layer-0 renderers off for a panel-only frame (true), or back (false).
  void HideScene(bool hide);

  /// The raymarchPresets camera preset @p name on the volume's bounds; false with @p error.
  bool ApplyCameraPreset(const std::string& name, std::string& error);
  /// Both planes through the volume's centre, their normals away from the camera.
  void ResetPlanes();
  /// The largest side of the volume's bounds (1 without a volume).
  double SceneSize();
  /// Window pixel (from the top-left) of clipping plane @p index's "origin" handle (the
  /// sphere) or of a point of its "surface" (its polygon, drawn while it is selected).
  bool GetPlaneHandle(int index, const std::string& part, double xy[2]);
  /// The 3D view's rectangle (x, y, width, height; pixels from the top-left).
  std::array<int, 4> GetViewRect() const;

  vtkRenderer* GetView() { return this->View; }
  vtkRenderer* GetOverlay() { return this->Overlay; }
  vtkCamera* GetCamera() { return this->View->GetActiveCamera(); }
  vtkRayMarchVolumeMapper* GetOurMapper() { return this->OurMapper; }
  vtkVolume* GetOurVolume() { return this->OurVolume; }
  vtkGPUVolumeRayCastMapper* GetVtkMapper() { return this->VtkMapper; }
  /// vtkVolumeMapper's CroppingRegionFlags of a preset (VTK_CROP_SUBVOLUME, ...).
  static int CropRegionFlags(ViewerCropFlags preset);
  bool IsWidgetShown(int index) { return this->PlaneWidgets[index]->GetEnabled() != 0; }

private:
  static void OnWidgetEvent(vtkObject* caller, unsigned long, void* clientData, void*);
  void OnPlaneInteraction(int index);
  void ApplyTransform(bool all);
  void ApplySampling();
  void ApplyBlend();
  void ApplyCropping();
  void ApplyClassification(bool all, std::string& error);
  void ApplyClipping(bool all);
  vtkSmartPointer<vtkImageData> ReadView();

  ViewerSettings& Settings;
  const ViewerVolume& Volume;
  ViewerSettings Applied; // what the objects show
  bool AppliedOnce = false;
  vtkRenderWindow* Window = nullptr;
  vtkRenderWindowInteractor* Interactor = nullptr;
  vtkInteractorStyle* Style = nullptr;
  bool HiddenDraws[3] = { false, false, false }; // View, Right, Heat before HideScene(true)

  vtkNew<vtkRenderer> View;
  vtkNew<vtkRenderer> Right;
  vtkNew<vtkRenderer> Heat;
  vtkNew<vtkRenderer> Overlay;
  vtkNew<vtkRayMarchVolumeMapper> OurMapper;
  vtkNew<vtkGPUVolumeRayCastMapper> VtkMapper;
  vtkNew<vtkVolume> OurVolume;
  vtkNew<vtkVolume> VtkVolume;      // in View (VTK mode)
  vtkNew<vtkVolume> VtkVolumeRight; // in Right (side by side), same mapper and property
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPlane> Planes[2];
  vtkNew<vtkImplicitPlaneRepresentation> PlaneReps[2];
  vtkNew<vtkImplicitPlaneWidget2> PlaneWidgets[2];
  vtkNew<vtkImageData> HeatImage;
  vtkNew<vtkImageMapper> HeatMapper;
  vtkNew<vtkActor2D> HeatActor;
};

#endif
