#include "ViewerApp.h"

#include "ViewerLoader.h"
#include "ViewerScript.h"

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchTissuePreset.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace
{

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool Same3(const double a[3], const double b[3])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/** Copy the colour of one framebuffer into another (same size, no scissor). */
void BlitColor(vtkOpenGLState* state,
  vtkOpenGLFramebufferObject* from,
  vtkOpenGLFramebufferObject* to,
  int width,
  int height)
{
  state->PushFramebufferBindings();
  from->Bind(GL_READ_FRAMEBUFFER);
  from->ActivateReadBuffer(0);
  to->Bind(GL_DRAW_FRAMEBUFFER);
  to->ActivateDrawBuffer(0);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglBlitFramebuffer(
    0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();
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

} // namespace

ViewerApp::ViewerApp()
{
  this->CreateScene();
}

ViewerApp::~ViewerApp()
{
  if (this->ErrorTag != 0)
  {
    vtkOutputWindow::GetInstance()->RemoveObserver(this->ErrorTag);
  }
  this->Ui.Shutdown();
  if (this->Cache)
  {
    this->Cache->ReleaseGraphicsResources(this->Window);
    this->Cache = nullptr;
  }
  for (auto& widget : this->PlaneWidgets)
  {
    widget->SetEnabled(0);
  }
}

vtkRenderWindowInteractor* ViewerApp::GetInteractor()
{
  return this->Interactor;
}

vtkRenderWindow* ViewerApp::GetWindow()
{
  return this->Window;
}

void ViewerApp::CreateScene()
{
  this->Window->SetMultiSamples(0); // the panel's frame cache blits the render framebuffer
  this->Window->SetNumberOfLayers(2);
  this->Window->SetWindowName("raymarch-viewer");
  for (vtkRenderer* renderer : { this->Left.Get(), this->Right.Get(), this->Heat.Get() })
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    renderer->SetLayer(0);
    this->Window->AddRenderer(renderer);
  }
  this->Overlay->SetLayer(1);
  this->Overlay->SetInteractive(0);
  this->Heat->SetInteractive(0);
  this->Window->AddRenderer(this->Overlay);
  this->Right->SetActiveCamera(this->Left->GetActiveCamera());

  this->Interactor->SetRenderWindow(this->Window);
  this->Interactor->SetInteractorStyle(this->Style);
  this->Interactor->EnableRenderOff(); // every frame goes through RenderFrame
  vtkNew<vtkCallbackCommand> onRender;
  onRender->SetCallback(&ViewerApp::OnRenderEvent);
  onRender->SetClientData(this);
  this->Interactor->AddObserver(vtkCommand::RenderEvent, onRender);

  vtkNew<vtkCallbackCommand> onOverlayStart;
  onOverlayStart->SetCallback(&ViewerApp::OnOverlayStartEvent);
  onOverlayStart->SetClientData(this);
  this->Overlay->AddObserver(vtkCommand::StartEvent, onOverlayStart);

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
  this->Left->AddVolume(this->OurVolume);
  this->Left->AddVolume(this->VtkVolume);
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
    rep->DrawPlaneOff(); // on only while the plane is the selected entity (ApplySettings)
    rep->GetPlaneProperty()->SetOpacity(0.12);
    rep->GetSelectedPlaneProperty()->SetOpacity(0.25);
    rep->DrawOutlineOff();
    rep->OutlineTranslationOff();
    rep->ScaleEnabledOff();
    rep->OutsideBoundsOff();
    rep->SetEdgeColor(colors[i][0], colors[i][1], colors[i][2]);
    rep->GetNormalProperty()->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    vtkImplicitPlaneWidget2* widget = this->PlaneWidgets[i];
    widget->SetInteractor(this->Interactor);
    widget->SetRepresentation(rep);
    widget->SetDefaultRenderer(this->Left);
    widget->SetCurrentRenderer(this->Left);
    vtkNew<vtkCallbackCommand> onWidget;
    onWidget->SetCallback(&ViewerApp::OnWidgetEvent);
    onWidget->SetClientData(this);
    widget->AddObserver(vtkCommand::InteractionEvent, onWidget);
    widget->AddObserver(vtkCommand::EndInteractionEvent, onWidget);
  }
}

void ViewerApp::OnRenderEvent(vtkObject*, unsigned long, void* clientData, void*)
{
  // The style, a widget or an expose asked for a frame: the scene may have changed in ways
  // no MTime shows (a widget's highlight), so draw it.
  static_cast<ViewerApp*>(clientData)->RenderFrame(FrameKind::Full);
}

