// raymarch-benchmark's PNG plots (VTK's charts, off screen): error versus frame time per
// scene, error versus step, cost versus volume size. Without the chart modules
// (RAYMARCH_BENCHMARK_PLOTS undefined) PlotAll only leaves a note.

#include "BenchmarkCommon.h"

#ifdef RAYMARCH_BENCHMARK_PLOTS
#include <vtkAxis.h>
#include <vtkChart.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkType.h>
#include <vtkWindowToImageFilter.h>
#endif

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace raymarchBenchmark
{
#ifdef RAYMARCH_BENCHMARK_PLOTS
namespace
{
// Colours and line styles of the series.
void StyleFor(const std::string& series, unsigned char rgb[3], int& lineType)
{
  const bool vtk = series.rfind("VTK", 0) == 0;
  lineType = series.find("jitter") != std::string::npos ? vtkPen::DASH_LINE : vtkPen::SOLID_LINE;
  if (vtk)
  {
    rgb[0] = 214, rgb[1] = 39, rgb[2] = 40;
  }
  else if (series.find("first-order") != std::string::npos)
  {
    rgb[0] = 44, rgb[1] = 160, rgb[2] = 44;
  }
  else if (series.find("skipping") != std::string::npos)
  {
    rgb[0] = 148, rgb[1] = 103, rgb[2] = 189;
  }
  else if (series.find("exact") != std::string::npos)
  {
    rgb[0] = 96, rgb[1] = 96, rgb[2] = 96;
    lineType = vtkPen::DASH_LINE;
  }
  else if (series.find("halved") != std::string::npos)
  {
    rgb[0] = 23, rgb[1] = 190, rgb[2] = 207;
  }
  else if (series.find("progressive, step 1/2") != std::string::npos)
  {
    rgb[0] = 148, rgb[1] = 103, rgb[2] = 189;
  }
  else if (series.find("pre-integrated") != std::string::npos ||
    series.find("refined") != std::string::npos)
  {
    rgb[0] = 255, rgb[1] = 127, rgb[2] = 14;
  }
  else
  {
    rgb[0] = 31, rgb[1] = 119, rgb[2] = 180;
  }
  // The gradient steps and image sizes of one mapper: lighter for smaller h or images.
  if (series.find("h=0.5") != std::string::npos || series.find(" 128x") != std::string::npos)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = static_cast<unsigned char>(rgb[c] + (255 - rgb[c]) / 2);
    }
  }
  if (series.find("h=2") != std::string::npos || series.find(" 512x") != std::string::npos)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = static_cast<unsigned char>(rgb[c] / 2);
    }
    lineType = vtkPen::DOT_LINE;
  }
}

