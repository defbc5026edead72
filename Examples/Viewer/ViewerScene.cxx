#include "ViewerScene.h"

#include "raymarchPresets.h"
#include "vtkRayMarchTissuePreset.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkContourValues.h>
#include <vtkFloatArray.h>
#include <vtkInteractorStyle.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace
{

bool Same3(const double a[3], const double b[3])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

} // namespace

ViewerScene::ViewerScene(ViewerSettings& settings, const ViewerVolume& volume)
  : Settings(settings)
  , Volume(volume)
{
  for (vtkRenderer* renderer : { this->View.Get(), this->Right.Get(), this->Heat.Get() })
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    renderer->SetLayer(0);
  }
  this->Overlay->SetLayer(1);
  this->Overlay->SetInteractive(0);
  this->Heat->SetInteractive(0);
  this->Right->SetActiveCamera(this->View->GetActiveCamera());

  // Both mappers read one property and the same image; three props (ours, VTK's in the left
  // view, VTK's in the right view) so that each renderer shows exactly its own.
  this->VtkMapper->SetAutoAdjustSampleDistances(0);
  this->VtkMapper->SetLockSampleDistanceToInputSpacing(0);
  this->OurVolume->SetMapper(this->OurMapper);
  this->VtkVolume->SetMapper(this->VtkMapper);
  this->VtkVolumeRight->SetMapper(this->VtkMapper);
  for (vtkVolume* volume :
    { this->OurVolume.Get(), this->VtkVolume.Get(), this->VtkVolumeRight.Get() })
  {
    volume->SetProperty(this->Property);
    volume->SetVisibility(0); // until there is a volume
  }
  this->Property->SetInterpolationTypeToLinear();
  this->View->AddVolume(this->OurVolume);
  this->View->AddVolume(this->VtkVolume);
  this->Right->AddVolume(this->VtkVolumeRight);

  this->HeatMapper->SetInputData(this->HeatImage);
  this->HeatMapper->SetColorWindow(255.0);
  this->HeatMapper->SetColorLevel(127.5);
  this->HeatActor->SetMapper(this->HeatMapper);
  this->HeatActor->SetPosition(0.0, 0.0);
  this->Heat->AddActor2D(this->HeatActor);

  const double colors[2][3] = { { 1.0, 0.85, 0.2 }, { 0.2, 0.85, 1.0 } };
  for (int i = 0; i < 2; ++i)
  {
    vtkImplicitPlaneRepresentation* rep = this->PlaneReps[i];
    rep->SetPlaceFactor(1.0);
    rep->DrawPlaneOff(); // on only while the plane is the selected entity (Apply)
    rep->GetPlaneProperty()->SetOpacity(0.12);
    rep->GetSelectedPlaneProperty()->SetOpacity(0.25);
    rep->DrawOutlineOff();
    rep->OutlineTranslationOff();
    rep->ScaleEnabledOff();
    rep->OutsideBoundsOff();
    rep->SetEdgeColor(colors[i][0], colors[i][1], colors[i][2]);
    rep->GetNormalProperty()->SetColor(colors[i][0], colors[i][1], colors[i][2]);
  }
}

void ViewerScene::Attach(vtkRenderWindow* window,
  vtkRenderWindowInteractor* interactor,
  vtkInteractorStyle* style)
{
  this->Window = window;
  this->Interactor = interactor;
  this->Style = style;
  for (vtkRenderer* renderer :
    { this->View.Get(), this->Right.Get(), this->Heat.Get(), this->Overlay.Get() })
  {
    window->AddRenderer(renderer);
  }
  for (int i = 0; i < 2; ++i)
  {
    vtkImplicitPlaneWidget2* widget = this->PlaneWidgets[i];
    widget->SetInteractor(interactor);
    widget->SetRepresentation(this->PlaneReps[i]);
    widget->SetDefaultRenderer(this->View);
    widget->SetCurrentRenderer(this->View);
    vtkNew<vtkCallbackCommand> onWidget;
    onWidget->SetCallback(&ViewerScene::OnWidgetEvent);
    onWidget->SetClientData(this);
    widget->AddObserver(vtkCommand::InteractionEvent, onWidget);
    widget->AddObserver(vtkCommand::EndInteractionEvent, onWidget);
  }
}

void ViewerScene::DisableWidgets()
{
  for (auto& widget : this->PlaneWidgets)
  {
    widget->SetEnabled(0);
  }
}