void ViewerApp::OnVtkError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  // "ERROR: In file.cxx, line N\nvtkClass (0x...): message": keep the message, on one line.
  auto* self = static_cast<ViewerApp*>(clientData);
  std::istringstream lines(callData ? static_cast<const char*>(callData) : "unknown error");
  std::string line;
  std::string message;
  while (std::getline(lines, line))
  {
    if (line.find_first_not_of(" \t\r") != std::string::npos && line.rfind("ERROR: In ", 0) != 0)
    {
      const auto colon = line.find("): ");
      message += (message.empty() ? "" : " ") +
        (line.rfind("vtk", 0) == 0 && colon != std::string::npos ? line.substr(colon + 3) : line);
    }
  }
  self->Status = "VTK: " + (message.empty() ? std::string("unknown error") : message);
  self->StatusIsError = true;
  self->ErrorArrived = true;
}

void ViewerApp::OnOverlayStartEvent(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<ViewerApp*>(clientData)->OnOverlayStart();
}

void ViewerApp::OnWidgetEvent(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<ViewerApp*>(clientData);
  for (int i = 0; i < 2; ++i)
  {
    if (caller == self->PlaneWidgets[i].Get())
    {
      self->OnPlaneInteraction(i);
    }
  }
}

void ViewerApp::OnPlaneInteraction(int index)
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

void ViewerApp::SetStatus(const std::string& status, bool error)
{
  this->Status = status;
  this->StatusIsError = error;
  if (error)
  {
    std::cerr << "raymarch-viewer: " << status << "\n";
  }
}

std::array<int, 4> ViewerApp::GetViewRect() const
{
  const int* size = this->Window->GetSize();
  const int x = std::min(PanelWidth, std::max(0, size[0] - 1));
  return { x, 0, std::max(1, size[0] - x), std::max(1, size[1]) };
}

void ViewerApp::ApplyLayout(bool forCapture)
{
  const int* size = this->Window->GetSize();
  const double x0 = size[0] > 0 ? static_cast<double>(GetViewRect()[0]) / size[0] : 0.0;
  const double xm = 0.5 * (x0 + 1.0);
  const MapperMode mode = this->Settings.Mode;
  const bool side = mode == MapperMode::SideBySide;
  this->Left->SetViewport(x0, 0.0, side ? xm : 1.0, 1.0);
  this->Right->SetViewport(side ? xm : 0.0, 0.0, 1.0, side ? 1.0 : 0.0);
  this->Heat->SetViewport(x0, 0.0, 1.0, 1.0);
  this->Right->SetInteractive(side ? 1 : 0);
  if (forCapture)
  {
    return;
  }
  this->Left->SetDraw(mode != MapperMode::Difference);
  this->Right->SetDraw(side);
  this->Heat->SetDraw(mode == MapperMode::Difference && this->Image);
  const bool any = this->Image != nullptr; // a mapper without input only reports errors
  this->OurVolume->SetVisibility(any && mode != MapperMode::Vtk);
  this->VtkVolume->SetVisibility(any && mode == MapperMode::Vtk);
  this->VtkVolumeRight->SetVisibility(any && side);
}

