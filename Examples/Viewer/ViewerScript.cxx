#include "ViewerScript.h"

#include "ViewerApp.h"
#include "ViewerScriptImages.h"
#include "ViewerVolumeWriter.h"

#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace
{

/** Split a line into words; "quoted words" keep their spaces; '#' outside quotes ends it. */
std::vector<std::string> SplitWords(const std::string& line)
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

} // namespace

const std::map<std::string, ViewerScript::Handler>& ViewerScript::Commands()
{
  static const std::map<std::string, Handler> commands = {
    { "move", &ViewerScript::MoveOrClick },
    { "click", &ViewerScript::MoveOrClick },
    { "drag", &ViewerScript::Drag },
    { "drag-plane", &ViewerScript::Drag },
    { "wheel", &ViewerScript::Wheel },
    { "key", &ViewerScript::Key },
    { "type", &ViewerScript::Type },
    { "x11", &ViewerScript::X11Mode },
    { "render", &ViewerScript::Render },
    { "idle", &ViewerScript::Idle },
    { "frame-times", &ViewerScript::FrameTimes },
    { "print", &ViewerScript::Print },
    { "resize", &ViewerScript::Resize },
    { "capture", &ViewerScript::KeepCapture },
    { "save-capture", &ViewerScript::WriteImage },
    { "screenshot", &ViewerScript::WriteImage },
    { "expect", &ViewerScript::Expect },
    { "note", &ViewerScript::NoteOrCompare },
    { "expect-changed", &ViewerScript::NoteOrCompare },
    { "expect-unchanged", &ViewerScript::NoteOrCompare },
    { "expect-diff", &ViewerScript::ExpectImages },
    { "expect-psnr", &ViewerScript::ExpectImages },
    { "expect-mean", &ViewerScript::ExpectMean },
    { "expect-item", &ViewerScript::ExpectItem },
    { "baseline", &ViewerScript::Baseline },
    { "save-volume", &ViewerScript::WriteVolume },
    { "dump-layout", &ViewerScript::DumpLayout },
    { "echo", &ViewerScript::Echo },
  };
  return commands;
}

ViewerScript::ViewerScript(ViewerApp& app)
  : App(app)
  , StateTable(app)
{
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

bool ViewerScript::RunLine(const std::string& rawLine, int number)
{
  this->Line = number;
  const std::map<std::string, std::string> own = { { "SCRIPT_DIR", this->ScriptDir } };
  std::vector<std::string> words = SplitWords(rawLine);
  for (std::string& word : words)
  {
    word = Expand(word, own);
  }
  if (words.empty())
  {
    return true;
  }
  const auto command = Commands().find(words[0]);
  if (command == Commands().end())
  {
    return this->Fail("unknown command '" + words[0] + "'");
  }
  return (this->*(command->second))(words);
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

bool ViewerScript::Need(const Words& words, size_t count)
{
  if (words.size() < count + 1)
  {
    return this->Fail("'" + words[0] + "' needs " + std::to_string(count) + " argument(s)");
  }
  return true;
}

bool ViewerScript::ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end && end != text.c_str() && *end == '\0' && std::isfinite(value);
}

vtkImageData* ViewerScript::Kept(const std::string& name)
{
  auto it = this->Captures.find(name);
  if (it == this->Captures.end())
  {
    this->Fail("no capture named '" + name + "'");
    return nullptr;
  }
  return it->second;
}

bool ViewerScript::State(const std::string& key, std::string& value)
{
  return this->StateTable.Get(key, value) || this->Fail("unknown state '" + key + "'");
}

bool ViewerScript::Position(const Words& words, size_t& i, double xy[2])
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
  if (!this->App.GetPanel().GetItemRect(words[i], rect))
  {
    return this->Fail("no panel item labelled '" + words[i] + "' in the last frame");
  }
  xy[0] = rect[0] + 0.5 * rect[2];
  xy[1] = rect[1] + 0.5 * rect[3];
  const int* size = this->App.GetWindow()->GetSize();
  if (xy[0] < 0.0 || xy[1] < 0.0 || xy[0] >= size[0] || xy[1] >= size[1])
  {
    return this->Fail("panel item '" + words[i] + "' is outside the " + std::to_string(size[0]) +
      "x" + std::to_string(size[1]) + " window (a taller window shows it)");
  }
  i += 1;
  return true;
}

