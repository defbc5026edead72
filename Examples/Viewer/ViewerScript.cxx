#include "ViewerScript.h"

#include "ViewerApp.h"

#include "vtkRayMarchImageMetrics.h"

#include <vtkCommand.h>
#include <vtkExtractVOI.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkUnsignedCharArray.h>

#ifdef RAYMARCH_VIEWER_HAS_X11
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <vtkXRenderWindowInteractor.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace
{

/** Split a line into words; "quoted words" keep their spaces; '#' outside quotes ends it. */
std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> words;
  std::string word;
  bool quoted = false;
  bool any = false;
  for (char c : line)
  {
    if (c == '"')
    {
      quoted = !quoted;
      any = true;
    }
    else if (!quoted && c == '#')
    {
      break;
    }
    else if (!quoted && std::isspace(static_cast<unsigned char>(c)))
    {
      if (any)
      {
        words.push_back(word);
      }
      word.clear();
      any = false;
    }
    else
    {
      word += c;
      any = true;
    }
  }
  if (any)
  {
    words.push_back(word);
  }
  return words;
}

/** ${NAME} -> the environment's NAME (or the script's own variables). */
std::string Expand(const std::string& text, const std::map<std::string, std::string>& own)
{
  std::string out;
  for (size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] == '$' && i + 1 < text.size() && text[i + 1] == '{')
    {
      const size_t end = text.find('}', i + 2);
      if (end != std::string::npos)
      {
        const std::string name = text.substr(i + 2, end - i - 2);
        auto it = own.find(name);
        const char* env = std::getenv(name.c_str());
        out += it != own.end() ? it->second : (env ? env : "");
        i = end;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end && end != text.c_str() && *end == '\0' && std::isfinite(value);
}

bool Compare(double a, const std::string& op, double b, bool& known)
{
  known = true;
  if (op == "==")
  {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
  }
  if (op == "!=")
  {
    return std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b));
  }
  if (op == "<")
  {
    return a < b;
  }
  if (op == "<=")
  {
    return a <= b;
  }
  if (op == ">")
  {
    return a > b;
  }
  if (op == ">=")
  {
    return a >= b;
  }
  known = false;
  return false;
}

/** The part [x, x + w) x [y, y + h) (rows from the top) of a bottom-up RGB image. */
vtkSmartPointer<vtkImageData> Crop(vtkImageData* image, const int box[4])
{
  int dims[3];
  image->GetDimensions(dims);
  const int y0 = dims[1] - box[1] - box[3];
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(box[0], box[0] + box[2] - 1, y0, y0 + box[3] - 1, 0, 0);
  voi->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(voi->GetOutput());
  out->SetOrigin(0, 0, 0);
  out->SetExtent(0, box[2] - 1, 0, box[3] - 1, 0, 0);
  return out;
}

/** Mean absolute difference (levels) over the RGB channels of two images of one size. */
double MeanDifference(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfTuples() != pb->GetNumberOfTuples())
  {
    return -1.0;
  }
  const int ca = pa->GetNumberOfComponents();
  const int cb = pb->GetNumberOfComponents();
  double sum = 0.0;
  const vtkIdType n = pa->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(static_cast<int>(pa->GetValue(i * ca + c)) - pb->GetValue(i * cb + c));
    }
  }
  return n > 0 ? sum / (3.0 * n) : 0.0;
}

double Mean(vtkImageData* image, const std::string& channel, bool& known)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  known = p && (channel == "r" || channel == "g" || channel == "b" || channel == "gray");
  if (!known)
  {
    return 0.0;
  }
  const int c = channel == "g" ? 1 : (channel == "b" ? 2 : 0);
  const int nc = p->GetNumberOfComponents();
  double sum = 0.0;
  const vtkIdType n = p->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (channel == "gray")
    {
      sum += (p->GetValue(i * nc) + p->GetValue(i * nc + 1) + p->GetValue(i * nc + 2)) / 3.0;
    }
    else
    {
      sum += p->GetValue(i * nc + c);
    }
  }
  return n > 0 ? sum / n : 0.0;
}

