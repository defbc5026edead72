#include "ViewerApp.h"

#include "ViewerLoader.h"

#include "raymarchPresets.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cctype>
#include <cmath>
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

/**
 * The default CT: $RAYMARCH_VIEWER_DEFAULT_VOLUME alone when set (tests), else beside the
 * build tree's bin/, then in this build tree, then where ./setup.sh converts it. Empty when
 * none is a file; @p tried lists where it looked.
 */
std::string DefaultVolume(std::string& tried)
{
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("RAYMARCH_VIEWER_DEFAULT_VOLUME"))
  {
    candidates.emplace_back(env); // only this one (tests)
  }
  else
  {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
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

} // namespace

ViewerApp::ViewerApp()
  : Scene(this->Settings, this->Volume)
  , Panel(this->Settings, this->Scene, this->Volume, this->Status, this->Stats)
{
  this->Window->SetMultiSamples(0); // the frame cache blits the render framebuffer
  this->Window->SetNumberOfLayers(2);
  this->Window->SetWindowName("raymarch-viewer");
  this->Interactor->SetRenderWindow(this->Window);
  this->Interactor->SetInteractorStyle(this->Style);
  this->Interactor->EnableRenderOff(); // every frame goes through RenderFrame
  vtkNew<vtkCallbackCommand> onRender;
  onRender->SetCallback(&ViewerApp::OnRenderEvent);
  onRender->SetClientData(this);
  this->Interactor->AddObserver(vtkCommand::RenderEvent, onRender);
  this->Scene.Attach(this->Window, this->Interactor, this->Style);

  vtkNew<vtkCallbackCommand> onOverlayStart;
  onOverlayStart->SetCallback(&ViewerApp::OnOverlayStartEvent);
  onOverlayStart->SetClientData(this);
  this->Scene.GetOverlay()->AddObserver(vtkCommand::StartEvent, onOverlayStart);
}

ViewerApp::~ViewerApp()
{
  if (this->ErrorTag != 0)
  {
    vtkOutputWindow::GetInstance()->RemoveObserver(this->ErrorTag);
  }
  this->Ui.Shutdown();
  this->Cache.Release(this->Window);
  this->Scene.DisableWidgets();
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
  self->Status.Text = "VTK: " + (message.empty() ? std::string("unknown error") : message);
  self->Status.IsError = true;
  self->ErrorArrived = true;
}

void ViewerApp::OnOverlayStartEvent(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<ViewerApp*>(clientData)->OnOverlayStart();
}

bool ViewerApp::Start(const ViewerOptions& options)
{
  this->Scripted = !options.Script.empty() || !options.Screenshot.empty();
  this->CameraPreset = options.Camera;
  this->Window->SetSize(options.Width, options.Height);
  std::string error;
  if (!CheckDisplay(this->Window, error))
  {
    std::cerr << "raymarch-viewer: error: " << error << "\n";
    return false;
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
    return false;
  }
  this->Ui.BuildUi = [this]() { this->Panel.Build(); };
  this->Ui.RequestRender = [this]() { this->RenderFrame(FrameKind::Auto); };
  this->Ui.Attach(this->Interactor, this->Scene.GetOverlay());
  if (!this->Ui.InitializeGraphics(gl, error))
  {
    std::cerr << "raymarch-viewer: error: " << error << "\n";
    return false;
  }
  if (this->Scripted)
  {
    this->Ui.SetFixedDeltaTime(1.0 / 30.0);
  }
  this->LoadFirstVolume(options);
  this->RenderFrame(FrameKind::Full);

  vtkNew<vtkCallbackCommand> onTimer;
  onTimer->SetCallback(&ViewerApp::OnTimerEvent);
  onTimer->SetClientData(this);
  this->Interactor->AddObserver(vtkCommand::TimerEvent, onTimer);
  this->RefineTimerId = this->Interactor->CreateRepeatingTimer(RefineTimerMs);
  return true;
}

void ViewerApp::OnTimerEvent(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<ViewerApp*>(clientData);
  if (callData && *static_cast<int*>(callData) == self->RefineTimerId)
  {
    self->OnRefineTimer();
  }
}

bool ViewerApp::IsRefinementPending()
{
  vtkRayMarchVolumeMapper* ours = this->Scene.GetOurMapper();
  return this->Settings.Refine && this->Settings.Mode != MapperMode::Vtk && this->Volume.Image &&
    !ours->GetProgressiveRefinementConverged();
}

bool ViewerApp::OnRefineTimer()
{
  // Refinement is the still view's: while a button drags (the style's state) the style's own
  // renders restart it anyway.
  if (this->InFrame || this->Style->GetState() != VTKIS_NONE || !this->IsRefinementPending())
  {
    return false;
  }
  // A mapper that adds nothing (it refused the scene with an error, say) is not asked again
  // until the scene changes: two frames without a new one (the first may be a preview).
  const unsigned long long token = this->Scene.Token();
  if (this->RefineStalls >= 2 && token == this->RefineStalledToken)
  {
    return false;
  }
  vtkRayMarchVolumeMapper* ours = this->Scene.GetOurMapper();
  auto progress = [ours]()
  {
    return ours->GetProgressiveLevel() * ours->GetProgressiveFrames() +
      ours->GetProgressiveFrameCount();
  };
  const int before = progress();
  this->RenderFrame(FrameKind::Full);
  const int after = progress();
  this->RefineStalls = after > before ? 0 : this->RefineStalls + 1;
  this->RefineStalledToken = token;
  if (!this->IsRefinementPending())
  {
    this->RenderFrame(FrameKind::PanelOnly); // the panel built before the frame: update it
  }
  return true;
}