unsigned long long ViewerApp::SceneToken()
{
  // What the scene image depends on: the objects' MTimes, the layout, the window's size.
  vtkMTimeType t = 0;
  for (vtkObject* object : std::initializer_list<vtkObject*>{ this->Left->GetActiveCamera(),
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
  if (this->Image)
  {
    t = std::max(t, this->Image->GetMTime());
  }
  const int* size = this->Window->GetSize();
  unsigned long long token = static_cast<unsigned long long>(t);
  token = token * 31 + static_cast<unsigned long long>(this->Settings.Mode);
  token = token * 8191 + static_cast<unsigned long long>(size[0]);
  token = token * 8191 + static_cast<unsigned long long>(size[1]);
  token = token * 4 + static_cast<unsigned long long>(this->PlaneWidgets[0]->GetEnabled() != 0) +
    2 * static_cast<unsigned long long>(this->PlaneWidgets[1]->GetEnabled() != 0);
  token = token * 2 + (this->Image ? 1 : 0);
  return token;
}

void ViewerApp::OnOverlayStart()
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  vtkOpenGLFramebufferObject* target = gl ? gl->GetRenderFramebuffer() : nullptr;
  if (!target)
  {
    return;
  }
  vtkOpenGLState* state = gl->GetState();
  const int* size = this->Window->GetSize();
  if (this->PanelOnlyFrame)
  {
    if (this->CacheValid && this->CacheSize[0] == size[0] && this->CacheSize[1] == size[1])
    {
      BlitColor(state, this->Cache, target, size[0], size[1]);
    }
    else
    {
      vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
      state->vtkglDisable(GL_SCISSOR_TEST);
      vtkOpenGLState::ScopedglClearColor clear(state);
      state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
      state->vtkglClear(GL_COLOR_BUFFER_BIT);
    }
    return;
  }
  if (!this->Cache || this->CacheSize[0] != size[0] || this->CacheSize[1] != size[1])
  {
    if (this->Cache)
    {
      this->Cache->ReleaseGraphicsResources(this->Window);
    }
    this->Cache = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Cache->SetContext(gl);
    state->PushFramebufferBindings();
    this->Cache->PopulateFramebuffer(size[0], size[1], true, 1, VTK_UNSIGNED_CHAR, false, 0, 0);
    state->PopFramebufferBindings();
    this->CacheSize[0] = size[0];
    this->CacheSize[1] = size[1];
  }
  {
    // No renderer covers the panel's strip: clear it, or the last panel would show through.
    vtkOpenGLState::ScopedglScissor scissorBox(state);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglClearColor clear(state);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(0, 0, this->GetViewRect()[0], size[1]);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  BlitColor(state, target, this->Cache, size[0], size[1]);
  this->CacheValid = true;
}

void ViewerApp::RenderFrame(FrameKind kind)
{
  if (this->InFrame || !this->Ui.IsReady())
  {
    return;
  }
  this->InFrame = true;
  this->Ui.Frame(); // the panel's widgets: may change the settings
  this->ApplySettings();
  this->ApplyLayout(false);

  const int* size = this->Window->GetSize();
  const bool cacheFits =
    this->CacheValid && this->CacheSize[0] == size[0] && this->CacheSize[1] == size[1];
  const bool scene = kind == FrameKind::Full ||
    (kind == FrameKind::Auto && (!cacheFits || this->SceneToken() != this->LastToken));

  // One window render; the frame time counts from `start` (before the difference's renders).
  auto draw = [this](bool sceneToo, double start)
  {
    this->PanelOnlyFrame = !sceneToo;
    const bool drawLeft = this->Left->GetDraw() != 0;
    const bool drawRight = this->Right->GetDraw() != 0;
    const bool drawHeat = this->Heat->GetDraw() != 0;
    if (!sceneToo)
    {
      this->Left->SetDraw(0);
      this->Right->SetDraw(0);
      this->Heat->SetDraw(0);
    }
    const double panelStart = Now();
    this->Window->Render();
    this->Window->MakeCurrent();
    glFinish(); // the frame time includes the GPU's work
    if (sceneToo)
    {
      this->FrameMs = 1000.0 * (Now() - start);
    }
    else
    {
      this->PanelMs = 1000.0 * (Now() - panelStart);
    }
    this->Left->SetDraw(drawLeft);
    this->Right->SetDraw(drawRight);
    this->Heat->SetDraw(drawHeat);
    this->PanelOnlyFrame = false;
    (sceneToo ? this->FullFrames : this->PanelFrames)++;
  };

  if (scene && this->Image)
  {
    // The first frame of a mapper on a new volume uploads it: say so first.
    const MapperMode mode = this->Settings.Mode;
    const bool needOurs = mode != MapperMode::Vtk && !this->UploadedOurs;
    const bool needVtk = mode != MapperMode::Ours && !this->UploadedVtk;
    if (needOurs || needVtk)
    {
      this->LoadStage = std::string("uploading the volume to ") +
        (needOurs && needVtk
            ? "both mappers"
            : (needOurs ? "vtkRayMarchVolumeMapper" : "vtkGPUVolumeRayCastMapper")) +
        " (first frame)";
      this->Progress = 1.0;
      this->Ui.Frame();
      draw(false, Now());
      const double start = Now();
      if (mode == MapperMode::Difference)
      {
        this->ComputeDifference();
      }
      draw(true, start);
      const double ms = this->FrameMs;
      this->UploadedOurs = this->UploadedOurs || needOurs;
      this->UploadedVtk = this->UploadedVtk || needVtk;
      std::ostringstream os;
      os << "uploaded to " << (needOurs && needVtk ? "both mappers" : (needOurs ? "ours" : "VTK's"))
         << ": first frame " << static_cast<int>(ms + 0.5) << " ms";
      this->Status = os.str();
      this->StatusIsError = false;
      this->LoadStage.clear();
      this->Progress = -1.0;
      this->LastToken = this->SceneToken();
      this->InFrame = false;
      this->RenderFrame(FrameKind::PanelOnly); // the panel with the new status
      return;
    }
  }

  const double start = Now();
  if (scene && this->Image && this->Settings.Mode == MapperMode::Difference)
  {
    this->ComputeDifference();
  }
  draw(scene, start);
  if (scene)
  {
    this->LastToken = this->SceneToken();
  }
  this->InFrame = false;

  if (this->ErrorArrived)
  {
    this->ErrorArrived = false; // VTK reported an error while drawing: show it now
    this->RenderFrame(FrameKind::PanelOnly);
  }
  if (this->OpenRequested)
  {
    this->OpenRequested = false;
    this->Open(this->PathBuffer);
  }
}

vtkSmartPointer<vtkImageData> ViewerApp::ReadView()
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

vtkSmartPointer<vtkImageData> ViewerApp::Capture()
{
  const int* size = this->Window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels, 0);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size[0], size[1], 1);
  pixels->SetNumberOfComponents(3);
  image->GetPointData()->SetScalars(pixels);
  return image;
}

