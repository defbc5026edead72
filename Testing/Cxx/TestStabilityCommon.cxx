// Shared by the numerical-stability families (TestStability<Family>.cxx): each family's file
// includes this one (it is not compiled on its own), so that every family is one small
// executable. What every case asserts:
//   - no crash, no OpenGL error after the render (glGetError() == GL_NO_ERROR);
//   - the float readback (the shader's own output, unclamped, premultiplied) is finite, every
//     channel in [0, 1], and no colour above its alpha;
//   - alpha never decreases along a ray: rendered with MaximumNumberOfSamples 1, 2, 4, ...
//     (each a longer prefix of the same rays), alpha is non-decreasing per pixel;
//   - the documented behaviour (converges, clamps, or refuses with an error whose text is
//     checked through observers).
#include "RayMarchTestUtilities.h"

#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace stability
{
/// One 8-bit level: the tolerance for "the same image".
constexpr double Level = 1.0 / 255.0;

using raymarch_test::Messages;

/// A float RGBA readback, rows bottom to top, and the OpenGL error flag after the render.
struct Frame
{
  std::vector<float> RGBA;
  int Width = 0;
  int Height = 0;
  unsigned int GLError = GL_NO_ERROR;

  float At(int x, int y, int c) const
  {
    return this->RGBA[4 * (static_cast<size_t>(y) * this->Width + x) + c];
  }
  float Alpha(int x, int y) const { return this->At(x, y, 3); }
  size_t Pixels() const { return this->RGBA.size() / 4; }
};

using raymarch_test::DrainGLErrors;

/**
 * Render `volume`'s mapper alone into a float RGBA framebuffer of the window's size (cleared
 * to 0, depth 1) with `renderer`'s camera and read it back (as
 * raymarch_test::RenderVolumeToFloat), recording the OpenGL error flag raised by the window's
 * render or by the mapper's.
 */
inline Frame RenderFloat(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume)
{
  Frame frame;
  const int* size = window->GetSize();
  frame.Width = size[0];
  frame.Height = size[1];
  frame.RGBA =
    raymarch_test::RenderVolumeToFloat(window, renderer, volume, nullptr, &frame.GLError);
  return frame;
}

/// Every value finite and in [0, 1], no colour above its alpha (premultiplied output).
inline ::testing::AssertionResult Bounded(const Frame& frame)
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

/// Share of pixels whose alpha exceeds `threshold`.
inline double Coverage(const Frame& frame, float threshold = 0.0f)
{
  size_t covered = 0;
  for (size_t p = 3; p < frame.RGBA.size(); p += 4)
  {
    covered += frame.RGBA[p] > threshold;
  }
  return frame.RGBA.empty() ? 0.0 : static_cast<double>(covered) / frame.Pixels();
}

/// Number of non-finite values.
inline size_t NonFinite(const Frame& frame)
{
  return static_cast<size_t>(
    std::count_if(frame.RGBA.begin(), frame.RGBA.end(), [](float v) { return !std::isfinite(v); }));
}

/// Largest |a - b| over every channel (infinite when the sizes differ or a value is not
/// finite).
inline double MaxDifference(const Frame& a, const Frame& b)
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

/// Share of values whose |a - b| exceeds `tolerance`.
inline double ShareAbove(const Frame& a, const Frame& b, double tolerance)
{
  size_t above = 0;
  for (size_t i = 0; i < a.RGBA.size(); ++i)
  {
    above += !(std::abs(static_cast<double>(a.RGBA[i]) - b.RGBA[i]) <= tolerance);
  }
  return a.RGBA.empty() ? 0.0 : static_cast<double>(above) / a.RGBA.size();
}

/// The frame mirrored left to right.
inline Frame MirrorX(const Frame& in)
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

/// The phantom (vtkRayMarchPhantomSource), n^3 points of `type`.
inline vtkSmartPointer<vtkImageData> Phantom(int nx, int ny, int nz, int type = VTK_SHORT)
{
  vtkNew<vtkRayMarchPhantomSource> source;
  source->SetDimensions(nx, ny, nz);
  source->SetOutputScalarType(type);
  source->Update();
  vtkSmartPointer<vtkImageData> image = source->GetOutput();
  return image;
}
inline vtkSmartPointer<vtkImageData> Phantom(int n, int type = VTK_SHORT)
{
  return Phantom(n, n, n, type);
}

/// An n^3 float volume whose value depends on the slice only: value(k), k = 0 ... n - 1.
template<typename Value>
vtkSmartPointer<vtkImageData> Layers(int n, Value value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    v[i] = static_cast<float>(value(static_cast<int>(i / (static_cast<vtkIdType>(n) * n))));
  }
  return image;
}