/** Paint the rectangles (x, y, w, h from the top-left) black, in place. */
void MaskBoxes(vtkImageData* image, const std::vector<std::array<int, 4>>& boxes)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = p->GetNumberOfComponents();
  for (const auto& box : boxes)
  {
    for (int y = std::max(0, box[1]); y < std::min(dims[1], box[1] + box[3]); ++y)
    {
      for (int x = std::max(0, box[0]); x < std::min(dims[0], box[0] + box[2]); ++x)
      {
        const vtkIdType row = dims[1] - 1 - y;
        for (int c = 0; c < nc; ++c)
        {
          p->SetValue((row * dims[0] + x) * nc + c, 0);
        }
      }
    }
  }
}

bool WritePng(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

} // namespace

ViewerScript::ViewerScript(ViewerApp& app)
  : App(app)
{
}

bool ViewerScript::Fail(const std::string& message)
{
  std::cerr << "script line " << this->Line << ": FAIL: " << message << "\n";
  this->Failures++;
  return false;
}

bool ViewerScript::Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    return this->Fail(what);
  }
  std::cout << "script line " << this->Line << ": ok: " << what << "\n";
  return true;
}

int ViewerScript::RunFile(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    std::cerr << "raymarch-viewer: error: cannot read the script '" << path << "'\n";
    return 1;
  }
  this->ScriptDir = fs::absolute(path).parent_path().string();
  std::string line;
  int number = 0;
  while (std::getline(file, line))
  {
    ++number;
    this->RunLine(line, number);
  }
  std::cout << "script: " << number << " lines, " << this->Failures << " failure(s)\n";
  return this->Failures == 0 ? 0 : 1;
}

void ViewerScript::MouseEvent(unsigned long event, double x, double y)
{
  if (this->X11 && this->SendX11Mouse(event, x, y))
  {
    return;
  }
  vtkRenderWindowInteractor* interactor = this->App.GetInteractor();
  const int* size = this->App.GetWindow()->GetSize();
  const int vx = static_cast<int>(std::lround(x));
  const int vy = size[1] - 1 - static_cast<int>(std::lround(y)); // VTK counts from the bottom
  interactor->SetEventInformation(vx, vy, 0, 0, 0, 0, nullptr);
  interactor->InvokeEvent(event, nullptr);
}

void ViewerScript::KeyEvent(const std::string& sym, char code, bool ctrl, bool shift)
{
  if (this->X11 && this->SendX11Key(sym, code, ctrl, shift))
  {
    return;
  }
  // As vtkXRenderWindowInteractor sends a key: KeyPress, then Char, then KeyRelease.
  vtkRenderWindowInteractor* interactor = this->App.GetInteractor();
  const int* position = interactor->GetEventPosition();
  const int x = position[0];
  const int y = position[1];
  interactor->SetEventInformation(x, y, ctrl, shift, code, 0, sym.c_str());
  interactor->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
  if (code != 0)
  {
    interactor->InvokeEvent(vtkCommand::CharEvent, nullptr);
  }
  interactor->SetEventInformation(x, y, ctrl, shift, code, 0, sym.c_str());
  interactor->InvokeEvent(vtkCommand::KeyReleaseEvent, nullptr);
  interactor->SetEventInformation(x, y, 0, 0, 0, 0, nullptr);
}

#ifdef RAYMARCH_VIEWER_HAS_X11
namespace
{
/** Deliver the pending X events as vtkXRenderWindowInteractor's event loop would. */
void DispatchPending(vtkRenderWindowInteractor* interactor, Display* display)
{
  auto* x = vtkXRenderWindowInteractor::SafeDownCast(interactor);
  XSync(display, False);
  while (x && XPending(display) > 0)
  {
    XEvent event;
    XNextEvent(display, &event);
    x->DispatchEvent(&event);
  }
}
}