void ViewerApp::ComputeDifference()
{
  // Both mappers in the same view, one after the other, into the back buffer only.
  const vtkTypeBool swap = this->Window->GetSwapBuffers();
  this->Window->SetSwapBuffers(0);
  this->ApplyLayout(true);
  this->Overlay->SetDraw(0);
  this->Heat->SetDraw(0);
  this->Right->SetDraw(0);
  this->Left->SetDraw(1);
  vtkSmartPointer<vtkImageData> images[2];
  double* times[2] = { &this->OurMs, &this->VtkMs };
  for (int i = 0; i < 2; ++i)
  {
    this->OurVolume->SetVisibility(i == 0);
    this->VtkVolume->SetVisibility(i == 1);
    const double start = Now();
    this->Window->Render();
    this->Window->MakeCurrent();
    glFinish();
    *times[i] = 1000.0 * (Now() - start);
    images[i] = this->ReadView();
  }
  this->Window->SetSwapBuffers(swap);
  this->Overlay->SetDraw(1);
  this->ApplyLayout(false);

  this->Difference = vtkRayMarchImageMetrics::Compare(images[0], images[1]);
  vtkSmartPointer<vtkImageData> heat = vtkRayMarchImageMetrics::HeatMap(images[0], images[1], 8);
  if (heat)
  {
    this->HeatImage->DeepCopy(heat);
  }
}

double ViewerApp::SceneSize()
{
  if (!this->Image)
  {
    return 1.0;
  }
  double bounds[6];
  this->OurVolume->GetBounds(bounds);
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  return size > 0.0 && std::isfinite(size) ? size : 1.0;
}

void ViewerApp::ApplyCameraPreset(const std::string& name)
{
  if (!this->Image)
  {
    return;
  }
  double bounds[6];
  this->OurVolume->GetBounds(bounds);
  std::string error;
  if (!::ApplyCameraPreset(name, this->Left, bounds, error))
  {
    this->SetStatus(error, true);
  }
  if (this->AutoClippingRange)
  {
    this->Left->ResetCameraClippingRange(bounds);
  }
}

