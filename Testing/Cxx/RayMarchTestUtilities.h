// Helpers shared by the rendering tests: one render window, both mappers, images out.
#ifndef RayMarchTestUtilities_h
#define RayMarchTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkRayMarchReferenceRenderer;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

namespace raymarch_test
{
/// The errors and warnings an object emits, kept as text (observers on it).
struct Messages
{
  std::string Errors;
  std::string Warnings;
  vtkNew<vtkCallbackCommand> Callback;

  explicit Messages(vtkObject* object);
  /// How many times `what` occurs in `text`.
  static size_t Count(const std::string& text, const std::string& what);
  void Clear();
};

/// The analytic phantom (vtkRayMarchPhantomSource), nx x ny x nz (or n^3) points of `type`.
vtkSmartPointer<vtkImageData> Phantom(int nx, int ny, int nz, int type = VTK_SHORT);
vtkSmartPointer<vtkImageData> Phantom(int n, int type = VTK_SHORT);

/// An n^3 float volume: a block of value `inside` in a one-voxel shell of 0 (air); inside,
/// the gradient is zero.
vtkSmartPointer<vtkImageData> ShelledBlock(int n, double inside);

/// Render `window` and read back its RGB pixels.
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window);

/**
 * Render only `volume`'s mapper into a float RGBA framebuffer of the window's size (cleared
 * to 0, depth 1) with `renderer`'s camera, and read it back: the shader's own output,
 * unclamped, premultiplied. Rows bottom to top, 4 floats a pixel. `depth`, when given,
 * receives the depth buffer (window coordinates in [0, 1], 1 where nothing was written);
 * `glError`, when given, the first OpenGL error raised by the window's render or by the
 * mapper's draw (GL_NO_ERROR when none; the framebuffer's own set-up is not counted).
 */
std::vector<float> RenderVolumeToFloat(vtkRenderWindow* window,
  vtkRenderer* renderer,
  vtkVolume* volume,
  std::vector<float>* depth = nullptr,
  unsigned int* glError = nullptr);

/**
 * `reference`'s premultiplied RGBA (rows bottom to top, 4 floats a pixel) of `image` with
 * `property`, `volume`'s matrix and `renderer`'s camera, in a `size` x `size` image (aspect
 * 1), after whatever else the caller gave it (its step, planes, ...); empty when it fails.
 */
std::vector<float> ReferenceRGBA(vtkRayMarchReferenceRenderer* reference,
  vtkImageData* image,
  vtkVolumeProperty* property,
  vtkRenderer* renderer,
  vtkVolume* volume,
  int size);

/// Drain every OpenGL error flag; returns the first one (GL_NO_ERROR when none).
unsigned int DrainGLErrors();

/// Write `image` as PNG to `path`; returns false on failure.
bool WritePNG(vtkImageData* image, const std::string& path);

/// The folder for this test's output images (created): $RAYMARCH_TEST_OUTPUT or ".".
std::string OutputDirectory();

/// The trunk CT (Data/ct-trunk-totalsegmentator.nii.gz) when present ($RAYMARCH_SHARED_DATA
/// or the configured RAYMARCH_SHARED_DATA_DIR), else empty.
std::string SharedTrunkCT();

/// Exit code that ctest reads as "skipped" (SKIP_RETURN_CODE).
constexpr int SkipCode = 77;
}

#endif