bool ViewerScript::SendX11Mouse(unsigned long event, double x, double y)
{
  vtkRenderWindow* window = this->App.GetWindow();
  auto* display = static_cast<Display*>(window->GetGenericDisplayId());
  const auto id = reinterpret_cast<Window>(window->GetGenericWindowId());
  if (!display || !id)
  {
    return false;
  }
  XEvent xevent;
  std::memset(&xevent, 0, sizeof(xevent));
  long mask = 0;
  int button = 0;
  switch (event)
  {
    case vtkCommand::LeftButtonPressEvent:
    case vtkCommand::LeftButtonReleaseEvent:
      button = 1;
      break;
    case vtkCommand::MiddleButtonPressEvent:
    case vtkCommand::MiddleButtonReleaseEvent:
      button = 2;
      break;
    case vtkCommand::RightButtonPressEvent:
    case vtkCommand::RightButtonReleaseEvent:
      button = 3;
      break;
    case vtkCommand::MouseWheelForwardEvent:
      button = 4;
      break;
    case vtkCommand::MouseWheelBackwardEvent:
      button = 5;
      break;
    default:
      break;
  }
  const bool press = event == vtkCommand::LeftButtonPressEvent ||
    event == vtkCommand::MiddleButtonPressEvent || event == vtkCommand::RightButtonPressEvent;
  const bool wheel = button >= 4;
  auto fill = [&](int type)
  {
    std::memset(&xevent, 0, sizeof(xevent));
    xevent.type = type;
    xevent.xany.display = display;
    xevent.xany.window = id;
    if (type == MotionNotify)
    {
      xevent.xmotion.x = static_cast<int>(std::lround(x));
      xevent.xmotion.y = static_cast<int>(std::lround(y));
      xevent.xmotion.state = this->X11Buttons;
      xevent.xmotion.same_screen = True;
      xevent.xmotion.root = DefaultRootWindow(display);
      mask = PointerMotionMask | ButtonMotionMask;
    }
    else
    {
      xevent.xbutton.x = static_cast<int>(std::lround(x));
      xevent.xbutton.y = static_cast<int>(std::lround(y));
      xevent.xbutton.button = static_cast<unsigned int>(button);
      xevent.xbutton.state = this->X11Buttons;
      xevent.xbutton.same_screen = True;
      xevent.xbutton.root = DefaultRootWindow(display);
      mask = type == ButtonPress ? ButtonPressMask : ButtonReleaseMask;
    }
    XSendEvent(display, id, True, mask, &xevent);
  };
  if (event == vtkCommand::MouseMoveEvent)
  {
    fill(MotionNotify);
  }
  else if (wheel)
  {
    fill(ButtonPress);
    fill(ButtonRelease);
  }
  else if (button > 0)
  {
    fill(press ? ButtonPress : ButtonRelease);
    const unsigned int bit = Button1Mask << (button - 1);
    this->X11Buttons = press ? (this->X11Buttons | bit) : (this->X11Buttons & ~bit);
  }
  else
  {
    return false;
  }
  DispatchPending(this->App.GetInteractor(), display);
  return true;
}