void ViewerScene::OnWidgetEvent(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<ViewerScene*>(clientData);
  for (int i = 0; i < 2; ++i)
  {
    if (caller == self->PlaneWidgets[i].Get())
    {
      self->OnPlaneInteraction(i);
    }
  }
}

void ViewerScene::OnPlaneInteraction(int index)
{
  vtkImplicitPlaneRepresentation* rep = this->PlaneReps[index];
  ViewerPlane& plane = this->Settings.Planes[index];
  rep->GetOrigin(plane.Origin);
  rep->GetNormal(plane.Normal);
  this->Planes[index]->SetOrigin(plane.Origin);
  this->Planes[index]->SetNormal(plane.Normal);
  // Already where the widget is: nothing to push back to it.
  std::copy(plane.Origin, plane.Origin + 3, this->Applied.Planes[index].Origin);
  std::copy(plane.Normal, plane.Normal + 3, this->Applied.Planes[index].Normal);
}

void ViewerScene::SetInput(vtkImageData* image)
{
  this->OurMapper->SetInputData(image);
  this->VtkMapper->SetInputData(image);
  this->AppliedOnce = false;
}

std::array<int, 4> ViewerScene::GetViewRect() const
{
  const int* size = this->Window->GetSize();
  const int x = std::min(PanelWidth, std::max(0, size[0] - 1));
  return { x, 0, std::max(1, size[0] - x), std::max(1, size[1]) };
}

void ViewerScene::ApplyLayout(bool forCapture)
{
  const int* size = this->Window->GetSize();
  const double x0 = size[0] > 0 ? static_cast<double>(GetViewRect()[0]) / size[0] : 0.0;
  const double xm = 0.5 * (x0 + 1.0);
  const MapperMode mode = this->Settings.Mode;
  const bool side = mode == MapperMode::SideBySide;
  this->View->SetViewport(x0, 0.0, side ? xm : 1.0, 1.0);
  this->Right->SetViewport(side ? xm : 0.0, 0.0, 1.0, side ? 1.0 : 0.0);
  this->Heat->SetViewport(x0, 0.0, 1.0, 1.0);
  this->Right->SetInteractive(side ? 1 : 0);
  if (forCapture)
  {
    return;
  }
  const bool any = this->Volume.Image != nullptr; // a mapper without input only reports errors
  this->View->SetDraw(mode != MapperMode::Difference);
  this->Right->SetDraw(side);
  this->Heat->SetDraw(mode == MapperMode::Difference && any);
  this->OurVolume->SetVisibility(any && mode != MapperMode::Vtk);
  this->VtkVolume->SetVisibility(any && mode == MapperMode::Vtk);
  this->VtkVolumeRight->SetVisibility(any && side);
}

unsigned long long ViewerScene::Token()
{
  // What the scene image depends on: the objects' MTimes, the layout, the window's size.
  vtkMTimeType t = 0;
  for (vtkObject* object : std::initializer_list<vtkObject*>{ this->View->GetActiveCamera(),
         this->OurVolume.Get(),
         this->VtkVolume.Get(),
         this->VtkVolumeRight.Get(),
         this->OurMapper.Get(),
         this->VtkMapper.Get(),
         this->Property.Get(),
         this->Planes[0].Get(),
         this->Planes[1].Get(),
         this->PlaneReps[0].Get(),
         this->PlaneReps[1].Get() })
  {
    t = std::max(t, object->GetMTime());
  }
  if (this->Volume.Image)
  {
    t = std::max(t, this->Volume.Image->GetMTime());
  }
  const int* size = this->Window->GetSize();
  unsigned long long token = static_cast<unsigned long long>(t);
  token = token * 31 + static_cast<unsigned long long>(this->Settings.Mode);
  token = token * 8191 + static_cast<unsigned long long>(size[0]);
  token = token * 8191 + static_cast<unsigned long long>(size[1]);
  token = token * 4 + static_cast<unsigned long long>(this->PlaneWidgets[0]->GetEnabled() != 0) +
    2 * static_cast<unsigned long long>(this->PlaneWidgets[1]->GetEnabled() != 0);
  token = token * 2 + (this->Volume.Image ? 1 : 0);
  return token;
}

