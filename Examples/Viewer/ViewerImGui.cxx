#include "ViewerImGui.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstring>

namespace
{

/** X11 key names (vtkRenderWindowInteractor::GetKeySym) of the keys ImGui's IO knows. */
struct KeyName
{
  ImGuiKey Key;
  const char* Sym;
};
const KeyName KeyNames[] = {
  { ImGuiKey_Tab, "Tab" },
  { ImGuiKey_LeftArrow, "Left" },
  { ImGuiKey_RightArrow, "Right" },
  { ImGuiKey_UpArrow, "Up" },
  { ImGuiKey_DownArrow, "Down" },
  { ImGuiKey_PageUp, "Prior" },
  { ImGuiKey_PageDown, "Next" },
  { ImGuiKey_Home, "Home" },
  { ImGuiKey_End, "End" },
  { ImGuiKey_Insert, "Insert" },
  { ImGuiKey_Delete, "Delete" },
  { ImGuiKey_Backspace, "BackSpace" },
  { ImGuiKey_Space, "space" },
  { ImGuiKey_Enter, "Return" },
  { ImGuiKey_Escape, "Escape" },
  { ImGuiKey_KeyPadEnter, "KP_Enter" },
  { ImGuiKey_A, "a" },
  { ImGuiKey_C, "c" },
  { ImGuiKey_V, "v" },
  { ImGuiKey_X, "x" },
  { ImGuiKey_Y, "y" },
  { ImGuiKey_Z, "z" },
};

/** io.KeysDown index of a key symbol (its row in KeyNames), or -1. */
int KeyIndex(const char* sym)
{
  if (!sym)
  {
    return -1;
  }
  for (int i = 0; i < static_cast<int>(sizeof(KeyNames) / sizeof(KeyNames[0])); ++i)
  {
    if (std::strcmp(KeyNames[i].Sym, sym) == 0)
    {
      return i;
    }
  }
  return -1;
}

/** FNV-1a over raw bytes. */
void Hash(std::uint64_t& h, const void* data, size_t size)
{
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i)
  {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
}

int ButtonOf(unsigned long event)
{
  switch (event)
  {
    case vtkCommand::LeftButtonPressEvent:
    case vtkCommand::LeftButtonReleaseEvent:
      return 0;
    case vtkCommand::RightButtonPressEvent:
    case vtkCommand::RightButtonReleaseEvent:
      return 1;
    case vtkCommand::MiddleButtonPressEvent:
    case vtkCommand::MiddleButtonReleaseEvent:
      return 2;
    default:
      return -1;
  }
}

constexpr int Nobody = 0;
constexpr int OwnedByImGui = 1;
constexpr int OwnedByVtk = 2;

} // namespace

ViewerImGui::ViewerImGui() = default;

ViewerImGui::~ViewerImGui()
{
  this->Shutdown();
}