bool ViewerScript::SendX11Key(const std::string& sym, char code, bool ctrl, bool shift)
{
  vtkRenderWindow* window = this->App.GetWindow();
  auto* display = static_cast<Display*>(window->GetGenericDisplayId());
  const auto id = reinterpret_cast<Window>(window->GetGenericWindowId());
  if (!display || !id)
  {
    return false;
  }
  // Printable ASCII: the keysym is the character itself; else the name (Return, Left...).
  const KeySym keysym = sym.size() == 1 ? static_cast<KeySym>(static_cast<unsigned char>(sym[0]))
                                        : XStringToKeysym(sym.c_str());
  const KeyCode keycode = keysym == NoSymbol ? 0 : XKeysymToKeycode(display, keysym);
  if (keycode == 0)
  {
    return false; // not on this keyboard: the interactor's path instead
  }
  unsigned int state = (ctrl ? ControlMask : 0) | (shift ? ShiftMask : 0);
  XEvent xevent;
  std::memset(&xevent, 0, sizeof(xevent));
  xevent.xkey.display = display;
  xevent.xkey.window = id;
  xevent.xkey.keycode = keycode;
  xevent.xkey.same_screen = True;
  xevent.xkey.root = DefaultRootWindow(display);
  if (XLookupKeysym(&xevent.xkey, 0) != keysym && XLookupKeysym(&xevent.xkey, 1) == keysym)
  {
    state |= ShiftMask; // '_', ':', capitals...
  }
  const int* position = this->App.GetInteractor()->GetEventPosition();
  const int* size = this->App.GetWindow()->GetSize();
  xevent.xkey.x = position[0];
  xevent.xkey.y = size[1] - 1 - position[1];
  xevent.xkey.state = state;
  (void)code;
  for (int type : { KeyPress, KeyRelease })
  {
    xevent.type = type;
    XSendEvent(display, id, True, type == KeyPress ? KeyPressMask : KeyReleaseMask, &xevent);
  }
  DispatchPending(this->App.GetInteractor(), display);
  return true;
}
#else
bool ViewerScript::SendX11Mouse(unsigned long, double, double)
{
  return false;
}

bool ViewerScript::SendX11Key(const std::string&, char, bool, bool)
{
  return false;
}
#endif

bool ViewerScript::Position(const std::vector<std::string>& words, size_t& i, double xy[2])
{
  if (i >= words.size())
  {
    return this->Fail("a position is missing");
  }
  double x = 0.0;
  double y = 0.0;
  if (i + 1 < words.size() && ParseNumber(words[i], x) && ParseNumber(words[i + 1], y))
  {
    xy[0] = x;
    xy[1] = y;
    i += 2;
    return true;
  }
  std::array<float, 4> rect;
  if (!this->App.GetItemRect(words[i], rect))
  {
    return this->Fail("no panel item labelled '" + words[i] + "' in the last frame");
  }
  xy[0] = rect[0] + 0.5 * rect[2];
  xy[1] = rect[1] + 0.5 * rect[3];
  i += 1;
  return true;
}

bool ViewerScript::Region(const std::string& text, vtkImageData* image, int box[4])
{
  int dims[3];
  image->GetDimensions(dims);
  const std::array<int, 4> view = this->App.GetViewRect();
  if (text == "all")
  {
    box[0] = 0;
    box[1] = 0;
    box[2] = dims[0];
    box[3] = dims[1];
  }
  else if (text == "view" || text == "left" || text == "right")
  {
    // Below the line where the view's label is written.
    box[0] = view[0];
    box[1] = ViewerApp::ViewLabelHeight;
    box[2] = view[2];
    box[3] = dims[1] - ViewerApp::ViewLabelHeight;
    if (text != "view")
    {
      box[2] = view[2] / 2;
      box[0] = text == "left" ? view[0] : view[0] + view[2] - box[2];
    }
  }
  else if (text == "panel")
  {
    box[0] = 0;
    box[1] = 0;
    box[2] = view[0];
    box[3] = dims[1];
  }
  else
  {
    std::istringstream in(text);
    char comma = 0;
    if (!(in >> box[0] >> comma >> box[1] >> comma >> box[2] >> comma >> box[3]))
    {
      return this->Fail("bad region '" + text + "' (view, panel, all, left, right or x,y,w,h)");
    }
  }
  if (box[0] < 0 || box[1] < 0 || box[2] <= 0 || box[3] <= 0 || box[0] + box[2] > dims[0] ||
    box[1] + box[3] > dims[1])
  {
    return this->Fail("region '" + text + "' is outside the image");
  }
  return true;
}