void ViewerApp::ResetPlanes()
{
  if (!this->Image)
  {
    return;
  }
  double bounds[6];
  this->OurVolume->GetBounds(bounds);
  const double center[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  // The wedge opens towards the camera: each normal points away from it.
  const double* eye = this->Left->GetActiveCamera()->GetPosition();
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

void ViewerApp::SetVolume(vtkImageData* image, const std::string& label, const std::string& path)
{
  this->Image = image;
  this->VolumeLabel = label;
  this->VolumePath = path;
  this->OurMapper->SetInputData(image);
  this->VtkMapper->SetInputData(image);
  this->UploadedOurs = false;
  this->UploadedVtk = false;

  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->GetRange(this->Range, 0);
  double bounds[6];
  image->GetBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    this->Center[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
  std::ostringstream info;
  info << dims[0] << "x" << dims[1] << "x" << dims[2] << " " << scalars->GetDataTypeAsString()
       << " [" << this->Range[0] << ", " << this->Range[1] << "]";
  this->VolumeInfo = info.str();

  // The settings a new volume starts with (the panel's choices of mode and material stay).
  ViewerSettings& s = this->Settings;
  const double smallest =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  s.Step = smallest > 0.0 && std::isfinite(smallest) ? 0.5 * smallest : 1.0;
  s.ThresholdValue = ScalarRangeLooksLikeHounsfield(this->Range) && this->Range[1] > this->Range[0]
    ? (300.0 - this->Range[0]) / (this->Range[1] - this->Range[0]) // bone
    : 0.5;
  for (int i = 0; i < 3; ++i)
  {
    s.Translate[i] = 0.0;
    s.Rotate[i] = 0.0;
    s.Scale[i] = 1.0;
  }
  this->AppliedOnce = false;
  this->ApplySettings();
  this->ApplyCameraPreset(this->CameraPreset.empty() ? "oblique" : this->CameraPreset);
  this->ResetPlanes();
  this->ApplySettings();
}

void ViewerApp::ApplySettings()
{
  ViewerSettings& s = this->Settings;
  const ViewerSettings& a = this->Applied;
  const bool all = !this->AppliedOnce;

  if (all || !Same3(s.Translate, a.Translate) || !Same3(s.Rotate, a.Rotate) ||
    !Same3(s.Scale, a.Scale))
  {
    for (vtkVolume* volume :
      { this->OurVolume.Get(), this->VtkVolume.Get(), this->VtkVolumeRight.Get() })
    {
      volume->SetOrigin(this->Center);
      volume->SetPosition(s.Translate);
      volume->SetOrientation(s.Rotate);
      volume->SetScale(s.Scale);
    }
  }

  // Sampling, jitter, shading, compositing (setters only mark a change when there is one).
  this->OurMapper->SetSampleDistance(s.Step);
  this->VtkMapper->SetSampleDistance(static_cast<float>(s.Step));
  this->OurMapper->SetMaximumNumberOfSamples(s.MaxSamples);
  this->OurMapper->SetUseJittering(s.Jitter);
  this->VtkMapper->SetUseJittering(s.Jitter);
  this->OurMapper->SetJitterNoise(s.Noise);
  this->OurMapper->SetGradientStep(s.GradientStep);
  this->OurMapper->SetCompositing(s.FirstOrder ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                               : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  this->OurMapper->SetEmptySpaceSkipping(s.EmptySpaceSkipping);
  this->OurMapper->SetPreIntegration(s.PreIntegration);
  this->OurMapper->SetIsoSurfaceRefinementSteps(s.RefinementSteps);

  // Threshold: the isosurface blend at one value, in the data's units.
  const int blend =
    s.Threshold ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND;
  this->OurMapper->SetBlendMode(blend);
  this->VtkMapper->SetBlendMode(blend);
  this->OurMapper->SetIsoSurfaceModel(s.LabIsoSurface ? vtkRayMarchVolumeMapper::LAB_ISOSURFACE
                                                      : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
  const double iso = this->Range[0] + s.ThresholdValue * (this->Range[1] - this->Range[0]);
  vtkContourValues* isoValues = this->Property->GetIsoSurfaceValues();
  if (isoValues->GetNumberOfContours() != 1 || isoValues->GetValue(0) != iso)
  {
    isoValues->SetNumberOfContours(1);
    isoValues->SetValue(0, iso);
  }

  // Classification: our table or grayscale; the property for VTK's mapper (and ours in TF).
  if (this->Image && (all || s.TransferFunction != a.TransferFunction || s.Preset != a.Preset))
  {
    std::string error;
    if (!s.TransferFunction)
    {
      this->OurMapper->SetClassification(vtkRayMarchVolumeMapper::GRAYSCALE);
      ApplyTransferFunctionPreset("grayscale-ramp", this->Range, this->Property, error);
    }
    else if (s.Preset == TissuePreset::LabTissue)
    {
      this->OurMapper->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
      this->OurMapper->SetClassification(vtkRayMarchVolumeMapper::LOOKUP_TABLE);
      vtkRayMarchTissuePreset::ApplyToProperty(this->Property, this->Range);
    }
    else
    {
      this->OurMapper->SetClassification(vtkRayMarchVolumeMapper::TRANSFER_FUNCTION);
      ApplyTransferFunctionPreset(
        s.Preset == TissuePreset::Grayscale ? "grayscale-ramp" : "ct-bone-skin",
        this->Range,
        this->Property,
        error);
    }
    if (!error.empty())
    {
      this->SetStatus(error, true);
    }
  }
  this->Property->SetShade(s.Shade ? 1 : 0);

  // Clipping: the planes, the mappers' plane lists, the widgets.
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
  const bool wedge = s.Wedge;
  bool wanted[2] = { false, false };
  for (int i = 0; i < 2; ++i)
  {
    // The wedge is made of both planes; VTK's planes of the enabled ones.
    wanted[i] = s.Clipping && this->Image && (wedge || s.Planes[i].Enabled);
  }
  bool appliedWanted[2] = { false, false };
  for (int i = 0; i < 2; ++i)
  {
    appliedWanted[i] = a.Clipping && this->Image && (a.Wedge || a.Planes[i].Enabled);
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
    wedge ? vtkRayMarchVolumeMapper::CLIP_WEDGE : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  this->OurMapper->SetVTKCompatibleClipping(s.VtkCompatibleClipping);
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
    const bool drawPlane = this->Entity == 2 + i;
    if ((this->PlaneReps[i]->GetDrawPlane() != 0) != drawPlane)
    {
      this->PlaneReps[i]->SetDrawPlane(drawPlane);
    }
  }

  this->Style->SetAutoAdjustCameraClippingRange(this->AutoClippingRange ? 1 : 0);
  this->Applied = s;
  this->AppliedOnce = true;
}

bool ViewerApp::Open(const std::string& rawPath)
{
  std::string path = rawPath;
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back())))
  {
    path.pop_back();
  }
  path.erase(0, std::min(path.size(), path.find_first_not_of(" \t")));
  if (path.empty())
  {
    this->SetStatus("type the path of a volume first (" +
        std::string(".nii, .nii.gz, .mha, .mhd, .vti, .nrrd, .nhdr, .dcm or a DICOM folder") + ")",
      true);
    this->RenderFrame(FrameKind::PanelOnly);
    return false;
  }

  this->Status.clear();
  this->StatusIsError = false;
  this->Progress = 0.0;
  this->ProgressKnown = true;
  this->LoadStage = "opening " + path;
  double lastFrame = -1.0;
  this->RenderFrame(FrameKind::PanelOnly);
  ViewerLoadResult result = LoadVolume(path,
    [this, &lastFrame](double progress, const std::string& stage)
    {
      this->Progress = progress;
      this->LoadStage = stage;
      // A frame at most every 50 ms: the panel's bar, over the last scene image.
      const double now = Now();
      if (lastFrame < 0.0 || now - lastFrame > 0.05 || progress >= 1.0)
      {
        lastFrame = now;
        this->RenderFrame(FrameKind::PanelOnly);
      }
    });
  this->ProgressEvents = result.ProgressEvents;
  this->ReaderReportsProgress = result.ReportsProgress;
  this->Progress = -1.0;
  this->LoadStage.clear();
  if (!result.Image)
  {
    this->SetStatus(result.Error, true);
    this->RenderFrame(FrameKind::PanelOnly);
    return false;
  }
  std::snprintf(this->PathBuffer, sizeof(this->PathBuffer), "%s", path.c_str());
  this->SetVolume(result.Image, fs::path(path).filename().string(), path);
  std::ostringstream os;
  os << "read in " << static_cast<int>(1000.0 * result.Seconds + 0.5) << " ms";
  this->Status = os.str();
  this->RenderFrame(FrameKind::Auto); // uploads (its status says so), then draws
  return true;
}

bool ViewerApp::SaveVolume(const std::string& path, std::string& error)
{
  if (!this->Image)
  {
    error = "no volume to save";
    return false;
  }
  const std::string name = Lower(path);
  int code = 0;
  if (EndsWith(name, ".vti"))
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(this->Image);
    code = writer->Write() ? 0 : 1;
  }
  else if (EndsWith(name, ".mhd") || EndsWith(name, ".mha"))
  {
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(this->Image);
    writer->SetCompression(false);
    writer->Write();
    code = writer->GetErrorCode();
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(this->Image);
    writer->Write();
    code = writer->GetErrorCode();
  }
  else
  {
    error = "save-volume: '" + path + "' must end with .vti, .mhd, .mha, .nii or .nii.gz";
    return false;
  }
  std::error_code ec;
  if (code != 0 || !fs::exists(path, ec))
  {
    error = "save-volume: writing '" + path + "' failed";
    return false;
  }
  return true;
}

bool ViewerApp::GetItemRect(const std::string& label, std::array<float, 4>& rect) const
{
  auto it = this->Items.find(label);
  if (it == this->Items.end())
  {
    return false;
  }
  rect = it->second;
  return true;
}

bool ViewerApp::GetPlaneHandle(int index, const std::string& part, double xy[2])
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
  this->Left->SetWorldPoint(point[0], point[1], point[2], 1.0);
  this->Left->WorldToDisplay();
  const double* display = this->Left->GetDisplayPoint();
  const int* size = this->Window->GetSize();
  xy[0] = display[0];
  xy[1] = size[1] - 1 - display[1];
  return true;
}

