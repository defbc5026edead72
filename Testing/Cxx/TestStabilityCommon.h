// Shared by the numerical-stability families (TestStability<Family>.cxx, one small
// executable each): the static library raymarch_stability_common (TestStabilityCommon.cxx)
// that every family links. What every case asserts:
//   - no crash, no OpenGL error after the render (glGetError() == GL_NO_ERROR);
//   - the float readback (the shader's own output, unclamped, premultiplied) is finite, every
//     channel in [0, 1], and no colour above its alpha;
//   - alpha never decreases along a ray: rendered with MaximumNumberOfSamples 1, 2, 4, ...
//     (each a longer prefix of the same rays), alpha is non-decreasing per pixel;
//   - the documented behaviour (converges, clamps, or refuses with an error whose text is
//     checked through observers).
#ifndef TestStabilityCommon_h
#define TestStabilityCommon_h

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

using raymarch_test::DrainGLErrors;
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

/**
 * Render `volume`'s mapper alone into a float RGBA framebuffer of the window's size (cleared
 * to 0, depth 1) with `renderer`'s camera and read it back (as
 * raymarch_test::RenderVolumeToFloat), recording the OpenGL error flag raised by the window's
 * render or by the mapper's.
 */
Frame RenderFloat(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume);

/// Every value finite and in [0, 1], no colour above its alpha (premultiplied output).
::testing::AssertionResult Bounded(const Frame& frame);

/// Share of pixels whose alpha exceeds `threshold`.
double Coverage(const Frame& frame, float threshold = 0.0f);

/// Number of non-finite values.
size_t NonFinite(const Frame& frame);

/// Largest |a - b| over every channel (infinite when the sizes differ or a value is not
/// finite).
double MaxDifference(const Frame& a, const Frame& b);

/// Share of values whose |a - b| exceeds `tolerance`.
double ShareAbove(const Frame& a, const Frame& b, double tolerance);

/// The frame mirrored left to right.
Frame MirrorX(const Frame& in);

using raymarch_test::Phantom; // nx x ny x nz (or n^3) points of a type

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
vtkSmartPointer<vtkImageData> Constant(int nx,
  int ny,
  int nz,
  double value,
  int type = VTK_FLOAT,
  const double spacing[3] = nullptr);

/**
 * The process's one render window. Every vtkXOpenGLRenderWindow opens its own X connection
 * and Xvfb runs out of them after about a hundred windows in one process, so the scenes share
 * one window (left alive until the process ends, so that no teardown order matters).
 */
vtkRenderWindow* SharedWindow();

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

  explicit Scene(vtkImageData* image, int size = 64);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Colour black -> orange -> white and opacity 0 -> `opacity` over `range`.
  void Ramp(const double range[2], double opacity);

  /// Constant colour `rgb` and constant opacity `alpha` over every scalar.
  void Uniform(const double rgb[3], double alpha);

  /**
   * Parallel projection looking along +axis (sign > 0) or -axis through the centre of the
   * volume's bounds, with `scale` the parallel scale (half the viewport height); the camera
   * is `distance` away from the focal point.
   */
  void LookAlong(int axis, int sign, double scale, double distance = 0.0);

  Frame Float() { return RenderFloat(this->Window, this->Renderer, this->Volume); }

  /// Render with another mapper in the same volume (e.g. vtkGPUVolumeRayCastMapper).
  Frame FloatWith(vtkAbstractVolumeMapper* other);

  /// 8-bit RGB of the whole window.
  vtkSmartPointer<vtkImageData> Capture() { return raymarch_test::Capture(this->Window); }
};

/// vtkGPUVolumeRayCastMapper set as VTK's parity tests set it (no auto-adjust, no jitter).
vtkSmartPointer<vtkGPUVolumeRayCastMapper> VTKMapper(vtkImageData* image, double step);

/**
 * Alpha never decreases along a ray: render with MaximumNumberOfSamples 1, 2, 4, ... up to
 * `longest` (then 0, every sample), each a longer prefix of the same rays; every frame must
 * be bounded, without an OpenGL error, and alpha non-decreasing per pixel from one to the
 * next. The mapper's settings and its message log are restored.
 */
::testing::AssertionResult AlphaNonDecreasing(Scene& scene, int longest = 4096);

/**
 * The per-case invariants of one render: no OpenGL error, bounded, and (unless `longest` is
 * 0) alpha non-decreasing along the rays up to `longest` samples; returns the frame.
 */
Frame Checked(Scene& scene, const std::string& label, int longest = 256);

/// Checked() with the ray-prefix check up to `longest` samples.
Frame CheckedAlongRays(Scene& scene, const std::string& label, int longest = 4096);

/// A line of figures for the report, on stdout (ctest -V shows them).
void Report(const std::string& line);

std::string Fmt(double v, int precision = 6);

/// The largest 3D texture of the scene's context.
int Max3DTextureSize(Scene& scene);
}

#endif
