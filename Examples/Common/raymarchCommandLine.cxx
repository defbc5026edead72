#include "raymarchCommandLine.h"

#include "raymarchPresets.h" // JoinPresetNames

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

bool ParseInt(const std::string& text, long long& value)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size();
}

bool ParseDouble(const std::string& text, double& value)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

int ParseSide(const std::string& option,
  const std::string& text,
  const std::string& whole,
  int low,
  int high,
  const char* forms)
{
  long long value = 0;
  if (!ParseInt(text, value))
  {
    throw UsageError(option + ": '" + whole + "' is not a size (" + forms + ", whole numbers)");
  }
  if (value < low || value > high)
  {
    throw UsageError(option + ": " + text + " is out of range (" + std::to_string(low) + ".." +
      std::to_string(high) + ")");
  }
  return static_cast<int>(value);
}

std::string CheckChoice(const std::string& option,
  const std::string& value,
  const std::vector<std::string>& choices)
{
  if (std::find(choices.begin(), choices.end(), value) == choices.end())
  {
    throw UsageError(
      option + ": unknown value '" + value + "' (one of " + JoinPresetNames(choices, ", ") + ")");
  }
  return value;
}

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
  {
    return std::string();
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string Lower(std::string text)
{
  std::transform(text.begin(),
    text.end(),
    text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Join3(const double v[3])
{
  std::ostringstream os;
  os << v[0] << " " << v[1] << " " << v[2];
  return os.str();
}

std::string DescribeBytes(double bytes)
{
  static const char* const units[] = { "KiB", "MiB", "GiB", "TiB", "PiB", "EiB" };
  std::ostringstream os;
  os << std::fixed << std::setprecision(0) << bytes << " bytes";
  if (bytes >= 1024.0)
  {
    int unit = 0;
    double scaled = bytes / 1024.0;
    while (scaled >= 1024.0 && unit < 5)
    {
      scaled /= 1024.0;
      ++unit;
    }
    os << " (" << std::setprecision(1) << scaled << " " << units[unit] << ")";
  }
  return os.str();
}

void CheckDisplay(vtkRenderWindow* window)
{
  if (!window->IsA("vtkXOpenGLRenderWindow"))
  {
    return;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw RuntimeError("no X display (DISPLAY is not set): run it under 'xvfb-run -a'");
  }
  const std::string name = display;
  if (name.size() > 1 && name[0] == ':')
  {
    const std::string number = name.substr(1, name.find('.') - 1);
    long long n = 0;
    if (ParseInt(number, n) && !fs::exists("/tmp/.X11-unix/X" + number))
    {
      throw RuntimeError(
        "no X server for DISPLAY=" + name + ": start one or run it under 'xvfb-run -a'");
    }
  }
}

void RenderErrors::Execute(vtkObject*, unsigned long, void* callData)
{
  if (!this->First.empty())
  {
    return;
  }
  std::istringstream lines(callData ? static_cast<const char*>(callData) : "unknown error");
  std::string line;
  while (std::getline(lines, line))
  {
    if (line.find_first_not_of(" \t\r") != std::string::npos && line.rfind("ERROR: In ", 0) != 0)
    {
      this->First = line;
      break;
    }
  }
  if (this->First.empty())
  {
    this->First = "unknown error";
  }
}

void RenderErrors::Start()
{
  if (!this->Observing)
  {
    this->Tag = vtkOutputWindow::GetInstance()->AddObserver(vtkCommand::ErrorEvent, this);
    this->Observing = true;
  }
}

void RenderErrors::Stop()
{
  if (this->Observing)
  {
    vtkOutputWindow::GetInstance()->RemoveObserver(this->Tag);
    this->Observing = false;
  }
}

vtkSmartPointer<vtkImageData> CaptureImage(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

bool WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  std::error_code ec;
  return writer->GetErrorCode() == 0 && fs::exists(path, ec) && fs::file_size(path, ec) != 0;
}