void ViewerImGui::Attach(vtkRenderWindowInteractor* interactor, vtkRenderer* overlay)
{
  this->Interactor = interactor;
  this->Overlay = overlay;

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  this->ContextCreated = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr; // the layout is fixed: nothing to save or load
  io.LogFilename = nullptr;
  io.ConfigInputTextCursorBlink = false; // no frame is drawn just to blink
  io.BackendPlatformName = "vtkRenderWindowInteractor";
  for (int i = 0; i < static_cast<int>(sizeof(KeyNames) / sizeof(KeyNames[0])); ++i)
  {
    io.KeyMap[KeyNames[i].Key] = i;
  }
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 2.0f;
  style.FramePadding = ImVec2(4.0f, 2.0f); // rows of 17 + 3 px: the panel fits 640 x 480
  style.ItemSpacing = ImVec2(6.0f, 3.0f);
  style.Colors[ImGuiCol_WindowBg].w = 1.0f; // opaque: nothing of the frame below shows

  this->EventCommand = vtkCallbackCommand::New();
  this->EventCommand->SetCallback(&ViewerImGui::OnEvent);
  this->EventCommand->SetClientData(this);
  for (unsigned long event : { vtkCommand::MouseMoveEvent,
         vtkCommand::LeftButtonPressEvent,
         vtkCommand::LeftButtonReleaseEvent,
         vtkCommand::MiddleButtonPressEvent,
         vtkCommand::MiddleButtonReleaseEvent,
         vtkCommand::RightButtonPressEvent,
         vtkCommand::RightButtonReleaseEvent,
         vtkCommand::MouseWheelForwardEvent,
         vtkCommand::MouseWheelBackwardEvent,
         vtkCommand::KeyPressEvent,
         vtkCommand::KeyReleaseEvent,
         vtkCommand::CharEvent,
         vtkCommand::LeaveEvent })
  {
    interactor->AddObserver(event, this->EventCommand, ObserverPriority);
  }

  // A widget that starts an interaction grabs the interactor's focus: until it lets go, only
  // it (and passive observers) get events, so the release of a press that went to VTK may
  // never reach EventCommand. A passive observer sees every release and frees the button.
  this->ReleaseCommand = vtkCallbackCommand::New();
  this->ReleaseCommand->SetCallback(&ViewerImGui::OnRelease);
  this->ReleaseCommand->SetClientData(this);
  this->ReleaseCommand->PassiveObserverOn();
  for (unsigned long event : { vtkCommand::LeftButtonReleaseEvent,
         vtkCommand::MiddleButtonReleaseEvent,
         vtkCommand::RightButtonReleaseEvent })
  {
    interactor->AddObserver(event, this->ReleaseCommand, ObserverPriority);
  }

  this->DrawCommand = vtkCallbackCommand::New();
  this->DrawCommand->SetCallback(&ViewerImGui::OnOverlayEnd);
  this->DrawCommand->SetClientData(this);
  overlay->AddObserver(vtkCommand::EndEvent, this->DrawCommand);
}

bool ViewerImGui::InitializeGraphics(vtkOpenGLRenderWindow* window, std::string& error)
{
  this->Window = window;
  window->MakeCurrent();
  vtkOpenGLState* state = window->GetState();
  state->Push();
  // 150: GLSL of OpenGL 3.2, the least VTK's core context gives.
  const bool ok = ImGui_ImplOpenGL3_Init("#version 150") && ImGui_ImplOpenGL3_CreateDeviceObjects();
  state->Pop();
  window->GetShaderCache()->ReleaseCurrentShader();
  if (!ok)
  {
    error = "Dear ImGui's OpenGL3 backend could not start on this context";
    return false;
  }
  this->GraphicsReady = true;
  return true;
}

void ViewerImGui::Shutdown()
{
  if (this->Interactor && this->EventCommand)
  {
    this->Interactor->RemoveObserver(this->EventCommand);
  }
  if (this->Overlay && this->DrawCommand)
  {
    this->Overlay->RemoveObserver(this->DrawCommand);
  }
  if (this->Interactor && this->ReleaseCommand)
  {
    this->Interactor->RemoveObserver(this->ReleaseCommand);
  }
  for (vtkCallbackCommand** command :
    { &this->EventCommand, &this->ReleaseCommand, &this->DrawCommand })
  {
    if (*command)
    {
      (*command)->Delete();
      *command = nullptr;
    }
  }
  if (this->GraphicsReady && this->Window)
  {
    this->Window->MakeCurrent();
    ImGui_ImplOpenGL3_Shutdown();
  }
  this->GraphicsReady = false;
  if (this->ContextCreated)
  {
    ImGui::DestroyContext();
    this->ContextCreated = false;
  }
  this->Interactor = nullptr;
  this->Overlay = nullptr;
  this->Window = nullptr;
}

void ViewerImGui::Frame()
{
  if (!this->GraphicsReady)
  {
    return;
  }
  // Frames are drawn on demand, not continuously: run frames until the picture settles, so
  // that what needs a second frame (a popup is hidden the frame it opens, while it measures
  // itself) is on screen now rather than at the next event. Usually two frames, at most four.
  for (int i = 0; i < 4; ++i)
  {
    const std::uint64_t before = this->FrameHash;
    this->FrameOnce();
    if (i > 0 && this->FrameHash == before)
    {
      break;
    }
  }
}