/// An image of `dims` points and `type`, every scalar `value`.
inline vtkSmartPointer<vtkImageData> Constant(int nx,
  int ny,
  int nz,
  double value,
  int type = VTK_FLOAT,
  const double spacing[3] = nullptr)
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

/**
 * The process's one render window. Every vtkXOpenGLRenderWindow opens its own X connection
 * and Xvfb runs out of them after about a hundred windows in one process, so the scenes share
 * one window (left alive until the process ends, so that no teardown order matters).
 */
inline vtkRenderWindow* SharedWindow()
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

/// A renderer in the shared window, our mapper in a volume with its own property.
struct Scene
{
  vtkRenderWindow* Window = SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRayMarchVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  std::unique_ptr<Messages> Log;
  std::vector<vtkSmartPointer<vtkAbstractVolumeMapper>> Others; // released with the scene

  explicit Scene(vtkImageData* image, int size = 64)
  {
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
    if (image)
    {
      this->Mapper->SetInputData(image);
    }
    this->Mapper->SetMaximumNumberOfSamples(0);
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

  ~Scene()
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
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Colour black -> orange -> white and opacity 0 -> `opacity` over `range`.
  void Ramp(const double range[2], double opacity)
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

  /// Constant colour `rgb` and constant opacity `alpha` over every scalar.
  void Uniform(const double rgb[3], double alpha)
  {
    this->Color->RemoveAllPoints();
    this->Color->AddRGBPoint(-1e30, rgb[0], rgb[1], rgb[2]);
    this->Color->AddRGBPoint(1e30, rgb[0], rgb[1], rgb[2]);
    this->Opacity->RemoveAllPoints();
    this->Opacity->AddPoint(-1e30, alpha);
    this->Opacity->AddPoint(1e30, alpha);
  }

  /**
   * Parallel projection looking along +axis (sign > 0) or -axis through the centre of the
   * volume's bounds, with `scale` the parallel scale (half the viewport height); the camera
   * is `distance` away from the focal point.
   */
  void LookAlong(int axis, int sign, double scale, double distance = 0.0)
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

  Frame Float() { return RenderFloat(this->Window, this->Renderer, this->Volume); }

  /// Render with another mapper in the same volume (e.g. vtkGPUVolumeRayCastMapper).
  Frame FloatWith(vtkAbstractVolumeMapper* other)
  {
    this->Others.emplace_back(other);
    this->Volume->SetMapper(other);
    Frame frame = this->Float();
    this->Volume->SetMapper(this->Mapper);
    return frame;
  }

  /// 8-bit RGB of the whole window.
  vtkSmartPointer<vtkImageData> Capture() { return raymarch_test::Capture(this->Window); }
};

/// vtkGPUVolumeRayCastMapper set as VTK's parity tests set it (no auto-adjust, no jitter).
inline vtkSmartPointer<vtkGPUVolumeRayCastMapper> VTKMapper(vtkImageData* image, double step)
{
  auto vtk = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  vtk->SetInputData(image);
  vtk->SetAutoAdjustSampleDistances(0);
  vtk->SetSampleDistance(step);
  vtk->SetUseJittering(0);
  return vtk;
}

/**
 * Alpha never decreases along a ray: render with MaximumNumberOfSamples 1, 2, 4, ... up to
 * `longest` (then 0, every sample), each a longer prefix of the same rays; every frame must
 * be bounded, without an OpenGL error, and alpha non-decreasing per pixel from one to the
 * next. The mapper's settings and its message log are restored.
 */
inline ::testing::AssertionResult AlphaNonDecreasing(Scene& scene, int longest = 4096)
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

/**
 * The per-case invariants of one render: no OpenGL error, bounded, and (unless `longest` is
 * 0) alpha non-decreasing along the rays up to `longest` samples; returns the frame.
 */
inline Frame Checked(Scene& scene, const std::string& label, int longest = 256)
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

/// Checked() with the ray-prefix check up to `longest` samples.
inline Frame CheckedAlongRays(Scene& scene, const std::string& label, int longest = 4096)
{
  return Checked(scene, label, longest);
}

/// A line of figures for the report, on stdout (ctest -V shows them).
inline void Report(const std::string& line)
{
  std::cout << "[stability] " << line << std::endl;
}

inline std::string Fmt(double v, int precision = 6)
{
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

/// The largest 3D texture of the scene's context.
inline int Max3DTextureSize(Scene& scene)
{
  scene.Window->Render();
  scene.Window->MakeCurrent();
  GLint size = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &size);
  DrainGLErrors();
  return size;
}
}
