// The shared part of the numerical-stability families (TestStabilityCommon.h says what each
// piece does): the static library raymarch_stability_common.
#include "TestStabilityCommon.h"

namespace stability
{
Frame RenderFloat(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume)
{
  Frame frame;
  const int* size = window->GetSize();
  frame.Width = size[0];
  frame.Height = size[1];
  frame.RGBA =
    raymarch_test::RenderVolumeToFloat(window, renderer, volume, nullptr, &frame.GLError);
  return frame;
}

::testing::AssertionResult Bounded(const Frame& frame)
{
  if (frame.RGBA.empty())
  {
    return ::testing::AssertionFailure() << "empty frame";
  }
  for (size_t p = 0; p < frame.RGBA.size(); p += 4)
  {
    for (int c = 0; c < 4; ++c)
    {
      const float v = frame.RGBA[p + c];
      if (!std::isfinite(v) || v < 0.0f || v > 1.0f)
      {
        return ::testing::AssertionFailure()
          << "pixel (" << (p / 4) % frame.Width << ", " << (p / 4) / frame.Width << ") channel "
          << c << " = " << v;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      if (frame.RGBA[p + c] > frame.RGBA[p + 3] + 1e-5f)
      {
        return ::testing::AssertionFailure()
          << "pixel (" << (p / 4) % frame.Width << ", " << (p / 4) / frame.Width << ") colour "
          << frame.RGBA[p + c] << " above alpha " << frame.RGBA[p + 3];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

double Coverage(const Frame& frame, float threshold)
{
  size_t covered = 0;
  for (size_t p = 3; p < frame.RGBA.size(); p += 4)
  {
    covered += frame.RGBA[p] > threshold;
  }
  return frame.RGBA.empty() ? 0.0 : static_cast<double>(covered) / frame.Pixels();
}

size_t NonFinite(const Frame& frame)
{
  return static_cast<size_t>(
    std::count_if(frame.RGBA.begin(), frame.RGBA.end(), [](float v) { return !std::isfinite(v); }));
}

double MaxDifference(const Frame& a, const Frame& b)
{
  if (a.RGBA.size() != b.RGBA.size())
  {
    return HUGE_VAL;
  }
  double worst = 0.0;
  for (size_t i = 0; i < a.RGBA.size(); ++i)
  {
    const double d = std::abs(static_cast<double>(a.RGBA[i]) - b.RGBA[i]);
    if (!std::isfinite(d))
    {
      return HUGE_VAL;
    }
    worst = std::max(worst, d);
  }
  return worst;
}

double ShareAbove(const Frame& a, const Frame& b, double tolerance)
{
  size_t above = 0;
  for (size_t i = 0; i < a.RGBA.size(); ++i)
  {
    above += !(std::abs(static_cast<double>(a.RGBA[i]) - b.RGBA[i]) <= tolerance);
  }
  return a.RGBA.empty() ? 0.0 : static_cast<double>(above) / a.RGBA.size();
}

Frame MirrorX(const Frame& in)
{
  Frame out = in;
  for (int y = 0; y < in.Height; ++y)
  {
    for (int x = 0; x < in.Width; ++x)
    {
      for (int c = 0; c < 4; ++c)
      {
        out.RGBA[4 * (static_cast<size_t>(y) * in.Width + x) + c] = in.At(in.Width - 1 - x, y, c);
      }
    }
  }
  return out;
}

vtkSmartPointer<vtkImageData> Constant(int nx,
  int ny,
  int nz,
  double value,
  int type,
  const double spacing[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  if (spacing)
  {
    image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  }
  image->AllocateScalars(type, 1);
  image->GetPointData()->GetScalars()->Fill(value);
  return image;
}

vtkRenderWindow* SharedWindow()
{
  static vtkRenderWindow* window = nullptr;
  if (!window)
  {
    window = vtkRenderWindow::New();
    window->SetMultiSamples(0);
    window->SetOffScreenRendering(1);
  }
  return window;
}

Scene::Scene(vtkImageData* image, int size)
{
  this->Window->SetSize(size, size);
  this->Window->AddRenderer(this->Renderer);
  if (image)
  {
    this->Mapper->SetInputData(image);
  }
  this->Mapper->SetMaximumNumberOfSamples(0);
  this->Mapper->SetAutoAdjustSampleDistances(0);
  this->Mapper->SetSampleDistance(0.5);
  this->Property->SetColor(this->Color);
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetInterpolationTypeToLinear();
  this->Property->SetScalarOpacityUnitDistance(1.0);
  if (image && image->GetPointData()->GetScalars())
  {
    double range[2];
    image->GetPointData()->GetScalars()->GetFiniteRange(range, 0);
    if (!(range[0] <= range[1]))
    {
      range[0] = range[1] = 0.0;
    }
    this->Ramp(range, 0.05);
  }
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Renderer->AddVolume(this->Volume);
  this->Renderer->ResetCamera();
  this->Renderer->GetActiveCamera()->Azimuth(25);
  this->Renderer->GetActiveCamera()->Elevation(15);
  this->Renderer->ResetCameraClippingRange();
  this->Log.reset(new Messages(this->Mapper));
}

Scene::~Scene()
{
  this->Mapper->ReleaseGraphicsResources(this->Window);
  for (auto& other : this->Others)
  {
    other->ReleaseGraphicsResources(this->Window);
  }
  this->Renderer->RemoveAllViewProps();
  this->Renderer->ReleaseGraphicsResources(this->Window);
  this->Window->RemoveRenderer(this->Renderer);
}

void Scene::Ramp(const double range[2], double opacity)
{
  const double lo = range[0];
  const double hi = range[1] > range[0] ? range[1] : range[0] + 1.0;
  this->Color->RemoveAllPoints();
  this->Color->AddRGBPoint(lo, 0.0, 0.0, 0.0);
  this->Color->AddRGBPoint(lo + 0.5 * (hi - lo), 1.0, 0.5, 0.2);
  this->Color->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  this->Opacity->RemoveAllPoints();
  this->Opacity->AddPoint(lo, 0.0);
  this->Opacity->AddPoint(hi, opacity);
}

void Scene::Uniform(const double rgb[3], double alpha)
{
  this->Color->RemoveAllPoints();
  this->Color->AddRGBPoint(-1e30, rgb[0], rgb[1], rgb[2]);
  this->Color->AddRGBPoint(1e30, rgb[0], rgb[1], rgb[2]);
  this->Opacity->RemoveAllPoints();
  this->Opacity->AddPoint(-1e30, alpha);
  this->Opacity->AddPoint(1e30, alpha);
}

void Scene::LookAlong(int axis, int sign, double scale, double distance)
{
  double bounds[6];
  this->Volume->GetBounds(bounds);
  double centre[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  double extent = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    extent = std::max(extent, bounds[2 * a + 1] - bounds[2 * a]);
  }
  if (distance <= 0.0)
  {
    distance = 4.0 * (extent > 0.0 ? extent : 1.0);
  }
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double position[3] = { centre[0], centre[1], centre[2] };
  position[axis] -= sign * distance;
  double up[3] = { 0, 0, 0 };
  up[axis == 2 ? 1 : 2] = 1.0;
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  camera->SetViewUp(up);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(scale);
  this->Renderer->ResetCameraClippingRange();
}

Frame Scene::FloatWith(vtkAbstractVolumeMapper* other)
{
  this->Others.emplace_back(other);
  this->Volume->SetMapper(other);
  Frame frame = this->Float();
  this->Volume->SetMapper(this->Mapper);
  return frame;
}

vtkSmartPointer<vtkGPUVolumeRayCastMapper> VTKMapper(vtkImageData* image, double step)
{
  auto vtk = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  vtk->SetInputData(image);
  vtk->SetAutoAdjustSampleDistances(0);
  vtk->SetSampleDistance(step);
  vtk->SetUseJittering(0);
  return vtk;
}

::testing::AssertionResult AlphaNonDecreasing(Scene& scene, int longest)
{
  const int cap = scene.Mapper->GetMaximumNumberOfSamples();
  const std::string warnings = scene.Log->Warnings;
  std::vector<int> caps;
  for (int n = 1; n <= longest; n *= 2)
  {
    caps.push_back(n);
  }
  caps.push_back(cap);
  Frame previous;
  int previousCap = 0;
  ::testing::AssertionResult result = ::testing::AssertionSuccess();
  for (int n : caps)
  {
    scene.Mapper->SetMaximumNumberOfSamples(n);
    Frame frame = scene.Float();
    if (frame.GLError != GL_NO_ERROR)
    {
      result = ::testing::AssertionFailure() << "OpenGL error " << frame.GLError << " at cap " << n;
      break;
    }
    auto bounded = Bounded(frame);
    if (!bounded)
    {
      result = ::testing::AssertionFailure() << "cap " << n << ": " << bounded.message();
      break;
    }
    if (!previous.RGBA.empty())
    {
      for (size_t p = 3; p < frame.RGBA.size(); p += 4)
      {
        if (frame.RGBA[p] < previous.RGBA[p] - 1e-6f)
        {
          result = ::testing::AssertionFailure()
            << "alpha decreases at pixel " << p / 4 << " from " << previous.RGBA[p] << " (cap "
            << previousCap << ") to " << frame.RGBA[p] << " (cap " << n << ")";
          break;
        }
      }
      if (!result)
      {
        break;
      }
    }
    previous = std::move(frame);
    previousCap = n;
  }
  scene.Mapper->SetMaximumNumberOfSamples(cap);
  scene.Log->Warnings = warnings;
  return result;
}

Frame Checked(Scene& scene, const std::string& label, int longest)
{
  Frame frame = scene.Float();
  EXPECT_EQ(frame.GLError, static_cast<unsigned int>(GL_NO_ERROR)) << label;
  EXPECT_TRUE(Bounded(frame)) << label;
  if (longest > 0)
  {
    EXPECT_TRUE(AlphaNonDecreasing(scene, longest)) << label;
  }
  return frame;
}

Frame CheckedAlongRays(Scene& scene, const std::string& label, int longest)
{
  return Checked(scene, label, longest);
}

void Report(const std::string& line)
{
  std::cout << "[stability] " << line << std::endl;
}

std::string Fmt(double v, int precision)
{
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

int Max3DTextureSize(Scene& scene)
{
  scene.Window->Render();
  scene.Window->MakeCurrent();
  GLint size = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &size);
  DrainGLErrors();
  return size;
}
}