bool ViewerApp::GetState(const std::string& key, std::string& value)
{
  const ViewerSettings& s = this->Settings;
  vtkCamera* camera = this->Left->GetActiveCamera();
  std::ostringstream os;
  auto flag = [&os](bool on) { os << (on ? 1 : 0); };
  if (key == "mapper")
  {
    os << ModeName(s.Mode);
  }
  else if (key == "jitter")
  {
    flag(s.Jitter);
  }
  else if (key == "noise")
  {
    os << (s.Noise == vtkRayMarchVolumeMapper::WHITE_NOISE ? "white" : "blue");
  }
  else if (key == "threshold")
  {
    flag(s.Threshold);
  }
  else if (key == "threshold.value")
  {
    os << s.ThresholdValue;
  }
  else if (key == "iso.model")
  {
    os << (s.LabIsoSurface ? "lab" : "vtk");
  }
  else if (key == "step")
  {
    os << s.Step;
  }
  else if (key == "h")
  {
    os << s.GradientStep;
  }
  else if (key == "tf")
  {
    flag(s.TransferFunction);
  }
  else if (key == "preset")
  {
    os << PresetName(s.Preset);
  }
  else if (key == "shade")
  {
    flag(s.Shade);
  }
  else if (key == "skipping")
  {
    flag(s.EmptySpaceSkipping);
  }
  else if (key == "preintegration")
  {
    flag(s.PreIntegration);
  }
  else if (key == "refinement")
  {
    os << s.RefinementSteps;
  }
  else if (key == "shader.skipping" || key == "shader.preintegration")
  {
    // Whether our mapper's last fragment shader has the feature's code.
    const char* source = this->OurMapper->GetLastFragmentShaderSource();
    const std::string text = source ? source : "";
    flag(text.find(key == "shader.skipping"
             ? "uniform sampler3D in_occupancy"
             : "uniform sampler2D in_preIntegrated") != std::string::npos);
  }
  else if (key == "clipping")
  {
    flag(s.Clipping);
  }
  else if (key == "clip.mode")
  {
    os << (s.Wedge ? "wedge" : "planes");
  }
  else if (key == "clip.planes")
  {
    os << this->OurMapper->GetClippingPlanes()->GetNumberOfItems();
  }
  else if (key.rfind("plane", 0) == 0 && key.size() > 6 && (key[5] == '1' || key[5] == '2'))
  {
    const int i = key[5] - '1';
    const std::string field = key.substr(7);
    const ViewerPlane& plane = s.Planes[i];
    if (field == "origin")
    {
      os << Join3(plane.Origin);
    }
    else if (field == "origin.x" || field == "origin.y" || field == "origin.z")
    {
      os << plane.Origin[field.back() - 'x'];
    }
    else if (field == "normal")
    {
      os << Join3(plane.Normal);
    }
    else if (field == "offset") // where the plane cuts along its normal
    {
      os << plane.Origin[0] * plane.Normal[0] + plane.Origin[1] * plane.Normal[1] +
          plane.Origin[2] * plane.Normal[2];
    }
    else if (field == "enabled")
    {
      flag(plane.Enabled);
    }
    else if (field == "widget")
    {
      flag(this->PlaneWidgets[i]->GetEnabled() != 0);
    }
    else
    {
      return false;
    }
  }
  else if (key == "translate")
  {
    os << Join3(s.Translate);
  }
  else if (key == "rotate")
  {
    os << Join3(s.Rotate);
  }
  else if (key == "scale")
  {
    os << Join3(s.Scale);
  }
  else if (key == "camera.parallel")
  {
    flag(camera->GetParallelProjection() != 0);
  }
  else if (key == "camera.position")
  {
    os << Join3(camera->GetPosition());
  }
  else if (key == "camera.focal")
  {
    os << Join3(camera->GetFocalPoint());
  }
  else if (key == "camera.fov")
  {
    os << camera->GetViewAngle();
  }
  else if (key == "camera.near" || key == "camera.far")
  {
    os << camera->GetClippingRange()[key == "camera.near" ? 0 : 1];
  }
  else if (key == "camera.auto")
  {
    flag(this->AutoClippingRange);
  }
  else if (key == "volume.loaded")
  {
    flag(this->Image != nullptr);
  }
  else if (key == "volume.label")
  {
    os << this->VolumeLabel;
  }
  else if (key == "volume.path")
  {
    os << this->VolumePath;
  }
  else if (key == "volume.dims")
  {
    int dims[3] = { 0, 0, 0 };
    if (this->Image)
    {
      this->Image->GetDimensions(dims);
    }
    os << dims[0] << " " << dims[1] << " " << dims[2];
  }
  else if (key == "status")
  {
    os << this->Status;
  }
  else if (key == "status.error")
  {
    flag(this->StatusIsError);
  }
  else if (key == "progress.events")
  {
    os << this->ProgressEvents;
  }
  else if (key == "progress.reported")
  {
    flag(this->ReaderReportsProgress);
  }
  else if (key == "frames.full")
  {
    os << this->FullFrames;
  }
  else if (key == "frames.panel")
  {
    os << this->PanelFrames;
  }
  else if (key == "imgui.captured")
  {
    os << this->Ui.GetCapturedEventCount();
  }
  else if (key == "entity")
  {
    const char* names[] = { "volume", "camera", "plane1", "plane2" };
    os << names[this->Entity];
  }
  else if (key == "difference.psnr")
  {
    os << this->Difference.PSNR;
  }
  else if (key == "difference.max")
  {
    os << this->Difference.MaxDifference;
  }
  else if (key == "difference.within2")
  {
    os << this->Difference.Within2;
  }
  else if (key == "frame.ms")
  {
    os << this->FrameMs;
  }
  else if (key == "panel.ms")
  {
    os << this->PanelMs;
  }
  else if (key == "window.size")
  {
    os << this->Window->GetSize()[0] << " " << this->Window->GetSize()[1];
  }
  else if (key == "uploaded.ours")
  {
    flag(this->UploadedOurs);
  }
  else if (key == "uploaded.vtk")
  {
    flag(this->UploadedVtk);
  }
  else
  {
    return false;
  }
  value = os.str();
  return true;
}