bool Plot(const fs::path& path,
  const std::string& title,
  const std::string& xTitle,
  const std::string& yTitle,
  const std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>& series,
  bool legendLeft = false)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(960, 640);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(
    legendLeft ? vtkChartLegend::LEFT : vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (const auto& s : series)
  {
    if (s.second.empty())
    {
      continue;
    }
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(xTitle.c_str());
    y->SetName(s.first.c_str());
    for (const auto& p : s.second)
    {
      x->InsertNextValue(p.first);
      y->InsertNextValue(p.second);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetLabel(s.first);
    unsigned char rgb[3];
    int lineType;
    StyleFor(s.first, rgb, lineType);
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(2.0);
    line->GetPen()->SetLineType(lineType);
    if (auto* points = vtkPlotPoints::SafeDownCast(line))
    {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(7);
    }
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0;
}
} // namespace
#endif

void PlotAll(const fs::path& dir,
  const std::vector<Record>& records,
  std::vector<std::string>& notes)
{
#ifdef RAYMARCH_BENCHMARK_PLOTS
  using Points = std::vector<std::pair<double, double>>;
  using Series = std::vector<std::pair<std::string, Points>>;
  // The points of the curve named `name`, a new curve at the end when there is none yet.
  auto curve = [](Series& series, const std::string& name) -> Points&
  {
    auto it =
      std::find_if(series.begin(), series.end(), [&](const auto& s) { return s.first == name; });
    if (it == series.end())
    {
      series.push_back({ name, {} });
      it = series.end() - 1;
    }
    return it->second;
  };
  // The refinement run: error versus wall time since the view stopped, per CT scene.
  std::vector<std::string> refined;
  for (const Record& r : records)
  {
    if (r.Kind == "refinement" &&
      std::find(refined.begin(), refined.end(), r.Scene) == refined.end())
    {
      refined.push_back(r.Scene);
    }
  }
  for (const std::string& scene : refined)
  {
    Series series;
    for (const Record& r : records)
    {
      if (r.Kind == "refinement" && r.Scene == scene && r.HaveMetrics)
      {
        curve(series, r.Series).push_back({ r.MedianMs / 1000.0, std::max(r.Metrics.RMSE, 0.01) });
      }
    }
    const fs::path path = dir / ("refinement-" + scene + ".png");
    if (Plot(path,
          "Once the view stops: " + scene + " (ours: the mean so far; VTK: one frame a step)",
          "wall time since the view stopped (s)",
          "RMSE against the reference (8-bit levels)",
          series))
    {
      notes.push_back("plot " + path.string());
    }
  }
  std::vector<std::string> scenes;
  for (const Record& r : records)
  {
    if (r.Kind == "sweep" && std::find(scenes.begin(), scenes.end(), r.Scene) == scenes.end())
    {
      scenes.push_back(r.Scene);
    }
  }
  for (const std::string& scene : scenes)
  {
    Series series;
    for (const Record& r : records)
    {
      if (r.Kind != "sweep" || r.Scene != scene || !r.HaveMetrics)
      {
        continue;
      }
      // RMSE 0 cannot go on a log axis: floor at 0.01 levels.
      curve(series, r.Series).push_back({ r.MedianMs, std::max(r.Metrics.RMSE, 0.01) });
    }
    double largest = 0.0, smallest = VTK_DOUBLE_MAX;
    for (const Record& r : records)
    {
      if (r.Kind == "sweep" && r.Scene == scene)
      {
        largest = std::max(largest, r.SampleDistanceInVoxels);
        smallest = std::min(smallest, r.SampleDistanceInVoxels);
      }
    }
    const fs::path path = dir / ("performance-" + scene + ".png");
    if (Plot(path,
          "Error versus frame time: " + scene + " (step " + VoxelsLabel(largest) + " .. " +
            VoxelsLabel(smallest) + " voxel along each curve)",
          "median frame time (ms)",
          "RMSE against the reference (8-bit levels)",
          series))
    {
      notes.push_back("plot " + path.string());
    }
  }
  // Per composite scene: error versus step, post-classified, pre-integrated and
  // pre-integration's exact integral.
  for (const std::string& scene : scenes)
  {
    Series bySampleDistance;
    for (const Record& r : records)
    {
      if (r.Scene != scene || !r.HaveMetrics)
      {
        continue;
      }
      const bool sweep = r.Kind == "sweep" && r.Mapper == "raymarch";
      const char* name = r.Kind == "pre-integration-bound" ? "exact pre-integration"
        : sweep && r.Series == "ours pre-integrated"       ? "pre-integrated (ours)"
        : sweep && r.Series == "ours corrected"            ? "post-classified (ours)"
                                                           : nullptr;
      if (name)
      {
        curve(bySampleDistance, name)
          .push_back({ r.SampleDistanceInVoxels, std::max(r.Metrics.RMSE, 0.01) });
      }
    }
    if (bySampleDistance.size() < 3)
    {
      continue; // the isosurface scene, or a run without the bound
    }
    const fs::path path = dir / ("pre-integration-" + scene + ".png");
    if (Plot(path,
          "Error versus step: " + scene +
            ", post-classified, pre-integrated and pre-integration's exact integral",
          "step (voxels)",
          "RMSE against the reference (8-bit levels)",
          bySampleDistance,
          true))
    {
      notes.push_back("plot " + path.string());
    }
  }
  Series scaling;
  for (const Record& r : records)
  {
    if (r.Kind != "scaling")
    {
      continue;
    }
    curve(scaling, r.Series).push_back({ static_cast<double>(r.VolumeSize), r.MedianMs });
  }
  if (!scaling.empty())
  {
    const fs::path path = dir / "performance-scaling.png";
    if (Plot(path,
          "Cost versus volume size (phantom, 1 voxel step), one curve per image size",
          "voxels along each axis",
          "median frame time (ms)",
          scaling,
          true))
    {
      notes.push_back("plot " + path.string());
    }
  }
#else
  (void)dir;
  (void)records;
  notes.push_back("no plots: built without VTK's chart modules");
#endif
}
} // namespace raymarchBenchmark
