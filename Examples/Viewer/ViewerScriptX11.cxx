// The scripted session's X11 path (`x11 on`): events sent to the X server with XSendEvent
// come back through vtkXRenderWindowInteractor, as in an interactive session.

#include "ViewerScript.h"

#include "ViewerApp.h"

#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#ifdef RAYMARCH_VIEWER_HAS_X11
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <vtkXRenderWindowInteractor.h>
#endif

#include <cmath>
#include <cstring>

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

bool ViewerScript::X11Mode(const Words& words)
{
  // x11 on: send the events to the X server (XSendEvent) and let vtkXRenderWindowInteractor
  // turn them into VTK events, as in an interactive session.
#ifdef RAYMARCH_VIEWER_HAS_X11
  if (!this->Need(words, 1))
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
  (void)words;
  return this->Fail("x11: this viewer was built without X11");
#endif
}