std::string ViewerApp::DefaultVolume(const char* argv0, std::string& tried) const
{
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("RAYMARCH_VIEWER_DEFAULT_VOLUME"))
  {
    candidates.emplace_back(env); // only this one (tests)
  }
  else
  {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec && argv0)
    {
      exe = fs::absolute(argv0, ec);
    }
    if (!exe.empty())
    {
      // <build>/bin/raymarch-viewer -> <build>/Data/cranium/cranium.mhd
      candidates.push_back(
        (exe.parent_path().parent_path() / "Data" / "cranium" / "cranium.mhd").string());
    }
    candidates.emplace_back(RAYMARCH_VIEWER_BUILD_DEFAULT);
    candidates.emplace_back(RAYMARCH_VIEWER_SETUP_DEFAULT);
  }
  tried.clear();
  std::set<std::string> seen;
  for (const std::string& candidate : candidates)
  {
    const std::string normal = fs::path(candidate).lexically_normal().string();
    if (!seen.insert(normal).second)
    {
      continue;
    }
    std::error_code ec;
    if (fs::is_regular_file(normal, ec))
    {
      return normal;
    }
    tried += (tried.empty() ? "" : ", ") + normal;
  }
  return std::string();
}

namespace
{

/** VTK aborts the process when it cannot reach the X display: check first. */
bool CheckDisplay(vtkRenderWindow* window, std::string& error)
{
  if (!window->IsA("vtkXOpenGLRenderWindow"))
  {
    return true;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    error = "no X display (DISPLAY is not set): run it under 'xvfb-run -a'";
    return false;
  }
  const std::string name = display;
  if (name.size() > 1 && name[0] == ':')
  {
    const std::string number = name.substr(1, name.find('.') - 1);
    const bool digits = !number.empty() &&
      std::all_of(number.begin(), number.end(), [](unsigned char c) { return std::isdigit(c); });
    std::error_code ec;
    if (digits && !fs::exists("/tmp/.X11-unix/X" + number, ec))
    {
      error = "no X server for DISPLAY=" + name + ": start one or run it under 'xvfb-run -a'";
      return false;
    }
  }
  return true;
}

} // namespace