void ViewerApp::LoadFirstVolume(const ViewerOptions& options)
{
  // The phantom, the file, or the default CT.
  if (options.Phantom > 0)
  {
    vtkNew<vtkRayMarchPhantomSource> phantom;
    phantom->SetDimensions(options.Phantom, options.Phantom, options.Phantom);
    phantom->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(phantom->GetOutput());
    const std::string label = "phantom " + std::to_string(options.Phantom) + "^3";
    this->SetVolume(image, label, std::string());
    this->Panel.SetPath("");
    this->Status.Text = "the analytic phantom (vtkRayMarchPhantomSource)";
    return;
  }
  std::string path = options.File;
  if (path.empty())
  {
    std::string tried;
    path = DefaultVolume(tried);
    if (path.empty())
    {
      this->Status.Set("the default CT is missing (looked for " + tried + "): run ./setup.sh in " +
          RAYMARCH_VIEWER_SOURCE_DIR +
          " (it installs invesalius-examples and converts the cranium), or open a file",
        true);
    }
  }
  if (!path.empty())
  {
    this->Panel.SetPath(path);
    this->Open(path);
  }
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
    this->Status.Set("type the path of a volume first (" +
        std::string(".nii, .nii.gz, .mha, .mhd, .vti, .nrrd, .nhdr, .dcm or a DICOM folder") + ")",
      true);
    this->RenderFrame(FrameKind::PanelOnly);
    return false;
  }

  ViewerStatus& status = this->Status;
  status.Text.clear();
  status.IsError = false;
  status.Progress = 0.0;
  status.LoadStage = "opening " + path;
  double lastFrame = -1.0;
  this->RenderFrame(FrameKind::PanelOnly);
  ViewerLoadResult result = LoadVolume(path,
    [this, &lastFrame](double progress, const std::string& stage)
    {
      this->Status.Progress = progress;
      this->Status.LoadStage = stage;
      // A frame at most every 50 ms: the panel's bar, over the last scene image.
      const double now = ViewerSeconds();
      if (lastFrame < 0.0 || now - lastFrame > 0.05 || progress >= 1.0)
      {
        lastFrame = now;
        this->RenderFrame(FrameKind::PanelOnly);
      }
    });
  status.ProgressEvents = result.ProgressEvents;
  status.ReaderReportsProgress = result.ReportsProgress;
  status.Progress = -1.0;
  status.LoadStage.clear();
  if (!result.Image)
  {
    status.Set(result.Error, true);
    this->RenderFrame(FrameKind::PanelOnly);
    return false;
  }
  this->Panel.SetPath(path);
  this->SetVolume(result.Image, fs::path(path).filename().string(), path);
  std::ostringstream os;
  os << "read in " << static_cast<int>(1000.0 * result.Seconds + 0.5) << " ms";
  status.Text = os.str();
  this->RenderFrame(FrameKind::Auto); // uploads (its status says so), then draws
  return true;
}

void ViewerApp::SetVolume(vtkImageData* image, const std::string& label, const std::string& path)
{
  ViewerVolume& volume = this->Volume;
  volume.Image = image;
  volume.Label = label;
  volume.Path = path;
  this->Scene.SetInput(image);
  volume.UploadedOurs = false;
  volume.UploadedVtk = false;

  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->GetRange(volume.Range, 0);
  double bounds[6];
  image->GetBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    volume.Center[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
  std::ostringstream info;
  info << dims[0] << "x" << dims[1] << "x" << dims[2] << " " << scalars->GetDataTypeAsString()
       << " [" << volume.Range[0] << ", " << volume.Range[1] << "]";
  volume.Info = info.str();

  // The settings a new volume starts with (the panel's choices of mode and material stay).
  ViewerSettings& s = this->Settings;
  const double smallest =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  s.SampleDistance = smallest > 0.0 && std::isfinite(smallest) ? 0.5 * smallest : 1.0;
  s.ThresholdValue =
    ScalarRangeLooksLikeHounsfield(volume.Range) && volume.Range[1] > volume.Range[0]
    ? (300.0 - volume.Range[0]) / (volume.Range[1] - volume.Range[0]) // bone
    : 0.5;
  for (int i = 0; i < 3; ++i)
  {
    s.Translate[i] = 0.0;
    s.Rotate[i] = 0.0;
    s.Scale[i] = 1.0;
  }
  this->ApplySettings();
  this->ApplyCameraPreset(this->CameraPreset.empty() ? "oblique" : this->CameraPreset);
  this->Scene.ResetPlanes();
  this->ApplySettings();
}

void ViewerApp::ApplySettings()
{
  std::string error;
  this->Scene.Apply(error);
  if (!error.empty())
  {
    this->Status.Set(error, true);
  }
}

void ViewerApp::ApplyCameraPreset(const std::string& name)
{
  std::string error;
  if (!this->Scene.ApplyCameraPreset(name, error))
  {
    this->Status.Set(error, true);
  }
}

bool ViewerApp::WriteScreenshot(const std::string& path)
{
  this->RenderFrame(FrameKind::Auto);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(this->Capture());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::cerr << "raymarch-viewer: error: cannot write '" << path << "'\n";
    return false;
  }
  std::cout << "screenshot: " << path << "\n";
  return true;
}