void ViewerScene::HideScene(bool hide)
{
  vtkRenderer* renderers[3] = { this->View, this->Right, this->Heat };
  for (int i = 0; i < 3; ++i)
  {
    if (hide)
    {
      this->HiddenDraws[i] = renderers[i]->GetDraw() != 0;
      renderers[i]->SetDraw(0);
    }
    else
    {
      renderers[i]->SetDraw(this->HiddenDraws[i]);
    }
  }
}

vtkSmartPointer<vtkImageData> ViewerScene::ReadView()
{
  const std::array<int, 4> view = this->GetViewRect();
  const int* size = this->Window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  this->Window->GetPixelData(view[0], 0, view[0] + view[2] - 1, size[1] - 1, 0, pixels, 0);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(view[2], size[1], 1);
  pixels->SetNumberOfComponents(3);
  image->GetPointData()->SetScalars(pixels);
  return image;
}

void ViewerScene::ComputeDifference(ViewerFrameStats& stats)
{
  // Both mappers in the same view, one after the other, into the back buffer only.
  const vtkTypeBool swap = this->Window->GetSwapBuffers();
  this->Window->SetSwapBuffers(0);
  this->ApplyLayout(true);
  this->Overlay->SetDraw(0);
  this->Heat->SetDraw(0);
  this->Right->SetDraw(0);
  this->View->SetDraw(1);
  vtkSmartPointer<vtkImageData> images[2];
  double* times[2] = { &stats.OurMs, &stats.VtkMs };
  for (int i = 0; i < 2; ++i)
  {
    this->OurVolume->SetVisibility(i == 0);
    this->VtkVolume->SetVisibility(i == 1);
    const double start = ViewerSeconds();
    this->Window->Render();
    this->Window->MakeCurrent();
    glFinish();
    *times[i] = 1000.0 * (ViewerSeconds() - start);
    images[i] = this->ReadView();
  }
  this->Window->SetSwapBuffers(swap);
  this->Overlay->SetDraw(1);
  this->ApplyLayout(false);

  stats.Difference = vtkRayMarchImageMetrics::Compare(images[0], images[1]);
  vtkSmartPointer<vtkImageData> heat = vtkRayMarchImageMetrics::HeatMap(images[0], images[1], 8);
  if (heat)
  {
    this->HeatImage->DeepCopy(heat);
  }
}

double ViewerScene::SceneSize()
{
  if (!this->Volume.Image)
  {
    return 1.0;
  }
  double bounds[6];
  this->OurVolume->GetBounds(bounds);
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  return size > 0.0 && std::isfinite(size) ? size : 1.0;
}

bool ViewerScene::ApplyCameraPreset(const std::string& name, std::string& error)
{
  if (!this->Volume.Image)
  {
    return true;
  }
  double bounds[6];
  this->OurVolume->GetBounds(bounds);
  const bool applied = ::ApplyCameraPreset(name, this->View, bounds, error);
  if (this->Settings.AutoClippingRange)
  {
    this->View->ResetCameraClippingRange(bounds);
  }
  return applied;
}