bool ViewerScript::RunLine(const std::string& rawLine, int number)
{
  this->Line = number;
  const std::map<std::string, std::string> own = { { "SCRIPT_DIR", this->ScriptDir } };
  std::vector<std::string> words = Words(rawLine);
  for (std::string& word : words)
  {
    word = Expand(word, own);
  }
  if (words.empty())
  {
    return true;
  }
  const std::string& command = words[0];
  auto need = [&](size_t count) -> bool
  {
    if (words.size() < count + 1)
    {
      return this->Fail("'" + command + "' needs " + std::to_string(count) + " argument(s)");
    }
    return true;
  };
  auto image = [&](const std::string& name) -> vtkImageData*
  {
    auto it = this->Captures.find(name);
    if (it == this->Captures.end())
    {
      this->Fail("no capture named '" + name + "'");
      return nullptr;
    }
    return it->second;
  };
  auto button = [](const std::string& name, unsigned long& press, unsigned long& release)
  {
    press = vtkCommand::LeftButtonPressEvent;
    release = vtkCommand::LeftButtonReleaseEvent;
    if (name == "right")
    {
      press = vtkCommand::RightButtonPressEvent;
      release = vtkCommand::RightButtonReleaseEvent;
    }
    else if (name == "middle")
    {
      press = vtkCommand::MiddleButtonPressEvent;
      release = vtkCommand::MiddleButtonReleaseEvent;
    }
    return name == "left" || name == "right" || name == "middle";
  };

  if (command == "move" || command == "click")
  {
    size_t i = 1;
    double xy[2];
    if (!this->Position(words, i, xy))
    {
      return false;
    }
    this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0], xy[1]);
    if (command == "click")
    {
      unsigned long press = 0;
      unsigned long release = 0;
      if (!button(i < words.size() ? words[i] : "left", press, release))
      {
        return this->Fail("unknown button '" + words[i] + "'");
      }
      this->MouseEvent(press, xy[0], xy[1]);
      this->MouseEvent(release, xy[0], xy[1]);
    }
    return true;
  }
  if (command == "drag" || command == "drag-plane")
  {
    size_t i = 1;
    double xy[2];
    if (command == "drag-plane")
    {
      // drag-plane N PART DX DY [STEPS] [BUTTON], PART: surface (push along the normal; the
      // plane must be the selected entity) or origin (the sphere: slides in the plane).
      double n = 0;
      if (!need(4) || !ParseNumber(words[1], n) ||
        !this->App.GetPlaneHandle(static_cast<int>(n) - 1, words[2], xy))
      {
        return this->Fail("drag-plane N PART DX DY: N is 1 or 2, PART surface or origin");
      }
      i = 3;
    }
    else if (!this->Position(words, i, xy))
    {
      return false;
    }
    double dx = 0.0;
    double dy = 0.0;
    if (i + 1 >= words.size() || !ParseNumber(words[i], dx) || !ParseNumber(words[i + 1], dy))
    {
      return this->Fail(command + ": DX DY expected");
    }
    i += 2;
    double steps = 8;
    if (i < words.size() && ParseNumber(words[i], steps))
    {
      ++i;
    }
    unsigned long press = 0;
    unsigned long release = 0;
    if (!button(i < words.size() ? words[i] : "left", press, release))
    {
      return this->Fail("unknown button '" + words[i] + "'");
    }
    const int n = std::max(1, static_cast<int>(steps));
    this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0], xy[1]);
    this->MouseEvent(press, xy[0], xy[1]);
    for (int k = 1; k <= n; ++k)
    {
      this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0] + dx * k / n, xy[1] + dy * k / n);
    }
    this->MouseEvent(release, xy[0] + dx, xy[1] + dy);
    return true;
  }
  if (command == "wheel")
  {
    size_t i = 1;
    double xy[2];
    double n = 0;
    if (!this->Position(words, i, xy) || i >= words.size() || !ParseNumber(words[i], n))
    {
      return this->Fail("wheel POS N");
    }
    this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0], xy[1]);
    for (int k = 0; k < std::abs(static_cast<int>(n)); ++k)
    {
      this->MouseEvent(
        n > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent,
        xy[0],
        xy[1]);
    }
    return true;
  }
  if (command == "key")
  {
    if (!need(1))
    {
      return false;
    }
    // [ctrl+][shift+]KEYSYM
    std::string sym = words[1];
    bool ctrl = false;
    bool shift = false;
    for (bool found = true; found;)
    {
      found = false;
      for (const char* prefix : { "ctrl+", "shift+" })
      {
        if (sym.size() > std::strlen(prefix) && sym.rfind(prefix, 0) == 0)
        {
          (prefix[0] == 'c' ? ctrl : shift) = true;
          sym = sym.substr(std::strlen(prefix));
          found = true;
        }
      }
    }
    char code = 0;
    if (sym.size() == 1)
    {
      code = sym[0];
    }
    else if (sym == "Return" || sym == "KP_Enter")
    {
      code = '\r';
    }
    else if (sym == "BackSpace")
    {
      code = '\b';
    }
    else if (sym == "Tab")
    {
      code = '\t';
    }
    else if (sym == "Escape")
    {
      code = 27;
    }
    else if (sym == "space")
    {
      code = ' ';
    }
    this->KeyEvent(sym, code, ctrl, shift);
    return true;
  }
  if (command == "type")
  {
    if (!need(1))
    {
      return false;
    }
    for (char c : words[1])
    {
      this->KeyEvent(c == ' ' ? std::string("space") : std::string(1, c), c, false, false);
    }
    return true;
  }
  if (command == "render")
  {
    this->App.RenderFrame(ViewerApp::FrameKind::Auto);
    return true;
  }
  if (command == "resize")
  {
    double w = 0;
    double h = 0;
    if (!need(2) || !ParseNumber(words[1], w) || !ParseNumber(words[2], h) || w < 64 || h < 64)
    {
      return this->Fail("resize W H");
    }
    this->App.GetWindow()->SetSize(static_cast<int>(w), static_cast<int>(h));
    this->App.GetInteractor()->UpdateSize(static_cast<int>(w), static_cast<int>(h));
    this->App.RenderFrame(ViewerApp::FrameKind::Auto);
    return true;
  }
  if (command == "capture")
  {
    if (!need(1))
    {
      return false;
    }
    this->Captures[words[1]] = this->App.Capture();
    return true;
  }
  if (command == "save-capture" || command == "screenshot")
  {
    const bool named = command == "save-capture";
    if (!need(named ? 2 : 1))
    {
      return false;
    }
    vtkSmartPointer<vtkImageData> shot =
      named ? vtkSmartPointer<vtkImageData>(image(words[1])) : this->App.Capture();
    const std::string& file = words[named ? 2 : 1];
    if (!shot)
    {
      return false;
    }
    return this->Check(WritePng(shot, file), "wrote " + file);
  }
  if (command == "expect")
  {
    if (!need(3))
    {
      return false;
    }
    std::string value;
    if (!this->App.GetState(words[1], value))
    {
      return this->Fail("unknown state '" + words[1] + "'");
    }
    const std::string& op = words[2];
    const std::string& want = words[3];
    const std::string what = words[1] + " = '" + value + "' " + op + " '" + want + "'";
    if (op == "contains" || op == "!contains")
    {
      const bool has = value.find(want) != std::string::npos;
      return this->Check(op == "contains" ? has : !has, what);
    }
    double a = 0.0;
    double b = 0.0;
    bool known = false;
    if (ParseNumber(value, a) && ParseNumber(want, b))
    {
      const bool ok = ::Compare(a, op, b, known);
      return known ? this->Check(ok, what) : this->Fail("unknown operator '" + op + "'");
    }
    if (op == "==" || op == "!=")
    {
      return this->Check((value == want) == (op == "=="), what);
    }
    return this->Fail(what + ": not numbers");
  }
  if (command == "note" || command == "expect-changed" || command == "expect-unchanged")
  {
    if (!need(1))
    {
      return false;
    }
    std::string value;
    if (!this->App.GetState(words[1], value))
    {
      return this->Fail("unknown state '" + words[1] + "'");
    }
    if (command == "note")
    {
      this->Notes[words[1]] = value;
      return true;
    }
    auto it = this->Notes.find(words[1]);
    if (it == this->Notes.end())
    {
      return this->Fail("'" + words[1] + "' was not noted");
    }
    const bool changed = it->second != value;
    return this->Check(command == "expect-changed" ? changed : !changed,
      words[1] + ": '" + it->second + "' -> '" + value + "'");
  }
  if (command == "expect-diff" || command == "expect-psnr")
  {
    if (!need(5))
    {
      return false;
    }
    vtkImageData* a = image(words[1]);
    vtkImageData* b = image(words[2]);
    // REGION, or REGION_A:REGION_B (e.g. left:right, the two halves of side by side).
    const auto colon = words[3].find(':');
    const std::string regionA = words[3].substr(0, colon);
    const std::string regionB = colon == std::string::npos ? regionA : words[3].substr(colon + 1);
    int boxA[4];
    int boxB[4];
    double want = 0.0;
    if (!a || !b || !this->Region(regionA, a, boxA) || !this->Region(regionB, b, boxB) ||
      !ParseNumber(words[5], want))
    {
      return false;
    }
    if (boxA[2] != boxB[2] || boxA[3] != boxB[3])
    {
      return this->Fail("the regions " + words[3] + " differ in size");
    }
    vtkSmartPointer<vtkImageData> ca = Crop(a, boxA);
    vtkSmartPointer<vtkImageData> cb = Crop(b, boxB);
    double value = 0.0;
    if (command == "expect-diff")
    {
      value = MeanDifference(ca, cb);
    }
    else
    {
      const vtkRayMarchImageMetrics::Result r = vtkRayMarchImageMetrics::Compare(ca, cb);
      if (!r.Valid)
      {
        return this->Fail("cannot compare: " + r.Error);
      }
      value = std::isinf(r.PSNR) ? 1000.0 : r.PSNR;
      std::cout << "  " << vtkRayMarchImageMetrics::Format(r) << "\n";
    }
    bool known = false;
    const bool ok = ::Compare(value, words[4], want, known);
    std::ostringstream what;
    what << command.substr(7) << "(" << words[1] << ", " << words[2] << ", " << words[3]
         << ") = " << std::fixed << std::setprecision(3) << value << " " << words[4] << " " << want;
    return known ? this->Check(ok, what.str()) : this->Fail("unknown operator '" + words[4] + "'");
  }
  if (command == "expect-mean")
  {
    if (!need(5))
    {
      return false;
    }
    vtkImageData* a = image(words[1]);
    int box[4];
    double want = 0.0;
    if (!a || !this->Region(words[2], a, box) || !ParseNumber(words[5], want))
    {
      return false;
    }
    bool known = false;
    const double value = Mean(Crop(a, box), words[3], known);
    if (!known)
    {
      return this->Fail("channel '" + words[3] + "' (r, g, b or gray)");
    }
    const bool ok = ::Compare(value, words[4], want, known);
    std::ostringstream what;
    what << "mean " << words[3] << "(" << words[1] << ", " << words[2] << ") = " << std::fixed
         << std::setprecision(3) << value << " " << words[4] << " " << want;
    return known ? this->Check(ok, what.str()) : this->Fail("unknown operator '" + words[4] + "'");
  }
  if (command == "expect-item")
  {
    std::array<float, 4> rect;
    return need(1) && this->Check(this->App.GetItemRect(words[1], rect), "item '" + words[1] + "'");
  }
  if (command == "baseline")
  {
    if (!need(3))
    {
      return false;
    }
    double minPsnr = 0.0;
    double minWithin2 = 0.0;
    if (!ParseNumber(words[2], minPsnr) || !ParseNumber(words[3], minWithin2))
    {
      return this->Fail("baseline FILE MIN_PSNR MIN_WITHIN2");
    }
    // The texts that change from run to run (timings) are masked in both images.
    std::vector<std::array<int, 4>> boxes;
    for (const std::string& key : this->App.GetDynamicItems())
    {
      std::array<float, 4> rect;
      if (this->App.GetItemRect(key, rect))
      {
        // The text may be longer or shorter in another run: up to the panel's right edge.
        const int x = static_cast<int>(std::floor(rect[0]));
        boxes.push_back({ x,
          static_cast<int>(std::floor(rect[1])) - 1, // descenders pass the line by a pixel
          std::max(static_cast<int>(std::ceil(rect[2])), ViewerApp::PanelWidth - 16 - x),
          static_cast<int>(std::ceil(rect[3])) + 3 });
      }
    }
    vtkSmartPointer<vtkImageData> current = this->App.Capture();
    MaskBoxes(current, boxes);
    const std::string& file = words[1];
    std::error_code ec;
    if (!fs::exists(file, ec))
    {
      const bool written = WritePng(current, file);
      std::cout << "script line " << this->Line << ": the baseline " << file << " was missing: "
                << (written ? "written (look at it, then keep it)" : "cannot write it") << "\n";
      return written || this->Fail("cannot write the baseline " + file);
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkNew<vtkImageData> expected;
    expected->DeepCopy(reader->GetOutput());
    const vtkRayMarchImageMetrics::Result r = vtkRayMarchImageMetrics::Compare(current, expected);
    // This run's image, for a look when the comparison fails: in $VIEWER_OUT (else here).
    const char* outDir = std::getenv("VIEWER_OUT");
    const std::string out = ((outDir && *outDir ? fs::path(outDir) : fs::path(".")) /
      (fs::path(file).filename().replace_extension("").string() + ".new.png"))
                              .string();
    if (!r.Valid)
    {
      WritePng(current, out);
      return this->Fail("baseline " + file + ": " + r.Error + " (this run: " + out + ")");
    }
    std::ostringstream what;
    what << "baseline " << file << ": " << vtkRayMarchImageMetrics::Format(r)
         << "; needs PSNR >= " << minPsnr << " dB and " << 100.0 * minWithin2 << "% within 2/255";
    const bool ok = r.PSNR >= minPsnr && r.Within2 >= minWithin2;
    if (!ok)
    {
      WritePng(current, out);
      what << " (this run: " << fs::absolute(out).string() << ")";
    }
    return this->Check(ok, what.str());
  }
  if (command == "save-volume")
  {
    std::string error;
    if (!need(1))
    {
      return false;
    }
    return this->App.SaveVolume(words[1], error) ? this->Check(true, "saved " + words[1])
                                                 : this->Fail(error);
  }
  if (command == "dump-layout")
  {
    for (const auto& item : this->App.GetItemRects())
    {
      std::cout << "  \"" << item.first << "\" " << item.second[0] << " " << item.second[1] << " "
                << item.second[2] << " x " << item.second[3] << "\n";
    }
    return true;
  }
  if (command == "x11")
  {
    // x11 on: send the events to the X server (XSendEvent) and let vtkXRenderWindowInteractor
    // turn them into VTK events, as in an interactive session.
#ifdef RAYMARCH_VIEWER_HAS_X11
    if (!need(1))
    {
      return false;
    }
    this->X11 = words[1] == "on";
    if (this->X11)
    {
      // What is already queued (the window's map and expose events) first.
      DispatchPending(this->App.GetInteractor(),
        static_cast<Display*>(this->App.GetWindow()->GetGenericDisplayId()));
    }
    return this->Check(
      !this->X11 || vtkXRenderWindowInteractor::SafeDownCast(this->App.GetInteractor()),
      std::string("x11 ") + words[1]);
#else
    return this->Fail("x11: this viewer was built without X11");
#endif
  }
  if (command == "echo")
  {
    for (size_t i = 1; i < words.size(); ++i)
    {
      std::cout << (i > 1 ? " " : "") << words[i];
    }
    std::cout << "\n";
    return true;
  }
  return this->Fail("unknown command '" + command + "'");
}