void ViewerImGui::FrameOnce()
{
  ImGuiIO& io = ImGui::GetIO();
  const int* size = this->Window->GetSize();
  io.DisplaySize = ImVec2(static_cast<float>(size[0]), static_cast<float>(size[1]));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  const double now =
    std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  double dt = this->FixedDeltaTime > 0.0
    ? this->FixedDeltaTime
    : (this->LastTime < 0.0 ? 1.0 / 60.0 : now - this->LastTime);
  this->LastTime = now;
  io.DeltaTime = static_cast<float>(dt < 1e-4 ? 1e-4 : (dt > 0.5 ? 0.5 : dt));
  if (this->FixedDeltaTime > 0.0)
  {
    io.MouseDoubleClickTime = 0.0f; // scripted clicks are never double clicks
  }

  ImGui_ImplOpenGL3_NewFrame(); // CPU only once the device objects exist
  ImGui::NewFrame();
  if (this->BuildUi)
  {
    this->BuildUi();
  }
  ImGui::Render();

  std::uint64_t h = 1469598103934665603ull;
  ImDrawData* data = ImGui::GetDrawData();
  for (int i = 0; data && i < data->CmdListsCount; ++i)
  {
    const ImDrawList* list = data->CmdLists[i];
    Hash(h, list->VtxBuffer.Data, list->VtxBuffer.Size * sizeof(ImDrawVert));
    Hash(h, list->IdxBuffer.Data, list->IdxBuffer.Size * sizeof(ImDrawIdx));
    for (const ImDrawCmd& cmd : list->CmdBuffer)
    {
      Hash(h, &cmd.ClipRect, sizeof(cmd.ClipRect));
      Hash(h, &cmd.ElemCount, sizeof(cmd.ElemCount));
    }
  }
  this->FrameHash = h;
}

void ViewerImGui::OnEvent(vtkObject*, unsigned long event, void* clientData, void*)
{
  static_cast<ViewerImGui*>(clientData)->HandleEvent(event);
}

void ViewerImGui::OnRelease(vtkObject*, unsigned long event, void* clientData, void*)
{
  auto* self = static_cast<ViewerImGui*>(clientData);
  const int button = ButtonOf(event);
  if (button >= 0 && self->ButtonOwner[button] == OwnedByVtk)
  {
    self->ButtonOwner[button] = Nobody; // ImGui's own presses are released in HandleEvent
  }
}

void ViewerImGui::OnOverlayEnd(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<ViewerImGui*>(clientData)->Draw();
}

void ViewerImGui::UpdateMousePosition()
{
  ImGuiIO& io = ImGui::GetIO();
  const int* position = this->Interactor->GetEventPosition();
  const int* size = this->Interactor->GetSize();
  // VTK counts rows from the bottom (y = height - 1 - X11's y); ImGui from the top.
  io.MousePos =
    ImVec2(static_cast<float>(position[0]), static_cast<float>(size[1] - 1 - position[1]));
}

void ViewerImGui::UpdateModifiers()
{
  ImGuiIO& io = ImGui::GetIO();
  io.KeyCtrl = this->Interactor->GetControlKey() != 0;
  io.KeyShift = this->Interactor->GetShiftKey() != 0;
  io.KeyAlt = this->Interactor->GetAltKey() != 0;
}

void ViewerImGui::HandleEvent(unsigned long event)
{
  if (!this->GraphicsReady)
  {
    return;
  }
  const bool key = event == vtkCommand::KeyPressEvent || event == vtkCommand::KeyReleaseEvent ||
    event == vtkCommand::CharEvent;
  const Reaction reaction = key ? this->HandleKey(event) : this->HandleMouse(event);
  if (reaction.Capture)
  {
    this->EventCommand->SetAbortFlag(1);
    this->CapturedEvents++;
  }
  if (reaction.Render && this->RequestRender)
  {
    this->RequestRender();
  }
}

