/**
 * @file ViewerImGui.h
 * @brief Dear ImGui inside a VTK render window: input from the interactor, drawing in a renderer.
 *
 * - Input. ViewerImGui observes the interactor's mouse, wheel, key and char events with a
 *   priority above the interactor style's and the widgets' (ObserverPriority). It feeds each
 *   one to ImGui's IO (Dear ImGui 1.86: io.MousePos, io.MouseDown[], io.MouseWheel,
 *   io.KeysDown[] through io.KeyMap, io.AddInputCharacter). When ImGui wants the event
 *   (io.WantCaptureMouse / io.WantCaptureKeyboard, decided on a frame run with the event's
 *   position), the command's abort flag is set, so the style and the widgets never see it.
 *   A button press belongs to whoever got it until its release: a drag that starts in the 3D
 *   view and ends over the panel stays the camera's, and the other way round. (A widget that
 *   grabs the interactor's focus during its drag hides the release from normal observers; a
 *   passive observer frees the button then.)
 * - Frames. Frame() runs one ImGui frame (NewFrame, the application's BuildUi, Render) on the
 *   CPU only, and hashes the draw data: RequestRender is called after an event only when ImGui
 *   took it or when its picture changed (a hover highlight, a toggled box).
 * - Drawing. The draw data is drawn by the OpenGL3 backend (GLSL "#version 150", which the
 *   3.2+ core context VTK creates accepts) at the EndEvent of an overlay renderer on a layer
 *   above the scene, so it lands in VTK's render framebuffer after the scene and before VTK
 *   blits and swaps. The backend saves and restores the GL state it touches; around it,
 *   vtkOpenGLState::Push() / Pop() re-apply VTK's recorded state (enables, blend, viewport,
 *   scissor, framebuffer bindings), and the shader cache forgets its bound program, so VTK's
 *   state cache matches OpenGL afterwards.
 */
#ifndef ViewerImGui_h
#define ViewerImGui_h

#include <cstdint>
#include <functional>
#include <string>

class vtkCallbackCommand;
class vtkObject;
class vtkOpenGLRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;

class ViewerImGui
{
public:
  /// Above vtkInteractorStyle (0) and vtkAbstractWidget (0.5) observers.
  static constexpr float ObserverPriority = 100.0f;

  ViewerImGui();
  ~ViewerImGui();
  ViewerImGui(const ViewerImGui&) = delete;
  ViewerImGui& operator=(const ViewerImGui&) = delete;

  /// The widgets of one frame (between ImGui::NewFrame and ImGui::Render).
  std::function<void()> BuildUi;
  /// ImGui took an event or its picture changed: the application should draw a frame.
  std::function<void()> RequestRender;

  /**
   * Create the ImGui context (fixed style, no imgui.ini, the default font) and observe
   * @p interactor's events; draw at @p overlay's EndEvent. Call once.
   */
  void Attach(vtkRenderWindowInteractor* interactor, vtkRenderer* overlay);

  /**
   * Create the backend's OpenGL objects; @p window's context must exist (after its first
   * Render). Returns false with @p error when the backend cannot start.
   */
  bool InitializeGraphics(vtkOpenGLRenderWindow* window, std::string& error);

  /// Free the OpenGL objects and the context (before the window goes).
  void Shutdown();

  /// Run frames on the CPU until the picture settles (needs InitializeGraphics): usually two.
  /// Sets FrameHash().
  void Frame();

  /// Hash of the last frame's draw data, and of the last one drawn.
  std::uint64_t GetFrameHash() const { return this->FrameHash; }
  std::uint64_t GetDrawnHash() const { return this->DrawnHash; }
  bool IsReady() const { return this->GraphicsReady; }

  /// A fixed frame time (scripted sessions: no wall clock); <= 0 uses the wall clock.
  void SetFixedDeltaTime(double seconds) { this->FixedDeltaTime = seconds; }

  /// How many events ImGui took from the interactor (tests).
  int GetCapturedEventCount() const { return this->CapturedEvents; }

private:
  static void OnEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData);
  static void OnRelease(vtkObject* caller, unsigned long event, void* clientData, void*);
  static void OnOverlayEnd(vtkObject* caller, unsigned long event, void* clientData, void*);
  /** What an event does: ImGui takes it (its abort flag), and the picture changes. */
  struct Reaction
  {
    bool Capture = false;
    bool Render = false;
  };
  void FrameOnce();
  void HandleEvent(unsigned long event);
  Reaction HandleMouse(unsigned long event);
  Reaction HandleKey(unsigned long event);
  void UpdateMousePosition();
  void UpdateModifiers();
  void Draw();

  vtkRenderWindowInteractor* Interactor = nullptr;
  vtkRenderer* Overlay = nullptr;
  vtkOpenGLRenderWindow* Window = nullptr;
  vtkCallbackCommand* EventCommand = nullptr;
  vtkCallbackCommand* ReleaseCommand = nullptr;
  vtkCallbackCommand* DrawCommand = nullptr;
  bool GraphicsReady = false;
  bool ContextCreated = false;
  /// Who owns each mouse button while it is down: 0 nobody, 1 ImGui, 2 VTK.
  int ButtonOwner[3] = { 0, 0, 0 };
  bool MouseOverImGui = false; // at the last mouse move
  double FixedDeltaTime = 0.0;
  double LastTime = -1.0;
  std::uint64_t FrameHash = 0;
  std::uint64_t DrawnHash = 1;
  int CapturedEvents = 0;
};

#endif