int ViewerApp::Run(const ViewerOptions& options)
{
  this->Scripted = !options.Script.empty() || !options.Screenshot.empty();
  this->CameraPreset = options.Camera;
  this->Window->SetSize(options.Width, options.Height);
  std::string error;
  if (!CheckDisplay(this->Window, error))
  {
    std::cerr << "raymarch-viewer: error: " << error << "\n";
    return 1;
  }
  // A VTK error while drawing (a volume too large for the GPU, ...) goes to the panel too.
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(&ViewerApp::OnVtkError);
  onError->SetClientData(this);
  this->ErrorTag = vtkOutputWindow::GetInstance()->AddObserver(vtkCommand::ErrorEvent, onError);

  this->Interactor->Initialize();
  this->Window->Render(); // the OpenGL context
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  if (!gl)
  {
    std::cerr << "raymarch-viewer: error: the render window is not an OpenGL window\n";
    return 1;
  }
  this->Ui.BuildUi = [this]() { this->BuildPanel(); };
  this->Ui.RequestRender = [this]() { this->RenderFrame(FrameKind::Auto); };
  this->Ui.Attach(this->Interactor, this->Overlay);
  if (!this->Ui.InitializeGraphics(gl, error))
  {
    std::cerr << "raymarch-viewer: error: " << error << "\n";
    return 1;
  }
  if (this->Scripted)
  {
    this->Ui.SetFixedDeltaTime(1.0 / 30.0);
  }

  // The volume: the phantom, the file, or the default CT.
  bool loaded = false;
  if (options.Phantom > 0)
  {
    vtkNew<vtkRayMarchPhantomSource> phantom;
    phantom->SetDimensions(options.Phantom, options.Phantom, options.Phantom);
    phantom->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(phantom->GetOutput());
    const std::string label = "phantom " + std::to_string(options.Phantom) + "^3";
    this->SetVolume(image, label, std::string());
    std::snprintf(this->PathBuffer, sizeof(this->PathBuffer), "%s", "");
    this->Status = "the analytic phantom (vtkRayMarchPhantomSource)";
    loaded = true;
  }
  else
  {
    std::string path = options.File;
    if (path.empty())
    {
      std::string tried;
      path = this->DefaultVolume(nullptr, tried);
      if (path.empty())
      {
        this->SetStatus("the default CT is missing (looked for " + tried + "): run ./setup.sh in " +
            RAYMARCH_VIEWER_SOURCE_DIR +
            " (it installs invesalius-examples and converts the cranium), or open a file",
          true);
      }
    }
    if (!path.empty())
    {
      std::snprintf(this->PathBuffer, sizeof(this->PathBuffer), "%s", path.c_str());
      loaded = this->Open(path);
    }
  }
  this->RenderFrame(FrameKind::Full);

  int status = 0;
  if (!options.Script.empty())
  {
    ViewerScript script(*this);
    status = script.RunFile(options.Script);
  }
  if (!options.Screenshot.empty())
  {
    this->RenderFrame(FrameKind::Auto);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(options.Screenshot.c_str());
    writer->SetInputData(this->Capture());
    writer->Write();
    if (writer->GetErrorCode() != 0)
    {
      std::cerr << "raymarch-viewer: error: cannot write '" << options.Screenshot << "'\n";
      status = 1;
    }
    else
    {
      std::cout << "screenshot: " << options.Screenshot << "\n";
    }
    if (!loaded && options.Script.empty())
    {
      status = 1; // a screenshot of nothing: the volume did not load
    }
  }
  if (!this->Scripted)
  {
    this->Interactor->Start();
  }
  return status;
}