ViewerImGui::Reaction ViewerImGui::HandleMouse(unsigned long event)
{
  ImGuiIO& io = ImGui::GetIO();
  Reaction reaction;
  bool& capture = reaction.Capture;
  bool& render = reaction.Render;
  const bool vtkDragging = this->ButtonOwner[0] == OwnedByVtk ||
    this->ButtonOwner[1] == OwnedByVtk || this->ButtonOwner[2] == OwnedByVtk;
  const bool imguiDragging = this->ButtonOwner[0] == OwnedByImGui ||
    this->ButtonOwner[1] == OwnedByImGui || this->ButtonOwner[2] == OwnedByImGui;
  switch (event)
  {
    case vtkCommand::MouseMoveEvent:
      this->UpdateMousePosition();
      if (!vtkDragging)
      {
        const bool wasOver = this->MouseOverImGui;
        this->Frame(); // hover state at the new position
        this->MouseOverImGui = io.WantCaptureMouse;
        // The first move onto the panel still reaches VTK: a plane widget the mouse just left
        // drops its highlight. The next ones (and any drag of a slider) are ImGui's only.
        capture = imguiDragging || (io.WantCaptureMouse && wasOver);
        render = imguiDragging || io.WantCaptureMouse || this->FrameHash != this->DrawnHash;
      }
      break;

    case vtkCommand::LeftButtonPressEvent:
    case vtkCommand::RightButtonPressEvent:
    case vtkCommand::MiddleButtonPressEvent:
    {
      const int button = ButtonOf(event);
      this->UpdateMousePosition();
      this->UpdateModifiers();
      if (!vtkDragging)
      {
        this->Frame(); // is the press over ImGui? (decided at this very position)
      }
      if (!vtkDragging && (imguiDragging || io.WantCaptureMouse))
      {
        this->ButtonOwner[button] = OwnedByImGui;
        io.MouseDown[button] = true;
        capture = render = true;
      }
      else
      {
        this->ButtonOwner[button] = OwnedByVtk;
      }
      break;
    }

    case vtkCommand::LeftButtonReleaseEvent:
    case vtkCommand::RightButtonReleaseEvent:
    case vtkCommand::MiddleButtonReleaseEvent:
    {
      const int button = ButtonOf(event);
      this->UpdateMousePosition();
      if (this->ButtonOwner[button] == OwnedByImGui)
      {
        io.MouseDown[button] = false;
        capture = render = true;
      }
      this->ButtonOwner[button] = Nobody;
      break;
    }

    case vtkCommand::MouseWheelForwardEvent:
    case vtkCommand::MouseWheelBackwardEvent:
      this->UpdateMousePosition();
      if (!vtkDragging)
      {
        this->Frame();
        if (io.WantCaptureMouse)
        {
          io.MouseWheel += event == vtkCommand::MouseWheelForwardEvent ? 1.0f : -1.0f;
          capture = render = true;
        }
      }
      break;

    case vtkCommand::LeaveEvent:
      if (!imguiDragging)
      {
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        this->Frame();
        render = this->FrameHash != this->DrawnHash;
      }
      break;

    default:
      break;
  }
  return reaction;
}

ViewerImGui::Reaction ViewerImGui::HandleKey(unsigned long event)
{
  ImGuiIO& io = ImGui::GetIO();
  Reaction reaction;
  bool& capture = reaction.Capture;
  bool& render = reaction.Render;
  switch (event)
  {
    case vtkCommand::KeyPressEvent:
    case vtkCommand::KeyReleaseEvent:
    {
      this->UpdateModifiers();
      const int index = KeyIndex(this->Interactor->GetKeySym());
      if (index >= 0)
      {
        io.KeysDown[index] = event == vtkCommand::KeyPressEvent;
      }
      if (io.WantCaptureKeyboard)
      {
        capture = true;
        // Printable keys are drawn at their CharEvent; the others (Return, arrows...) now.
        const char code = this->Interactor->GetKeyCode();
        render = event == vtkCommand::KeyPressEvent &&
          (static_cast<unsigned char>(code) < 32 || code == 127 || io.KeyCtrl);
      }
      break;
    }

    case vtkCommand::CharEvent:
      if (io.WantCaptureKeyboard)
      {
        const unsigned char code = static_cast<unsigned char>(this->Interactor->GetKeyCode());
        if (code >= 32 && code != 127 && !io.KeyCtrl)
        {
          io.AddInputCharacter(code);
        }
        capture = render = true;
      }
      break;

    default:
      break;
  }
  return reaction;
}

void ViewerImGui::Draw()
{
  ImDrawData* data = ImGui::GetCurrentContext() ? ImGui::GetDrawData() : nullptr;
  if (!this->GraphicsReady || !data || !data->Valid)
  {
    return;
  }
  vtkOpenGLState* state = this->Window->GetState();
  state->Push();
  ImGui_ImplOpenGL3_RenderDrawData(data);
  state->Pop();
  // The backend put the program it found back; still, make VTK bind its own next time.
  this->Window->GetShaderCache()->ReleaseCurrentShader();
  this->DrawnHash = this->FrameHash;
}
