// The scripted session's checks: the viewer's state (`expect`, `note`), the images
// (`expect-diff`, `expect-psnr`, `expect-mean`, `baseline`) and the panel's items.

#include "ViewerScript.h"

#include "ViewerApp.h"
#include "ViewerScriptImages.h"

#include "vtkRayMarchImageMetrics.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace
{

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

} // namespace

bool ViewerScript::Expect(const Words& words)
{
  std::string value;
  if (!this->Need(words, 3) || !this->State(words[1], value))
  {
    return false;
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

bool ViewerScript::NoteOrCompare(const Words& words)
{
  std::string value;
  if (!this->Need(words, 1) || !this->State(words[1], value))
  {
    return false;
  }
  const std::string& command = words[0];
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

bool ViewerScript::ExpectImages(const Words& words)
{
  if (!this->Need(words, 5))
  {
    return false;
  }
  const std::string& command = words[0];
  vtkImageData* a = this->Kept(words[1]);
  vtkImageData* b = this->Kept(words[2]);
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

bool ViewerScript::ExpectMean(const Words& words)
{
  if (!this->Need(words, 5))
  {
    return false;
  }
  vtkImageData* a = this->Kept(words[1]);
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

bool ViewerScript::ExpectItem(const Words& words)
{
  std::array<float, 4> rect;
  return this->Need(words, 1) &&
    this->Check(this->App.GetPanel().GetItemRect(words[1], rect), "item '" + words[1] + "'");
}

bool ViewerScript::Baseline(const Words& words)
{
  if (!this->Need(words, 3))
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
  const ViewerPanel& panel = this->App.GetPanel();
  for (const std::string& key : panel.GetDynamicItems())
  {
    std::array<float, 4> rect;
    if (panel.GetItemRect(key, rect))
    {
      // The text may be longer or shorter in another run: up to the panel's right edge.
      const int x = static_cast<int>(std::floor(rect[0]));
      boxes.push_back({ x,
        static_cast<int>(std::floor(rect[1])) - 1, // descenders pass the line by a pixel
        std::max(static_cast<int>(std::ceil(rect[2])), ViewerScene::PanelWidth - 16 - x),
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
