// The scripted session's input: mouse and key events through the interactor (or, after
// `x11 on`, through the X server: ViewerScriptX11.cxx).

#include "ViewerScript.h"

#include "ViewerApp.h"

#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace
{

/** The press and release events of a button name; false when it is none of the three. */
bool ButtonEvents(const std::string& name, unsigned long& press, unsigned long& release)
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
}

/** The character a key sends (0 for none): printable keys, Return, BackSpace... */
char KeyCharacter(const std::string& sym)
{
  if (sym.size() == 1)
  {
    return sym[0];
  }
  if (sym == "Return" || sym == "KP_Enter")
  {
    return '\r';
  }
  if (sym == "BackSpace")
  {
    return '\b';
  }
  if (sym == "Tab")
  {
    return '\t';
  }
  if (sym == "Escape")
  {
    return 27;
  }
  if (sym == "space")
  {
    return ' ';
  }
  return 0;
}

} // namespace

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

bool ViewerScript::MoveOrClick(const Words& words)
{
  size_t i = 1;
  double xy[2];
  if (!this->Position(words, i, xy))
  {
    return false;
  }
  this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0], xy[1]);
  if (words[0] == "click")
  {
    unsigned long press = 0;
    unsigned long release = 0;
    if (!ButtonEvents(i < words.size() ? words[i] : "left", press, release))
    {
      return this->Fail("unknown button '" + words[i] + "'");
    }
    this->MouseEvent(press, xy[0], xy[1]);
    this->MouseEvent(release, xy[0], xy[1]);
  }
  return true;
}

bool ViewerScript::Drag(const Words& words)
{
  const std::string& command = words[0];
  size_t i = 1;
  double xy[2];
  if (command == "drag-plane")
  {
    // drag-plane N PART DX DY [STEPS] [BUTTON], PART: surface (push along the normal; the
    // plane must be the selected entity) or origin (the sphere: slides in the plane).
    double n = 0;
    if (!this->Need(words, 4) || !ParseNumber(words[1], n) ||
      !this->App.GetScene().GetPlaneHandle(static_cast<int>(n) - 1, words[2], xy))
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
  double moves = 8;
  if (i < words.size() && ParseNumber(words[i], moves))
  {
    ++i;
  }
  unsigned long press = 0;
  unsigned long release = 0;
  if (!ButtonEvents(i < words.size() ? words[i] : "left", press, release))
  {
    return this->Fail("unknown button '" + words[i] + "'");
  }
  const int n = std::max(1, static_cast<int>(moves));
  this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0], xy[1]);
  this->MouseEvent(press, xy[0], xy[1]);
  for (int k = 1; k <= n; ++k)
  {
    this->MouseEvent(vtkCommand::MouseMoveEvent, xy[0] + dx * k / n, xy[1] + dy * k / n);
  }
  this->MouseEvent(release, xy[0] + dx, xy[1] + dy);
  return true;
}

bool ViewerScript::Wheel(const Words& words)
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

bool ViewerScript::Key(const Words& words)
{
  if (!this->Need(words, 1))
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
  this->KeyEvent(sym, KeyCharacter(sym), ctrl, shift);
  return true;
}

bool ViewerScript::Type(const Words& words)
{
  if (!this->Need(words, 1))
  {
    return false;
  }
  for (char c : words[1])
  {
    this->KeyEvent(c == ' ' ? std::string("space") : std::string(1, c), c, false, false);
  }
  return true;
}
