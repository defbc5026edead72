// Helpers shared by the rendering tests: one render window, both mappers, images out.
#ifndef RayMarchTestUtilities_h
#define RayMarchTestUtilities_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkRenderWindow;
class vtkVolumeMapper;

namespace raymarch_test
{
/// Render `window` and read back its RGB pixels.
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window);

/// Write `image` as PNG to `path`; returns false on failure.
bool WritePNG(vtkImageData* image, const std::string& path);

/// The folder for this test's output images (created): $RAYMARCH_TEST_OUTPUT or ".".
std::string OutputDirectory();

/// The trunk CT of ../shared/data when present ($RAYMARCH_SHARED_DATA or the configured
/// path), else empty.
std::string SharedTrunkCT();

/// Exit code that ctest reads as "skipped" (SKIP_RETURN_CODE).
constexpr int SkipCode = 77;
}

#endif
