// The command table below keeps one row a line: clang-format must not reflow it.
// clang-format off
/**
 * @file ViewerScript.h
 * @brief A scripted viewer session: synthetic interactor events and checks, for the tests.
 *
 * A script is a text file, one command a line; '#' starts a comment; "quoted words" keep
 * their spaces; ${NAME} is replaced by the environment variable NAME (${SCRIPT_DIR}: the
 * script's folder). Positions are window pixels from the top-left corner (as in a
 * screenshot), or "LABEL": the centre of the panel item recorded under that label in the
 * last frame (ViewerPanel::Track; `dump-layout` lists them). Input goes through the real path:
 * vtkRenderWindowInteractor::SetEventInformation + InvokeEvent, so ImGui's observer, the
 * interactor style and the plane widgets see what they would see from X11; after `x11 on`,
 * the events go to the X server itself and come back through vtkXRenderWindowInteractor.
 *
 * | command | what |
 * |---|---|
 * | `move POS` | a MouseMoveEvent |
 * | `click POS [left\|middle\|right]` | move, press, release |
 * | `drag POS DX DY [STEPS] [BUTTON]` | press at POS, STEPS moves (8), release at POS + (DX, DY) |
 * | `drag-plane N PART DX DY [STEPS] [BUTTON]` | drag clipping plane N (1 or 2) by its `surface` (pushes it along its normal; drawn while the plane is the selected entity) or its `origin` sphere (slides in the plane) |
 * | `wheel POS N` | N wheel steps (forward when N > 0) |
 * | `key [ctrl+][shift+]KEYSYM` | KeyPress, Char (printable keys), KeyRelease: `key Return`, `key r`, `key ctrl+a` |
 * | `type TEXT` | one key per character |
 * | `x11 on\|off` | send the events through the X server (XSendEvent) and VTK's X interactor, or not |
 * | `render` | a frame (the scene only when it changed) |
 * | `idle SECONDS` | the still window: the refinement timer's ticks (as the event loop fires them) for SECONDS at most, until ours has nothing left to refine |
 * | `frame-times reset` | forget the scene frames' times and keep them from here (`frame-times.*` count from here) |
 * | `print KEY...` | write KEY = value of each state key to stdout (figures from a scripted run) |
 * | `resize W H` | the window's size (64 or more each), then a frame |
 * | `capture NAME` | keep the window's image under NAME |
 * | `save-capture NAME FILE` | write a kept image as PNG |
 * | `expect KEY OP VALUE` | the viewer's state (ViewerStateTable.h lists the keys); OP: == != < <= > >= contains !contains |
 * | `note KEY` / `expect-changed KEY` / `expect-unchanged KEY` | compare with the noted value |
 * | `expect-diff A B REGION OP VALUE` | mean absolute difference (levels, RGB) of two images; REGION may be RA:RB (A's RA against B's RB) |
 * | `expect-psnr A B REGION OP VALUE` | PSNR (dB) of two images over REGION |
 * | `expect-mean NAME REGION CHANNEL OP VALUE` | mean of r, g, b or gray over REGION |
 * | `expect-item LABEL` | the panel shows an item with this label |
 * | `baseline FILE MIN_PSNR MIN_WITHIN2` | the window against a PNG (written when missing) |
 * | `screenshot FILE` | write the window as PNG |
 * | `save-volume FILE` | write the current volume (.vti, .mhd, .mha, .nii, .nii.gz) |
 * | `dump-layout` / `echo TEXT` | print the panel items' rectangles / a line |
 *
 * REGION: view (right of the panel, below its label line), left / right (halves of the view,
 * below the label line), panel, all, or x,y,w,h. Every failed check is reported; the session
 * ends with status 1 if any failed.
 *
 * The sources: ViewerScript.cxx (the runner, the command table, the window and image
 * commands), ViewerScriptInput.cxx (mouse and keys), ViewerScriptX11.cxx (the X server's
 * path), ViewerScriptChecks.cxx (the checks), ViewerScriptImages.h/.cxx (the image measures),
 * ViewerStateTable.h/.cxx (the state keys).
 */
// clang-format on
#ifndef ViewerScript_h
#define ViewerScript_h

#include "ViewerStateTable.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <map>
#include <string>
#include <vector>

class ViewerApp;

class ViewerScript
{
public:
  explicit ViewerScript(ViewerApp& app);

  /// Run the script in @p path; 0 when every command ran and every check held, else 1.
  int RunFile(const std::string& path);

  /// Run one line (exposed for tests); false when it failed.
  bool RunLine(const std::string& line, int number);

private:
  /// A command's words: words[0] is its name.
  using Words = std::vector<std::string>;
  using Handler = bool (ViewerScript::*)(const Words& words);
  /// The commands by name.
  static const std::map<std::string, Handler>& Commands();

  ///@{
  /** Input (ViewerScriptInput.cxx). */
  bool MoveOrClick(const Words& words);
  bool Drag(const Words& words); // drag and drag-plane
  bool Wheel(const Words& words);
  bool Key(const Words& words);
  bool Type(const Words& words);
  bool X11Mode(const Words& words); // ViewerScriptX11.cxx
  ///@}
  ///@{
  /** The window and its images (ViewerScript.cxx). */
  bool Render(const Words& words);
  bool Idle(const Words& words);
  bool FrameTimes(const Words& words);
  bool Print(const Words& words);
  bool Resize(const Words& words);
  bool KeepCapture(const Words& words);
  bool WriteImage(const Words& words); // save-capture and screenshot
  bool WriteVolume(const Words& words);
  bool DumpLayout(const Words& words);
  bool Echo(const Words& words);
  ///@}
  ///@{
  /** Checks (ViewerScriptChecks.cxx). */
  bool Expect(const Words& words);
  bool NoteOrCompare(const Words& words); // note, expect-changed, expect-unchanged
  bool ExpectImages(const Words& words);  // expect-diff, expect-psnr
  bool ExpectMean(const Words& words);
  bool ExpectItem(const Words& words);
  bool Baseline(const Words& words);
  ///@}

  static bool ParseNumber(const std::string& text, double& value);
  bool Need(const Words& words, size_t count);
  vtkImageData* Kept(const std::string& name);
  bool State(const std::string& key, std::string& value);
  bool Position(const Words& words, size_t& i, double xy[2]);
  bool Region(const std::string& text, vtkImageData* image, int box[4]);
  void MouseEvent(unsigned long event, double x, double y);
  void KeyEvent(const std::string& sym, char code, bool ctrl, bool shift);
  bool SendX11Mouse(unsigned long event, double x, double y);
  bool SendX11Key(const std::string& sym, char code, bool ctrl, bool shift);
  bool Fail(const std::string& message);
  bool Check(bool ok, const std::string& what);

  ViewerApp& App;
  ViewerStateTable StateTable;
  std::map<std::string, vtkSmartPointer<vtkImageData>> Captures;
  std::map<std::string, std::string> Notes;
  std::string ScriptDir;
  bool X11 = false;            // send events through the X server
  unsigned int X11Buttons = 0; // the X button state mask
  int Line = 0;
  int Failures = 0;
};

#endif
