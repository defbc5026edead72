// ViewerApp's frame loop: RenderFrame, the first frame on a new volume (the upload), the
// frame cache at the overlay's StartEvent, and reading the window back.

#include "ViewerApp.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <sstream>

void ViewerApp::RenderFrame(FrameKind kind)
{
  if (this->InFrame || !this->Ui.IsReady())
  {
    return;
  }
  this->InFrame = true;
  this->Ui.Frame(); // the panel's widgets: may change the settings
  this->ApplySettings();
  this->Scene.ApplyLayout(false);
  this->Scene.ApplyFrameBudget(this->Stats.PanelMs / 1000.0);

  const bool scene = kind == FrameKind::Full ||
    (kind == FrameKind::Auto &&
      (!this->Cache.Fits(this->Window->GetSize()) || this->Scene.Token() != this->LastToken));
  if (scene && this->Volume.Image && this->DrawFirstUpload())
  {
    return;
  }

  // The frame time counts from `start`, before the difference's renders.
  const double start = ViewerSeconds();
  if (scene && this->Volume.Image && this->Settings.Mode == MapperMode::Difference)
  {
    this->Scene.ComputeDifference(this->Stats);
  }
  this->DrawWindow(scene, start);
  if (scene)
  {
    this->LastToken = this->Scene.Token();
  }
  this->InFrame = false;

  if (this->ErrorArrived)
  {
    this->ErrorArrived = false; // VTK reported an error while drawing: show it now
    this->RenderFrame(FrameKind::PanelOnly);
  }
  if (this->Panel.TakeOpenRequest())
  {
    this->Open(this->Panel.GetPath());
  }
}

void ViewerApp::DrawWindow(bool scene, double start)
{
  // One window render: the panel over the scene, or over the kept image of the last one.
  this->PanelOnlyFrame = !scene;
  if (!scene)
  {
    this->Scene.HideScene(true);
  }
  const double panelStart = ViewerSeconds();
  this->Window->Render();
  this->Window->MakeCurrent();
  glFinish(); // the frame time includes the GPU's work
  if (scene)
  {
    this->Stats.FrameMs = 1000.0 * (ViewerSeconds() - start);
    this->Stats.FullFrames++;
    if (this->Stats.RecordSceneFrames)
    {
      this->Stats.SceneFrames.push_back({ this->Stats.FrameMs,
        1000.0 * this->Scene.GetOurVolume()->GetAllocatedRenderTime(),
        this->Scene.GetOurMapper()->GetReductionFactor() });
    }
  }
  else
  {
    this->Stats.PanelMs = 1000.0 * (ViewerSeconds() - panelStart);
    this->Stats.PanelFrames++;
    this->Scene.HideScene(false);
  }
  this->PanelOnlyFrame = false;
}

bool ViewerApp::DrawFirstUpload()
{
  // The first frame of a mapper on a new volume uploads it: say so first.
  const MapperMode mode = this->Settings.Mode;
  const bool needOurs = mode != MapperMode::Vtk && !this->Volume.UploadedOurs;
  const bool needVtk = mode != MapperMode::Ours && !this->Volume.UploadedVtk;
  if (!needOurs && !needVtk)
  {
    return false;
  }
  ViewerStatus& status = this->Status;
  status.LoadStage = std::string("uploading the volume to ") +
    (needOurs && needVtk ? "both mappers"
                         : (needOurs ? "vtkRayMarchVolumeMapper" : "vtkGPUVolumeRayCastMapper")) +
    " (first frame)";
  status.Progress = 1.0;
  this->Ui.Frame();
  this->DrawWindow(false, ViewerSeconds());
  const double start = ViewerSeconds();
  if (mode == MapperMode::Difference)
  {
    this->Scene.ComputeDifference(this->Stats);
  }
  this->DrawWindow(true, start);
  this->Volume.UploadedOurs = this->Volume.UploadedOurs || needOurs;
  this->Volume.UploadedVtk = this->Volume.UploadedVtk || needVtk;
  std::ostringstream os;
  os << "uploaded to " << (needOurs && needVtk ? "both mappers" : (needOurs ? "ours" : "VTK's"))
     << ": first frame " << static_cast<int>(this->Stats.FrameMs + 0.5) << " ms";
  status.Text = os.str();
  status.IsError = false;
  status.LoadStage.clear();
  status.Progress = -1.0;
  this->LastToken = this->Scene.Token();
  this->InFrame = false;
  this->RenderFrame(FrameKind::PanelOnly); // the panel with the new status
  return true;
}

void ViewerApp::OnOverlayStart()
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  if (!gl || !gl->GetRenderFramebuffer())
  {
    return;
  }
  if (this->PanelOnlyFrame)
  {
    this->Cache.Restore(gl);
  }
  else
  {
    this->Cache.Keep(gl, this->Scene.GetViewRect()[0]);
  }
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
