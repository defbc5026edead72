/**
 * @file ViewerScript.h
 * @brief A scripted viewer session: synthetic interactor events and checks, for the tests.
 *
 * A script is a text file, one command a line; '#' starts a comment; "quoted words" keep
 * their spaces; ${NAME} is replaced by the environment variable NAME (${SCRIPT_DIR}: the
 * script's folder). Positions are window pixels from the top-left corner (as in a
 * screenshot), or "LABEL": the centre of the panel item recorded under that label in the
 * last frame (ViewerApp::Track; `dump-layout` lists them). Input goes through the real path:
 * vtkRenderWindowInteractor::SetEventInformation + InvokeEvent, so ImGui's observer, the
 * interactor style and the plane widgets see what they would see from X11; after `x11 on`,
 * the events go to the X server itself and come back through vtkXRenderWindowInteractor.
 *
 * | command | what |
 * |---|---|
 * | `move POS` | a MouseMoveEvent |
 * | `click POS [left\|middle\|right]` | move, press, release |
 * | `drag POS DX DY [STEPS] [BUTTON]` | press at POS, STEPS moves (8), release at POS + (DX, DY) |
 * | `drag-plane N PART DX DY [STEPS] [BUTTON]` | drag clipping plane N (1 or 2) by its `surface`
 * (pushes it along its normal; drawn while the plane is the selected entity) or its `origin` sphere
 * (slides in the plane) | | `wheel POS N` | N wheel steps (forward when N > 0) | | `key
 * [ctrl+][shift+]KEYSYM` | KeyPress, Char (printable keys), KeyRelease: `key Return`, `key r`, `key
 * ctrl+a` | | `type TEXT` | one key per character | | `render` | a frame (the scene only when it
 * changed) | | `capture NAME` | keep the window's image under NAME | | `save-capture NAME FILE` |
 * write a kept image as PNG | | `expect KEY OP VALUE` | the viewer's state (ViewerApp::GetState);
 * OP: == != < <= > >= contains | | `note KEY` / `expect-changed KEY` / `expect-unchanged KEY` |
 * compare with the noted value | | `expect-diff A B REGION OP VALUE` | mean absolute difference
 * (levels, RGB) of two images; REGION may be RA:RB (A's RA against B's RB) | | `expect-psnr A B
 * REGION OP VALUE` | PSNR (dB) of two images over REGION | | `expect-mean NAME REGION CHANNEL OP
 * VALUE` | mean of r, g, b or gray over REGION | | `expect-item LABEL` | the panel shows an item
 * with this label | | `baseline FILE MIN_PSNR MIN_WITHIN2` | the window against a PNG (written when
 * missing) | | `screenshot FILE` | write the window as PNG | | `save-volume FILE` | write the
 * current volume (.vti, .mhd, .nii, .nii.gz) | | `dump-layout` / `echo TEXT` | print the panel
 * items' rectangles / a line |
 *
 * REGION: view (right of the panel, below its label line), left / right (halves of the view,
 * below the label line), panel, all, or x,y,w,h. Every failed check is reported; the session ends
 * with status 1 if any failed.
 */
#ifndef ViewerScript_h
#define ViewerScript_h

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
  bool Position(const std::vector<std::string>& words, size_t& i, double xy[2]);
  bool Region(const std::string& text, vtkImageData* image, int box[4]);
  void MouseEvent(unsigned long event, double x, double y);
  void KeyEvent(const std::string& sym, char code, bool ctrl, bool shift);
  bool SendX11Mouse(unsigned long event, double x, double y);
  bool SendX11Key(const std::string& sym, char code, bool ctrl, bool shift);
  bool Fail(const std::string& message);
  bool Check(bool ok, const std::string& what);

  ViewerApp& App;
  std::map<std::string, vtkSmartPointer<vtkImageData>> Captures;
  std::map<std::string, std::string> Notes;
  std::string ScriptDir;
  bool X11 = false;            // send events through the X server
  unsigned int X11Buttons = 0; // the X button state mask
  int Line = 0;
  int Failures = 0;
};

#endif