void ViewerScene::ResetPlanes()
{
  if (!this->Volume.Image)
  {
    return;
  }
  double bounds[6];
  this->OurVolume->GetBounds(bounds);
  const double center[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  // The wedge opens towards the camera: each normal points away from it.
  const double* eye = this->View->GetActiveCamera()->GetPosition();
  const double sx = eye[0] >= center[0] ? 1.0 : -1.0;
  const double sy = eye[1] >= center[1] ? 1.0 : -1.0;
  const double normals[2][3] = { { -sx, 0.0, 0.0 }, { 0.0, -sy, 0.0 } };
  for (int i = 0; i < 2; ++i)
  {
    ViewerPlane& plane = this->Settings.Planes[i];
    std::copy(center, center + 3, plane.Origin);
    std::copy(normals[i], normals[i] + 3, plane.Normal);
    this->PlaneReps[i]->PlaceWidget(bounds);
    this->PlaneReps[i]->SetOrigin(plane.Origin);
    this->PlaneReps[i]->SetNormal(plane.Normal);
    this->Planes[i]->SetOrigin(plane.Origin);
    this->Planes[i]->SetNormal(plane.Normal);
    this->Applied.Planes[i] = plane;
  }
}

bool ViewerScene::GetPlaneHandle(int index, const std::string& part, double xy[2])
{
  if (index < 0 || index > 1 || (part != "origin" && part != "surface"))
  {
    return false;
  }
  double point[3];
  this->PlaneReps[index]->GetOrigin(point);
  if (part == "surface")
  {
    // A point of the plane away from the sphere and the arrow: a quarter of the box's size
    // from the origin, along a direction in the plane.
    double normal[3];
    this->PlaneReps[index]->GetNormal(normal);
    double axis[3] = { 0.0, 0.0, 1.0 };
    if (std::abs(normal[2]) > 0.9)
    {
      axis[1] = 1.0;
      axis[2] = 0.0;
    }
    double u[3] = { normal[1] * axis[2] - normal[2] * axis[1],
      normal[2] * axis[0] - normal[0] * axis[2],
      normal[0] * axis[1] - normal[1] * axis[0] };
    const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double size = this->SceneSize();
    for (int i = 0; i < 3; ++i)
    {
      point[i] += 0.25 * size * u[i] / length;
    }
  }
  this->View->SetWorldPoint(point[0], point[1], point[2], 1.0);
  this->View->WorldToDisplay();
  const double* display = this->View->GetDisplayPoint();
  const int* size = this->Window->GetSize();
  xy[0] = display[0];
  xy[1] = size[1] - 1 - display[1];
  return true;
}

void ViewerScene::Apply(std::string& error)
{
  const bool all = !this->AppliedOnce;
  this->ApplyTransform(all);
  this->ApplySampling();
  this->ApplyBlend();
  this->ApplyCropping();
  this->ApplyClassification(all, error);
  this->ApplyClipping(all);
  this->Style->SetAutoAdjustCameraClippingRange(this->Settings.AutoClippingRange ? 1 : 0);
  this->Applied = this->Settings;
  this->AppliedOnce = true;
}

void ViewerScene::ApplyFrameBudget(double panelSeconds)
{
  // vtkRenderWindow::SetDesiredUpdateRate(r) gives each of its renderers 1 / (r n); here the
  // views get the frame less what the panel takes (its last panel-only frame, at most half
  // the frame), as a VTK program's one renderer gets 1 / r, shared by its visible props.
  const double rate = this->Window ? this->Window->GetDesiredUpdateRate() : 0.0;
  if (this->Settings.FrameBudget && rate > 0.0)
  {
    const double frame = 1.0 / rate;
    const double views = frame - std::min(std::max(panelSeconds, 0.0), 0.5 * frame);
    this->View->SetAllocatedRenderTime(views);
    this->Right->SetAllocatedRenderTime(views);
  }
}

void ViewerScene::ApplyTransform(bool all)
{
  ViewerSettings& s = this->Settings; // vtkProp3D's setters take non-const arrays
  const ViewerSettings& a = this->Applied;
  if (all || !Same3(s.Translate, a.Translate) || !Same3(s.Rotate, a.Rotate) ||
    !Same3(s.Scale, a.Scale))
  {
    for (vtkVolume* volume :
      { this->OurVolume.Get(), this->VtkVolume.Get(), this->VtkVolumeRight.Get() })
    {
      volume->SetOrigin(this->Volume.Center);
      volume->SetPosition(s.Translate);
      volume->SetOrientation(s.Rotate);
      volume->SetScale(s.Scale);
    }
  }
}

void ViewerScene::ApplySampling()
{
  // Sampling, jitter, shading, compositing (setters only mark a change when there is one).
  const ViewerSettings& s = this->Settings;
  // The frame budget: VTK's AutoAdjustSampleDistances on both (the step from the spacing, the
  // reduction factor from the time the renderer gives the volume), and the interactor's
  // DesiredUpdateRate, which the style hands to the window while the mouse drags.
  this->OurMapper->SetAutoAdjustSampleDistances(s.FrameBudget);
  this->VtkMapper->SetAutoAdjustSampleDistances(s.FrameBudget);
  this->OurMapper->SetContinuousReductionFactor(s.ContinuousReduction);
  if (this->Interactor && s.UpdateRate > 0.0)
  {
    this->Interactor->SetDesiredUpdateRate(s.UpdateRate);
  }
  this->OurMapper->SetSampleDistance(s.SampleDistance);
  this->VtkMapper->SetSampleDistance(static_cast<float>(s.SampleDistance));
  this->OurMapper->SetProgressiveRefinement(s.Refine);
  this->OurMapper->SetProgressiveFrames(std::max(1, s.RefineFrames));
  this->OurMapper->SetProgressiveHalvings(s.RefineHalvings);
  this->OurMapper->SetMaximumNumberOfSamples(s.MaxSamples);
  this->OurMapper->SetUseJittering(s.Jitter);
  this->VtkMapper->SetUseJittering(s.Jitter);
  this->OurMapper->SetJitterNoise(s.Noise);
  this->OurMapper->SetGradientStep(s.GradientStepInVoxels);
  this->OurMapper->SetCompositing(s.FirstOrder ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                               : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  this->OurMapper->SetEmptySpaceSkipping(s.EmptySpaceSkipping);
  this->OurMapper->SetPreIntegration(s.PreIntegration);
  this->OurMapper->SetIsoSurfaceRefinementSteps(s.RefinementSteps);

  this->OurMapper->SetIsoSurfaceModel(s.LabIsoSurface ? vtkRayMarchVolumeMapper::LAB_ISOSURFACE
                                                      : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
}

void ViewerScene::ApplyBlend()
{
  // The blend mode on both mappers; the threshold is the isosurface's one value and the
  // average's range, both given as fractions of the data's range, in the data's units.
  static_assert(static_cast<int>(ViewerBlend::IsoSurface) == vtkVolumeMapper::ISOSURFACE_BLEND &&
      static_cast<int>(ViewerBlend::Additive) == vtkVolumeMapper::ADDITIVE_BLEND,
    "ViewerBlend holds vtkVolumeMapper's blend modes");
  const ViewerSettings& s = this->Settings;
  const double* range = this->Volume.Range;
  auto scalar = [range](double fraction) { return range[0] + fraction * (range[1] - range[0]); };
  const double average[2] = { scalar(s.AverageRange[0]), scalar(s.AverageRange[1]) };
  for (vtkVolumeMapper* mapper :
    std::initializer_list<vtkVolumeMapper*>{ this->OurMapper.Get(), this->VtkMapper.Get() })
  {
    mapper->SetBlendMode(static_cast<int>(s.Blend));
    mapper->SetAverageIPScalarRange(average[0], average[1]);
  }
  const double iso = scalar(s.ThresholdValue);
  vtkContourValues* isoValues = this->Property->GetIsoSurfaceValues();
  if (isoValues->GetNumberOfContours() != 1 || isoValues->GetValue(0) != iso)
  {
    isoValues->SetNumberOfContours(1);
    isoValues->SetValue(0, iso);
  }
}

int ViewerScene::CropRegionFlags(ViewerCropFlags preset)
{
  const int flags[] = { VTK_CROP_SUBVOLUME,
    VTK_CROP_FENCE,
    VTK_CROP_INVERTED_FENCE,
    VTK_CROP_CROSS,
    VTK_CROP_INVERTED_CROSS };
  return flags[static_cast<int>(preset)];
}

void ViewerScene::ApplyCropping()
{
  // vtkVolumeMapper's cropping on both mappers: the planes in the data's coordinates (the
  // input's bounds, before the vtkVolume's transform), from the settings' fractions.
  const ViewerSettings& s = this->Settings;
  double planes[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  if (this->Volume.Image)
  {
    double bounds[6];
    this->Volume.Image->GetBounds(bounds);
    for (int i = 0; i < 6; ++i)
    {
      const int axis = i / 2;
      planes[i] = bounds[2 * axis] + s.CropPlanes[i] * (bounds[2 * axis + 1] - bounds[2 * axis]);
    }
  }
  for (vtkVolumeMapper* mapper :
    std::initializer_list<vtkVolumeMapper*>{ this->OurMapper.Get(), this->VtkMapper.Get() })
  {
    mapper->SetCropping(s.Cropping ? 1 : 0);
    mapper->SetCroppingRegionPlanes(planes);
    mapper->SetCroppingRegionFlags(CropRegionFlags(s.CropFlags));
  }
}

void ViewerScene::ApplyClassification(bool all, std::string& error)
{
  // Classification: our table or grayscale; the property for VTK's mapper (and ours in TF).
  const ViewerSettings& s = this->Settings;
  const ViewerSettings& a = this->Applied;
  const double* range = this->Volume.Range;
  if (this->Volume.Image &&
    (all || s.TransferFunction != a.TransferFunction || s.Preset != a.Preset))
  {
    if (!s.TransferFunction)
    {
      this->OurMapper->SetClassification(vtkRayMarchVolumeMapper::GRAYSCALE);
      ApplyTransferFunctionPreset("grayscale-ramp", range, this->Property, error);
    }
    else if (s.Preset == TissuePreset::LabTissue)
    {
      this->OurMapper->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
      this->OurMapper->SetClassification(vtkRayMarchVolumeMapper::LOOKUP_TABLE);
      vtkRayMarchTissuePreset::ApplyToProperty(this->Property, range);
    }
    else
    {
      this->OurMapper->SetClassification(vtkRayMarchVolumeMapper::TRANSFER_FUNCTION);
      ApplyTransferFunctionPreset(
        s.Preset == TissuePreset::Grayscale ? "grayscale-ramp" : "ct-bone-skin",
        range,
        this->Property,
        error);
    }
  }
  this->Property->SetShade(s.Shade ? 1 : 0);
}

void ViewerScene::ApplyClipping(bool all)
{
  // Clipping: the planes, the mappers' plane lists, the widgets.
  ViewerSettings& s = this->Settings;
  const ViewerSettings& a = this->Applied;
  const bool image = this->Volume.Image != nullptr;
  for (int i = 0; i < 2; ++i)
  {
    ViewerPlane& plane = s.Planes[i];
    const double length = std::sqrt(plane.Normal[0] * plane.Normal[0] +
      plane.Normal[1] * plane.Normal[1] + plane.Normal[2] * plane.Normal[2]);
    if (!(length > 1e-9) || !std::isfinite(length))
    {
      std::copy(a.Planes[i].Normal, a.Planes[i].Normal + 3, plane.Normal);
    }
    if (all || !Same3(plane.Origin, a.Planes[i].Origin) || !Same3(plane.Normal, a.Planes[i].Normal))
    {
      // The widget keeps its origin inside the volume's box: the plane goes where it is.
      this->PlaneReps[i]->SetOrigin(plane.Origin);
      this->PlaneReps[i]->SetNormal(plane.Normal);
      this->PlaneReps[i]->GetOrigin(plane.Origin);
      this->PlaneReps[i]->GetNormal(plane.Normal);
    }
    this->Planes[i]->SetOrigin(plane.Origin);
    this->Planes[i]->SetNormal(plane.Normal);
  }
  // The wedge is made of both planes; VTK's planes of the enabled ones.
  bool wanted[2] = { false, false };
  bool appliedWanted[2] = { false, false };
  for (int i = 0; i < 2; ++i)
  {
    wanted[i] = s.Clipping && image && (s.Wedge || s.Planes[i].Enabled);
    appliedWanted[i] = a.Clipping && image && (a.Wedge || a.Planes[i].Enabled);
  }
  if (all || wanted[0] != appliedWanted[0] || wanted[1] != appliedWanted[1])
  {
    for (vtkVolumeMapper* mapper :
      std::initializer_list<vtkVolumeMapper*>{ this->OurMapper.Get(), this->VtkMapper.Get() })
    {
      mapper->RemoveAllClippingPlanes();
      for (int i = 0; i < 2; ++i)
      {
        if (wanted[i])
        {
          mapper->AddClippingPlane(this->Planes[i]);
        }
      }
    }
  }
  this->OurMapper->SetClipMode(
    s.Wedge ? vtkRayMarchVolumeMapper::CLIP_WEDGE : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  this->OurMapper->SetVTKCompatible(s.VtkCompatible);
  for (int i = 0; i < 2; ++i)
  {
    const bool show = wanted[i] && s.Planes[i].ShowWidget && s.Mode != MapperMode::Difference;
    if ((this->PlaneWidgets[i]->GetEnabled() != 0) != show)
    {
      this->PlaneWidgets[i]->SetEnabled(show ? 1 : 0);
    }
  }

  // The selected plane shows its (faint) polygon, which a left drag pushes along the normal;
  // the others only their edges, arrow and sphere, so that a click on the volume turns the
  // camera.
  for (int i = 0; i < 2; ++i)
  {
    const bool drawPlane = static_cast<int>(s.Entity) == 2 + i;
    if ((this->PlaneReps[i]->GetDrawPlane() != 0) != drawPlane)
    {
      this->PlaneReps[i]->SetDrawPlane(drawPlane);
    }
  }
}