bool ViewerScript::Region(const std::string& text, vtkImageData* image, int box[4])
{
  int dims[3];
  image->GetDimensions(dims);
  const std::array<int, 4> view = this->App.GetScene().GetViewRect();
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
    box[1] = ViewerPanel::ViewLabelHeight;
    box[2] = view[2];
    box[3] = dims[1] - ViewerPanel::ViewLabelHeight;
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

bool ViewerScript::Render(const Words&)
{
  this->App.RenderFrame(ViewerApp::FrameKind::Auto);
  return true;
}

bool ViewerScript::Idle(const Words& words)
{
  // What the event loop does while the mouse rests: it fires the repeating refinement timer
  // every ViewerApp::RefineTimerMs (vtkXRenderWindowInteractor's FireTimers is not public, so
  // the TimerEvent goes through InvokeEvent, as the other synthetic events here).
  double seconds = 0.0;
  if (!this->Need(words, 1) || !ParseNumber(words[1], seconds) || seconds < 0.0)
  {
    return this->Fail("usage: idle SECONDS");
  }
  const double end = ViewerSeconds() + seconds;
  while (ViewerSeconds() < end && this->App.IsRefinementPending())
  {
    int timerId = this->App.GetRefineTimerId();
    this->App.GetInteractor()->InvokeEvent(vtkCommand::TimerEvent, &timerId);
    std::this_thread::sleep_for(std::chrono::milliseconds(ViewerApp::RefineTimerMs));
  }
  return true;
}

bool ViewerScript::FrameTimes(const Words& words)
{
  if (words.size() != 2 || words[1] != "reset")
  {
    return this->Fail("usage: frame-times reset");
  }
  this->App.ResetFrameTimes();
  return true;
}

bool ViewerScript::Print(const Words& words)
{
  if (!this->Need(words, 1))
  {
    return false;
  }
  for (size_t i = 1; i < words.size(); ++i)
  {
    std::string value;
    if (!this->State(words[i], value))
    {
      return false;
    }
    std::cout << words[i] << " = " << value << "\n";
  }
  return true;
}

bool ViewerScript::Resize(const Words& words)
{
  double w = 0;
  double h = 0;
  if (!this->Need(words, 2) || !ParseNumber(words[1], w) || !ParseNumber(words[2], h) || w < 64 ||
    h < 64)
  {
    return this->Fail("resize W H");
  }
  this->App.GetWindow()->SetSize(static_cast<int>(w), static_cast<int>(h));
  this->App.GetInteractor()->UpdateSize(static_cast<int>(w), static_cast<int>(h));
  this->App.RenderFrame(ViewerApp::FrameKind::Auto);
  return true;
}

bool ViewerScript::KeepCapture(const Words& words)
{
  if (!this->Need(words, 1))
  {
    return false;
  }
  this->Captures[words[1]] = this->App.Capture();
  return true;
}

bool ViewerScript::WriteImage(const Words& words)
{
  const bool named = words[0] == "save-capture";
  if (!this->Need(words, named ? 2 : 1))
  {
    return false;
  }
  vtkSmartPointer<vtkImageData> shot =
    named ? vtkSmartPointer<vtkImageData>(this->Kept(words[1])) : this->App.Capture();
  const std::string& file = words[named ? 2 : 1];
  if (!shot)
  {
    return false;
  }
  return this->Check(WritePng(shot, file), "wrote " + file);
}

bool ViewerScript::WriteVolume(const Words& words)
{
  std::string error;
  if (!this->Need(words, 1))
  {
    return false;
  }
  return SaveVolume(this->App.GetVolume().Image, words[1], error)
    ? this->Check(true, "saved " + words[1])
    : this->Fail(error);
}

bool ViewerScript::DumpLayout(const Words&)
{
  for (const auto& item : this->App.GetPanel().GetItemRects())
  {
    std::cout << "  \"" << item.first << "\" " << item.second[0] << " " << item.second[1] << " "
              << item.second[2] << " x " << item.second[3] << "\n";
  }
  return true;
}

bool ViewerScript::Echo(const Words& words)
{
  for (size_t i = 1; i < words.size(); ++i)
  {
    std::cout << (i > 1 ? " " : "") << words[i];
  }
  std::cout << "\n";
  return true;
}
